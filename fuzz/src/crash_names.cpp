#include "topofuzz/fuzz/crash_names.hpp"

#include <cxxabi.h>
#include <dlfcn.h>
#include <execinfo.h>
#include <link.h>
#include <signal.h>

#include <cctype>
#include <cstdlib>
#include <cstring>
#include <iterator>

namespace topofuzz::crash {

namespace {

constexpr int kFatalSignals[] = {SIGSEGV, SIGBUS, SIGILL, SIGFPE, SIGABRT};
Trace* g_trace = nullptr;
struct sigaction g_previous[std::size(kFatalSignals)];

void on_fatal_signal(int sig) {
  if (g_trace && g_trace->frames == 0) g_trace->frames = ::backtrace(g_trace->pc, kMaxFrames);
  for (std::size_t i = 0; i < std::size(kFatalSignals); ++i)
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

/// Frames of the runtime (libc, the sanitizers, the standard library, the step guards) or
/// of the signal handler.
bool runtime_frame(const std::string& module, const std::string& symbol) {
  for (const char* m : {"libc.so", "libstdc++", "libgcc_s", "libasan", "libubsan", "liblsan",
                        "libclang_rt", "ld-linux"})
    if (module.find(m) != std::string::npos) return true;
  for (const char* p :
       {"__sanitizer", "__asan", "__ubsan", "__lsan", "__interceptor", "__cxa_", "std::",
        "__gnu_cxx::", "abort", "raise", "__assert_fail", "operator new", "operator delete",
        "malloc", "free", "calloc", "realloc", "topofuzz::detail::walk_overrun",
        "topofuzz::detail::WalkGuard", "topofuzz::crash::"})
    if (symbol.rfind(p, 0) == 0) return true;
  return false;
}

/// Frames named so far, without repeating one (a lambda is named as its function).
void add_frame(std::vector<std::string>& out, const std::string& name) {
  if (out.empty() || out.back() != name) out.push_back(name);
}

}  // namespace

void record_fatal_signals(Trace* trace) {
  g_trace = trace;
  {
    void* warm[2];
    ::backtrace(warm, 2);  // loads the unwinder before the handler needs it
  }
  for (std::size_t i = 0; i < std::size(kFatalSignals); ++i) {
    struct sigaction sa {};
    sa.sa_handler = on_fatal_signal;
    sigemptyset(&sa.sa_mask);
    ::sigaction(kFatalSignals[i], &sa, &g_previous[i]);
  }
}

std::string signal_name(int sig) {
  switch (sig) {
    case SIGSEGV: return "SIGSEGV";
    case SIGBUS: return "SIGBUS";
    case SIGILL: return "SIGILL";
    case SIGFPE: return "SIGFPE";
    case SIGABRT: return "SIGABRT";
    case SIGKILL: return "SIGKILL";
    case SIGTERM: return "SIGTERM";
    case SIGPIPE: return "SIGPIPE";
    case SIGALRM: return "SIGALRM";
    default: return "signal " + std::to_string(sig);
  }
}

std::string short_symbol(const std::string& s) {
  std::string out;
  int angle = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '<') {
      if (angle++ == 0) out += "<>";
    } else if (c == '>') {
      angle = angle > 0 ? angle - 1 : 0;
    } else if (angle > 0) {
      continue;
    } else if (c == '(' && s.compare(i, 21, "(anonymous namespace)") == 0) {
      out += "(anonymous namespace)";
      i += 20;
    } else if (c == '(' || c == '[') {
      break;  // the parameter list, or [abi:cxx11]
    } else {
      out += c;
    }
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  // a template's return type ("auto ", "void ") before its qualified name
  const std::size_t space = out.find(' '), scope = out.find("::");
  if (space != std::string::npos && scope != std::string::npos && space < scope)
    out.erase(0, space + 1);
  return out;
}

std::vector<std::string> name_frames(const Trace& t, const OwnFrame& own) {
  std::vector<std::string> out;
  std::string first_unnamed;
  for (int i = 1; i < t.frames && out.size() < 3; ++i) {  // frame 0 is the handler
    Dl_info info{};
    void* entry = nullptr;
    char* pc = static_cast<char*>(t.pc[i]) - 1;  // a return address points after the call
    if (!::dladdr1(pc, &info, &entry, RTLD_DL_SYMENT) || !info.dli_fname) continue;
    const auto* sym = static_cast<const ElfW(Sym)*>(entry);
    const char* slash = std::strrchr(info.dli_fname, '/');
    const std::string module = slash ? slash + 1 : info.dli_fname;
    const bool inside = info.dli_sname && sym && info.dli_saddr &&
                        pc < static_cast<char*>(info.dli_saddr) + sym->st_size;
    const std::string symbol = inside ? short_symbol(demangle(info.dli_sname)) : "";
    if (runtime_frame(module, symbol)) continue;
    if (!symbol.empty() && own(symbol)) break;
    if (!symbol.empty())
      add_frame(out, symbol);
    else if (first_unnamed.empty())
      first_unnamed = module + "+" + std::to_string(pc - static_cast<char*>(info.dli_fbase));
  }
  if (out.empty() && !first_unnamed.empty()) out.push_back(first_unnamed);
  return out;
}

SanitizerReport sanitizer_report(const std::string& log, const OwnFrame& own) {
  SanitizerReport r;
  std::size_t at = log.find("ERROR: AddressSanitizer: ");
  std::size_t body = std::string::npos;
  if (at != std::string::npos) {
    const std::size_t from = at + 7, end = log.find_first_of(" \n", from + 18);
    r.kind = log.substr(from, end - from);
    const std::string line = log.substr(from + 18, log.find('\n', from) - from - 18);
    r.says = line.substr(0, std::min(line.find(" 0x"), line.find(" (pc")));
    body = log.find('\n', at);
  } else if ((at = log.find("ERROR: LeakSanitizer: detected memory leaks")) != std::string::npos) {
    r.kind = "LeakSanitizer: memory leak";
    body = log.find("leak of", at);
    if (body != std::string::npos)
      r.says = log.substr(body, log.find('\n', body) - body).substr(0, 120);
  } else if ((at = log.find(": runtime error: ")) != std::string::npos) {
    r.kind = "UndefinedBehaviorSanitizer";
    const std::size_t from = log.rfind('\n', at);
    const std::size_t begin = from == std::string::npos ? 0 : from + 1;
    const std::string where = log.substr(begin, at - begin);  // path:line:column
    const std::size_t slash = where.rfind('/');
    const std::string base = slash == std::string::npos ? where : where.substr(slash + 1);
    r.says = base + log.substr(at, log.find('\n', at) - at);
    r.ubsan_file = base.substr(0, base.find(':'));
    const std::string what = log.substr(at + 17, log.find('\n', at) - at - 17);
    for (std::size_t i = 0; i < what.size() && r.ubsan_what.size() < 60; ++i) {
      if (std::isdigit(static_cast<unsigned char>(what[i]))) {
        while (i + 1 < what.size() && std::isalnum(static_cast<unsigned char>(what[i + 1]))) ++i;
        r.ubsan_what += '#';
      } else {
        r.ubsan_what += what[i];
      }
    }
    body = log.find('\n', at);
  } else {
    return r;
  }
  // the report's stack: "    #N 0x… in FUNCTION FILE:LINE"
  for (std::size_t pos = body; pos != std::string::npos && pos < log.size() && r.frames.size() < 3;) {
    const std::size_t eol = log.find('\n', pos + 1);
    const std::size_t first = log[pos] == '\n' ? pos + 1 : pos;
    const std::string line = log.substr(first, eol == std::string::npos ? eol : eol - first);
    pos = eol;
    const std::size_t hash = line.find('#'), in = line.find(" in ");
    if (hash == std::string::npos || in == std::string::npos) {
      if (!r.frames.empty() || line.find("freed by") != std::string::npos) break;
      continue;
    }
    std::string fn = line.substr(in + 4);
    const std::size_t file = fn.rfind(' ');
    if (file != std::string::npos && fn.find('/', file) != std::string::npos) fn.resize(file);
    fn = short_symbol(fn);
    if (runtime_frame("", fn)) continue;
    if (own(fn)) break;
    add_frame(r.frames, fn);
  }
  return r;
}

}  // namespace topofuzz::crash
