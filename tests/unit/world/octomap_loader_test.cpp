// OctoMap .bt files: a real tree written by OctoMap, and corrupt ones that must be rejected
// before OctoMap's unchecked reader sees them.

#include "test_support.h"
#include "world/octomap_loader.h"

#include <fstream>
#include <gtest/gtest.h>
#include <octomap/OcTree.h>
#include <sstream>

namespace rcl::verifier::test {
namespace {

std::string writtenTree() {
  octomap::OcTree tree(0.05);
  for (int i = 0; i < 20; ++i) {
    tree.updateNode(octomap::point3d(0.5f + 0.05f * static_cast<float>(i), 1.0f, 0.75f), true);
  }
  tree.updateNode(octomap::point3d(-1.0f, -1.0f, 0.1f), false);
  std::ostringstream out;
  EXPECT_TRUE(tree.writeBinary(out));
  return out.str();
}

class OctomapLoader : public ::testing::Test {
protected:
  LoadError errorFor(const std::string& bytes) {
    const fs::path file = dir_.write("house.bt", bytes);
    LoadError error = expectLoadError([&] { loadOctomap(file); });
    EXPECT_EQ(error.file(), file.string());
    return error;
  }
  TempDir dir_;
};

TEST_F(OctomapLoader, ReadsATreeOctomapWrote) {
  const std::string bytes = writtenTree();
  const auto tree = loadOctomap(dir_.write("house.bt", bytes));
  ASSERT_NE(tree, nullptr);
  EXPECT_DOUBLE_EQ(tree->getResolution(), 0.05);
  const octomap::OcTreeNode* occupied = tree->search(0.5 + 0.05 * 3, 1.0, 0.75);
  ASSERT_NE(occupied, nullptr);
  EXPECT_TRUE(tree->isNodeOccupied(occupied));
  const octomap::OcTreeNode* free = tree->search(-1.0, -1.0, 0.1);
  ASSERT_NE(free, nullptr);
  EXPECT_FALSE(tree->isNodeOccupied(free));
  EXPECT_EQ(tree->search(5.0, 5.0, 5.0), nullptr); // never observed
}

TEST_F(OctomapLoader, RejectsAWrongHeader) {
  EXPECT_EQ(errorFor("# Not an octree\nid OcTree\n").problem(),
            "not an OctoMap binary file (.bt): the first line must be '# Octomap OcTree binary "
            "file'");
  EXPECT_EQ(errorFor("# Octomap OcTree binary file\nid OcTree\nsize 1\nres 0.1\n").problem(),
            "the header ends without a 'data' line");
  const LoadError res = errorFor("# Octomap OcTree binary file\nid OcTree\nsize 1\nres -2\ndata\n");
  EXPECT_EQ(res.problem(), "expected a positive resolution after 'res', got '-2'");
  EXPECT_EQ(res.line(), 4);
  EXPECT_EQ(errorFor("# Octomap OcTree binary file\nid OcTree\nres 0.1\ndata\n").problem(),
            "the header lacks the 'size' line");
}

TEST_F(OctomapLoader, RejectsCorruptTreeData) {
  const std::string bytes = writtenTree();
  const std::size_t data = bytes.find("data\n") + 5;

  // Truncated data.
  EXPECT_EQ(
      errorFor(bytes.substr(0, bytes.size() - 3)).problem().rfind("the tree data is truncated", 0),
      0u);
  // Every child an inner node, all the way down: OctoMap would recurse past its depth.
  const std::string deep = bytes.substr(0, data) + std::string(4096, '\xff');
  EXPECT_NE(errorFor(deep).problem().find("below the deepest level"), std::string::npos);
  // Trailing garbage.
  EXPECT_NE(errorFor(bytes + "junk").problem().find("4 unexpected bytes follow the tree data"),
            std::string::npos);
  // A node count that does not match.
  std::string wrongSize = bytes;
  const std::size_t size = wrongSize.find("size ");
  wrongSize.replace(size, wrongSize.find('\n', size) - size, "size 3");
  EXPECT_NE(errorFor(wrongSize).problem().find("the header says 3 nodes"), std::string::npos);
  // A 'data' line that is the last line of the file, with no newline: nothing follows it.
  // (Found by rcl-fuzz-octomap: the tree reader started one byte past the end.)
  EXPECT_EQ(errorFor("# Octomap OcTree binary file\nid OcTree\nsize 39\nres 0.05\ndata")
                .problem()
                .rfind("the tree data is truncated", 0),
            0u);
  EXPECT_EQ(errorFor("# Octomap OcTree binary file\nid OcTree\nsize 39\nres 0.05\ndata\t\xfd\xc0")
                .problem()
                .rfind("the tree data is truncated", 0),
            0u);
  // Random bytes after a valid header.
  std::string noise = bytes.substr(0, data);
  for (int i = 0; i < 5000; ++i) {
    noise += static_cast<char>((i * 7919 + 13) % 251);
  }
  EXPECT_EQ(errorFor(noise).problem().rfind("the tree ", 0), 0u);
}

TEST_F(OctomapLoader, EmptyTree) {
  const auto tree = loadOctomap(
      dir_.write("empty.bt", "# Octomap OcTree binary file\nid OcTree\nsize 0\nres 0.1\ndata\n"));
  EXPECT_EQ(tree->size(), 0u);
}

TEST_F(OctomapLoader, NothingReachesStdout) {
  const std::string bytes = writtenTree();
  const fs::path good = dir_.write("good.bt", bytes);
  const fs::path bad = dir_.write("bad.bt", bytes.substr(0, bytes.size() / 2));
  const std::string printed = captureStdout([&] {
    (void)loadOctomap(good);
    EXPECT_THROW((void)loadOctomap(bad), LoadError);
  });
  EXPECT_EQ(printed, "");
}

} // namespace
} // namespace rcl::verifier::test
