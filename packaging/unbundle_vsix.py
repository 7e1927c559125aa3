#!/usr/bin/env python3
"""Copies a .vsix (a zip) without its bundled language server (extension/server/) and the
verifier's part beside it (extension/libexec/), for the Debian package, which installs rcl-lsp
in /usr/bin, where the extension finds it on PATH, and the part in /usr/libexec/rcl.
  unbundle_vsix.py IN.vsix OUT.vsix"""
import sys
import zipfile

src, dst = sys.argv[1:3]
with zipfile.ZipFile(src) as zin, zipfile.ZipFile(dst + ".tmp", "w", zipfile.ZIP_DEFLATED) as zout:
    dropped = 0
    for item in zin.infolist():
        if item.filename.startswith(("extension/server/", "extension/libexec/")):
            dropped += 1
            continue
        zout.writestr(item, zin.read(item.filename))
if dropped == 0:
    sys.exit(f"unbundle_vsix: {src} has no extension/server/ to drop")
import os
os.replace(dst + ".tmp", dst)
