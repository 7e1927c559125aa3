// PNG through libpng. libpng reports errors by longjmp; this file keeps every object with a
// destructor outside the function that calls setjmp, so a jump never skips a destructor.
// Transforms bring every colour type to 8- or 16-bit grey, grey+alpha, RGB or RGBA: palettes
// become RGB, tRNS becomes an alpha channel, 1/2/4-bit grey becomes 8-bit.

#include "world/file_io.h"
#include "world/image_reader.h"
#include "world/load_error.h"

#include <csetjmp>
#include <cstring>
#include <png.h>
#include <string>
#include <vector>

namespace rcl::verifier::detail {
namespace {

// libpng's own defaults are 1e6 x 1e6; kMaxMapCells bounds the product further.
constexpr png_uint_32 kMaxSide = 1'000'000;
// Bounds ancillary chunks (compressed text, ICC profiles) that could inflate without limit.
constexpr png_alloc_size_t kMaxChunkBytes = 8u << 20;
// An interlaced image must be decoded whole; cap that buffer.
constexpr std::size_t kMaxInterlacedBytes = 512u << 20;

struct PngContext {
  png_structp png = nullptr;
  png_infop info = nullptr;
  char message[256] = "";
  std::vector<png_byte> pixels;       // one row, or the whole image when interlaced
  std::vector<png_bytep> rowPointers; // into pixels, when interlaced
  std::vector<std::uint16_t> samples;
  ImageInfo image;
  std::size_t rowBytes = 0;
  int bitDepth = 8;
  bool interlaced = false;

