// DiagnosticCap: bounded memory on hostile input, and the right diagnostics kept.

#include "diagnostics/codes.h"
#include "diagnostics/diagnostic.h"
#include "test_support.h"

#include <algorithm>
#include <cstddef>
#include <gtest/gtest.h>

#if defined(__SANITIZE_ADDRESS__)
#define RCL_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define RCL_TEST_ASAN 1
#endif
#endif

#ifdef RCL_TEST_ASAN
// From the sanitizer runtime (sanitizer/allocator_interface.h, not always installed).
extern "C" size_t __sanitizer_get_current_allocated_bytes();
#else
#include <malloc.h>
#endif

namespace {

/// Bytes the heap holds now, from the allocator in use (ASan's own, or glibc's).
int64_t heapInUse() {
#ifdef RCL_TEST_ASAN
  return static_cast<int64_t>(__sanitizer_get_current_allocated_bytes());
#else
  const struct mallinfo2 info = mallinfo2();
  return static_cast<int64_t>(info.uordblks + info.hblkhd);
#endif
}

} // namespace

namespace rcl {
namespace {

Diagnostic at(uint32_t offset, Severity severity = Severity::Error, std::string message = "x") {
  return test::makeDiagnostic(Phase::Syntactic, severity, "S001", {offset, offset + 1},
                              std::move(message));
}

TEST(DiagnosticCap, KeepsEverythingUnderTheLimitSortedByPosition) {
  DiagnosticCap cap(10);
  for (uint32_t offset : {40u, 10u, 30u, 20u, 0u}) {
    cap.add(at(offset));
  }
  EXPECT_EQ(cap.size(), 5u);
  const std::vector<Diagnostic> kept = cap.take();
  ASSERT_EQ(kept.size(), 5u);
  for (size_t i = 0; i < kept.size(); ++i) {
    EXPECT_EQ(kept[i].range.begin, 10 * i);
  }
  EXPECT_EQ(cap.omitted().total(), 0u);
}

TEST(DiagnosticCap, KeepsTheEarliestAndCountsTheRest) {
  DiagnosticCap cap(3);
  for (uint32_t offset = 10; offset-- > 0;) { // added last to first
    cap.add(at(offset));
  }
  EXPECT_EQ(cap.size(), 3u);
  EXPECT_EQ(cap.omitted(), (DiagnosticCounts{7, 0, 0}));
  const std::vector<Diagnostic> kept = cap.take();
  ASSERT_EQ(kept.size(), 3u);
  EXPECT_EQ(kept[0].range.begin, 0u);
  EXPECT_EQ(kept[1].range.begin, 1u);
  EXPECT_EQ(kept[2].range.begin, 2u);
  EXPECT_EQ(cap.omitted().errors, 7u) << "take() keeps the counts";
}

TEST(DiagnosticCap, AFloodOfWarningsNeverPushesOutAnError) {
  DiagnosticCap cap(2);
  for (uint32_t offset = 0; offset < 5; ++offset) {
    cap.add(at(offset, Severity::Warning));
  }
  cap.add(at(100, Severity::Info));
  cap.add(at(1000, Severity::Error));
  EXPECT_TRUE(cap.hasErrors());
  const std::vector<Diagnostic> kept = cap.take();
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_EQ(kept[0].severity, Severity::Warning);
  EXPECT_EQ(kept[0].range.begin, 0u);
  EXPECT_EQ(kept[1].severity, Severity::Error);
  EXPECT_TRUE(hasErrors(kept));
  EXPECT_EQ(cap.omitted(), (DiagnosticCounts{0, 4, 1}));
}

TEST(DiagnosticCap, ReportsErrorsItDropped) {
  DiagnosticCap cap(0);
  cap.add(at(0));
  EXPECT_EQ(cap.size(), 0u);
  EXPECT_TRUE(cap.hasErrors());
  EXPECT_FALSE(hasErrors(cap.take()));
  EXPECT_EQ(cap.omitted().errors, 1u);
}

TEST(DiagnosticCap, TiesKeepTheOrderOfAdding) {
  DiagnosticCap cap(2);
  cap.add(at(5, Severity::Error, "first"));
  cap.add(at(5, Severity::Error, "second"));
  cap.add(at(5, Severity::Error, "third"));
  const std::vector<Diagnostic> kept = cap.take();
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_EQ(kept[0].message, "first");
  EXPECT_EQ(kept[1].message, "second");
}

TEST(DiagnosticCap, TakesVectorsFromPasses) {
  DiagnosticCap cap(3);
  cap.add(std::vector<Diagnostic>{at(9), at(8)});
  cap.add(std::vector<Diagnostic>{at(1), at(7)});
  const std::vector<Diagnostic> kept = cap.take();
  ASSERT_EQ(kept.size(), 3u);
  EXPECT_EQ(kept[0].range.begin, 1u);
  EXPECT_EQ(kept[2].range.begin, 8u);
}

TEST(DiagnosticCap, AMillionDiagnosticsCostBoundedMemory) {
  constexpr uint32_t kCount = 1'000'000;
  const std::string message(100, 'm'); // heap-allocated in every diagnostic
  DiagnosticCap cap;                   // the default limit
  const int64_t before = heapInUse();
  int64_t peak = 0;
  for (uint32_t i = 0; i < kCount; ++i) {
    cap.add(at(i, Severity::Error, message));
    if (i % 100'000 == 0 || i + 1 == kCount) {
      peak = std::max(peak, heapInUse() - before);
    }
  }
  EXPECT_EQ(cap.size(), DiagnosticCap::kDefaultLimit);
  EXPECT_EQ(cap.omitted().errors, kCount - DiagnosticCap::kDefaultLimit);
  // A kept diagnostic costs a few hundred bytes; keeping all would take over 100 MB.
  EXPECT_LT(peak, 2'000'000) << "heap growth while adding";
  const std::vector<Diagnostic> kept = cap.take();
  ASSERT_EQ(kept.size(), DiagnosticCap::kDefaultLimit);
  EXPECT_EQ(kept.front().range.begin, 0u);
  EXPECT_EQ(kept.back().range.begin, DiagnosticCap::kDefaultLimit - 1);
}

TEST(TooManyDiagnostics, SaysWhatWasDropped) {
  const SourceText source("a.rcl", "forward 1;\n");
  const Diagnostic errors = tooManyDiagnostics(source, {12, 0, 0});
  EXPECT_EQ(errors.code, codes::TooManyErrors);
  EXPECT_EQ(errors.severity, Severity::Info);
  EXPECT_EQ(errors.range, (TextRange{11, 11}));
  EXPECT_EQ(errors.message, "too many errors: 12 more not shown");
  EXPECT_EQ(tooManyDiagnostics(source, {0, 3, 0}).message, "too many warnings: 3 more not shown");
  EXPECT_EQ(tooManyDiagnostics(source, {2, 3, 1}).message,
            "too many diagnostics: 6 more not shown (2 errors, 3 warnings, 1 infos)");
}

TEST(DiagnosticCounts, CountsBySeverity) {
  const std::vector<Diagnostic> diagnostics{at(0), at(1, Severity::Warning), at(2),
                                            at(3, Severity::Info)};
  DiagnosticCounts counts = countDiagnostics(diagnostics);
  EXPECT_EQ(counts, (DiagnosticCounts{2, 1, 1}));
  counts += DiagnosticCounts{1, 1, 1};
  EXPECT_EQ(counts.total(), 7u);
}

} // namespace
} // namespace rcl
