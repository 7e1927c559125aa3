// The .bt format (octomap AbstractOccupancyOcTree::writeBinary):
//   # Octomap OcTree binary file
//   # comment lines
//   id OcTree
//   size <number of nodes>
//   res <voxel size in metres>
//   data
//   <binary tree>
// The tree is written depth first from the root: per node two bytes, two bits per child
// (children 0-3 in the first byte, 4-7 in the second; bit 2i set and bit 2i+1 clear: free leaf;
// 2i clear and 2i+1 set: occupied leaf; both set: inner node, whose own two bytes follow in
// child order; both clear: no child). An OcTree is 16 levels deep, so a node at depth 16 cannot
// have children.

#include "world/octomap_loader.h"

#include "world/file_io.h"
#include "world/load_error.h"

#include <charconv>
#include <cmath>
#include <octomap/OcTree.h>
#include <optional>
#include <sstream>
#include <string_view>
#include <vector>

namespace rcl::verifier {
namespace {

constexpr std::string_view kHeader = "# Octomap OcTree binary file";
constexpr int kTreeDepth = 16;

struct BtHeader {
  std::string id;
  std::uint64_t size = 0;
  double resolution = 0;
  std::size_t dataOffset = 0;
};

class BtValidator {
public:
  BtValidator(const std::string& bytes, std::string file) : bytes_(bytes), file_(std::move(file)) {}

  BtHeader header() {
    std::size_t position = 0;
    int line = 0;
    const auto nextLine = [&]() -> std::optional<std::string_view> {
      if (position >= bytes_.size()) {
        return std::nullopt;
      }
      std::size_t end = bytes_.find('\n', position);
      if (end == std::string::npos) {
        end = bytes_.size();
      }
      std::string_view text(bytes_.data() + position, end - position);
      // A last line without '\n' leaves the cursor at the end, never past it: the tree
      // reader below measures what is left as `size - position`.
      position = end == bytes_.size() ? end : end + 1;
      ++line;
      if (!text.empty() && text.back() == '\r') {
        text.remove_suffix(1);
      }
      return text;
    };
    const auto first = nextLine();
    if (!first || first->substr(0, kHeader.size()) != kHeader) {
      throw LoadError(file_, "",
                      "not an OctoMap binary file (.bt): the first line must be '" +
                          std::string(kHeader) + "'");
    }
    BtHeader header;
    bool haveSize = false;
    bool haveRes = false;
    while (true) {
      const auto text = nextLine();
      if (!text) {
        throw LoadError(file_, "", "the header ends without a 'data' line");
      }
      std::string_view rest = *text;
      while (!rest.empty() && (rest.front() == ' ' || rest.front() == '\t')) {
        rest.remove_prefix(1);
      }
      if (rest.empty() || rest.front() == '#') {
        continue;
      }
      const std::size_t space = rest.find_first_of(" \t");
      const std::string_view key = rest.substr(0, space);
      std::string_view value = space == std::string_view::npos ? "" : rest.substr(space + 1);
      while (!value.empty() && (value.front() == ' ' || value.front() == '\t')) {
        value.remove_prefix(1);
      }
      while (!value.empty() && (value.back() == ' ' || value.back() == '\t')) {
        value.remove_suffix(1);
      }
      if (key == "data") {
        header.dataOffset = position;
        break;
      }
      if (key == "id") {
        header.id = std::string(value);
      } else if (key == "size") {
        const auto [end, error] =
            std::from_chars(value.data(), value.data() + value.size(), header.size);
        if (error != std::errc() || end != value.data() + value.size() || value.empty()) {
          throw LoadError::atLine(
              file_, line, "expected a node count after 'size', got '" + std::string(value) + "'");
        }
        haveSize = true;
      } else if (key == "res") {
        const auto [end, error] =
            std::from_chars(value.data(), value.data() + value.size(), header.resolution);
        if (error != std::errc() || end != value.data() + value.size() || value.empty() ||
            !(header.resolution > 0) || !std::isfinite(header.resolution)) {
          throw LoadError::atLine(file_, line,
                                  "expected a positive resolution after 'res', got '" +
                                      std::string(value) + "'");
        }
        haveRes = true;
      } else {
        throw LoadError::atLine(file_, line, "unknown header keyword '" + std::string(key) + "'");
      }
    }
    if (!haveSize || !haveRes) {
      throw LoadError(file_, "",
                      std::string("the header lacks the '") + (haveSize ? "res" : "size") +
                          "' line");
    }
    return header;
  }

