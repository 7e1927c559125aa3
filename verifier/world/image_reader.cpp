#include "world/image_reader.h"

#include "world/file_io.h"
#include "world/load_error.h"
#include "world/map_metadata.h"

#include <algorithm>
#include <string>

namespace rcl::verifier::detail {

void checkImageSize(const std::string& display, std::uint64_t width, std::uint64_t height) {
  if (width == 0 || height == 0) {
    throw LoadError(display, "",
                    "image is " + std::to_string(width) + " x " + std::to_string(height) +
                        " pixels; a map needs at least one pixel");
  }
  // Each side is below 2^32 (the parsers guarantee it), so the product cannot overflow.
  if (width > kMaxMapCells || height > kMaxMapCells || width * height > kMaxMapCells) {
    throw LoadError(display, "",
                    "image is " + std::to_string(width) + " x " + std::to_string(height) +
                        " pixels, more than the limit of " + std::to_string(kMaxMapCells) +
                        " map cells");
  }
}

void readImage(const std::filesystem::path& path, ImageSink& sink) {
  InputFile file(path);
  unsigned char signature[8] = {};
  const std::size_t got = file.read(signature, sizeof signature);
  file.rewind();
  static constexpr unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (got == sizeof signature && std::equal(signature, signature + 8, kPng)) {
    readPng(file, sink);
    return;
  }
  if (got >= 2 && signature[0] == 'P' && (signature[1] == '2' || signature[1] == '5')) {
    readPgm(file, sink);
    return;
  }
  if (got == 0) {
    throw LoadError(file.display(), "", "the image file is empty");
  }
  throw LoadError(file.display(), "",
                  "not a PGM (P2, P5) or PNG image (unrecognised file signature)");
}

} // namespace rcl::verifier::detail
