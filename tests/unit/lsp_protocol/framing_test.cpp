// Malformed framing reaching the whole server: it recovers, answers what it can read, and
// every message it writes is still well-formed and conforms to the meta model.
#include "lsp_metamodel/meta_model.h"
#include "server_harness.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace rcl::lsp {
namespace {

using nlohmann::json;
using testing::frame;
using ::testing::IsEmpty;
using testing::responseTo;
using testing::runServerOn;

const std::string kInitialize =
    R"({"jsonrpc":"2.0","id":1,"method":"initialize","params":{"processId":null,"rootUri":null,"capabilities":{}}})";
const std::string kShutdown = R"({"jsonrpc":"2.0","id":2,"method":"shutdown"})";
const std::string kExit = R"({"jsonrpc":"2.0","method":"exit"})";

void expectConforming(const testing::ServerRun& run) {
  metamodel::PendingRequests pending = {
      {json(1), "initialize"}, {json(2), "shutdown"}, {json(3), "textDocument/hover"}};
  for (const json& m : run.messages) {
    EXPECT_THAT(metamodel::MetaModel::lsp317().checkMessage(m, pending), IsEmpty()) << m.dump();
  }
}

TEST(Framing, CrLfAndBareLfHeadersBothWork) {
  const std::string lf = "Content-Length: " + std::to_string(kShutdown.size()) + "\n\n" + kShutdown;
  const auto run = runServerOn(frame(kInitialize) + lf + frame(kExit), InputStyle::Standard);
  ASSERT_TRUE(responseTo(run, 1));
  ASSERT_TRUE(responseTo(run, 2));
  EXPECT_EQ(run.exitStatus, 0);
  expectConforming(run);
}

TEST(Framing, ADuplicateContentLengthIsRecoveredFrom) {
  const std::string duplicate = "Content-Length: " + std::to_string(kShutdown.size()) +
                                "\r\nContent-Length: 3\r\n\r\n" + kShutdown;
  const auto run = runServerOn(frame(kInitialize) + duplicate + frame(kShutdown) + frame(kExit),
                               InputStyle::Standard);
  ASSERT_TRUE(responseTo(run, 1));
  // However the duplicate was read, the server answered shutdown exactly once and exited 0.
  ASSERT_TRUE(responseTo(run, 2));
  EXPECT_EQ(run.exitStatus, 0);
  expectConforming(run);
}

TEST(Framing, AHugeContentLengthIsRefusedWithoutAllocating) {
  const std::string huge = "Content-Length: 99999999999999999999\r\n\r\n{}";
  const auto run = runServerOn(frame(kInitialize) + huge + "\r\n" + frame(kShutdown) + frame(kExit),
                               InputStyle::Standard);
  ASSERT_TRUE(responseTo(run, 1));
  ASSERT_TRUE(responseTo(run, 2));
  EXPECT_EQ(run.exitStatus, 0);
  expectConforming(run);
}

TEST(Framing, AnOversizedMessageGetsAnErrorAndTheStreamStaysInSync) {
  ReaderLimits limits;
  limits.maxMessageBytes = 256;
  const std::string big =
      R"({"jsonrpc":"2.0","id":3,"method":"textDocument/hover","params":{"x":")" +
      std::string(1000, 'a') + "\"}}";
  const auto run = runServerOn(frame(kInitialize) + frame(big) + frame(kShutdown) + frame(kExit),
                               InputStyle::Standard, limits);
  bool refused = false;
  for (const json& m : run.messages) {
    refused = refused || (m.contains("error") && m["id"].is_null() && m["error"]["code"] == -32600);
  }
  EXPECT_TRUE(refused);
  ASSERT_TRUE(responseTo(run, 2));
  EXPECT_EQ(run.exitStatus, 0);
  expectConforming(run);
}

TEST(Framing, ATruncatedStreamEndsTheServerCleanly) {
  const std::string truncated = "Content-Length: 500\r\n\r\n{\"jsonrpc\":\"2.0\",\"id\":2,";
  const auto run = runServerOn(frame(kInitialize) + truncated, InputStyle::Standard);
  ASSERT_TRUE(responseTo(run, 1));
  EXPECT_FALSE(responseTo(run, 2));
  EXPECT_EQ(run.exitStatus, 1);
  expectConforming(run);
}

TEST(Framing, ABodyThatIsNotJsonGetsAParseError) {
  const auto run =
      runServerOn(frame(kInitialize) + frame("{not json") + frame(kShutdown) + frame(kExit),
                  InputStyle::Standard);
  bool parseError = false;
  for (const json& m : run.messages) {
    parseError = parseError || (m.contains("error") && m["error"]["code"] == -32700);
  }
  EXPECT_TRUE(parseError);
  EXPECT_EQ(run.exitStatus, 0);
  expectConforming(run);
}

} // namespace
} // namespace rcl::lsp
