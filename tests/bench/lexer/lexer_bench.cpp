// Hand-written rcl::lex against a re2c scanner of the same token classes, on the same ~10 MB of
// generated RCL. A plain timing program (not Google Benchmark): best of several runs, in MB/s
// (10^6 bytes per second) of the thread's CPU time, so that other work on a shared machine
// does not count (the wall-clock rate is printed too).
//
//   rcl-lexer-bench [megabytes=10] [runs=7]

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "lexer/lexer.h"
#include "programs/program_generator.h"
#include "re2c_scanner.h"

namespace {

double threadCpuSeconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + static_cast<double>(now.tv_nsec) * 1e-9;
}

struct Timing {
  double cpu = 1e30;
  double wall = 1e30;
  double firstWall = 0; // the first run, which also pays for fresh memory pages
};

template <typename F> Timing best(int runs, F&& run) {
  Timing out;
  for (int i = 0; i < runs; ++i) {
    const double cpuStart = threadCpuSeconds();
    const auto wallStart = std::chrono::steady_clock::now();
    run();
    const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - wallStart;
    out.cpu = std::min(out.cpu, threadCpuSeconds() - cpuStart);
    out.wall = std::min(out.wall, wall.count());
    if (i == 0) {
      out.firstWall = wall.count();
    }
  }
  return out;
}

} // namespace

int main(int argc, char** argv) {
#if defined(__GLIBC__)
  // Keep freed memory mapped, so the runs after the first measure the scanner and not the
  // kernel's first-touch page faults (very slow on some virtual machines).
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
  const double megabytes = argc > 1 ? std::atof(argv[1]) : 10.0;
  const int runs = argc > 2 ? std::atoi(argv[2]) : 7;
  std::string text;
  for (uint32_t seed = 1; static_cast<double>(text.size()) < megabytes * 1e6; ++seed) {
    text += rcl::testing::generateProgram(5000, seed);
  }
  const rcl::SourceText source("bench.rcl", text);
  const double bytes = static_cast<double>(text.size());

  size_t handTokens = 0;
  size_t handDiagnostics = 0;
  const Timing hand = best(runs, [&] {
    const rcl::LexResult result = rcl::lex(source);
    handTokens = result.tokens.size();
    handDiagnostics = result.diagnostics.size();
  });

  size_t re2cTokens = 0;
  std::vector<rcl::Token> tokens;
  const Timing generated = best(runs, [&] {
    tokens = {}; // the same allocation pattern as rcl::lex, which starts empty
    tokens.reserve(text.size() / 3 + 64);
    rcl::bench::re2cScan(text, tokens);
    re2cTokens = tokens.size();
  });

  std::printf("text: %.2f MB of generated RCL, %d runs, best run shown\n", bytes / 1e6, runs);
  std::printf("hand-written rcl::lex: %7.1f MB/s CPU, %7.1f MB/s wall  (%zu tokens incl. layout, "
              "%zu diagnostics)\n",
              bytes / hand.cpu / 1e6, bytes / hand.wall / 1e6, handTokens, handDiagnostics);
  std::printf("re2c scanner:          %7.1f MB/s CPU, %7.1f MB/s wall  (%zu tokens, no "
              "INDENT/DEDENT)\n",
              bytes / generated.cpu / 1e6, bytes / generated.wall / 1e6, re2cTokens);
  std::printf("first runs (fresh memory pages), wall: hand-written %.1f MB/s, re2c %.1f MB/s\n",
              bytes / hand.firstWall / 1e6, bytes / generated.firstWall / 1e6);
  return handDiagnostics == 0 ? 0 : 1;
}
