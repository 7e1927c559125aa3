#include "corpus.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace rcl::lsp::testing {

const std::vector<CorpusFile>& corpus() {
  static const std::vector<CorpusFile> files = [] {
    namespace fs = std::filesystem;
    const fs::path root = RCL_SOURCE_DIR;
    std::vector<CorpusFile> out;
    for (const char* dir : {"tests/golden", "examples/programs", "tests/codegen_corpus"}) {
      for (const auto& entry : fs::recursive_directory_iterator(root / dir)) {
        if (entry.is_regular_file() && entry.path().extension() == ".rcl") {
          std::ifstream in(entry.path(), std::ios::binary);
          std::stringstream text;
          text << in.rdbuf();
          out.push_back({fs::relative(entry.path(), root).string(), text.str()});
        }
      }
    }
    std::ranges::sort(out, {}, &CorpusFile::name);
    return out;
  }();
  return files;
}

} // namespace rcl::lsp::testing
