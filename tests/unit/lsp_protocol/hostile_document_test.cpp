// A hostile document: one line of 100 000 statements (1.6 MB, with non-ASCII strings so that
// UTF-16 columns differ from bytes), and every request the server answers about it. Before
// issue 16 semanticTokens/full was quadratic in the tokens of one line (a 68 KiB line took
// seconds); every request must now be linear, which this test cannot time (the benchmark
// tests/bench/lsp does, with a bound) but it runs them all and checks their answers, so a
// quadratic request shows as a test that does not finish. Every message is checked against the
// LSP 3.17 meta model.
#include "lsp_metamodel/meta_model.h"
#include "server_harness.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace rcl::lsp {
namespace {

using nlohmann::json;
using ::testing::IsEmpty;
using testing::notification;
using testing::request;
using testing::resultOf;

constexpr int kGroups = 25000; // four statements each
constexpr const char* kHostileUri = "file:///hostile.rcl";

/// "v = 1; forward v; say "é😀"; goto 1, v, 90; " a kGroups times, after "slam; " and before
/// "forward missing;" (the one diagnostic).
std::string oneLineProgram() {
  std::string text = "slam; ";
  for (int i = 0; i < kGroups; ++i) {
    text += "v = 1; forward v; say \"\xC3\xA9\xF0\x9F\x98\x80\"; goto 1, v, 90; ";
  }
  return text + "forward missing;\n";
}

/// UTF-16 code units of `text` (valid UTF-8): what an LSP client counts.
uint32_t utf16Length(std::string_view text) {
  uint32_t units = 0;
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if ((byte & 0xC0) != 0x80) {
      units += byte >= 0xF0 ? 2 : 1;
    }
  }
  return units;
}

json at(uint32_t character) {
  return {{"textDocument", {{"uri", kHostileUri}}},
          {"position", {{"line", 0}, {"character", character}}}};
}

