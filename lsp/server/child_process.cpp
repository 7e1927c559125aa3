#include "server/child_process.h"

#include <array>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <ctime>
#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/eventfd.h>
#include <sys/wait.h>
#include <unistd.h>
#include <utility>

extern char** environ;

namespace rcl::lsp {

namespace {

/// A file descriptor that closes itself.
class Fd {
public:
  Fd() = default;
  explicit Fd(int fd) : fd_(fd) {}
  Fd(Fd&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  Fd& operator=(Fd&&) = delete;
  ~Fd() { close(); }
  int get() const { return fd_; }
  bool open() const { return fd_ >= 0; }
  void close() {
    if (fd_ >= 0) {
      ::close(fd_);
      fd_ = -1;
    }
  }
  void reset(int fd) {
    close();
    fd_ = fd;
  }

private:
  int fd_ = -1;
};

/// A pipe whose ends are closed on exec (the child gets only its dup2'ed copies).
std::array<Fd, 2> makePipe() {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    throw ChildNotStarted(std::string("cannot make a pipe: ") + std::strerror(errno));
  }
  std::array<Fd, 2> ends;
  ends[0].reset(fds[0]);
  ends[1].reset(fds[1]);
  return ends;
}

void setNonBlocking(int fd) {
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
}

/// Blocks SIGPIPE on this thread while it writes to the child, so a child that exits without
/// reading its input makes the write fail with EPIPE instead of killing a server that did not
/// ignore the signal; a SIGPIPE raised meanwhile is taken before it is unblocked.
class SigpipeBlocked {
public:
  SigpipeBlocked() {
    sigemptyset(&pipe_);
    sigaddset(&pipe_, SIGPIPE);
    ::pthread_sigmask(SIG_BLOCK, &pipe_, &previous_);
  }
  SigpipeBlocked(const SigpipeBlocked&) = delete;
  SigpipeBlocked& operator=(const SigpipeBlocked&) = delete;
  ~SigpipeBlocked() {
    const timespec now{0, 0};
    while (::sigtimedwait(&pipe_, nullptr, &now) == SIGPIPE) {
    }
    ::pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
  }

private:
  sigset_t pipe_{};
  sigset_t previous_{};
};

/// Reads what is there; false at end of file or on an error.
bool drain(int fd, std::string& into) {
  char buffer[65536];
  while (true) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n > 0) {
      into.append(buffer, static_cast<size_t>(n));
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) {
      return true;
    }
    return false;
  }
}

pid_t spawn(const std::vector<std::string>& argv, int in, int out, int err) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in, 0);
  posix_spawn_file_actions_adddup2(&actions, out, 1);
  posix_spawn_file_actions_adddup2(&actions, err, 2);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  // rcl-lsp ignores SIGPIPE (tools/rcl-lsp/main.cpp) and an ignored signal stays ignored
  // across exec; the child gets the default, as from a shell, and none of the blocked signals.
  sigset_t pipe;
  sigemptyset(&pipe);
  sigaddset(&pipe, SIGPIPE);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigdefault(&attributes, &pipe);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
  std::vector<char*> args;
  for (const std::string& a : argv) {
    args.push_back(const_cast<char*>(a.c_str()));
  }
  args.push_back(nullptr);
  pid_t pid = -1;
  const int error =
      ::posix_spawn(&pid, argv.front().c_str(), &actions, &attributes, args.data(), environ);
  posix_spawnattr_destroy(&attributes);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) {
    throw ChildNotStarted("cannot run " + argv.front() + ": " + std::strerror(error));
  }
  return pid;
}

} // namespace

ChildResult runChild(const std::vector<std::string>& argv, std::string_view input,
                     std::stop_token stop) {
  if (argv.empty() || argv.front().empty()) {
    throw ChildNotStarted("no program to run");
  }
  auto in = makePipe();
  auto out = makePipe();
  auto err = makePipe();
  // The stop callback runs on the thread that requests the stop; it only signals this loop,
  // which kills the child it alone may still reap.
  Fd stopEvent(::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK));
  if (!stopEvent.open()) {
    throw ChildNotStarted(std::string("cannot make an eventfd: ") + std::strerror(errno));
  }
  const pid_t pid = spawn(argv, in[0].get(), out[1].get(), err[1].get());
  in[0].close();
  out[1].close();
  err[1].close();
  setNonBlocking(in[1].get());
  setNonBlocking(out[0].get());
  setNonBlocking(err[0].get());
  const std::stop_callback onStop(stop, [&stopEvent] {
    const uint64_t one = 1;
    (void)!::write(stopEvent.get(), &one, sizeof one);
  });

  ChildResult result;
  const SigpipeBlocked sigpipe;
  size_t written = 0;
  if (input.empty()) {
    in[1].close();
  }
  while (out[0].open() || err[0].open()) {
    pollfd fds[4] = {{stopEvent.get(), POLLIN, 0},
                     {out[0].get(), POLLIN, 0},
                     {err[0].get(), POLLIN, 0},
                     {in[1].get(), POLLOUT, 0}}; // a negative fd is skipped
    if (::poll(fds, 4, -1) < 0) {
      if (errno == EINTR) {
        continue;
      }
      break;
    }
    if (fds[0].revents != 0) {
      ::kill(pid, SIGKILL);
      result.stopped = true;
      break;
    }
    if (fds[1].revents != 0 && !drain(out[0].get(), result.out)) {
      out[0].close();
    }
    if (fds[2].revents != 0 && !drain(err[0].get(), result.err)) {
      err[0].close();
    }
    if (fds[3].revents != 0) {
      const ssize_t n = ::write(in[1].get(), input.data() + written, input.size() - written);
      if (n > 0) {
        written += static_cast<size_t>(n);
      }
      if ((n < 0 && errno != EAGAIN && errno != EINTR) || written == input.size()) {
        in[1].close(); // all of it, or the child stopped reading (EPIPE)
      }
    }
  }
  in[1].close();
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status)) {
    result.exitStatus = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    result.signal = WTERMSIG(status);
  }
  return result;
}

} // namespace rcl::lsp
