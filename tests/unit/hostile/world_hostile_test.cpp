// Hostile world files through the loaders (verifier/world), each in a child process with a
// bound on its peak memory and on the bytes it allocates (allocation_count.h): a file refused
// from its header or its size allocates next to nothing, whatever it claims. No test states a
// time (tests/bench/hostile has the rows). tests/unit/world checks the messages of many more
// malformed files; these are the ones issue 8 names, with the memory they may cost.
#include "hostile_texts.h"
#include "isolated.h"
#include "world/load_error.h"
#include "world/map_loader.h"
#include "world/robot_model.h"
#include "world/urdf_loader.h"

#include <cinttypes>
#include <cstdio>
#include <fstream>
#include <gtest/gtest.h>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

namespace rcl::hostile {
namespace {

using verifier::LoadError;

std::string fixture(const std::string& name) {
  std::ifstream in(std::string(RCL_WORLD_TEST_DATA) + "/" + name, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

verifier::RobotSpec specFor(const std::string& urdf) {
  verifier::RobotSpec spec;
  spec.urdf = urdf;
  spec.armRoot = "arm_base_link";
  spec.armTip = "tcp_link";
  spec.gripperJoint = "finger_joint";
  return spec;
}

/// "loaded <name>" or "LoadError: <problem>".
std::string loadUrdf(const std::string& path) {
  try {
    return "loaded " + verifier::loadRobotModel(specFor(path)).name.substr(0, 40);
  } catch (const LoadError& e) {
    return "LoadError: " + e.problem().substr(0, 120);
  }
}

/// The process stayed alive, under `maxMiB` of peak RSS, and allocated at most `maxBytes` in
/// all while loading.
void expectBounded(const Outcome& o, double maxMiB, uint64_t maxBytes) {
  EXPECT_TRUE(o.exited && o.exitCode == 0) << o.status();
  EXPECT_LT(o.peakMiB(), maxMiB * sanitizerFactor()) << "peak RSS";
  EXPECT_LE(o.work.bytes, maxBytes) << "bytes allocated while loading";
  std::printf("  peak %.1f MiB; %" PRIu64 " allocations, %.2f MiB allocated (%.2f s CPU)\n",
              o.peakMiB(), o.work.allocations, static_cast<double>(o.work.bytes) / kMiB,
              o.cpuSeconds);
}

// What TinyXML makes of a document with a DOCTYPE internal subset (see QuadraticEntityBlowup).
const std::string kNoRobotElement =
    "not a valid URDF: Could not find the 'robot' element in the xml file";

TEST(HostileWorld, PgmClaimingTenToTheTenPixels) {
  TempDir dir;
  std::ofstream(dir.file("map.yaml")) << "image: map.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n"
                                         "occupied_thresh: 0.65\nfree_thresh: 0.196\nnegate: 0\n";
  std::ofstream(dir.file("map.pgm"), std::ios::binary) << "P5\n100000 100000\n255\n\x01\x02";
  const Outcome o = runIsolated([&] {
    try {
      (void)verifier::loadMap(dir.file("map.yaml"));
      return std::string("loaded");
    } catch (const LoadError& e) {
      return "LoadError: " + e.problem();
    }
  });
  EXPECT_EQ(o.output, "LoadError: image is 100000 x 100000 pixels, more than the limit of "
                      "100000000 map cells");
  // Rejected from the header: nothing is allocated for the pixels (10^10 bytes).
  expectBounded(o, 32, kMiB);
}

TEST(HostileWorld, GigabyteUrdfAttributeIsRejectedBySize) {
  // `<robot name="` and then a gigabyte: a sparse file, so nothing is written to disk. The
  // loader compares the size with kMaxUrdfBytes before reading a byte of it.
  TempDir dir;
  const std::string path = dir.file("robot.urdf");
  std::ofstream(path, std::ios::binary) << "<robot name=\"";
  ASSERT_EQ(::truncate(path.c_str(), (off_t{1} << 30) + 2), 0);
  const Outcome o = runIsolated([&] { return loadUrdf(path); });
  EXPECT_EQ(o.output, "LoadError: file is 1024.0 MB, larger than the limit of 16.0 MB");
  expectBounded(o, 32, kMiB); // not a byte of the gigabyte is read
}

TEST(HostileWorld, AttributeJustUnderTheUrdfCap) {
  // 15 MiB in one attribute value, under the cap: parsed, and the robot keeps the name.
  TempDir dir;
  std::string urdf = fixture("robot.urdf");
  const std::string name = "name=\"test_bot\"";
  ASSERT_NE(urdf.find(name), std::string::npos);
  urdf.replace(urdf.find(name), name.size(), "name=\"" + std::string(15 << 20, 'a') + "\"");
  std::ofstream(dir.file("robot.urdf"), std::ios::binary) << urdf;
  const Outcome o = runIsolated([&] { return loadUrdf(dir.file("robot.urdf")); });
  EXPECT_EQ(o.output, "loaded " + std::string(40, 'a'));
  // measured under ASan: 199 MiB; allocated 120 MiB, eight times the attribute (TinyXML and
  // urdfdom keep copies)
  expectBounded(o, 256, 16 * (uint64_t{15} << 20));
}

TEST(HostileWorld, QuadraticEntityBlowup) {
  // One 64 KiB entity referenced 16 384 times: 1 GiB if a parser expanded it. TinyXML 1 does
  // not expand user-defined entities, nor read a DOCTYPE's internal subset: the '>' inside the
  // subset ends the DOCTYPE, so the document has no <robot> element and is refused at the cost
  // of the file alone.
  TempDir dir;
  std::string urdf = fixture("robot.urdf");
  const std::string name = "name=\"test_bot\"";
  std::string refs;
  for (int i = 0; i < 16384; ++i) {
    refs += "&a;";
  }
  urdf.replace(urdf.find(name), name.size(), "name=\"" + refs + "\"");
  urdf = "<?xml version=\"1.0\"?>\n<!DOCTYPE robot [<!ENTITY a \"" + std::string(65536, 'x') +
         "\">]>\n" + urdf.substr(urdf.find("<robot"));
  std::ofstream(dir.file("robot.urdf"), std::ios::binary) << urdf;
  const Outcome o = runIsolated([&] { return loadUrdf(dir.file("robot.urdf")); });
  EXPECT_EQ(o.output, "LoadError: " + kNoRobotElement);
  // measured: 0.7 MiB allocated for a 1.1 MB file, against the 1 GiB an expansion would take
  expectBounded(o, 128, 8 * urdf.size());
}

TEST(HostileWorld, ExternalEntityIsNotRead) {
  // XXE: an entity naming a local file must never pull the file into the model.
  TempDir dir;
  std::ofstream(dir.file("secret.txt")) << "SECRET";
  std::string urdf = fixture("robot.urdf");
  const std::string name = "name=\"test_bot\"";
  urdf.replace(urdf.find(name), name.size(), "name=\"&xxe;\"");
  urdf = "<?xml version=\"1.0\"?>\n<!DOCTYPE robot [<!ENTITY xxe SYSTEM \"file://" +
         dir.file("secret.txt") + "\">]>\n" + urdf.substr(urdf.find("<robot"));
  std::ofstream(dir.file("robot.urdf"), std::ios::binary) << urdf;
  const Outcome o = runIsolated([&] { return loadUrdf(dir.file("robot.urdf")); });
  EXPECT_EQ(o.output.find("SECRET"), std::string::npos) << o.output;
  EXPECT_EQ(o.output, "LoadError: " + kNoRobotElement);
  expectBounded(o, 64, 8 * urdf.size());
}

} // namespace
} // namespace rcl::hostile
