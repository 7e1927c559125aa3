#include "server/document_store.h"
#include "server/uri.h"

#include <gtest/gtest.h>

namespace rcl::lsp {
namespace {

TEST(DocumentStore, IncrementalChangesApplyInOrderInUtf16) {
  DocumentStore store;
  // "😀" takes two UTF-16 units: the edit after it must land after all four bytes.
  store.open("file:///a.rcl", 1, "say \"\xF0\x9F\x98\x80\";\nforward 1;\n");
  const std::vector<TextChange> changes = {
      {Range{{0, 7}, {0, 7}}, "!"},          // after the emoji, before the quote
      {Range{{1, 8}, {1, 9}}, "2"},          // forward 1 -> forward 2
      {Range{{2, 0}, {2, 0}}, "wait 1;\n"}}; // at the end
  ASSERT_EQ(store.change("file:///a.rcl", 2, changes, PositionEncoding::Utf16),
            ChangeResult::Applied);
  const auto snapshot = store.snapshot("file:///a.rcl");
  ASSERT_TRUE(snapshot);
  EXPECT_EQ(snapshot->version, 2);
  EXPECT_EQ(snapshot->source().text(), "say \"\xF0\x9F\x98\x80!\";\nforward 2;\nwait 1;\n");
  EXPECT_EQ(snapshot->source().path(), "/a.rcl");
}

TEST(DocumentStore, Utf8ColumnsAreBytes) {
  DocumentStore store;
  store.open("file:///a.rcl", 1, "say \"\xF0\x9F\x98\x80\";\n");
  ASSERT_EQ(
      store.change("file:///a.rcl", 2, {{Range{{0, 9}, {0, 9}}, "!"}}, PositionEncoding::Utf8),
      ChangeResult::Applied);
  EXPECT_EQ(store.snapshot("file:///a.rcl")->source().text(), "say \"\xF0\x9F\x98\x80!\";\n");
}

TEST(DocumentStore, StaleVersionsAndUnopenedDocumentsAreRefused) {
  DocumentStore store;
  EXPECT_EQ(store.change("file:///b.rcl", 1, {{std::nullopt, "x"}}, PositionEncoding::Utf16),
            ChangeResult::NotOpen);
  EXPECT_EQ(store.snapshot("file:///b.rcl"), nullptr);
  store.open("file:///b.rcl", 5, "slam;\n");
  EXPECT_EQ(store.change("file:///b.rcl", 5, {{std::nullopt, "x"}}, PositionEncoding::Utf16),
            ChangeResult::Stale);
  EXPECT_EQ(store.change("file:///b.rcl", 3, {{std::nullopt, "x"}}, PositionEncoding::Utf16),
            ChangeResult::Stale);
  EXPECT_EQ(store.snapshot("file:///b.rcl")->source().text(), "slam;\n");
  EXPECT_TRUE(store.close("file:///b.rcl"));
  EXPECT_FALSE(store.close("file:///b.rcl"));
}

TEST(DocumentStore, ASnapshotIsRebuiltOnlyAfterAChange) {
  DocumentStore store;
  store.open("file:///c.rcl", 1, "forward 1\n");
  const auto first = store.snapshot("file:///c.rcl");
  EXPECT_EQ(store.snapshot("file:///c.rcl"), first);
  ASSERT_EQ(
      store.change("file:///c.rcl", 2, {{Range{{0, 9}, {0, 9}}, ";"}}, PositionEncoding::Utf16),
      ChangeResult::Applied);
  const auto second = store.snapshot("file:///c.rcl");
  EXPECT_NE(second, first);
  EXPECT_FALSE(first->unit().diagnostics().empty());
  EXPECT_TRUE(second->unit().diagnostics().empty());
}

TEST(Uri, FileUrisAreDecoded) {
  EXPECT_EQ(pathFromUri("file:///home/a%20b/x.rcl"), "/home/a b/x.rcl");
  EXPECT_EQ(pathFromUri("file://localhost/x.rcl"), "/x.rcl");
  EXPECT_EQ(pathFromUri("untitled:Untitled-1"), std::nullopt);
  EXPECT_EQ(pathFromUri("file://server/share/x.rcl"), std::nullopt);
  EXPECT_EQ(uriFromPath("/home/a b/x.rcl"), "file:///home/a%20b/x.rcl");
  EXPECT_EQ(pathFromUri(uriFromPath("/t/\xC3\xA9#%.rcl")), "/t/\xC3\xA9#%.rcl");
}

} // namespace
} // namespace rcl::lsp
