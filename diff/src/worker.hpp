// A forked worker: runs a function in a child process that writes its answer to a pipe, so
// an abort, a signal, a sanitizer report or an endless loop in a foreign library ends the
// child, not the caller. The child's stderr is kept (a sanitizer's or an assertion's text),
// the stack of a crashing child is recorded (raw addresses in shared memory, named by the
// parent: the child is a fork, so every module sits at the same address), and in sanitizer
// builds the child runs LeakSanitizer before it leaves.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace topofuzz::diff {

void write_all(int fd, const std::string& s);

struct WorkerExit {
  std::string output;               ///< everything the child wrote to the pipe
  std::string log;                  ///< what it wrote to stderr (at most 64 KiB: the beginning)
  std::vector<std::string> frames;  ///< top frames of a crashing child's stack, named
  int signal = 0;       ///< the signal that ended it (SIGALRM: the timeout), 0 if it exited
  int exit_status = 0;  ///< its exit status when it exited
  bool leaked = false;  ///< LeakSanitizer reported a leak (exit status kLeakExit)
};

/// Exit status of a worker in which LeakSanitizer found a leak.
inline constexpr int kLeakExit = 23;

/// Forks; the child runs `work(fd)` with an alarm of `timeout_seconds`, then (in a
/// sanitizer build, with `leak_check`) LeakSanitizer, and exits.
WorkerExit run_worker(const std::function<void(int fd)>& work, unsigned timeout_seconds,
                      bool leak_check = false);

/// What a sanitizer said in `log`: its report kind ("AddressSanitizer: heap-use-after-free",
/// "LeakSanitizer: memory leak", "UndefinedBehaviorSanitizer: …") and the place (the first
/// frame outside the sanitizer and the allocator, or the file of a UBSan report); both empty
/// when no sanitizer reported.
struct SanitizerReport {
  std::string kind, place;
};
SanitizerReport sanitizer_report(const std::string& log);


}  // namespace topofuzz::diff
