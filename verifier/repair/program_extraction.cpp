#include "repair/program_extraction.h"

#include "support/enum_names.h"
#include "support/trim.h"

#include <optional>
#include <vector>

namespace rcl::verifier {

namespace {

/// A line or the whole reply without the white space around it.
std::string_view trim(std::string_view s) {
  return trimmed(s, " \t\r\n");
}

struct Block {
  std::string tag; // the info string after ```, trimmed and lower-cased
  std::string body;
};

std::vector<Block> fencedBlocks(std::string_view reply) {
  std::vector<Block> blocks;
  std::optional<Block> open;
  size_t pos = 0;
  while (pos <= reply.size()) {
    size_t end = reply.find('\n', pos);
    if (end == std::string_view::npos) {
      end = reply.size();
    }
    std::string_view line = reply.substr(pos, end - pos);
    if (!line.empty() && line.back() == '\r') {
      line.remove_suffix(1);
    }
    const std::string_view stripped = trim(line);
    const bool fence = stripped.substr(0, 3) == "```";
    if (open) {
      if (fence && trim(stripped.substr(3)).empty()) {
        blocks.push_back(std::move(*open));
        open.reset();
      } else {
        open->body.append(line);
        open->body += '\n';
      }
    } else if (fence) {
      Block b;
      for (char c : trim(stripped.substr(3))) {
        b.tag += static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
      }
      open = std::move(b);
    }
    if (end == reply.size()) {
      break;
    }
    pos = end + 1;
  }
  if (open) {
    blocks.push_back(std::move(*open));
  }
  return blocks;
}

} // namespace

ExtractedProgram extractProgram(std::string_view reply) {
  const std::vector<Block> blocks = fencedBlocks(reply);
  const Block* rcl = nullptr;
  const Block* other = nullptr;
  for (const Block& b : blocks) {
    (b.tag == "rcl" ? rcl : other) = &b;
  }
  ExtractedProgram out;
  if (rcl != nullptr || other != nullptr) {
    out.from =
        rcl != nullptr ? ExtractedProgram::From::RclFence : ExtractedProgram::From::OtherFence;
    out.text = (rcl != nullptr ? rcl : other)->body;
    return out;
  }
  out.text = std::string(trim(reply));
  if (!out.text.empty()) {
    out.text += '\n';
  }
  return out;
}

std::string_view toString(ExtractedProgram::From from) {
  static constexpr std::string_view kNames[] = {"rcl-fence", "fence", "bare"};
  return enumName<ExtractedProgram::From::BareText>(from, kNames);
}

} // namespace rcl::verifier
