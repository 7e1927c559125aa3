#include "test_streams.h"
#include "transport/logger.h"
#include "transport/stream_transport.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace rcl::lsp {
namespace {

using test::frame;

// Records every callback as a JSON object; answers calls with their params, stops on "exit",
// throws on "throw".
class Recorder : public MessageHandler {
public:
  std::vector<Json> events;
  Transport* transport = nullptr;

  bool onNotify(std::string_view method, Json params) override {
    if (method == "throw") {
      throw std::runtime_error("handler failure");
    }
    events.push_back({{"notify", method}, {"params", params}});
    return method != "exit";
  }
  bool onCall(std::string_view method, Json params, Json id) override {
    events.push_back({{"call", method}, {"params", params}, {"id", id}});
    if (transport != nullptr) {
      transport->reply(id, {{"echo", params}});
    }
    return true;
  }
  bool onReply(Json id, Json result) override {
    events.push_back({{"reply", id}, {"result", result}});
    return true;
  }
  bool onReplyError(Json id, int code, std::string message, Json data) override {
    events.push_back({{"replyError", id}, {"code", code}, {"message", message}, {"data", data}});
    return true;
  }
};

// Parses framed output strictly: the Content-Length must be the exact byte size of each body.
std::vector<Json> parseFrames(const std::string& output) {
  std::vector<Json> messages;
  std::size_t pos = 0;
  const std::string prefix = "Content-Length: ";
  while (pos < output.size()) {
    if (output.compare(pos, prefix.size(), prefix) != 0) {
      ADD_FAILURE() << "no header at output byte " << pos;
      break;
    }
    pos += prefix.size();
    const std::size_t end = output.find("\r\n\r\n", pos);
    if (end == std::string::npos) {
      ADD_FAILURE() << "unterminated header at output byte " << pos;
      break;
    }
    const std::size_t length = std::stoul(output.substr(pos, end - pos));
    pos = end + 4;
    if (pos + length > output.size()) {
      ADD_FAILURE() << "Content-Length " << length << " runs past the output";
      break;
    }
    const std::string body = output.substr(pos, length);
    pos += length;
    const Json message = Json::parse(body, nullptr, false);
    if (message.is_discarded()) {
      ADD_FAILURE() << "frame body is not JSON: " << body;
    }
    messages.push_back(message);
  }
  return messages;
}

struct Outcome {
  std::vector<Json> output;
  std::vector<Json> events;
  std::string log;
  LoopExit exit = LoopExit::EndOfInput;
  std::size_t framingErrors = 0;
};

Outcome run(const std::string& input, TransportOptions options = {}) {
  std::istringstream in(input);
  std::ostringstream out;
  std::ostringstream logText;
  Logger log(logText, LogLevel::Debug);
  StreamTransport transport(in, out, log, options);
  Recorder recorder;
  recorder.transport = &transport;
  Outcome result;
  result.exit = transport.loop(recorder);
  result.output = parseFrames(out.str());
  result.events = std::move(recorder.events);
  result.log = logText.str();
  result.framingErrors = transport.framingErrors();
  return result;
}

Json errorReply(const Json& id, ErrorCode code) {
  return {{"id", id}, {"code", static_cast<int>(code)}};
}

// The id and error code of an error response, for comparisons that ignore the message text.
Json errorOf(const Json& response) {
  EXPECT_EQ(response.value("jsonrpc", ""), "2.0");
  EXPECT_FALSE(response.contains("result"));
  return {{"id", response.at("id")}, {"code", response.at("error").at("code")}};
}

TEST(StreamTransport, DispatchesRequestsNotificationsAndResponses) {
  const Outcome r =
      run(frame(R"({"jsonrpc":"2.0","id":1,"method":"initialize","params":{"a":1}})") +
          frame(R"({"jsonrpc":"2.0","method":"initialized","params":{}})") +
          frame(R"({"jsonrpc":"2.0","id":"s1","result":{"ok":true}})") +
          frame(R"({"jsonrpc":"2.0","id":7,"error":{"code":-32601,"message":"nope",)"
                R"("data":{"x":1}}})") +
          frame(R"({"jsonrpc":"2.0","id":8,"result":null})") +
          frame(R"({"jsonrpc":"2.0","method":"exit"})") +
          frame(R"({"jsonrpc":"2.0","method":"never-read"})"));
  EXPECT_EQ(r.exit, LoopExit::Stopped);
  ASSERT_EQ(r.events.size(), 6u);
  EXPECT_EQ(r.events[0], (Json{{"call", "initialize"}, {"params", {{"a", 1}}}, {"id", 1}}));
  EXPECT_EQ(r.events[1], (Json{{"notify", "initialized"}, {"params", Json::object()}}));
  EXPECT_EQ(r.events[2], (Json{{"reply", "s1"}, {"result", {{"ok", true}}}}));
  EXPECT_EQ(r.events[3],
            (Json{{"replyError", 7}, {"code", -32601}, {"message", "nope"}, {"data", {{"x", 1}}}}));
  EXPECT_EQ(r.events[4], (Json{{"reply", 8}, {"result", nullptr}}));
  EXPECT_EQ(r.events[5], (Json{{"notify", "exit"}, {"params", nullptr}}));
  ASSERT_EQ(r.output.size(), 1u);
  EXPECT_EQ(r.output[0], (Json{{"jsonrpc", "2.0"}, {"id", 1}, {"result", {{"echo", {{"a", 1}}}}}}));
}

TEST(StreamTransport, NullParamsAreTreatedAsAbsent) {
  const Outcome r = run(frame(R"({"jsonrpc":"2.0","id":2,"method":"shutdown","params":null})"));
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0], (Json{{"call", "shutdown"}, {"params", nullptr}, {"id", 2}}));
}