  /// Walks the tree without building it; returns the number of nodes.
  std::uint64_t countNodes(std::size_t offset) {
    struct Frame {
      int depth;     // depth of the node whose children are being read
      int remaining; // inner children whose data is still to come
    };
    std::vector<Frame> stack;
    std::size_t position = offset;
    std::uint64_t nodes = 1; // the root
    const auto readNode = [&](int depth) {
      if (position > bytes_.size() || bytes_.size() - position < 2) {
        throw LoadError(file_, "",
                        "the tree data is truncated (it ends at byte " +
                            std::to_string(bytes_.size()) + ")");
      }
      const auto low = static_cast<unsigned char>(bytes_[position]);
      const auto high = static_cast<unsigned char>(bytes_[position + 1]);
      position += 2;
      const unsigned bits = low | (high << 8);
      int inner = 0;
      for (int child = 0; child < 8; ++child) {
        const unsigned pair = (bits >> (2 * child)) & 3u;
        if (pair != 0) {
          ++nodes;
        }
        if (pair == 3) {
          ++inner;
        }
      }
      if (inner > 0 && depth + 1 >= kTreeDepth) {
        throw LoadError(file_, "",
                        "the tree is corrupt: a node at byte " + std::to_string(position - 2) +
                            " has children below the deepest level");
      }
      stack.push_back({depth, inner});
    };
    readNode(0);
    while (!stack.empty()) {
      Frame& top = stack.back();
      if (top.remaining == 0) {
        stack.pop_back();
        continue;
      }
      --top.remaining;
      readNode(top.depth + 1);
    }
    if (position != bytes_.size()) {
      throw LoadError(file_, "",
                      "the tree is corrupt: " + std::to_string(bytes_.size() - position) +
                          " unexpected bytes follow the tree data");
    }
    return nodes;
  }

private:
  const std::string& bytes_;
  std::string file_;
};

} // namespace

std::shared_ptr<const octomap::OcTree> loadOctomap(const std::filesystem::path& path) {
  const std::string file = detail::displayPath(path);
  const std::string bytes = detail::readFileCapped(path, kMaxOctomapBytes);
  BtValidator validator(bytes, file);
  const BtHeader header = validator.header();
  if (header.size == 0) {
    if (header.dataOffset != bytes.size()) {
      throw LoadError(file, "", "the header says the tree is empty, but tree data follows");
    }
  } else {
    const std::uint64_t nodes = validator.countNodes(header.dataOffset);
    if (nodes != header.size) {
      throw LoadError(file, "",
                      "the tree is corrupt: the header says " + std::to_string(header.size) +
                          " nodes, the data holds " + std::to_string(nodes));
    }
  }
  // readBinaryData rather than readBinary: the header is already parsed, and readBinary logs
  // every read to stderr.
  auto tree = std::make_shared<octomap::OcTree>(header.resolution);
  if (header.size > 0) {
    std::istringstream stream(bytes.substr(header.dataOffset));
    tree->readBinaryData(stream);
  }
  if (tree->size() != header.size) {
    throw LoadError(file, "",
                    "OctoMap read " + std::to_string(tree->size()) + " nodes, the header says " +
                        std::to_string(header.size));
  }
  return tree;
}

} // namespace rcl::verifier
