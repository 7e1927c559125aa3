// rclc compile FILE [-o OUT.py] : the Python module a program runs as (codegen/python_emitter.h).
//
// A program with any error is refused: its diagnostics go to standard error in the human
// format and the status is 1, and no output is written. Warnings do not block: they are
// printed to standard error and the module is still written. I/O errors exit 2.
#include "cli/cli.h"
#include "cli/output_file.h"
#include "codegen/python_emitter.h"
#include "diagnostics/render.h"
#include "pipeline/compilation.h"
#include "rclc/commands.h"
#include "rclc/source_input.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
#include <sys/stat.h>
#include <unistd.h>

namespace rcl::rclc {

namespace {

struct CompileCommandOptions {
  std::string file;
  std::string output = "-";
  std::string color = "auto";
  bool noWarnings = false;
};

/// Writes `text` to `path` through a temporary file beside it, so a failed write never leaves
/// a half-written module where the robot would pick it up. A path that exists and is not a
/// plain regular file is written directly: a symbolic link (renaming over it would replace
/// the link itself, e.g. /dev/stdout), a device, a pipe.
bool writeFile(const std::string& path, const std::string& text, std::string& problem) {
  struct stat info {};
  if (::lstat(path.c_str(), &info) == 0 && !S_ISREG(info.st_mode)) {
    struct stat target {};
    if (::stat(path.c_str(), &target) == 0 && S_ISDIR(target.st_mode)) {
      info = target;
    }
    if (S_ISDIR(info.st_mode)) {
      problem = "cannot write '" + path + "': it is a directory";
      return false;
    }
    return cli::writeOutputFile(path, text, problem);
  }
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) {
      problem = "cannot write '" + path + "': " + std::strerror(errno);
      return false;
    }
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.flush();
    if (!out) {
      problem = "cannot write '" + path + "': " + std::strerror(errno);
      std::remove(temporary.c_str());
      return false;
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    problem = "cannot write '" + path + "': " + std::strerror(errno);
    std::remove(temporary.c_str());
    return false;
  }
  return true;
}

int runCompile(const CompileCommandOptions& options) {
  const auto compiled = compileFile(options.file, {.warnings = !options.noWarnings});
  if (!compiled) {
    return 2;
  }
  const Compilation& compilation = *compiled;
  if (!compilation.diagnostics().empty() || compilation.omitted().errors > 0 ||
      compilation.omitted().warnings > 0) {
    HumanRenderOptions human;
    human.color = cli::useColor(options.color);
    std::cerr << renderHuman(
        {compilation.source(), compilation.diagnostics(), compilation.omitted()}, human);
  }
  if (compilation.hasErrors()) {
    std::cerr << "rclc: " << compilation.source().path()
              << ": not compiled to Python: the program has errors\n";
    return 1;
  }
  const CodegenResult result =
      emitPython(compilation.program(), compilation.source(), compilation.commands());
  if (!result.ok()) {
    const LineColumn at = compilation.source().lineColumn(result.error->range.begin);
    std::cerr << compilation.source().path() << ":" << at.line << ":" << at.column
              << ": error: cannot compile to Python: " << result.error->message << "\n";
    return 1;
  }
  if (options.output == "-") {
    std::cout << result.python;
    std::cout.flush();
    if (!std::cout) {
      std::cerr << "rclc: cannot write to standard output\n";
      return 2;
    }
    return 0;
  }
  std::string problem;
  if (!writeFile(options.output, result.python, problem)) {
    std::cerr << "rclc: " << problem << "\n";
    return 2;
  }
  return 0;
}

} // namespace

Subcommand addCompileCommand(CLI::App& app) {
  auto options = std::make_shared<CompileCommandOptions>();
  CLI::App* compile = app.add_subcommand(
      "compile", "Compile an RCL program to the Python module that drives the robot");
  compile->add_option("file", options->file, "RCL file to compile ('-' reads standard input)")
      ->required();
  compile
      ->add_option("--output,-o", options->output,
                   "Where to write the Python module ('-' is standard output)")
      ->capture_default_str();
  cli::addColorOption(*compile, options->color, "Colour the diagnostics on standard error");
  cli::addNoWarningsFlag(*compile, options->noWarnings, "Report errors only");
  compile->footer("A program with errors is refused; warnings do not block.\n"
                  "Exit status: 0 compiled, 1 the program has errors, 2 usage or I/O error.");
  return {compile, [] { return Part::Compiler; }, [options] { return runCompile(*options); }};
}

} // namespace rcl::rclc
