// Keystroke-to-diagnostics latency of rcl-lsp over real stdio, and its memory with many open
// documents. Not a Google Benchmark: the time measured is a round trip through a child
// process (write a didChange, wait for the publishDiagnostics of that version).
//
//   rcl-lsp-keystroke-bench PATH/TO/rcl-lsp [keystrokes] [--case=1000|10000|100000|open10] [--json]
//
// For documents of 1k, 10k and 100k lines (tests/support/programs: valid, realistic programs)
// it types `keystrokes` characters in the middle of the document, alternately inserting a space
// at the end of a line and deleting it, each one its own didChange, and prints p50 / p99 / max
// and the server's peak resident memory for that document. Then it opens ten 10k-line documents
// and prints the server's resident memory (VmRSS, and the peak VmHWM).
//
// --case runs one of those in a server of its own, so that its peak memory is not the leftover
// of a bigger document before it (tests/bench/run_benchmarks.sh runs each case so); --json
// prints one JSON object a line instead of the text.
#include "programs/program_generator.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <optional>
#include <signal.h>
#include <sstream>
#include <stdexcept>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

class Server {
public:
  explicit Server(const char* path) {
    int toChild[2];
    int fromChild[2];
    if (pipe(toChild) != 0 || pipe(fromChild) != 0) {
      throw std::runtime_error("pipe failed");
    }
    pid_ = fork();
    if (pid_ == 0) {
      dup2(toChild[0], 0);
      dup2(fromChild[1], 1);
      close(toChild[1]);
      close(fromChild[0]);
      execl(path, path, "--log=warning", static_cast<char*>(nullptr));
      _exit(127);
    }
    close(toChild[0]);
    close(fromChild[1]);
    in_ = toChild[1];
    out_ = fromChild[0];
  }

  ~Server() {
    close(in_);
    int status = 0;
    waitpid(pid_, &status, 0);
  }

  pid_t pid() const { return pid_; }

  void send(const json& message) {
    const std::string body = message.dump();
    const std::string frame = "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
    for (size_t done = 0; done < frame.size();) {
      const ssize_t n = write(in_, frame.data() + done, frame.size() - done);
      if (n <= 0) {
        throw std::runtime_error("write to the server failed");
      }
      done += static_cast<size_t>(n);
    }
  }

  json receive() {
    for (;;) {
      const size_t header = buffer_.find("\r\n\r\n");
      if (header != std::string::npos) {
        const size_t length = std::stoul(buffer_.substr(16, header - 16));
        if (buffer_.size() >= header + 4 + length) {
          json message = json::parse(buffer_.substr(header + 4, length));
          buffer_.erase(0, header + 4 + length);
          return message;
        }
      }
      char chunk[65536];
      const ssize_t n = read(out_, chunk, sizeof chunk);
      if (n <= 0) {
        throw std::runtime_error("the server closed its output");
      }
      buffer_.append(chunk, static_cast<size_t>(n));
    }
  }

  json waitForResponse(int id) {
    for (;;) {
      json m = receive();
      if (m.contains("id") && m["id"] == id && !m.contains("method")) {
        return m;
      }
    }
  }

  void waitForDiagnostics(const std::string& uri, int64_t version) {
    for (;;) {
      json m = receive();
      if (m.value("method", "") == "textDocument/publishDiagnostics" && m["params"]["uri"] == uri &&
          m["params"].value("version", int64_t{-1}) == version) {
        return;
      }
    }
  }

private:
  pid_t pid_ = -1;
  int in_ = -1;
  int out_ = -1;
  std::string buffer_;
};

json notification(const char* method, json params) {
  return {{"jsonrpc", "2.0"}, {"method", method}, {"params", std::move(params)}};
}

void open(Server& server, const std::string& uri, const std::string& text) {
  server.send(notification(
      "textDocument/didOpen",
      {{"textDocument", {{"uri", uri}, {"languageId", "rcl"}, {"version", 1}, {"text", text}}}}));
  server.waitForDiagnostics(uri, 1);
}

