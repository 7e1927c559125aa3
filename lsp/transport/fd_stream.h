#pragma once

#include <array>
#include <cstddef>
#include <streambuf>

namespace rcl::lsp {

inline constexpr std::size_t kFdBufferBytes = std::size_t{64} * 1024;

// std::streambuf over a POSIX file descriptor, so the transport can read stdin (or a pipe) in
// large chunks without std::cin's per-character synchronisation. The descriptor is not closed.
class FdInputBuffer : public std::streambuf {
public:
  explicit FdInputBuffer(int fd) : fd_(fd) {}

protected:
  int_type underflow() override;

private:
  int fd_;
  std::array<char, kFdBufferBytes> buffer_{};
};

// Buffered writes to a file descriptor; sync() (std::ostream::flush) writes everything, retrying
// on EINTR and partial writes. The descriptor is not closed. A server writing to a pipe should
// ignore SIGPIPE so that a vanished client makes writes fail instead of killing the process.
class FdOutputBuffer : public std::streambuf {
public:
  explicit FdOutputBuffer(int fd);
  ~FdOutputBuffer() override;

protected:
  int_type overflow(int_type ch) override;
  int sync() override;

private:
  // Not virtual, so the destructor can flush too.
  bool flush();
  bool writeAll(const char* data, std::size_t size);

  int fd_;
  std::array<char, kFdBufferBytes> buffer_{};
};

} // namespace rcl::lsp
