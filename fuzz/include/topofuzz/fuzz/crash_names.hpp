// Naming a crash in a forked child: the stack a fatal-signal handler recorded, and what a
// sanitizer printed. Shared by the campaign's worker (fuzz/src/campaign.cpp) and the
// differential engine's worker (diff/src/worker.cpp). The child is a fork, so every module
// sits at the same address in the parent, which names the raw addresses.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace topofuzz::crash {

inline constexpr int kMaxFrames = 48;

/// Raw return addresses of a crashing child's stack; lives in memory shared with the parent.
struct Trace {
  int frames;
  void* pc[kMaxFrames];
};

/// In the child: on SIGSEGV, SIGBUS, SIGILL, SIGFPE or SIGABRT, records the stack into
/// `trace` (once), puts the earlier handler (a sanitizer's, or the default) back and lets
/// the signal take its course.
void record_fatal_signals(Trace* trace);

/// "SIGSEGV", "SIGABRT", … or "signal N".
std::string signal_name(int sig);

/// A demangled symbol without its return type, parameter list and template arguments
/// ("CGAL::Euler::join_face<>").
std::string short_symbol(const std::string& demangled);

/// The harness's own frames: naming stops at the first of them.
using OwnFrame = std::function<bool(const std::string& symbol)>;

/// The top frames (at most three) of a recorded stack above the harness's own, named from
/// the dynamic symbol table (executables are linked with -rdynamic). Runtime frames (libc,
/// the sanitizers, the standard library, the step guards) are left out; a frame the table
/// does not name is given as module+offset only when nothing else is named.
std::vector<std::string> name_frames(const Trace& trace, const OwnFrame& own);

/// What a sanitizer reported in `log`, with nothing that changes from run to run.
struct SanitizerReport {
  /// "AddressSanitizer: heap-use-after-free", "LeakSanitizer: memory leak",
  /// "UndefinedBehaviorSanitizer"; empty when no sanitizer reported.
  std::string kind;
  /// What it says without addresses ("SEGV on unknown address"; for UBSan
  /// "queries.cpp:12:5: runtime error: signed integer overflow: …").
  std::string says;
  /// UBSan: the message with every number blanked to '#', and the file it names.
  std::string ubsan_what, ubsan_file;
  /// The top frames (at most three) of its stack outside the runtime, above the harness's.
  std::vector<std::string> frames;
};
SanitizerReport sanitizer_report(const std::string& log, const OwnFrame& own);

}  // namespace topofuzz::crash