double percentile(std::vector<double> values, double p) {
  std::sort(values.begin(), values.end());
  const size_t index = static_cast<size_t>(p * static_cast<double>(values.size() - 1) + 0.5);
  return values[std::min(index, values.size() - 1)];
}

/// User plus system CPU time of `pid` so far, in milliseconds (/proc/PID/stat, clock ticks).
double cpuMillis(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  // Fields after the command name (which is in parentheses and may hold spaces).
  std::istringstream rest(text.substr(text.rfind(')') + 2));
  std::string field;
  double utime = 0;
  double stime = 0;
  for (int i = 3; i <= 15 && rest >> field; ++i) {
    if (i == 14) {
      utime = std::stod(field);
    } else if (i == 15) {
      stime = std::stod(field);
    }
  }
  return (utime + stime) * 1000.0 / static_cast<double>(sysconf(_SC_CLK_TCK));
}

long statusKilobytes(pid_t pid, const char* field) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  const std::string prefix = std::string(field) + ":";
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind(prefix, 0) == 0) {
      return std::stol(line.substr(prefix.size()));
    }
  }
  return -1;
}

long residentKilobytes(pid_t pid) {
  return statusKilobytes(pid, "VmRSS");
}
long peakKilobytes(pid_t pid) {
  return statusKilobytes(pid, "VmHWM");
}

/// Sets the server's peak resident memory (VmHWM) back to its current resident memory, so that
/// the peak read after a case is that case's. Without it (a kernel that refuses), the peak is
/// the server's whole life so far.
void resetPeak(pid_t pid) {
  std::ofstream clear("/proc/" + std::to_string(pid) + "/clear_refs");
  clear << "5";
}

double megabytes(long kilobytes) {
  return static_cast<double>(kilobytes) / 1024;
}

void typeInto(Server& server, size_t lines, int keystrokes, bool asJson) {
  const std::string text = rcl::testing::generateProgram(lines);
  const std::string uri = "file:///bench/" + std::to_string(lines) + ".rcl";
  resetPeak(server.pid());
  open(server, uri, text);
  // The middle line and its length (ASCII: bytes are UTF-16 units).
  size_t lineCount = static_cast<size_t>(std::count(text.begin(), text.end(), '\n'));
  const uint32_t line = static_cast<uint32_t>(lineCount / 2);
  size_t start = 0;
  for (uint32_t i = 0; i < line; ++i) {
    start = text.find('\n', start) + 1;
  }
  const uint32_t end = static_cast<uint32_t>(text.find('\n', start) - start);
  std::vector<double> millis;
  const double cpuBefore = cpuMillis(server.pid());
  for (int k = 0; k < keystrokes; ++k) {
    const bool insert = k % 2 == 0;
    const json from = {{"line", line}, {"character", end}};
    const json to = {{"line", line}, {"character", insert ? end : end + 1}};
    const auto started = Clock::now();
    server.send(
        notification("textDocument/didChange",
                     {{"textDocument", {{"uri", uri}, {"version", k + 2}}},
                      {"contentChanges", json::array({{{"range", {{"start", from}, {"end", to}}},
                                                       {"text", insert ? " " : ""}}})}}));
    server.waitForDiagnostics(uri, k + 2);
    millis.push_back(std::chrono::duration<double, std::milli>(Clock::now() - started).count());
  }
  const double cpuPerKeystroke = (cpuMillis(server.pid()) - cpuBefore) / keystrokes;
  const long peak = peakKilobytes(server.pid());
  const long resident = residentKilobytes(server.pid());
  server.send(notification("textDocument/didClose", {{"textDocument", {{"uri", uri}}}}));
  const double p50 = percentile(millis, 0.5);
  const double p99 = percentile(millis, 0.99);
  const double max = *std::max_element(millis.begin(), millis.end());
  if (asJson) {
    std::printf("%s\n", json{{"case", "keystrokes"},
                             {"lines", lineCount},
                             {"bytes", text.size()},
                             {"keystrokes", keystrokes},
                             {"p50_ms", p50},
                             {"p99_ms", p99},
                             {"max_ms", max},
                             {"server_cpu_ms_per_keystroke", cpuPerKeystroke},
                             {"server_rss_kb", resident},
                             {"server_peak_rss_kb", peak}}
                            .dump()
                            .c_str());
    return;
  }
  // Wall-clock latency depends on what else the machine runs; the server's CPU time per
  // keystroke does not.
  std::printf("%7zu lines (%8zu bytes): %4d keystrokes  p50 %7.2f ms  p99 %7.2f ms  max %7.2f ms"
              "  server CPU %6.2f ms/keystroke  peak RSS %6.1f MB\n",
              lineCount, text.size(), keystrokes, p50, p99, max, cpuPerKeystroke, megabytes(peak));
}

