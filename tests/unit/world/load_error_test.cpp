// LoadError's message format, and the file-level failures every loader shares: a missing file,
// an unreadable one, a directory, a file over the size cap, a file that is not YAML.

#include "test_support.h"
#include "world/load_error.h"
#include "world/map_loader.h"
#include "world/urdf_loader.h"
#include "world/world_loader.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

namespace rcl::verifier::test {
namespace {

TEST(LoadError, NamesFileFieldAndProblem) {
  const LoadError error("house.yaml", "resolution", "expected a positive number, got 'abc'", 3);
  EXPECT_STREQ(error.what(),
               "house.yaml: field 'resolution': expected a positive number, got 'abc'");
  EXPECT_EQ(error.file(), "house.yaml");
  EXPECT_EQ(error.field(), "resolution");
  EXPECT_EQ(error.problem(), "expected a positive number, got 'abc'");
  EXPECT_EQ(error.line(), 3);
}

TEST(LoadError, NamesTheLineWhenThereIsNoField) {
  const LoadError error = LoadError::atLine("house.pgm", 7, "expected a sample value, got 'x'");
  EXPECT_STREQ(error.what(), "house.pgm: line 7: expected a sample value, got 'x'");
  EXPECT_EQ(error.field(), "");
  const LoadError bare("robot.urdf", "", "not a valid URDF");
  EXPECT_STREQ(bare.what(), "robot.urdf: not a valid URDF");
}

TEST(FileErrors, MissingFile) {
  TempDir dir;
  const fs::path missing = dir / "nothing_here.yaml";
  const LoadError error = expectLoadError([&] { loadMap(missing); });
  EXPECT_EQ(error.file(), missing.string());
  EXPECT_EQ(error.problem(), "file not found");
  const LoadError world = expectLoadError([&] { loadWorld(missing); });
  EXPECT_EQ(world.problem(), "file not found");
}

TEST(FileErrors, DirectoryInsteadOfFile) {
  TempDir dir;
  fs::create_directory(dir / "house.yaml");
  const LoadError error = expectLoadError([&] { loadMap(dir / "house.yaml"); });
  EXPECT_EQ(error.file(), (dir / "house.yaml").string());
  EXPECT_EQ(error.problem(), "is a directory, not a file");
}

/// Drops the effective uid to `nobody` while alive, so permission bits apply to a root test
/// run too; the real uid stays, so the drop can be undone.
class AsNobody {
public:
  AsNobody() : active_(geteuid() == 0 && seteuid(65534) == 0) {}
  ~AsNobody() {
    if (active_) {
      EXPECT_EQ(seteuid(0), 0);
    }
  }
  AsNobody(const AsNobody&) = delete;
  AsNobody& operator=(const AsNobody&) = delete;
  bool canTest() const { return active_ || geteuid() != 0; }

private:
  bool active_;
};

TEST(FileErrors, UnreadableFile) {
  TempDir dir;
  fs::permissions(dir.path(), fs::perms::all, fs::perm_options::add); // nobody may enter
  const fs::path file = dir.write("house.yaml", mapYaml("house.pgm"));
  fs::permissions(file, fs::perms::none);
  LoadError error("", "", "");
  {
    AsNobody nobody;
    ASSERT_TRUE(nobody.canTest()) << "cannot drop root privileges to test permissions";
    error = expectLoadError([&] { loadMap(file); });
  }
  EXPECT_EQ(error.file(), file.string());
  EXPECT_EQ(error.problem(), "cannot open: Permission denied");
}

TEST(FileErrors, NotYaml) {
  TempDir dir;
  const fs::path file = dir.write("house.yaml", "image: [unclosed\nresolution: 0.05\n");
  const LoadError error = expectLoadError([&] { loadMap(file); });
  EXPECT_EQ(error.file(), file.string());
  EXPECT_EQ(error.field(), "");
  EXPECT_GT(error.line(), 0);
  EXPECT_NE(error.problem().find("not valid YAML"), std::string::npos) << error.what();

  const fs::path text = dir.write("prose.yaml", "just some words\n");
  EXPECT_NE(expectLoadError([&] { loadMap(text); }).problem().find("expected a YAML mapping"),
            std::string::npos);

  const fs::path binary = dir.write("binary.yaml", std::string("\x89PNG\r\n\x1a\n\0\0", 10));
  EXPECT_EQ(expectLoadError([&] { loadWorld(binary); }).problem(),
            "not a YAML file (it holds binary data)");

  const fs::path empty = dir.write("empty.yaml", "");
  EXPECT_EQ(expectLoadError([&] { loadMap(empty); }).problem(),
            "the file is empty; expected a YAML mapping of fields");
}

TEST(FileErrors, DeeplyNestedYamlIsAnErrorNotACrash) {
  TempDir dir;
  const fs::path file =
      dir.write("world.yaml", "map: " + std::string(100000, '[') + std::string(100000, ']'));
  const LoadError error = expectLoadError([&] { loadWorld(file); });
  EXPECT_EQ(error.file(), file.string());
  EXPECT_EQ(error.problem().rfind("not valid YAML", 0), 0u) << error.what();
}

TEST(FileErrors, WorldFileOverTheCap) {
  TempDir dir;
  std::string big = "# padding\n";
  big.resize(kMaxWorldYamlBytes + 1, '#');
  const fs::path file = dir.write("world.yaml", big);
  const LoadError error = expectLoadError([&] { loadWorld(file); });
  EXPECT_NE(error.problem().find("larger than the limit of 4.0 MB"), std::string::npos)
      << error.what();
}

} // namespace
} // namespace rcl::verifier::test
