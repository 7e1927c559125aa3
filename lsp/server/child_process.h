#pragma once
// Runs a program as a child process with a string on its standard input, collecting its
// standard output and error, and kills it when a stop is requested. rcl.runtimeVerify runs the
// verifier this way, in rclc's part rclc-world (runtime_verify.h), so that rcl-lsp never loads
// the verifier's libraries itself (issue 16: start-up).

#include <stdexcept>
#include <stop_token>
#include <string>
#include <string_view>
#include <vector>

namespace rcl::lsp {

struct ChildResult {
  /// How the child ended: its exit status, or the signal that ended it (exitStatus -1).
  int exitStatus = -1;
  int signal = 0;
  /// The stop was requested: the child was killed (SIGKILL) and reaped.
  bool stopped = false;
  std::string out;
  std::string err;
};

/// The child could not be started (the executable is missing or not executable): what() names
/// the executable and the reason.
class ChildNotStarted : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// Runs `argv` (argv[0]: the executable's path; no PATH search) to its end, or until `stop` is
/// requested. The child gets `input` on standard input, then end of file; nothing else of this
/// process (its standard streams are the server's protocol channel) and default signal
/// handling. Throws ChildNotStarted.
ChildResult runChild(const std::vector<std::string>& argv, std::string_view input,
                     std::stop_token stop);

} // namespace rcl::lsp