TEST(StreamTransport, WritesEachKindOfMessageFramedWithExactByteLength) {
  std::istringstream in;
  std::ostringstream out;
  std::ostringstream logText;
  Logger log(logText, LogLevel::Debug);
  StreamTransport transport(in, out, log);
  transport.notify("window/logMessage", {{"type", 3}, {"message", "ü → 🤖"}});
  transport.notify("exit", nullptr);
  transport.call("workspace/configuration", {{"items", Json::array()}}, "srv-1");
  transport.reply(5, nullptr);
  transport.replyError(6, ErrorCode::MethodNotFound, "no such method");
  transport.replyError("x", ErrorCode::RequestFailed, "failed", {{"retriggerRequest", false}});
  transport.notify("bad/utf8", {{"text", std::string("a\xff"
                                                     "b")}});

  const std::vector<Json> frames = parseFrames(out.str());
  ASSERT_EQ(frames.size(), 7u);
  EXPECT_EQ(frames[0], (Json{{"jsonrpc", "2.0"},
                             {"method", "window/logMessage"},
                             {"params", {{"type", 3}, {"message", "ü → 🤖"}}}}));
  EXPECT_EQ(frames[1], (Json{{"jsonrpc", "2.0"}, {"method", "exit"}}));
  EXPECT_EQ(frames[2], (Json{{"jsonrpc", "2.0"},
                             {"id", "srv-1"},
                             {"method", "workspace/configuration"},
                             {"params", {{"items", Json::array()}}}}));
  EXPECT_EQ(frames[3], (Json{{"jsonrpc", "2.0"}, {"id", 5}, {"result", nullptr}}));
  EXPECT_EQ(frames[4], (Json{{"jsonrpc", "2.0"},
                             {"id", 6},
                             {"error", {{"code", -32601}, {"message", "no such method"}}}}));
  EXPECT_EQ(
      frames[5],
      (Json{{"jsonrpc", "2.0"},
            {"id", "x"},
            {"error",
             {{"code", -32803}, {"message", "failed"}, {"data", {{"retriggerRequest", false}}}}}}));
  // Text that is not UTF-8 is repaired rather than throwing from a worker thread.
  EXPECT_EQ(frames[6]["params"]["text"], "a\xEF\xBF\xBD"
                                         "b");
  EXPECT_TRUE(logText.str().empty()) << logText.str();
}

