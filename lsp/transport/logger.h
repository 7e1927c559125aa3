#pragma once

#include <iosfwd>
#include <mutex>
#include <string_view>

namespace rcl::lsp {

enum class LogLevel { Debug, Info, Warning, Error };

// A thread-safe line logger. The server's stdout carries the protocol, so the default sink is
// stderr; nothing in lsp/ may write diagnostics anywhere else.
class Logger {
public:
  // Writes to std::cerr.
  explicit Logger(LogLevel threshold = LogLevel::Info);
  // Writes to `sink` (tests capture logs in a std::ostringstream). `sink` must outlive the logger.
  Logger(std::ostream& sink, LogLevel threshold);

  Logger(const Logger&) = delete;
  Logger& operator=(const Logger&) = delete;

  void setThreshold(LogLevel threshold);
  bool enabled(LogLevel level) const;
  void log(LogLevel level, std::string_view message);

  void debug(std::string_view message) { log(LogLevel::Debug, message); }
  void info(std::string_view message) { log(LogLevel::Info, message); }
  void warning(std::string_view message) { log(LogLevel::Warning, message); }
  void error(std::string_view message) { log(LogLevel::Error, message); }

private:
  std::ostream& sink_;
  LogLevel threshold_;
  mutable std::mutex mutex_;
};

} // namespace rcl::lsp
