#include "worker.hpp"

#include "topofuzz/fuzz/crash_names.hpp"

#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

// LeakSanitizer's explicit check; present only in sanitizer builds.
extern "C" int __lsan_do_recoverable_leak_check() __attribute__((weak));

namespace topofuzz::diff {

void write_all(int fd, const std::string& s) {
  std::size_t done = 0;
  while (done < s.size()) {
    const ssize_t k = ::write(fd, s.data() + done, s.size() - done);
    if (k <= 0) return;
    done += static_cast<std::size_t>(k);
  }
}

namespace {

constexpr std::size_t kMaxLog = 64 * 1024;

/// The engine's own frames: the frames above them are the ones that name the fault.
bool engine_frame(const std::string& symbol) {
  return symbol.rfind("topofuzz::diff::", 0) == 0 &&
         (symbol.find("lockstep") != std::string::npos ||
          symbol.find("check_state") != std::string::npos ||
          symbol.find("run_worker") != std::string::npos);
}

}  // namespace

WorkerExit run_worker(const std::function<void(int fd)>& work, unsigned timeout_seconds,
                      bool leak_check) {
  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error("pipe failed");
  // the child's stderr: an anonymous file (no file system involved), read once it is done
  const int err = ::memfd_create("topofuzz-worker-stderr", MFD_CLOEXEC);
  void* shared = ::mmap(nullptr, sizeof(crash::Trace), PROT_READ | PROT_WRITE,
                        MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (shared == MAP_FAILED) throw std::runtime_error("mmap failed");
  auto* trace = static_cast<crash::Trace*>(shared);
  trace->frames = 0;
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    ::close(fds[0]);
    if (err >= 0) ::dup2(err, STDERR_FILENO);
    crash::record_fatal_signals(trace);
    ::alarm(timeout_seconds);
    work(fds[1]);
    ::close(fds[1]);
    // What the work allocated is gone by now; anything still unreachable leaked.
    if (leak_check && __lsan_do_recoverable_leak_check && __lsan_do_recoverable_leak_check() != 0)
      ::_exit(kLeakExit);
    std::fflush(nullptr);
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
  if (err >= 0) {
    ssize_t k = 0;
    for (off_t at = 0; w.log.size() < kMaxLog && (k = ::pread(err, buf, sizeof buf, at)) > 0;
         at += k)
      w.log.append(buf, static_cast<std::size_t>(k));
    ::close(err);
  }
  if (trace->frames > 0) w.frames = crash::name_frames(*trace, engine_frame);
  ::munmap(shared, sizeof(crash::Trace));
  w.leaked = w.exit_status == kLeakExit && w.log.find("LeakSanitizer") != std::string::npos;
  return w;
}

SanitizerReport sanitizer_report(const std::string& log) {
  const crash::SanitizerReport c = crash::sanitizer_report(log, engine_frame);
  SanitizerReport r;
  if (c.kind == "UndefinedBehaviorSanitizer") {
    r.kind = c.kind + ": " + c.ubsan_what;
    r.place = c.ubsan_file;
  } else {
    r.kind = c.kind;
    if (!c.frames.empty()) r.place = c.frames.front();
  }
  return r;
}

}  // namespace topofuzz::diff
