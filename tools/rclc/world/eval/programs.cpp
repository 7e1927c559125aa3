#include "rclc/world/eval/programs.h"

#include "support/trim.h"

#include <algorithm>
#include <filesystem>
#include <set>
#include <system_error>

namespace rcl::rclc {

namespace fs = std::filesystem;

namespace {

/// What a line of a program's header comments is trimmed of (a CRLF file's lines end in '\r').
constexpr std::string_view kSpaces = " \t\r";

std::string withoutTrailingSlashes(std::string folder) {
  while (folder.size() > 1 && folder.back() == '/') {
    folder.pop_back();
  }
  return folder;
}

} // namespace

std::optional<std::vector<EvalProgram>> findPrograms(const std::vector<std::string>& folders,
                                                     std::string& error) {
  struct Found {
    std::string model;
    std::string relative;
  };
  std::vector<Found> found;
  std::set<std::string> models;
  for (const std::string& written : folders) {
    const std::string model = withoutTrailingSlashes(written);
    if (!models.insert(model).second) {
      continue; // the same folder twice is one model
    }
    const size_t before = found.size();
    std::error_code ec;
    fs::recursive_directory_iterator it(model, ec);
    for (; !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
      const fs::directory_entry& entry = *it;
      std::error_code typeError;
      if (entry.path().extension() == ".rcl" && !entry.is_directory(typeError)) {
        // A broken link or an unreadable file stays in the list: reading it reports it.
        found.push_back({model, entry.path().lexically_relative(model).generic_string()});
      }
    }
    if (ec) {
      error = "cannot list '" + model + "': " + ec.message();
      return std::nullopt;
    }
    if (found.size() == before) {
      error = "no .rcl files under '" + model + "'";
      return std::nullopt;
    }
  }
  std::sort(found.begin(), found.end(), [](const Found& a, const Found& b) {
    return a.model != b.model ? a.model < b.model : a.relative < b.relative;
  });
  std::vector<EvalProgram> programs;
  programs.reserve(found.size());
  for (Found& f : found) {
    const std::string separator = f.model.back() == '/' ? "" : "/";
    programs.push_back({programs.size(), f.model + separator + f.relative, std::move(f.model)});
  }
  return programs;
}

std::vector<EvalProgram> shardOf(const std::vector<EvalProgram>& programs, unsigned k, unsigned n) {
  std::vector<EvalProgram> shard;
  for (size_t i = k - 1; i < programs.size(); i += n) {
    shard.push_back(programs[i]);
  }
  return shard;
}

std::string frontMatterCategory(std::string_view text) {
  constexpr std::string_view key = "category:";
  while (!text.empty()) {
    const size_t end = text.find('\n');
    const std::string_view line = trimmed(text.substr(0, end), kSpaces);
    text = end == std::string_view::npos ? std::string_view() : text.substr(end + 1);
    if (line.empty()) {
      continue;
    }
    if (line.front() != '#') {
      break; // the first statement ends the front matter
    }
    const std::string_view comment = trimmed(line.substr(1), kSpaces);
    if (comment.substr(0, key.size()) == key) {
      if (std::string_view name = trimmed(comment.substr(key.size()), kSpaces); !name.empty()) {
        return std::string(name);
      }
    }
  }
  return {};
}

} // namespace rcl::rclc
