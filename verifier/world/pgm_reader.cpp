// PGM (netpbm "portable graymap"): "P5" binary or "P2" text, then width, height and maxval as
// decimal numbers separated by whitespace, with '#' comments to the end of a line anywhere in
// the header; one whitespace character; then the samples, top row first. maxval < 256 means
// one byte per binary sample, otherwise two, most significant first.

#include "world/file_io.h"
#include "world/image_reader.h"
#include "world/load_error.h"

#include <cstdint>
#include <string>
#include <vector>

namespace rcl::verifier::detail {
namespace {

bool isSpace(int c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

/// Reads the header and text samples byte by byte, tracking the line for messages.
class PgmScanner {
public:
  explicit PgmScanner(InputFile& file) : file_(file) {}

  int line() const { return line_; }

  int get() {
    const int c = file_.get();
    if (c == '\n') {
      ++line_;
    }
    return c;
  }

  /// Skips whitespace and comments; returns the first other byte (or -1 at the end).
  int skipSpace() {
    while (true) {
      int c = get();
      if (c == '#') {
        while (c != '\n' && c != -1) {
          c = get();
        }
        continue;
      }
      if (!isSpace(c)) {
        return c;
      }
    }
  }

  /// A decimal number; `what` names it in errors. Values above 2^32 - 1 are reported as such.
  std::uint64_t number(const char* what, int first) {
    const int startLine = line_;
    if (first < '0' || first > '9') {
      throw LoadError::atLine(file_.display(), startLine,
                              std::string("expected ") + what + ", got " + shown(first));
    }
    std::uint64_t value = 0;
    int c = first;
    while (c >= '0' && c <= '9') {
      value = value * 10 + static_cast<std::uint64_t>(c - '0');
      if (value > 0xffffffffULL) {
        throw LoadError::atLine(file_.display(), startLine, std::string(what) + " is too large");
      }
      c = get();
    }
    if (c == '#') { // a comment straight after a number ends it, like whitespace
      while (c != '\n' && c != -1) {
        c = get();
      }
    }
    last_ = c;
    numberLine_ = startLine;
    return value;
  }

  /// The byte that ended the last number, and the line the number was on.
  int last() const { return last_; }
  int numberLine() const { return numberLine_; }

  static std::string shown(int c) {
    if (c == -1) {
      return "the end of the file";
    }
    if (c >= 0x21 && c < 0x7f) {
      return std::string("'") + static_cast<char>(c) + "'";
    }
    char text[16];
    std::snprintf(text, sizeof text, "byte 0x%02x", c);
    return text;
  }

private:
  InputFile& file_;
  int line_ = 1;
  int last_ = -1;
  int numberLine_ = 1;
};

[[noreturn]] void truncated(const InputFile& file, std::uint64_t width, std::uint64_t height,
                            const std::string& detail) {
  throw LoadError(file.display(), "",
                  "image data is truncated: the header says " + std::to_string(width) + " x " +
                      std::to_string(height) + " pixels, " + detail);
}

} // namespace

void readPgm(InputFile& file, ImageSink& sink) {
  PgmScanner scan(file);
  const int p = scan.get();
  const int kind = scan.get();
  if (p != 'P' || (kind != '2' && kind != '5')) {
    throw LoadError(file.display(), "", "not a PGM image (expected 'P2' or 'P5')");
  }
  const bool binary = kind == '5';
  const std::uint64_t width = scan.number("the image width", scan.skipSpace());
  const std::uint64_t height = scan.number("the image height", scan.skipSpace());
  const std::uint64_t maxValue = scan.number("the maximum grey value", scan.skipSpace());
  if (maxValue == 0 || maxValue > 65535) {
    throw LoadError::atLine(file.display(), scan.numberLine(),
                            "maximum grey value must be 1..65535, got " + std::to_string(maxValue));
  }
  if (!isSpace(scan.last())) {
    throw LoadError::atLine(file.display(), scan.line(),
                            "expected whitespace after the maximum grey value, got " +
                                PgmScanner::shown(scan.last()));
  }
  checkImageSize(file.display(), width, height);

  // Compare what the header promises with what the file holds before allocating anything.
  const std::uint64_t samples = width * height;
  const std::uint64_t bytesPerSample = maxValue > 255 ? 2 : 1;
  const std::uint64_t remaining = file.size() > file.position() ? file.size() - file.position() : 0;
  if (binary && remaining < samples * bytesPerSample) {
    truncated(file, width, height,
              "needing " + std::to_string(samples * bytesPerSample) + " bytes of pixels, but " +
                  std::to_string(remaining) + " follow the header");
  }
  if (!binary && remaining < 2 * samples - 1) {
    truncated(file, width, height,
              "needing at least " + std::to_string(2 * samples - 1) +
                  " bytes of text samples, but " + std::to_string(remaining) +
                  " follow the header");
  }

  ImageInfo info;
  info.width = static_cast<int>(width);
  info.height = static_cast<int>(height);
  info.channels = 1;
  info.maxValue = static_cast<std::uint32_t>(maxValue);
  sink.begin(info);

  std::vector<std::uint16_t> row(width);
  std::vector<unsigned char> bytes(binary ? width * bytesPerSample : 0);
  for (int y = 0; y < info.height; ++y) {
    if (binary) {
      if (file.read(bytes.data(), bytes.size()) != bytes.size()) {
        truncated(file, width, height, "but the file ends in row " + std::to_string(y + 1));
      }
      for (std::size_t x = 0; x < width; ++x) {
        row[x] = bytesPerSample == 2
                     ? static_cast<std::uint16_t>((bytes[2 * x] << 8) | bytes[2 * x + 1])
                     : bytes[x];
      }
    } else {
      for (std::size_t x = 0; x < width; ++x) {
        const int first = scan.skipSpace();
        if (first == -1) {
          truncated(file, width, height,
                    "but the file ends after " +
                        std::to_string(static_cast<std::uint64_t>(y) * width + x) + " of " +
                        std::to_string(samples) + " samples");
        }
        const std::uint64_t value = scan.number("a sample value", first);
        if (scan.last() != -1 && !isSpace(scan.last())) {
          throw LoadError::atLine(file.display(), scan.numberLine(),
                                  "expected a sample value, got " + PgmScanner::shown(scan.last()));
        }
        if (value > maxValue) {
          throw LoadError::atLine(file.display(), scan.numberLine(),
                                  "sample value " + std::to_string(value) +
                                      " is larger than the maximum grey value " +
                                      std::to_string(maxValue));
        }
        row[x] = static_cast<std::uint16_t>(value);
      }
    }
    if (binary && maxValue != 255 && maxValue != 65535) {
      for (std::size_t x = 0; x < width; ++x) {
        if (row[x] > maxValue) {
          throw LoadError(file.display(), "",
                          "pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                              ") has value " + std::to_string(row[x]) +
                              ", larger than the maximum grey value " + std::to_string(maxValue));
        }
      }
    }
    sink.row(y, row);
  }
}

} // namespace rcl::verifier::detail
