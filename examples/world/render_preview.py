#!/usr/bin/env python3
"""Convert a PGM occupancy map (P5 or P2) to a grayscale PNG so a person can look at it.

Standard library only (the PNG is written with zlib + struct).

    python3 render_preview.py house.pgm                 # writes house.png
    python3 render_preview.py house.pgm out.png --scale 3

With --scale 1 (the default) the PNG has one pixel per map cell and the same gray values as
the PGM, so it is a faithful copy of the map.
"""

import argparse
import struct
import sys
import zlib


def read_pgm(path):
    """Return (width, height, rows) with rows a list of bytes objects, top row first."""
    with open(path, "rb") as f:
        data = f.read()
    pos = 0
    fields = []
    # Header: magic, width, height, maxval, separated by whitespace; '#' starts a comment.
    while len(fields) < 4:
        while pos < len(data) and data[pos:pos + 1].isspace():
            pos += 1
        if pos >= len(data):
            raise ValueError(f"{path}: truncated PGM header")
        if data[pos:pos + 1] == b"#":
            while pos < len(data) and data[pos:pos + 1] not in (b"\n", b"\r"):
                pos += 1
            continue
        start = pos
        while pos < len(data) and not data[pos:pos + 1].isspace():
            pos += 1
        fields.append(data[start:pos])
    magic = fields[0]
    if magic not in (b"P5", b"P2"):
        raise ValueError(f"{path}: not a PGM (magic {magic!r})")
    width, height, maxval = (int(v) for v in fields[1:4])
    if maxval > 255:
        raise ValueError(f"{path}: 16-bit PGM is not supported")
    if magic == b"P5":
        pos += 1  # the single whitespace byte after maxval
        pixels = data[pos:pos + width * height]
        if len(pixels) != width * height:
            raise ValueError(f"{path}: expected {width * height} pixels, found {len(pixels)}")
    else:
        values = data[pos:].split()
        if len(values) < width * height:
            raise ValueError(f"{path}: expected {width * height} pixels, found {len(values)}")
        pixels = bytes(int(v) for v in values[:width * height])
    if maxval != 255:
        pixels = bytes(p * 255 // maxval for p in pixels)
    rows = [pixels[r * width:(r + 1) * width] for r in range(height)]
    return width, height, rows


def png_chunk(kind, payload):
    body = kind + payload
    return struct.pack(">I", len(payload)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)


def write_png_gray(path, width, height, rows):
    """Write 8-bit grayscale rows (top row first) as a PNG."""
    raw = b"".join(b"\x00" + row for row in rows)  # filter type 0 on every row
    png = b"\x89PNG\r\n\x1a\n"
    png += png_chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0))
    png += png_chunk(b"IDAT", zlib.compress(raw, 9))
    png += png_chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(png)


def scale_rows(rows, scale):
    if scale == 1:
        return rows
    out = []
    for row in rows:
        wide = bytes(b for b in row for _ in range(scale))
        out.extend([wide] * scale)
    return out


def pgm_to_png(pgm_path, png_path, scale=1):
    width, height, rows = read_pgm(pgm_path)
    write_png_gray(png_path, width * scale, height * scale, scale_rows(rows, scale))
    return width * scale, height * scale


def main(argv):
    parser = argparse.ArgumentParser(description="Convert a PGM map to a PNG preview.")
    parser.add_argument("pgm")
    parser.add_argument("png", nargs="?", help="output file (default: the PGM name with .png)")
    parser.add_argument("--scale", type=int, default=1, help="pixels per map cell (default 1)")
    args = parser.parse_args(argv)
    if args.scale < 1:
        parser.error("--scale must be at least 1")
    out = args.png or (args.pgm[:-4] if args.pgm.lower().endswith(".pgm") else args.pgm) + ".png"
    try:
        w, h = pgm_to_png(args.pgm, out, args.scale)
    except (OSError, ValueError) as e:
        print(f"render_preview: {e}", file=sys.stderr)
        return 1
    print(f"wrote {out} ({w} x {h})")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
