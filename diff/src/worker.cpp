#include "worker.hpp"

#include <cxxabi.h>
#include <dlfcn.h>
#include <execinfo.h>
#include <link.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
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

constexpr int kMaxFrames = 48;
constexpr std::size_t kMaxLog = 64 * 1024;
constexpr int kFatalSignals[] = {SIGSEGV, SIGBUS, SIGILL, SIGFPE, SIGABRT};

struct Trace {
  int frames;
  void* pc[kMaxFrames];
};
Trace* g_trace = nullptr;
struct sigaction g_previous[sizeof kFatalSignals / sizeof kFatalSignals[0]];

// Records the stack, puts the earlier handler (a sanitizer's, or the default) back and lets
// the signal take its course once this handler returns.
void on_fatal_signal(int sig) {
  if (g_trace && g_trace->frames == 0) g_trace->frames = ::backtrace(g_trace->pc, kMaxFrames);
  for (std::size_t i = 0; i < sizeof kFatalSignals / sizeof kFatalSignals[0]; ++i)
    if (kFatalSignals[i] == sig) ::sigaction(sig, &g_previous[i], nullptr);
  ::raise(sig);
}

std::string demangle(const char* name) {
  int status = 0;
  char* d = abi::__cxa_demangle(name, nullptr, nullptr, &status);
  std::string out = status == 0 && d ? d : name;
  std::free(d);
  return out;
}

std::string basename_of(const char* path) {
  const char* slash = std::strrchr(path, '/');
  return slash ? slash + 1 : path;
}

/// Frames of the runtime rather than of the code under test.
bool runtime_frame(const std::string& module, const std::string& symbol) {
  for (const char* m : {"libc.so", "libstdc++", "libgcc_s", "libasan", "libubsan", "liblsan",
                        "libclang_rt", "ld-linux"})
    if (module.find(m) != std::string::npos) return true;
  for (const char* p :
       {"__sanitizer", "__asan", "__ubsan", "__lsan", "__interceptor",
        "topofuzz::diff::(anonymous namespace)::on_fatal_signal", "__cxa_", "std::terminate",
        "__gnu_cxx::__verbose_terminate_handler", "abort", "raise", "__assert_fail", "operator new",
        "operator delete", "malloc", "free", "calloc", "realloc"})
    if (symbol.rfind(p, 0) == 0) return true;
  return false;
}

/// The top frames under test, named from the dynamic symbol table (executables are linked
/// with -rdynamic; a frame in a function that table does not hold is left out, and named by
/// its module and offset only when nothing else is named).
std::vector<std::string> name_frames(const Trace& t) {
  std::vector<std::string> out;
  std::string first_unnamed;
  for (int i = 1; i < t.frames && out.size() < 3; ++i) {  // frame 0 is the handler
    Dl_info info{};
    void* entry = nullptr;
    // return addresses point after the call: look up the byte before
    char* pc = static_cast<char*>(t.pc[i]) - 1;
    if (!::dladdr1(pc, &info, &entry, RTLD_DL_SYMENT) || !info.dli_fname) continue;
    const auto* sym = static_cast<const ElfW(Sym)*>(entry);
    const std::string module = basename_of(info.dli_fname);
    const bool inside = info.dli_sname && sym && info.dli_saddr &&
                        pc < static_cast<char*>(info.dli_saddr) + sym->st_size;
    const std::string symbol = inside ? short_symbol(demangle(info.dli_sname)) : "";
    if (runtime_frame(module, symbol)) continue;
    // the engine's own frames: the frames above them are the ones that name the fault
    if (symbol.rfind("topofuzz::diff::", 0) == 0 &&
        (symbol.find("lockstep") != std::string::npos ||
         symbol.find("run_worker") != std::string::npos))
      break;
    if (!symbol.empty())
      out.push_back(symbol);
    else if (first_unnamed.empty())
      first_unnamed = module + "+" + std::to_string(pc - static_cast<char*>(info.dli_fbase));
  }
  if (out.empty() && !first_unnamed.empty()) out.push_back(first_unnamed);
  return out;
}

}  // namespace