TEST(StreamTransport, ReadsMessagesFedOneByteAtATime) {
  const std::string input = frame(R"({"jsonrpc":"2.0","id":1,"method":"a"})") +
                            frame(R"({"jsonrpc":"2.0","method":"b","params":[1]})");
  test::OneByteAtATime buffer(input);
  std::istream in(&buffer);
  std::ostringstream out;
  std::ostringstream logText;
  Logger log(logText, LogLevel::Debug);
  StreamTransport transport(in, out, log);
  Recorder recorder;
  EXPECT_EQ(transport.loop(recorder), LoopExit::EndOfInput);
  ASSERT_EQ(recorder.events.size(), 2u);
  EXPECT_EQ(recorder.events[0]["call"], "a");
  EXPECT_EQ(recorder.events[1]["params"], Json::array({1}));
}

TEST(StreamTransport, InvalidJsonGetsParseErrorWithNullIdAndTheLoopGoesOn) {
  const Outcome r = run(frame(R"({"jsonrpc":"2.0","id":1,"method":)") + frame("\xff\xfe") +
                        frame(R"({"jsonrpc":"2.0","method":"ok"})"));
  ASSERT_EQ(r.output.size(), 2u);
  EXPECT_EQ(errorOf(r.output[0]), errorReply(nullptr, ErrorCode::ParseError));
  EXPECT_EQ(errorOf(r.output[1]), errorReply(nullptr, ErrorCode::ParseError));
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0]["notify"], "ok");
}

TEST(StreamTransport, EmptyBodyIsAParseError) {
  const Outcome r = run("Content-Length: 0\r\n\r\n");
  ASSERT_EQ(r.output.size(), 1u);
  EXPECT_EQ(errorOf(r.output[0]), errorReply(nullptr, ErrorCode::ParseError));
  EXPECT_EQ(r.framingErrors, 0u);
}

TEST(StreamTransport, JsonThatIsNotJsonRpcGetsInvalidRequest) {
  struct Case {
    std::string body;
    Json expectedId;
  };
  const std::vector<Case> cases = {
      {R"({"foo":1})", nullptr},
      {R"({"jsonrpc":"2.0"})", nullptr},
      {R"({"jsonrpc":"1.0","id":3,"method":"x"})", 3},
      {R"({"id":"k","method":"x"})", "k"},
      {R"({"jsonrpc":"2.0","id":4,"method":5})", 4},
      {R"({"jsonrpc":"2.0","id":1.5,"method":"x"})", nullptr},
      {R"({"jsonrpc":"2.0","id":[1],"method":"x"})", nullptr},
      {R"({"jsonrpc":"2.0","id":9,"method":"x","params":3})", 9},
      {R"([{"jsonrpc":"2.0","method":"x"}])", nullptr},
      {R"("text")", nullptr},
      {"42", nullptr},
  };
  for (const Case& c : cases) {
    const Outcome r = run(frame(c.body));
    ASSERT_EQ(r.output.size(), 1u) << c.body;
    EXPECT_EQ(errorOf(r.output[0]), errorReply(c.expectedId, ErrorCode::InvalidRequest)) << c.body;
    EXPECT_TRUE(r.events.empty()) << c.body;
  }
}

TEST(StreamTransport, MalformedResponsesAreLoggedAndDroppedWithoutAnswer) {
  const Outcome r =
      run(frame(R"({"jsonrpc":"2.0","id":1})") +
          frame(R"({"jsonrpc":"2.0","id":2,"result":1,"error":{"code":1,"message":""}})") +
          frame(R"({"jsonrpc":"2.0","id":3,"error":{"code":"x","message":"m"}})") +
          frame(R"({"jsonrpc":"2.0","id":4,"error":"bad"})") +
          frame(R"({"jsonrpc":"1.0","id":5,"result":1})"));
  EXPECT_TRUE(r.output.empty());
  EXPECT_TRUE(r.events.empty());
  std::size_t dropped = 0;
  for (std::size_t pos = r.log.find("dropping malformed response"); pos != std::string::npos;
       pos = r.log.find("dropping malformed response", pos + 1)) {
    ++dropped;
  }
  EXPECT_EQ(dropped, 5u) << r.log;
}