TEST(HostileDocument, EveryRequestAboutA100000StatementLineIsAnswered) {
  const std::string text = oneLineProgram();
  const uint32_t lineUnits = utf16Length(text) - 1; // without the "\n"
  const uint32_t missing = utf16Length(text.substr(0, text.rfind("missing")));
  const uint32_t lastV = utf16Length(text.substr(0, text.rfind(" v, 90") + 1));
  const uint32_t lastGotoComma = utf16Length(text.substr(0, text.rfind(" v, 90")));
  const json document = {{"textDocument", {{"uri", kHostileUri}}}};
  const json wholeLine = {{"start", {{"line", 0}, {"character", 0}}},
                          {"end", {{"line", 0}, {"character", lineUnits}}}};
  const json capabilities = {
      {"textDocument",
       {{"diagnostic", json::object()}, {"hover", {{"contentFormat", {"plaintext"}}}}}}};
  std::vector<json> messages = {
      request(1, "initialize",
              {{"processId", nullptr}, {"rootUri", nullptr}, {"capabilities", capabilities}}),
      notification("initialized", json::object()),
      notification(
          "textDocument/didOpen",
          {{"textDocument",
            {{"uri", kHostileUri}, {"languageId", "rcl"}, {"version", 1}, {"text", text}}}}),
      request(2, "textDocument/diagnostic", document),
      request(3, "textDocument/semanticTokens/full", document),
      request(4, "textDocument/semanticTokens/full/delta",
              {{"textDocument", {{"uri", kHostileUri}}}, {"previousResultId", "1"}}),
      request(5, "textDocument/foldingRange", document),
      request(6, "textDocument/documentSymbol", document),
      request(7, "textDocument/inlayHint",
              {{"textDocument", {{"uri", kHostileUri}}}, {"range", wholeLine}}),
      request(8, "textDocument/hover", at(lastV)),
      request(9, "textDocument/definition", at(lastV)),
      request(10, "textDocument/references",
              {{"textDocument", {{"uri", kHostileUri}}},
               {"position", {{"line", 0}, {"character", lastV}}},
               {"context", {{"includeDeclaration", true}}}}),
      request(11, "textDocument/prepareRename", at(lastV)),
      request(12, "textDocument/rename",
              {{"textDocument", {{"uri", kHostileUri}}},
               {"position", {{"line", 0}, {"character", lastV}}},
               {"newName", "w"}}),
      request(13, "textDocument/completion", at(lineUnits)),
      request(14, "textDocument/signatureHelp", at(lastGotoComma + 1)),
      request(15, "textDocument/codeAction",
              {{"textDocument", {{"uri", kHostileUri}}},
               {"range", wholeLine},
               {"context", {{"diagnostics", json::array()}}}}),
      request(16, "textDocument/formatting",
              {{"textDocument", {{"uri", kHostileUri}}},
               {"options", {{"tabSize", 4}, {"insertSpaces", true}}}}),
      request(17, "shutdown", nullptr),
      notification("exit", nullptr)};

  std::string input;
  for (const json& m : messages) {
    input += m.dump() + "\n---\n";
  }
  const testing::ServerRun run = testing::runServerOn(input, InputStyle::Delimited);
  metamodel::ConversationChecker checker(metamodel::MetaModel::lsp317());
  for (const json& m : messages) {
    checker.clientSent(m);
  }
  for (const json& m : run.messages) {
    EXPECT_THAT(checker.serverSent(m), IsEmpty()) << m.dump().substr(0, 200);
  }
  EXPECT_THAT(checker.unanswered(), IsEmpty());
  EXPECT_EQ(run.exitStatus, 0);

  // Pulled, not pushed: the one diagnostic, at its UTF-16 column.
  for (const json& m : run.messages) {
    EXPECT_NE(m.value("method", ""), "textDocument/publishDiagnostics");
  }
  const json& diagnostics = resultOf(run, 2)["items"];
  ASSERT_EQ(diagnostics.size(), 1u);
  EXPECT_EQ(diagnostics[0]["code"], "M001");
  EXPECT_EQ(diagnostics[0]["range"]["start"], (json{{"line", 0}, {"character", missing}}));

  // Eleven tokens per group, slam, and `forward missing`; the last one is `missing`.
  const json& data = resultOf(run, 3)["data"];
  ASSERT_EQ(data.size(), 5u * (11u * kGroups + 3u));
  uint32_t column = 0;
  for (size_t i = 0; i < data.size(); i += 5) {
    EXPECT_EQ(data[i].get<uint32_t>(), 0u);
    column += data[i + 1].get<uint32_t>();
  }
  EXPECT_EQ(column, missing);
  EXPECT_THAT(resultOf(run, 4)["edits"], IsEmpty());

  EXPECT_THAT(resultOf(run, 5), IsEmpty());
  ASSERT_EQ(resultOf(run, 6).size(), 1u);
  EXPECT_EQ(resultOf(run, 6)[0]["name"], "v");
  // The type of v once, and x, y, yaw for every goto.
  EXPECT_EQ(resultOf(run, 7).size(), 3u * kGroups + 1u);
  EXPECT_EQ(resultOf(run, 8)["contents"]["value"].get<std::string>().substr(0, 9), "v: number");
  EXPECT_EQ(resultOf(run, 9).size(), static_cast<size_t>(kGroups));
  EXPECT_EQ(resultOf(run, 10).size(), 3u * kGroups);
  EXPECT_EQ(resultOf(run, 11)["placeholder"], "v");
  EXPECT_EQ(resultOf(run, 12)["changes"][kHostileUri].size(), 3u * kGroups);
  bool offersV = false;
  for (const json& item : resultOf(run, 13)["items"]) {
    offersV = offersV || item["label"] == "v";
  }
  EXPECT_TRUE(offersV);
  EXPECT_EQ(resultOf(run, 14)["activeParameter"], 1);
  EXPECT_TRUE(resultOf(run, 15).is_array());
  // The formatter puts each statement on a line of its own.
  const json& edits = resultOf(run, 16);
  ASSERT_EQ(edits.size(), 1u);
  const std::string formatted = edits[0]["newText"].get<std::string>();
  EXPECT_EQ(std::count(formatted.begin(), formatted.end(), '\n'), 4 * kGroups + 2);
}

} // namespace
} // namespace rcl::lsp