WorkerExit run_worker(const std::function<void(int fd)>& work, unsigned timeout_seconds,
                      bool leak_check) {
  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error("pipe failed");
  // the child's stderr: an anonymous file (no file system involved), read once it is done
  const int err = ::memfd_create("topofuzz-worker-stderr", MFD_CLOEXEC);
  void* shared =
      ::mmap(nullptr, sizeof(Trace), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (shared == MAP_FAILED) throw std::runtime_error("mmap failed");
  auto* trace = static_cast<Trace*>(shared);
  trace->frames = 0;
  {
    void* warm[2];
    ::backtrace(warm, 2);  // loads the unwinder before any signal handler needs it
  }
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    ::close(fds[0]);
    if (err >= 0) ::dup2(err, STDERR_FILENO);
    g_trace = trace;
    for (std::size_t i = 0; i < sizeof kFatalSignals / sizeof kFatalSignals[0]; ++i) {
      struct sigaction sa {};
      sa.sa_handler = on_fatal_signal;
      sigemptyset(&sa.sa_mask);
      ::sigaction(kFatalSignals[i], &sa, &g_previous[i]);
    }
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
  if (trace->frames > 0) w.frames = name_frames(*trace);
  ::munmap(shared, sizeof(Trace));
  w.leaked = w.exit_status == kLeakExit && w.log.find("LeakSanitizer") != std::string::npos;
  return w;
}

std::string short_symbol(const std::string& s) {
  std::string out;
  int angle = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '<') {
      if (angle++ == 0) out += "<>";
      continue;
    }
    if (c == '>') {
      angle = angle > 0 ? angle - 1 : 0;
      continue;
    }
    if (angle > 0) continue;
    if (c == '(' && s.compare(i, 21, "(anonymous namespace)") == 0) {
      out += "(anonymous namespace)";
      i += 20;
      continue;
    }
    if (c == '(' || c == '[') break;  // the parameter list, or [abi:cxx11]
    out += c;
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

SanitizerReport sanitizer_report(const std::string& log) {
  SanitizerReport r;
  std::size_t at = log.find("ERROR: AddressSanitizer: ");
  std::size_t body = std::string::npos;
  if (at != std::string::npos) {
    const std::size_t from = at + 7;
    std::size_t end = log.find_first_of(" \n", from + 18);
    r.kind = log.substr(from, end - from);
    body = end;
  } else if ((at = log.find("ERROR: LeakSanitizer: detected memory leaks")) != std::string::npos) {
    r.kind = "LeakSanitizer: memory leak";
    body = log.find("leak of", at);
  } else if ((at = log.find(": runtime error: ")) != std::string::npos) {
    std::size_t line_start = log.rfind('\n', at);
    line_start = line_start == std::string::npos ? 0 : line_start + 1;
    std::string file = log.substr(line_start, at - line_start);
    file = file.substr(0, file.find(':'));
    const std::size_t slash = file.rfind('/');
    std::string what = log.substr(at + 17, log.find('\n', at) - at - 17);
    std::string blanked;
    for (std::size_t i = 0; i < what.size() && blanked.size() < 60; ++i) {
      if (std::isdigit(static_cast<unsigned char>(what[i]))) {
        while (i + 1 < what.size() && std::isalnum(static_cast<unsigned char>(what[i + 1]))) ++i;
        blanked += '#';
      } else {
        blanked += what[i];
      }
    }
    r.kind = "UndefinedBehaviorSanitizer: " + blanked;
    r.place = slash == std::string::npos ? file : file.substr(slash + 1);
    return r;
  } else {
    return r;
  }
  // the first named frame of the report's stack outside the runtime: "#N 0x… in FUNC …"
  for (std::size_t pos = body; pos != std::string::npos && pos < log.size();) {
    const std::size_t eol = log.find('\n', pos);
    const std::string line = log.substr(pos, eol == std::string::npos ? eol : eol - pos);
    pos = eol == std::string::npos ? eol : eol + 1;
    const std::size_t hash = line.find('#'), in = line.find(" in ");
    if (hash == std::string::npos || in == std::string::npos) {
      if (!r.place.empty() || line.find("freed by") != std::string::npos) break;
      continue;
    }
    std::string fn = line.substr(in + 4);
    const std::size_t loc = fn.rfind(' ');
    if (loc != std::string::npos && fn.find('/', loc) != std::string::npos) fn = fn.substr(0, loc);
    fn = short_symbol(fn);
    if (runtime_frame("", fn) || fn.rfind("topofuzz::diff::", 0) == 0) continue;
    r.place = fn;
    break;
  }
  return r;
}

}  // namespace topofuzz::diff