TEST(StreamTransport, DeeplyNestedJsonIsRefusedAndTheProcessSurvives) {
  const std::string deep(100000, '[');
  const std::string balanced =
      R"({"jsonrpc":"2.0","method":"x","params":)" + deep + std::string(100000, ']') + "}";
  const Outcome r =
      run(frame(deep) + frame(balanced) + frame(R"({"jsonrpc":"2.0","method":"ok"})"));
  ASSERT_EQ(r.output.size(), 2u);
  EXPECT_EQ(errorOf(r.output[0]), errorReply(nullptr, ErrorCode::ParseError));
  EXPECT_EQ(errorOf(r.output[1]), errorReply(nullptr, ErrorCode::ParseError));
  EXPECT_NE(r.output[0]["error"]["message"].get<std::string>().find("nested deeper than 1000"),
            std::string::npos);
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0]["notify"], "ok");
}

TEST(StreamTransport, NestingAtTheLimitIsAccepted) {
  TransportOptions options;
  options.maxNestingDepth = 50;
  // The message object itself is one level, the params array 49 more.
  const std::string params = std::string(49, '[') + std::string(49, ']');
  const Outcome r = run(frame(R"({"jsonrpc":"2.0","method":"x","params":)" + params + "}") +
                            frame(R"({"jsonrpc":"2.0","method":"x","params":[)" + params + "]}"),
                        options);
  ASSERT_EQ(r.events.size(), 1u);
  ASSERT_EQ(r.output.size(), 1u);
  EXPECT_EQ(errorOf(r.output[0]), errorReply(nullptr, ErrorCode::ParseError));
}

TEST(StreamTransport, OversizedMessageGetsInvalidRequestAndTheStreamStaysInSync) {
  TransportOptions options;
  options.limits.maxMessageBytes = 64;
  const std::string big =
      R"({"jsonrpc":"2.0","id":1,"method":"x","params":{"pad":")" + std::string(200, 'p') + "\"}}";
  const Outcome r = run(frame(big) + "Content-Length: 9223372036854775808\r\n\r\n" +
                            frame(R"({"jsonrpc":"2.0","method":"ok"})"),
                        options);
  ASSERT_EQ(r.output.size(), 2u);
  EXPECT_EQ(errorOf(r.output[0]), errorReply(nullptr, ErrorCode::InvalidRequest));
  EXPECT_EQ(errorOf(r.output[1]), errorReply(nullptr, ErrorCode::InvalidRequest));
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0]["notify"], "ok");
  EXPECT_EQ(r.framingErrors, 2u);
}

TEST(StreamTransport, FramingErrorsAreLoggedOnlyAndLaterMessagesStillArrive) {
  const Outcome r =
      run("Content-Length: abc\r\n\r\n{}" + frame(R"({"jsonrpc":"2.0","method":"first"})") +
          "no colon here\r\n\r\n" + "Content-Length: 2\r\nContent-Length: 3\r\n\r\n{}" +
          frame(R"({"jsonrpc":"2.0","method":"second"})"));
  EXPECT_TRUE(r.output.empty());
  ASSERT_EQ(r.events.size(), 2u);
  EXPECT_EQ(r.events[0]["notify"], "first");
  EXPECT_EQ(r.events[1]["notify"], "second");
  EXPECT_EQ(r.framingErrors, 3u);
}

TEST(StreamTransport, TruncatedStreamEndsTheLoopCleanly) {
  const Outcome r =
      run(frame(R"({"jsonrpc":"2.0","method":"a"})") + "Content-Length: 100\r\n\r\n{\"jsonrpc\":");
  EXPECT_EQ(r.exit, LoopExit::EndOfInput);
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_TRUE(r.output.empty());
}

TEST(StreamTransport, DelimitedTranscriptWithCommentsProducesFramedOutput) {
  TransportOptions options;
  options.inputStyle = InputStyle::Delimited;
  const Outcome r = run("// initialize first\n"
                        "{\"jsonrpc\":\"2.0\",\"id\":1,\"method\":\"initialize\",\n"
                        " \"params\":{\"processId\":null}}\n"
                        "---\n"
                        "// then something that is not JSON\n"
                        "{oops\n"
                        "---\n"
                        "{\"jsonrpc\":\"2.0\",\"method\":\"exit\"}\n",
                        options);
  EXPECT_EQ(r.exit, LoopExit::Stopped);
  ASSERT_EQ(r.events.size(), 2u);
  EXPECT_EQ(r.events[0]["params"], (Json{{"processId", nullptr}}));
  ASSERT_EQ(r.output.size(), 2u);
  EXPECT_EQ(r.output[0]["id"], 1);
  EXPECT_EQ(errorOf(r.output[1]), errorReply(nullptr, ErrorCode::ParseError));
}