void openTen(Server& server, bool asJson) {
  const long before = residentKilobytes(server.pid());
  const std::string text = rcl::testing::generateProgram(10000);
  resetPeak(server.pid());
  for (int i = 0; i < 10; ++i) {
    open(server, "file:///bench/open" + std::to_string(i) + ".rcl", text);
  }
  const long resident = residentKilobytes(server.pid());
  const long peak = peakKilobytes(server.pid());
  if (asJson) {
    std::printf("%s\n", json{{"case", "open10"},
                             {"documents", 10},
                             {"lines", 10000},
                             {"server_rss_before_kb", before},
                             {"server_rss_kb", resident},
                             {"server_peak_rss_kb", peak}}
                            .dump()
                            .c_str());
    return;
  }
  std::printf("resident memory: %.1f MB before, %.1f MB with ten 10k-line documents open"
              " (peak %.1f MB)\n",
              megabytes(before), megabytes(resident), megabytes(peak));
}

} // namespace

int main(int argc, char** argv) {
  const char* usage = "usage: rcl-lsp-keystroke-bench PATH/TO/rcl-lsp [keystrokes]"
                      " [--case=1000|10000|100000|open10] [--json]\n";
  std::vector<std::string> positional;
  std::optional<std::string> only;
  bool asJson = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--case=", 0) == 0) {
      only = arg.substr(7);
    } else if (arg == "--json") {
      asJson = true;
    } else if (arg.rfind("--", 0) == 0) {
      std::cerr << usage;
      return 2;
    } else {
      positional.push_back(arg);
    }
  }
  if (positional.empty() || positional.size() > 2 ||
      (only && *only != "1000" && *only != "10000" && *only != "100000" && *only != "open10")) {
    std::cerr << usage;
    return 2;
  }
  signal(SIGPIPE, SIG_IGN);
  const int keystrokes = positional.size() > 1 ? std::stoi(positional[1]) : 200;
  try {
    Server server(positional[0].c_str());
    server.send(
        {{"jsonrpc", "2.0"},
         {"id", 1},
         {"method", "initialize"},
         {"params",
          {{"processId", nullptr}, {"rootUri", nullptr}, {"capabilities", json::object()}}}});
    server.waitForResponse(1);
    server.send(notification("initialized", json::object()));
    for (size_t lines : {1000, 10000, 100000}) {
      if (!only || *only == std::to_string(lines)) {
        typeInto(server, lines, lines >= 100000 ? std::max(20, keystrokes / 4) : keystrokes,
                 asJson);
      }
    }
    if (!only || *only == "open10") {
      openTen(server, asJson);
    }
    server.send({{"jsonrpc", "2.0"}, {"id", 2}, {"method", "shutdown"}});
    server.waitForResponse(2);
    server.send(notification("exit", json::object()));
  } catch (const std::exception& e) {
    std::cerr << "rcl-lsp-keystroke-bench: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
