#include "test_support.h"

#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <png.h>
#include <sstream>
#include <unistd.h>

namespace rcl::verifier::test {

fs::path fixture(const std::string& name) {
  return fs::path(RCL_WORLD_TEST_DATA) / name;
}
fs::path realMap(const std::string& name) {
  return fs::path(RCL_REAL_MAPS_DIR) / name;
}

TempDir::TempDir() {
  std::string pattern = (fs::temp_directory_path() / "rcl-world-test-XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) {
    throw std::runtime_error("mkdtemp failed");
  }
  path_ = pattern;
}

TempDir::~TempDir() {
  std::error_code error;
  fs::permissions(path_, fs::perms::owner_all, fs::perm_options::add, error);
  fs::remove_all(path_, error);
}

fs::path TempDir::write(const std::string& name, const std::string& content) const {
  fs::path file = path_ / name;
  fs::create_directories(file.parent_path());
  std::ofstream out(file, std::ios::binary);
  out << content;
  return file;
}

LoadError expectLoadError(const std::function<void()>& body) {
  try {
    body();
  } catch (const LoadError& error) {
    return error;
  } catch (const std::exception& error) {
    ADD_FAILURE() << "expected a LoadError, got another exception: " << error.what();
    return LoadError("", "", "");
  }
  ADD_FAILURE() << "expected a LoadError, nothing was thrown";
  return LoadError("", "", "");
}

std::string mapYaml(const std::string& image, const std::string& extra) {
  return "image: " + image +
         "\nresolution: 0.5\norigin: [0.0, 0.0, 0.0]\noccupied_thresh: 0.65\nfree_thresh: "
         "0.196\n" +
         extra;
}

std::string pgm(int width, int height, const std::vector<int>& samples, bool binary, int maxValue,
                const std::string& comment) {
  std::ostringstream out;
  out << (binary ? "P5" : "P2") << "\n";
  if (!comment.empty()) {
    out << "# " << comment << "\n";
  }
  out << width << " " << height << "\n" << maxValue << "\n";
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (binary) {
      if (maxValue > 255) {
        out.put(static_cast<char>(samples[i] >> 8));
      }
      out.put(static_cast<char>(samples[i] & 0xff));
    } else {
      out << samples[i] << ((i + 1) % static_cast<std::size_t>(width) == 0 ? "\n" : " ");
    }
  }
  return out.str();
}

namespace {
int channelsOf(int colourType) {
  switch (colourType) {
  case PNG_COLOR_TYPE_GRAY:
  case PNG_COLOR_TYPE_PALETTE:
    return 1;
  case PNG_COLOR_TYPE_GRAY_ALPHA:
    return 2;
  case PNG_COLOR_TYPE_RGB:
    return 3;
  default:
    return 4;
  }
}

bool writePngRows(png_structp png, png_infop info, FILE* file, const PngSpec& spec,
                  std::vector<png_bytep>& rows) {
  if (setjmp(png_jmpbuf(png)) != 0) {
    return false;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, spec.width, spec.height, spec.bitDepth, spec.colourType,
               spec.interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  std::vector<png_color> palette;
  for (const auto& entry : spec.palette) {
    palette.push_back({static_cast<png_byte>(entry[0]), static_cast<png_byte>(entry[1]),
                       static_cast<png_byte>(entry[2])});
  }
  if (!palette.empty()) {
    png_set_PLTE(png, info, palette.data(), static_cast<int>(palette.size()));
  }
  std::vector<png_byte> alpha(spec.paletteAlpha.begin(), spec.paletteAlpha.end());
  if (!alpha.empty()) {
    png_set_tRNS(png, info, alpha.data(), static_cast<int>(alpha.size()), nullptr);
  }
  png_write_info(png, info);
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  return true;
}
} // namespace

void writePng(const fs::path& path, const PngSpec& spec) {
  const int channels = channelsOf(spec.colourType);
  const std::size_t perRow = static_cast<std::size_t>(spec.width) * channels;
  // Pack samples: 16-bit big-endian, 8-bit bytes, or sub-byte depths packed MSB first.
  const std::size_t rowBytes = (perRow * spec.bitDepth + 7) / 8;
  std::vector<png_byte> data(rowBytes * spec.height, 0);
  for (int y = 0; y < spec.height; ++y) {
    png_byte* row = data.data() + y * rowBytes;
    for (std::size_t i = 0; i < perRow; ++i) {
      const int value = spec.samples.at(y * perRow + i);
      if (spec.bitDepth == 16) {
        row[2 * i] = static_cast<png_byte>(value >> 8);
        row[2 * i + 1] = static_cast<png_byte>(value & 0xff);
      } else if (spec.bitDepth == 8) {
        row[i] = static_cast<png_byte>(value);
      } else {
        const std::size_t bit = i * spec.bitDepth;
        row[bit / 8] |= static_cast<png_byte>(value << (8 - spec.bitDepth - bit % 8));
      }
    }
  }
  std::vector<png_bytep> rows(spec.height);
  for (int y = 0; y < spec.height; ++y) {
    rows[y] = data.data() + y * rowBytes;
  }
  FILE* file = std::fopen(path.c_str(), "wb");
  ASSERT_NE(file, nullptr);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  const bool ok = writePngRows(png, info, file, spec, rows);
  png_destroy_write_struct(&png, &info);
  std::fclose(file);
  ASSERT_TRUE(ok) << "libpng could not write " << path;
}

std::string captureStdout(const std::function<void()>& body) {
  std::fflush(stdout);
  std::cout.flush();
  char name[] = "/tmp/rcl-stdout-XXXXXX";
  const int capture = mkstemp(name);
  const int saved = dup(STDOUT_FILENO);
  dup2(capture, STDOUT_FILENO);
  try {
    body();
  } catch (...) {
    std::fflush(stdout);
    std::cout.flush();
    dup2(saved, STDOUT_FILENO);
    close(saved);
    close(capture);
    unlink(name);
    throw;
  }
  std::fflush(stdout);
  std::cout.flush();
  dup2(saved, STDOUT_FILENO);
  close(saved);
  std::ifstream in(name, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  close(capture);
  unlink(name);
  return text;
}

} // namespace rcl::verifier::test
