// Transcript tests: each cases/*.transcript is JSON-RPC in (the transport's delimited mode:
// messages separated by "---" lines) with expectations in "//" comment lines:
//
//   // EXPECT: {json}        some server message matches (see matches() below)
//   // EXPECT-NOT: {json}    no server message matches
//   // EXPECT-COUNT n: {json} exactly n server messages match
//   // EXIT: n               the server's exit status
//
// ${SOURCE_DIR} in a transcript stands for the repository root. The real server runs on the
// transcript in-process; every message it writes is checked against the LSP 3.17 meta model,
// and every request must have been answered exactly once.
#include "lsp_metamodel/meta_model.h"
#include "server_harness.h"

#include <filesystem>
#include <fstream>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace rcl::lsp {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

/// `expected` is a pattern: an object matches when each of its members matches the actual
/// member; an array matches element by element with the same length, or, when its first
/// element is "...", when each further element matches some element of the actual array;
/// anything else must be equal.
bool matches(const json& expected, const json& actual) {
  if (expected.is_object()) {
    if (!actual.is_object()) {
      return false;
    }
    for (const auto& [key, value] : expected.items()) {
      if (!actual.contains(key) || !matches(value, actual[key])) {
        return false;
      }
    }
    return true;
  }
  if (expected.is_array()) {
    if (!actual.is_array()) {
      return false;
    }
    if (!expected.empty() && expected[0] == "...") {
      for (size_t i = 1; i < expected.size(); ++i) {
        bool found = false;
        for (const json& a : actual) {
          found = found || matches(expected[i], a);
        }
        if (!found) {
          return false;
        }
      }
      return true;
    }
    if (expected.size() != actual.size()) {
      return false;
    }
    for (size_t i = 0; i < expected.size(); ++i) {
      if (!matches(expected[i], actual[i])) {
        return false;
      }
    }
    return true;
  }
  return expected == actual;
}

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::string substitute(std::string text) {
  const std::string key = "${SOURCE_DIR}";
  for (size_t at = text.find(key); at != std::string::npos; at = text.find(key, at)) {
    text.replace(at, key.size(), RCL_SOURCE_DIR);
  }
  return text;
}

struct Transcript {
  std::vector<json> clientMessages;
  struct Expectation {
    enum Kind { Some, None, Count } kind;
    size_t count = 0;
    json pattern;
    size_t line;
  };
  std::vector<Expectation> expectations;
  std::optional<int> exitStatus;
};

Transcript parse(const std::string& text) {
  Transcript t;
  std::istringstream lines(text);
  std::string line;
  std::string body;
  size_t number = 0;
  const auto flush = [&] {
    if (body.find_first_not_of(" \t\r\n") != std::string::npos) {
      // Bodies that are deliberately not JSON are the transport's business, not the checker's.
      json parsed = json::parse(body, nullptr, false);
      if (!parsed.is_discarded()) {
        t.clientMessages.push_back(std::move(parsed));
      }
    }
    body.clear();
  };
  while (std::getline(lines, line)) {
    ++number;
    if (line.rfind("---", 0) == 0) {
      flush();
    } else if (line.rfind("// EXPECT-NOT:", 0) == 0) {
      t.expectations.push_back(
          {Transcript::Expectation::None, 0, json::parse(line.substr(14)), number});
    } else if (line.rfind("// EXPECT-COUNT ", 0) == 0) {
      const size_t colon = line.find(':');
      t.expectations.push_back({Transcript::Expectation::Count,
                                std::stoul(line.substr(16, colon - 16)),
                                json::parse(line.substr(colon + 1)), number});
    } else if (line.rfind("// EXPECT:", 0) == 0) {
      t.expectations.push_back(
          {Transcript::Expectation::Some, 0, json::parse(line.substr(10)), number});
    } else if (line.rfind("// EXIT:", 0) == 0) {
      t.exitStatus = std::stoi(line.substr(8));
    } else if (line.rfind("//", 0) != 0) {
      body += line + "\n";
    }
  }
  flush();
  return t;
}

class TranscriptTest : public ::testing::TestWithParam<std::string> {};

TEST_P(TranscriptTest, Replays) {
  const fs::path path = fs::path(RCL_TRANSCRIPT_DIR) / (GetParam() + ".transcript");
  const std::string text = substitute(readFile(path));
  const Transcript transcript = parse(text);
  const testing::ServerRun run = testing::runServerOn(text, InputStyle::Delimited);

  metamodel::ConversationChecker checker(metamodel::MetaModel::lsp317());
  for (const json& m : transcript.clientMessages) {
    checker.clientSent(m);
  }
  for (const json& m : run.messages) {
    EXPECT_THAT(testing::withoutUnknownMethod(checker.serverSent(m), m), ::testing::IsEmpty())
        << m.dump();
  }
  EXPECT_THAT(checker.unanswered(), ::testing::IsEmpty());

  for (const auto& e : transcript.expectations) {
    size_t found = 0;
    for (const json& m : run.messages) {
      found += matches(e.pattern, m) ? 1 : 0;
    }
    const std::string where = path.filename().string() + ":" + std::to_string(e.line);
    switch (e.kind) {
    case Transcript::Expectation::Some:
      EXPECT_GE(found, 1u) << where << ": no server message matches " << e.pattern.dump();
      break;
    case Transcript::Expectation::None:
      EXPECT_EQ(found, 0u) << where << ": a server message matches " << e.pattern.dump();
      break;
    case Transcript::Expectation::Count:
      EXPECT_EQ(found, e.count) << where << ": messages matching " << e.pattern.dump();
      break;
    }
  }
  if (transcript.exitStatus) {
    EXPECT_EQ(run.exitStatus, *transcript.exitStatus);
  }
  if (::testing::Test::HasFailure()) {
    for (const json& m : run.messages) {
      std::cerr << "server: " << m.dump() << "\n";
    }
    std::cerr << "log:\n" << run.log;
  }
}

std::vector<std::string> transcripts() {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(RCL_TRANSCRIPT_DIR)) {
    if (entry.path().extension() == ".transcript") {
      names.push_back(entry.path().stem().string());
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

INSTANTIATE_TEST_SUITE_P(Cases, TranscriptTest, ::testing::ValuesIn(transcripts()),
                         [](const auto& info) {
                           std::string name = info.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

} // namespace
} // namespace rcl::lsp