TEST(StreamTransport, HandlerExceptionIsLoggedAndTheLoopGoesOn) {
  const Outcome r = run(frame(R"({"jsonrpc":"2.0","method":"throw"})") +
                        frame(R"({"jsonrpc":"2.0","method":"after"})"));
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0]["notify"], "after");
  EXPECT_NE(r.log.find("handler failure"), std::string::npos);
}

TEST(StreamTransport, LoopStopsWhenTheOutputFails) {
  std::istringstream in(frame(R"({"jsonrpc":"2.0","id":1,"method":"a"})") +
                        frame(R"({"jsonrpc":"2.0","id":2,"method":"b"})"));
  std::ostream out(nullptr); // every write fails
  std::ostringstream logText;
  Logger log(logText, LogLevel::Debug);
  StreamTransport transport(in, out, log);
  Recorder recorder;
  recorder.transport = &transport;
  EXPECT_EQ(transport.loop(recorder), LoopExit::OutputFailed);
  EXPECT_EQ(recorder.events.size(), 1u);
  EXPECT_NE(logText.str().find("writing to the output failed"), std::string::npos);
}

TEST(StreamTransport, ConcurrentNotificationsProduceIntactFrames) {
  std::istringstream in;
  std::ostringstream out;
  std::ostringstream logText;
  Logger log(logText, LogLevel::Debug);
  StreamTransport transport(in, out, log);
  constexpr int kPerThread = 500;
  const auto publish = [&](const std::string& worker) {
    for (int i = 0; i < kPerThread; ++i) {
      transport.notify("textDocument/publishDiagnostics",
                       {{"worker", worker}, {"seq", i}, {"pad", std::string(200, worker[0])}});
    }
  };
  std::thread first(publish, "a");
  std::thread second(publish, "b");
  first.join();
  second.join();
  const std::vector<Json> frames = parseFrames(out.str());
  ASSERT_EQ(frames.size(), 2u * kPerThread);
  std::map<std::string, int> next;
  for (const Json& f : frames) {
    const std::string worker = f["params"]["worker"];
    EXPECT_EQ(f["params"]["seq"], next[worker]++);
    EXPECT_EQ(f["params"]["pad"], std::string(200, worker[0]));
  }
  EXPECT_EQ(next["a"], kPerThread);
  EXPECT_EQ(next["b"], kPerThread);
}

TEST(StreamTransport, RandomInputNeverCrashesAndEveryAnswerIsAValidFrame) {
  std::mt19937 random(7);
  const std::vector<std::string> pieces = {"Content-Length: ",
                                           "12",
                                           "0",
                                           "\r\n",
                                           "\n",
                                           "{",
                                           "}",
                                           "[",
                                           "]",
                                           "\"",
                                           ":",
                                           ",",
                                           "\"jsonrpc\":\"2.0\"",
                                           "\"id\":1",
                                           "\"method\":\"m\"",
                                           "\"result\":",
                                           "null",
                                           "\xff",
                                           "\\"};
  TransportOptions options;
  options.limits.maxMessageBytes = 256;
  options.limits.maxSkipBytes = 1024;
  for (int round = 0; round < 200; ++round) {
    std::string input;
    const int count = static_cast<int>(random() % 60);
    for (int i = 0; i < count; ++i) {
      input += pieces[random() % pieces.size()];
    }
    if (round % 3 == 0) {
      const std::string body = input.substr(0, input.size() / 2);
      input.insert(0, frame(body));
    }
    const Outcome r = run(input, options); // parseFrames flags any broken output frame
    EXPECT_NE(r.exit, LoopExit::OutputFailed);
  }
}

} // namespace
} // namespace rcl::lsp
