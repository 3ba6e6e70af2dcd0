// fork/pipe/poll/waitpid worker processes (worker.hpp).
#include "io/worker.hpp"

#include "io/memory_limit.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <new>

namespace shade::io {

namespace {

// How often the parent samples the child's resident size (milliseconds).
constexpr int kWatchIntervalMs = 10;

void write_all(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return;
    }
    data += n;
    size -= std::size_t(n);
  }
}

[[noreturn]] void run_child(const WorkerJob& job, const WorkerLimits& limits, int fd) {
  WorkerChannel channel(fd);
  int code = 1;
  if (limits.memory_bytes > 0 && address_space_limit_available()) {
    const std::uint64_t now = virtual_bytes(::getpid());
    if (Status s = limit_address_space(now + limits.memory_bytes + limits.extra_address_space); !s)
      channel.send('W', "cannot set the memory limit: " + s.message());
  }
  try {
    code = job(channel);
  } catch (const std::bad_alloc&) {
    channel.send('E', "ran out of memory");
    code = 1;
  } catch (const std::exception& e) {
    channel.send('E', std::string("internal error: ") + e.what());
    code = 1;
  } catch (...) {
    channel.send('E', "internal error: an unknown exception");
    code = 1;
  }
  std::fflush(stdout);
  std::fflush(stderr);
  ::close(fd);
  // exit, not _exit: leak checkers and stdio run their exit handlers in the child too.
  std::exit(code);
}

}  // namespace

void WorkerChannel::send(char kind, std::string_view text) {
  std::string line;
  line.reserve(text.size() + 3);
  line.push_back(kind);
  line.push_back(' ');
  for (char c : text) line.push_back(c == '\n' || c == '\r' ? ' ' : c);
  line.push_back('\n');
  write_all(fd_, line.data(), line.size());
}

std::string describe_signal(int signal) {
  switch (signal) {
    case SIGSEGV: return "SIGSEGV (segmentation fault)";
    case SIGABRT: return "SIGABRT (abort)";
    case SIGBUS: return "SIGBUS (bus error)";
    case SIGFPE: return "SIGFPE (arithmetic error)";
    case SIGILL: return "SIGILL (illegal instruction)";
    case SIGKILL: return "SIGKILL (killed)";
    case SIGTERM: return "SIGTERM (terminated)";
    case SIGINT: return "SIGINT (interrupted)";
    default: return "signal " + std::to_string(signal);
  }
}

WorkerResult run_in_worker(const WorkerJob& job, const WorkerLimits& limits, const WorkerMessageSink& sink) {
  WorkerResult result;
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    result.error = std::string("cannot create a pipe: ") + std::strerror(errno);
    return result;
  }
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = ::fork();
  if (pid < 0) {
    result.error = std::string("cannot start a worker process: ") + std::strerror(errno);
    ::close(fds[0]);
    ::close(fds[1]);
    return result;
  }
  if (pid == 0) {
    ::close(fds[0]);
    run_child(job, limits, fds[1]);
  }
  ::close(fds[1]);
  result.pid = int(pid);

  const auto start = std::chrono::steady_clock::now();
  const std::uint64_t baseline = resident_bytes(pid);
  std::string pending;
  bool open = true;
  bool killed_for_memory = false, killed_for_time = false;
  int status = 0;
  for (;;) {
    if (open) {
      pollfd p{fds[0], POLLIN, 0};
      const int ready = ::poll(&p, 1, kWatchIntervalMs);
      if (ready > 0) {
        char buffer[4096];
        const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
        if (n > 0) {
          pending.append(buffer, std::size_t(n));
          std::size_t newline;
          while ((newline = pending.find('\n')) != std::string::npos) {
            const std::string line = pending.substr(0, newline);
            pending.erase(0, newline + 1);
            if (line.size() >= 2 && sink) sink(line[0], line.substr(2));
          }
        } else if (n == 0 || (errno != EINTR && errno != EAGAIN)) {
          open = false;
        }
      }
    } else {
      ::usleep(kWatchIntervalMs * 1000);
    }
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    const std::uint64_t resident = resident_bytes(pid);
    if (resident > baseline) result.peak_growth_bytes = std::max(result.peak_growth_bytes, resident - baseline);
    if (!killed_for_memory && !killed_for_time && limits.memory_bytes > 0 && resident > baseline &&
        resident - baseline > limits.memory_bytes) {
      killed_for_memory = true;
      ::kill(pid, SIGKILL);
    }
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!killed_for_memory && !killed_for_time && limits.seconds > 0.0 && elapsed > limits.seconds) {
      killed_for_time = true;
      ::kill(pid, SIGKILL);
    }
  }
  // Messages written just before the exit.
  if (open) {
    char buffer[4096];
    ssize_t n;
    while ((n = ::read(fds[0], buffer, sizeof buffer)) > 0) pending.append(buffer, std::size_t(n));
  }
  ::close(fds[0]);
  std::size_t newline;
  while ((newline = pending.find('\n')) != std::string::npos) {
    const std::string line = pending.substr(0, newline);
    pending.erase(0, newline + 1);
    if (line.size() >= 2 && sink) sink(line[0], line.substr(2));
  }

  if (killed_for_memory) {
    result.end = WorkerEnd::OutOfMemory;
  } else if (killed_for_time) {
    result.end = WorkerEnd::TimedOut;
  } else if (WIFSIGNALED(status)) {
    result.end = WorkerEnd::Crashed;
    result.signal = WTERMSIG(status);
  } else {
    result.end = WorkerEnd::Exited;
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 1;
  }
  return result;
}

}  // namespace shade::io
