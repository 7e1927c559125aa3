#include "test_streams.h"
#include "transport/byte_reader.h"

#include <gtest/gtest.h>
#include <sstream>

namespace rcl::lsp {
namespace {

using Status = ByteReader::LineStatus;

TEST(ByteReader, ReadsLinesEndedByCrlfOrBareLf) {
  std::stringbuf in("first\r\nsecond\nthird");
  ByteReader reader(in);
  std::string line;
  EXPECT_EQ(reader.readLine(line, 100), Status::Complete);
  EXPECT_EQ(line, "first");
  EXPECT_EQ(reader.readLine(line, 100), Status::Complete);
  EXPECT_EQ(line, "second");
  EXPECT_EQ(reader.readLine(line, 100), Status::TruncatedAtEnd);
  EXPECT_EQ(line, "third");
  EXPECT_EQ(reader.readLine(line, 100), Status::EndOfInput);
  EXPECT_EQ(reader.offset(), 19u);
}

TEST(ByteReader, OverlongLineIsConsumedButNotStored) {
  std::stringbuf in(std::string(1000, 'x') + "\nnext\n");
  ByteReader reader(in);
  std::string line;
  EXPECT_EQ(reader.readLine(line, 10), Status::TooLong);
  EXPECT_EQ(line.size(), 10u);
  EXPECT_EQ(reader.readLine(line, 10), Status::Complete);
  EXPECT_EQ(line, "next");
}

TEST(ByteReader, LineOfExactlyTheLimitMayEndInCrlf) {
  std::stringbuf in("0123456789\r\n0123456789a\r\n");
  ByteReader reader(in);
  std::string line;
  EXPECT_EQ(reader.readLine(line, 10), Status::Complete);
  EXPECT_EQ(line, "0123456789");
  EXPECT_EQ(reader.readLine(line, 10), Status::TooLong);
  EXPECT_EQ(line, "0123456789");
}

TEST(ByteReader, ReadExactlyAndSkipStopAtEndOfInput) {
  std::stringbuf in("abcdefgh");
  ByteReader reader(in);
  std::string out;
  EXPECT_TRUE(reader.readExactly(3, out));
  EXPECT_EQ(out, "abc");
  EXPECT_TRUE(reader.skip(2));
  out.clear();
  EXPECT_FALSE(reader.readExactly(10, out));
  EXPECT_EQ(out, "fgh");
  EXPECT_FALSE(reader.skip(1));
}

TEST(ByteReader, SkipPastFindsNeedleIgnoringCaseAcrossPartialMatches) {
  // "aab" inside "aaab" needs the KMP fallback: a naive restart would miss it.
  std::stringbuf in("xxAAaAB-rest");
  ByteReader reader(in);
  EXPECT_TRUE(reader.skipPast("aab"));
  std::string rest;
  EXPECT_EQ(reader.readLine(rest, 100), Status::TruncatedAtEnd);
  EXPECT_EQ(rest, "-rest");
}

TEST(ByteReader, SkipPastReportsEndOfInput) {
  std::stringbuf in("content-lengt");
  ByteReader reader(in);
  EXPECT_FALSE(reader.skipPast("content-length:"));
}

TEST(ByteReader, WorksWhenEveryReadReturnsOneByte) {
  test::OneByteAtATime in("Header: 1\r\nbody");
  ByteReader reader(in);
  std::string line;
  EXPECT_EQ(reader.readLine(line, 100), Status::Complete);
  EXPECT_EQ(line, "Header: 1");
  std::string body;
  EXPECT_TRUE(reader.readExactly(4, body));
  EXPECT_EQ(body, "body");
}

} // namespace
} // namespace rcl::lsp