  ~PngContext() { png_destroy_read_struct(&png, info != nullptr ? &info : nullptr, nullptr); }
};

[[noreturn]] void onError(png_structp png, png_const_charp message) {
  auto* context = static_cast<PngContext*>(png_get_error_ptr(png));
  std::snprintf(context->message, sizeof context->message, "%s", message);
  png_longjmp(png, 1);
}

void onWarning(png_structp, png_const_charp) {} // never print: stdout may carry JSON-RPC

void emitRow(PngContext& c, ImageSink& sink, int y, const png_byte* bytes) {
  const std::size_t count = static_cast<std::size_t>(c.image.width) * c.image.channels;
  if (c.bitDepth == 16) {
    for (std::size_t i = 0; i < count; ++i) {
      c.samples[i] = static_cast<std::uint16_t>((bytes[2 * i] << 8) | bytes[2 * i + 1]);
    }
  } else {
    for (std::size_t i = 0; i < count; ++i) {
      c.samples[i] = bytes[i];
    }
  }
  sink.row(y, c.samples);
}

/// Reads the header and sets the transforms. false: libpng failed (message in c.message).
bool readHeader(PngContext& c, InputFile& file) {
  if (setjmp(png_jmpbuf(c.png)) != 0) {
    return false;
  }
  png_init_io(c.png, file.handle());
  png_set_user_limits(c.png, kMaxSide, kMaxSide);
  png_set_chunk_malloc_max(c.png, kMaxChunkBytes);
  png_read_info(c.png, c.info);

  const png_byte colourType = png_get_color_type(c.png, c.info);
  const png_byte depth = png_get_bit_depth(c.png, c.info);
  if (colourType == PNG_COLOR_TYPE_PALETTE) {
    png_set_palette_to_rgb(c.png);
  }
  if (colourType == PNG_COLOR_TYPE_GRAY && depth < 8) {
    png_set_expand_gray_1_2_4_to_8(c.png);
  }
  if (png_get_valid(c.png, c.info, PNG_INFO_tRNS) != 0) {
    png_set_tRNS_to_alpha(c.png);
  }
  c.interlaced = png_get_interlace_type(c.png, c.info) != PNG_INTERLACE_NONE;
  if (c.interlaced) {
    png_set_interlace_handling(c.png);
  }
  png_read_update_info(c.png, c.info);

  c.image.width = static_cast<int>(png_get_image_width(c.png, c.info));
  c.image.height = static_cast<int>(png_get_image_height(c.png, c.info));
  c.image.channels = png_get_channels(c.png, c.info);
  c.bitDepth = png_get_bit_depth(c.png, c.info);
  c.image.maxValue = c.bitDepth == 16 ? 65535 : 255;
  c.rowBytes = png_get_rowbytes(c.png, c.info);
  return true;
}

/// Decodes the pixels into the sink. false: libpng failed (message in c.message).
bool readPixels(PngContext& c, ImageSink& sink) {
  if (setjmp(png_jmpbuf(c.png)) != 0) {
    return false;
  }
  if (c.interlaced) {
    png_read_image(c.png, c.rowPointers.data());
    for (int y = 0; y < c.image.height; ++y) {
      emitRow(c, sink, y, c.rowPointers[static_cast<std::size_t>(y)]);
    }
  } else {
    for (int y = 0; y < c.image.height; ++y) {
      png_read_row(c.png, c.pixels.data(), nullptr);
      emitRow(c, sink, y, c.pixels.data());
    }
  }
  png_read_end(c.png, nullptr);
  return true;
}

/// The size from the IHDR chunk, which the PNG format puts first; checked before libpng reads on
/// (it would read the following chunks before reporting the size).
void checkHeaderSize(InputFile& file) {
  unsigned char head[24] = {};
  const std::size_t got = file.read(head, sizeof head);
  file.rewind();
  if (got == sizeof head && std::memcmp(head + 12, "IHDR", 4) == 0) {
    const auto be32 = [&](int at) {
      return (std::uint64_t{head[at]} << 24) | (std::uint64_t{head[at + 1]} << 16) |
             (std::uint64_t{head[at + 2]} << 8) | std::uint64_t{head[at + 3]};
    };
    checkImageSize(file.display(), be32(16), be32(20));
  }
}

} // namespace

void readPng(InputFile& file, ImageSink& sink) {
  checkHeaderSize(file);
  PngContext c;
  c.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &c, onError, onWarning);
  if (c.png == nullptr) {
    throw LoadError(file.display(), "", "cannot initialise libpng");
  }
  c.info = png_create_info_struct(c.png);
  if (c.info == nullptr) {
    throw LoadError(file.display(), "", "cannot initialise libpng");
  }
  const auto corrupt = [&] {
    return LoadError(file.display(), "", std::string("corrupt or truncated PNG: ") + c.message);
  };
  if (!readHeader(c, file)) {
    throw corrupt();
  }
  if (c.image.channels < 1 || c.image.channels > 4 || (c.bitDepth != 8 && c.bitDepth != 16)) {
    throw LoadError(file.display(), "", "unsupported PNG pixel layout");
  }
  checkImageSize(file.display(), static_cast<std::uint64_t>(c.image.width),
                 static_cast<std::uint64_t>(c.image.height));
  const std::size_t bufferBytes =
      c.interlaced ? c.rowBytes * static_cast<std::size_t>(c.image.height) : c.rowBytes;
  if (bufferBytes > kMaxInterlacedBytes) {
    throw LoadError(file.display(), "",
                    "interlaced PNG needs " + formatBytes(bufferBytes) +
                        " to decode, more than the limit of " + formatBytes(kMaxInterlacedBytes) +
                        "; save it without interlacing");
  }
  c.pixels.resize(bufferBytes);
  if (c.interlaced) {
    c.rowPointers.resize(static_cast<std::size_t>(c.image.height));
    for (std::size_t y = 0; y < c.rowPointers.size(); ++y) {
      c.rowPointers[y] = c.pixels.data() + y * c.rowBytes;
    }
  }
  c.samples.resize(static_cast<std::size_t>(c.image.width) * c.image.channels);
  sink.begin(c.image);
  if (!readPixels(c, sink)) {
    throw corrupt();
  }
}

} // namespace rcl::verifier::detail
