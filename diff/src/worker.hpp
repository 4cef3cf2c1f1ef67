// A forked worker: runs a function in a child process that writes its answer to a pipe, so
// an abort, a signal or an endless loop in a foreign library ends the child, not the caller.
#pragma once

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <functional>
#include <stdexcept>
#include <string>

namespace topofuzz::diff {

inline void write_all(int fd, const std::string& s) {
  std::size_t done = 0;
  while (done < s.size()) {
    const ssize_t k = ::write(fd, s.data() + done, s.size() - done);
    if (k <= 0) return;
    done += static_cast<std::size_t>(k);
  }
}

struct WorkerExit {
  std::string output;   ///< everything the child wrote
  int signal = 0;       ///< the signal that ended it (SIGALRM: the timeout), 0 if it exited
  int exit_status = 0;  ///< its exit status when it exited
};

/// Forks; the child runs `work(fd)` with an alarm of `timeout_seconds` and exits 0.
inline WorkerExit run_worker(const std::function<void(int fd)>& work, unsigned timeout_seconds) {
  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error("pipe failed");
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    ::close(fds[0]);
    ::alarm(timeout_seconds);
    work(fds[1]);
    ::close(fds[1]);
    ::_exit(0);
  }
  ::close(fds[1]);
  WorkerExit w;
  char buf[4096];
  for (ssize_t k; (k = ::read(fds[0], buf, sizeof buf)) > 0;)
    w.output.append(buf, static_cast<std::size_t>(k));
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (WIFSIGNALED(status)) w.signal = WTERMSIG(status);
  if (WIFEXITED(status)) w.exit_status = WEXITSTATUS(status);
  return w;
}

}  // namespace topofuzz::diff
