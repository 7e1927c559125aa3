#include "program_generator.h"

#include <random>
#include <vector>

namespace rcl::testing {

std::string generateProgram(size_t lines, uint32_t seed) {
  std::mt19937 rng(seed);
  auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<uint32_t>(n)); };
  static const char* const objects[] = {"bottle", "cup", "remote", "book", "apple"};
  std::string out = "# generated benchmark program\nslam;\nobjs = get_objects;\ncount = 0;\n";
  out.reserve(lines * 28);
  size_t written = 4;
  int depth = 0;
  int counter = 0;
  auto indent = [&] { return std::string(static_cast<size_t>(depth) * 4, ' '); };
  while (written < lines) {
    const int choice = pick(20);
    const std::string pad = indent();
    const std::string obj = objects[pick(5)];
    std::string line;
    if (choice < 3 && depth < 3) {
      line = pad + "if \"" + obj + "\" in objs and count < " + std::to_string(pick(100)) + ":\n";
      ++depth;
      line += indent() + "approach \"" + obj + "\";\n";
      written += 1;
    } else if (choice == 3 && depth < 3) {
      const std::string v = "i" + std::to_string(counter++);
      line = pad + "for " + v + " in [1, 2, 3]:\n";
      ++depth;
      line += indent() + "forward " + v + " * 0.25;\n";
      written += 1;
    } else if (choice == 4 && depth < 3) {
      line = pad + "while count < " + std::to_string(pick(50) + 1) + ":\n";
      ++depth;
      line += indent() + "count = count + 1;\n";
      written += 1;
    } else if (choice == 5 && depth > 0) {
      --depth;
      line = indent() + "say \"step " + std::to_string(written) + "\";\n";
    } else if (choice < 8) {
      line = pad + "goto " + std::to_string(pick(10)) + "." + std::to_string(pick(10)) + ", " +
             std::to_string(pick(8)) + ".5, " + std::to_string(pick(360) - 180) + ";\n";
    } else if (choice < 10) {
      line = pad + "count = (count + " + std::to_string(pick(9) + 1) + ") * 2 - 1;\n";
    } else if (choice < 12) {
      line = pad + "p = get_position(\"" + obj + "\");\n" + pad + "say p[0] + p[1];\n";
      written += 1;
    } else if (choice < 14) {
      line = pad + "turnleft " + std::to_string(pick(359) + 1) + "; forward 0." +
             std::to_string(pick(9) + 1) + ";\n";
    } else if (choice < 15) {
      line = pad + "set_grip 0.0" + std::to_string(pick(8)) + ";  # open a little\n";
    } else if (choice < 16) {
      line = pad + "say \"I see \" + objs[0];\n";
    } else if (choice < 17) {
      line = pad + "wait " + std::to_string(pick(5)) + ";\n";
    } else if (choice < 18) {
      line = pad + "set_end 0.4, 0.0, 0." + std::to_string(pick(5) + 1) + ";\n";
    } else {
      line = pad + "say count;\n";
    }
    out += line;
    ++written;
  }
  return out;
}

} // namespace rcl::testing
