#pragma once
// Streaming decoders for map images: PGM (P2 text, P5 binary, 8- or 16-bit) and PNG (any colour
// type and depth libpng reads). They hand rows to a sink one at a time, top row first, so a
// large map never exists twice in memory. Internal to world/.

#include <cstdint>
#include <filesystem>
#include <span>

namespace rcl::verifier::detail {

class InputFile;

struct ImageInfo {
  int width = 0;
  int height = 0;
  int channels = 1;             // 1 grey, 2 grey + alpha, 3 RGB, 4 RGBA
  std::uint32_t maxValue = 255; // a sample's full scale: 255, 65535 or a PGM maxval
  bool hasAlpha() const { return channels == 2 || channels == 4; }
};

class ImageSink {
public:
  virtual ~ImageSink() = default;
  /// Called once, after the size has been checked against kMaxMapCells and the file size.
  virtual void begin(const ImageInfo& info) = 0;
  /// `samples` holds width * channels samples of row `row` (0 = top), channels interleaved.
  virtual void row(int row, std::span<const std::uint16_t> samples) = 0;
};

/// Rejects sizes of zero or above kMaxMapCells (throws LoadError naming `display`).
void checkImageSize(const std::string& display, std::uint64_t width, std::uint64_t height);

/// Decodes the file by its signature ("P2", "P5" or the PNG signature).
void readImage(const std::filesystem::path& path, ImageSink& sink);

void readPgm(InputFile& file, ImageSink& sink);
void readPng(InputFile& file, ImageSink& sink);

} // namespace rcl::verifier::detail
