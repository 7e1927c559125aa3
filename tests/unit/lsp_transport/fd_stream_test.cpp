#include "test_streams.h"
#include "transport/fd_stream.h"
#include "transport/logger.h"
#include "transport/message_reader.h"

#include <gtest/gtest.h>
#include <istream>
#include <ostream>
#include <sstream>
#include <thread>
#include <unistd.h>

namespace rcl::lsp {
namespace {

TEST(FdStream, ReaderSeesMessagesWrittenToAPipeOneByteAtATime) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const std::string input = test::frame("{\"a\":1}") + "content-length: 2\n\n[]";
  std::thread writer([&] {
    for (const char c : input) {
      ASSERT_EQ(::write(fds[1], &c, 1), 1);
    }
    ::close(fds[1]);
  });
  FdInputBuffer in(fds[0]);
  std::ostringstream logText;
  Logger log(logText, LogLevel::Debug);
  ContentLengthReader reader(in, ReaderLimits{}, log);
  const ReadEvent first = reader.next();
  const ReadEvent second = reader.next();
  const ReadEvent third = reader.next();
  writer.join();
  ::close(fds[0]);
  EXPECT_EQ(first.kind, ReadEvent::Kind::Message);
  EXPECT_EQ(first.body, "{\"a\":1}");
  EXPECT_EQ(second.kind, ReadEvent::Kind::Message);
  EXPECT_EQ(second.body, "[]");
  EXPECT_EQ(third.kind, ReadEvent::Kind::EndOfInput);
  EXPECT_EQ(reader.errorCount(), 0u);
}

TEST(FdStream, OutputBufferWritesEverythingOnFlush) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const std::string text(100000, 'z'); // larger than both the buffer and a pipe's capacity
  std::string received;
  std::thread reader([&] {
    char chunk[4096];
    ssize_t got = 0;
    while ((got = ::read(fds[0], chunk, sizeof chunk)) > 0) {
      received.append(chunk, static_cast<std::size_t>(got));
    }
  });
  {
    FdOutputBuffer buffer(fds[1]);
    std::ostream out(&buffer);
    out << "head:" << text;
    out.flush();
    EXPECT_TRUE(out.good());
  }
  ::close(fds[1]);
  reader.join();
  ::close(fds[0]);
  EXPECT_EQ(received, "head:" + text);
}

} // namespace
} // namespace rcl::lsp
