#pragma once

#include <streambuf>
#include <string>

namespace rcl::lsp::test {

// Hands out its input one byte per underflow, so every header and body arrives split across
// as many reads as possible.
class OneByteAtATime : public std::streambuf {
public:
  explicit OneByteAtATime(std::string data) : data_(std::move(data)) {}
  std::size_t reads() const { return reads_; }

protected:
  int_type underflow() override {
    if (gptr() != nullptr && gptr() < egptr()) {
      return traits_type::to_int_type(*gptr());
    }
    if (position_ >= data_.size()) {
      return traits_type::eof();
    }
    ++reads_;
    current_ = data_[position_++];
    setg(&current_, &current_, &current_ + 1);
    return traits_type::to_int_type(current_);
  }

private:
  std::string data_;
  std::size_t position_ = 0;
  std::size_t reads_ = 0;
  char current_ = 0;
};

// "Content-Length: N\r\n\r\n" + body.
inline std::string frame(const std::string& body) {
  return "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
}

} // namespace rcl::lsp::test
