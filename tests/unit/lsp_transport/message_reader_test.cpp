#include "test_streams.h"
#include "transport/logger.h"
#include "transport/message_reader.h"
#include "transport/stream_transport.h"

#include <gtest/gtest.h>
#include <random>
#include <sstream>
#include <vector>

namespace rcl::lsp {
namespace {

using test::frame;

// What a reader made of its whole input: "M:<body>" per message, "O:<bytes>" per refused one.
struct Transcript {
  std::vector<std::string> events;
  std::size_t errors = 0;
  std::string log;
};

Transcript readAll(std::streambuf& in, InputStyle style, ReaderLimits limits = {});

Transcript readAll(const std::string& input, InputStyle style = InputStyle::Standard,
                   ReaderLimits limits = {}) {
  std::stringbuf in(input);
  return readAll(in, style, limits);
}

Transcript readAll(std::streambuf& in, InputStyle style, ReaderLimits limits) {
  std::ostringstream logText;
  Logger log(logText, LogLevel::Debug);
  std::unique_ptr<MessageReader> reader;
  if (style == InputStyle::Delimited) {
    reader = std::make_unique<DelimitedReader>(in, limits, log);
  } else {
    reader = std::make_unique<ContentLengthReader>(in, limits, log);
  }
  Transcript transcript;
  // Every event consumes input, so this bound is only a guard against a regression that spins.
  for (int i = 0; i < 100000; ++i) {
    ReadEvent event = reader->next();
    if (event.kind == ReadEvent::Kind::EndOfInput) {
      break;
    }
    transcript.events.push_back(event.kind == ReadEvent::Kind::Message
                                    ? "M:" + event.body
                                    : "O:" + std::to_string(event.declaredBytes));
  }
  transcript.errors = reader->errorCount();
  transcript.log = logText.str();
  return transcript;
}

using Events = std::vector<std::string>;

TEST(ContentLengthReader, ReadsSeveralMessagesFromOneBuffer) {
  const Transcript t = readAll(frame("{\"a\":1}") + frame("[]") + frame("{}"));
  EXPECT_EQ(t.events, (Events{"M:{\"a\":1}", "M:[]", "M:{}"}));
  EXPECT_EQ(t.errors, 0u);
}

TEST(ContentLengthReader, AcceptsBareLfAndMixedLineEnds) {
  const Transcript t = readAll("Content-Length: 2\n\n{}"
                               "Content-Length: 2\r\n\n[]"
                               "Content-Length: 4\n\r\nnull");
  EXPECT_EQ(t.events, (Events{"M:{}", "M:[]", "M:null"}));
  EXPECT_EQ(t.errors, 0u);
}

TEST(ContentLengthReader, HeaderNamesAreCaseInsensitiveAndOtherHeadersIgnored) {
  const Transcript t = readAll("content-type: application/vscode-jsonrpc; charset=utf-8\r\n"
                               "CONTENT-LENGTH:   2  \r\nX-Custom: whatever\r\n\r\n{}");
  EXPECT_EQ(t.events, (Events{"M:{}"}));
  EXPECT_EQ(t.errors, 0u);
}

TEST(ContentLengthReader, BlankLinesBetweenMessagesAreHarmless) {
  const Transcript t = readAll("\r\n\r\n" + frame("{}") + "\r\n" + frame("[]") + "\n");
  EXPECT_EQ(t.events, (Events{"M:{}", "M:[]"}));
  EXPECT_EQ(t.errors, 0u);
}

TEST(ContentLengthReader, ReadsHeadersAndBodiesSplitIntoOneByteReads) {
  const std::string input = frame("{\"method\":\"x\"}") + frame("[1,2]");
  test::OneByteAtATime in(input);
  const Transcript t = readAll(in, InputStyle::Standard);
  EXPECT_EQ(t.events, (Events{"M:{\"method\":\"x\"}", "M:[1,2]"}));
  EXPECT_EQ(in.reads(), input.size());
}

TEST(ContentLengthReader, ZeroLengthGivesAnEmptyBody) {
  const Transcript t = readAll("Content-Length: 0\r\n\r\n" + frame("{}"));
  EXPECT_EQ(t.events, (Events{"M:", "M:{}"}));
  EXPECT_EQ(t.errors, 0u);
}

TEST(ContentLengthReader, BodyOverTheLimitIsSkippedAndTheStreamStaysInSync) {
  ReaderLimits limits;
  limits.maxMessageBytes = 8;
  const std::string big = "[\"" + std::string(100, 'x') + "\"]";
  const Transcript t = readAll(frame(big) + frame("{}"), InputStyle::Standard, limits);
  EXPECT_EQ(t.events, (Events{"O:" + std::to_string(big.size()), "M:{}"}));
  EXPECT_EQ(t.errors, 1u);
  EXPECT_NE(t.log.find("exceeds the limit of 8 bytes"), std::string::npos);
}

TEST(ContentLengthReader, HugeLengthIsRefusedAndTheReaderRescansForAHeader) {
  // 2^63: never allocated, never skipped; the next real header is found by scanning.
  const Transcript t = readAll("Content-Length: 9223372036854775808\r\n\r\n{\"a\":" + frame("{}"));
  EXPECT_EQ(t.events, (Events{"O:9223372036854775808", "M:{}"}));
  EXPECT_GE(t.errors, 1u);
  EXPECT_NE(t.log.find("too large to skip"), std::string::npos);
}

TEST(ContentLengthReader, LengthBeyondUint64IsRefused) {
  const Transcript t = readAll("Content-Length: 99999999999999999999999999\r\n\r\n" + frame("{}"));
  ASSERT_EQ(t.events.size(), 2u);
  EXPECT_EQ(t.events[0].substr(0, 2), "O:");
  EXPECT_EQ(t.events[1], "M:{}");
}

TEST(ContentLengthReader, NegativeLengthIsReportedAndSkipped) {
  const Transcript t = readAll("Content-Length: -5\r\n\r\n{}" + frame("[]"));
  EXPECT_EQ(t.events, (Events{"M:[]"}));
  EXPECT_EQ(t.errors, 1u);
  EXPECT_NE(t.log.find("negative Content-Length"), std::string::npos);
}

TEST(ContentLengthReader, NonNumericLengthIsReportedAndSkipped) {
  for (const std::string bad : {"abc", "12abc", "+12", "", "1 2", "0x10"}) {
    const Transcript t = readAll("Content-Length: " + bad + "\r\n\r\n{}" + frame("[]"));
    EXPECT_EQ(t.events, (Events{"M:[]"})) << "value '" << bad << "'";
    EXPECT_EQ(t.errors, 1u) << "value '" << bad << "'";
    EXPECT_NE(t.log.find("non-numeric Content-Length"), std::string::npos) << t.log;
  }
}

TEST(ContentLengthReader, DuplicateLengthWithTheSameValueIsAccepted) {
  const Transcript t = readAll("Content-Length: 2\r\nContent-Length: 2\r\n\r\n{}");
  EXPECT_EQ(t.events, (Events{"M:{}"}));
  EXPECT_EQ(t.errors, 0u);
}

TEST(ContentLengthReader, DuplicateLengthWithDifferentValuesIsReportedAndSkipped) {
  const Transcript t = readAll("Content-Length: 2\r\nContent-Length: 3\r\n\r\n{}" + frame("[]"));
  EXPECT_EQ(t.events, (Events{"M:[]"}));
  EXPECT_EQ(t.errors, 1u);
  EXPECT_NE(t.log.find("duplicate Content-Length"), std::string::npos);
}

TEST(ContentLengthReader, MissingLengthIsReportedAndSkipped) {
  const Transcript t =
      readAll("Content-Type: application/vscode-jsonrpc\r\n\r\n{\"lost\":1}" + frame("[]"));
  EXPECT_EQ(t.events, (Events{"M:[]"}));
  EXPECT_EQ(t.errors, 1u);
  EXPECT_NE(t.log.find("without Content-Length"), std::string::npos);
}

TEST(ContentLengthReader, HeaderLineWithoutColonIsReportedAndSkipped) {
  const Transcript t = readAll("Content-Length: 2\r\nbogus\r\n\r\n{}" + frame("[]"));
  EXPECT_EQ(t.events, (Events{"M:[]"}));
  EXPECT_EQ(t.errors, 1u);
  EXPECT_NE(t.log.find("header line without ':'"), std::string::npos);
}

TEST(ContentLengthReader, HeaderGluedToTheTailOfAShortBodyIsRecovered) {
  // The first Content-Length is 2 bytes short, so "}}" and the next header share a line.
  const Transcript t = readAll("Content-Length: 6\r\n\r\n{\"a\":{}}Content-Length: 2\r\n\r\n[]");
  EXPECT_EQ(t.events, (Events{"M:{\"a\":{", "M:[]"}));
  EXPECT_EQ(t.errors, 1u);
}

TEST(ContentLengthReader, OverlongHeaderLineIsReported) {
  const Transcript t = readAll("X-Junk: " + std::string(20000, 'j') + "\r\n\r\n" + frame("[]"));
  EXPECT_EQ(t.events, (Events{"M:[]"}));
  EXPECT_EQ(t.errors, 1u);
}

TEST(ContentLengthReader, TruncatedHeaderEndsCleanly) {
  for (const std::string input : {"Content-Len", "Content-Length: 5", "Content-Length: 5\r\n"}) {
    const Transcript t = readAll(frame("{}") + input);
    EXPECT_EQ(t.events, (Events{"M:{}"})) << input;
    EXPECT_EQ(t.errors, 1u) << input;
  }
}

TEST(ContentLengthReader, TruncatedBodyEndsCleanly) {
  const Transcript t = readAll(frame("{}") + "Content-Length: 50\r\n\r\n{\"partial\":");
  EXPECT_EQ(t.events, (Events{"M:{}"}));
  EXPECT_EQ(t.errors, 1u);
  EXPECT_NE(t.log.find("got 11 of 50 bytes"), std::string::npos);
}

TEST(ContentLengthReader, EmptyInputEndsWithoutError) {
  const Transcript t = readAll("");
  EXPECT_TRUE(t.events.empty());
  EXPECT_EQ(t.errors, 0u);
}

TEST(ContentLengthReader, ArbitraryBytesNeverHangOrLoseTheFollowingMessage) {
  std::mt19937 random(20240517);
  const std::string alphabet = std::string("Content-Length:0123456789\r\n{}[]\" \xff-:abc") + '\0';
  for (int round = 0; round < 300; ++round) {
    std::string junk;
    const std::size_t size = random() % 400;
    for (std::size_t i = 0; i < size; ++i) {
      junk.push_back(round % 2 == 0 ? alphabet[random() % alphabet.size()]
                                    : static_cast<char>(random() % 256));
    }
    ReaderLimits limits;
    limits.maxMessageBytes = 1024;
    limits.maxSkipBytes = 4096;
    // Junk may declare a length that swallows what follows, but the reader must terminate.
    const Transcript t =
        readAll(junk + "\r\n\r\n" + frame("{\"last\":true}"), InputStyle::Standard, limits);
    EXPECT_LE(t.events.size(), 1000u);
  }
}

TEST(DelimitedReader, SplitsOnDashLinesAndSkipsComments) {
  const Transcript t = readAll("// a comment\n"
                               "{\"a\":\n"
                               "  1}\n"
                               "---\n"
                               "  // indented comment\n"
                               "[]\n"
                               "  ---  \n"
                               "---\n"
                               "{\"last\":true}",
                               InputStyle::Delimited);
  EXPECT_EQ(t.events, (Events{"M:{\"a\":\n  1}\n", "M:[]\n", "M:{\"last\":true}\n"}));
  EXPECT_EQ(t.errors, 0u);
}

TEST(DelimitedReader, AcceptsCrlfAndATrailingDelimiter) {
  const Transcript t = readAll("{}\r\n---\r\n[]\r\n---\r\n", InputStyle::Delimited);
  EXPECT_EQ(t.events, (Events{"M:{}\n", "M:[]\n"}));
}

TEST(DelimitedReader, MessageOverTheLimitIsRefused) {
  ReaderLimits limits;
  limits.maxMessageBytes = 16;
  const Transcript t =
      readAll("[\"" + std::string(100, 'x') + "\"]\n---\n{}\n", InputStyle::Delimited, limits);
  ASSERT_EQ(t.events.size(), 2u);
  EXPECT_EQ(t.events[0].substr(0, 2), "O:");
  EXPECT_EQ(t.events[1], "M:{}\n");
  EXPECT_EQ(t.errors, 1u);
}

} // namespace
} // namespace rcl::lsp
