// rcl-fuzz-corpus-check [--python PYTHON] [--min-clean N] PATH...
//
// The fuzzers' second invariant (issue 8): every program in a corpus that checks clean compiles
// to Python that CPython accepts. Reads every file under the given paths (the committed corpora,
// or a fuzzer's output folder), compiles each, emits the module of each one with no errors, and
// hands all the modules to one Python process, which runs ast.parse and compile() on each
// (compile() also enforces CPython's limits that ast.parse does not: 20 nested loops, 100
// indentation levels). Exits 1 naming every program that fails, or when fewer than N programs
// checked clean (a corpus that has none tests nothing).
#include "codegen/python_emitter.h"
#include "compile_invariants.h"
#include "pipeline/compilation.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

constexpr const char* kChecker = R"PY(
import ast, sys
modules = open(sys.argv[1], 'rb').read().split(b'\0')
names = open(sys.argv[2], encoding='utf-8').read().split('\n')
failed = 0
for name, module in zip(names, modules):
    try:
        ast.parse(module, name)
        compile(module, name, 'exec')
    except (SyntaxError, ValueError, RecursionError, MemoryError) as e:
        failed += 1
        print('%s: Python rejects the module: %s: %s' % (name, type(e).__name__, e))
sys.exit(1 if failed else 0)
)PY";

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string shellQuoted(const std::string& s) {
  std::string out = "'";
  for (const char c : s) {
    out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  }
  return out + "'";
}

} // namespace

int main(int argc, char** argv) {
  std::string python = "/usr/bin/python3";
  size_t minClean = 0;
  std::vector<fs::path> files;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--python" && i + 1 < argc) {
      python = argv[++i];
    } else if (arg == "--min-clean" && i + 1 < argc) {
      minClean = std::stoul(argv[++i]);
    } else if (fs::is_directory(arg)) {
      for (const auto& entry : fs::recursive_directory_iterator(arg)) {
        if (entry.is_regular_file()) {
          files.push_back(entry.path());
        }
      }
    } else if (fs::is_regular_file(arg)) {
      files.emplace_back(arg);
    } else {
      std::cerr << "rcl-fuzz-corpus-check: no such file or folder: " << arg << "\n";
      return 2;
    }
  }
  std::sort(files.begin(), files.end());

  std::string modules;
  std::string names;
  size_t clean = 0;
  int failures = 0;
  for (const fs::path& file : files) {
    const rcl::Compilation c(rcl::SourceText(file.string(), readFile(file)));
    if (c.hasErrors()) {
      continue;
    }
    const rcl::CodegenResult result = rcl::emitPython(c.program(), c.source(), c.commands());
    if (!result.ok()) {
      std::cout << file.string() << ": checks clean but codegen refuses it: "
                << result.error->message << "\n";
      ++failures;
      continue;
    }
    if (clean > 0) {
      modules += '\0';
      names += '\n';
    }
    modules += result.python;
    names += file.string();
    ++clean;
  }

  if (clean > 0) {
    const fs::path dir = fs::temp_directory_path() / ("rcl-corpus-check-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    std::ofstream(dir / "modules", std::ios::binary) << modules;
    std::ofstream(dir / "names", std::ios::binary) << names;
    std::ofstream(dir / "check.py", std::ios::binary) << kChecker;
    const std::string command = shellQuoted(python) + " " + shellQuoted((dir / "check.py").string()) + " " +
                                shellQuoted((dir / "modules").string()) + " " +
                                shellQuoted((dir / "names").string());
    const int status = std::system(command.c_str());
    fs::remove_all(dir);
    if (status != 0) {
      ++failures;
    }
  }
  std::cout << "rcl-fuzz-corpus-check: " << files.size() << " programs, " << clean
            << " check clean, their modules " << (failures == 0 ? "all parse" : "FAIL") << "\n";
  if (clean < minClean) {
    std::cout << "rcl-fuzz-corpus-check: expected at least " << minClean
              << " programs that check clean\n";
    return 1;
  }
  return failures == 0 ? 0 : 1;
}
