// The readers on hostile inputs and file systems, one test per reported problem: a directory
// as input, the OS reason of an open error, FIFOs and pipes, a 2 GB sparse file (peak memory
// measured in a forked child), huge and non-UTF-8 tokens in messages, byte order marks, OBJ's
// 1-based numbers and its statement list, empty files, PLY body lines, and short messages
// about huge faces and misoriented meshes.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <malloc.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>

#include "topofuzz/formats/file_source.hpp"
#include "topofuzz/formats/manifold.hpp"
#include "topofuzz/formats/ops.hpp"
#include "topofuzz/formats/soup.hpp"
#include "topofuzz/formats/text.hpp"

namespace topofuzz {
namespace {

namespace fs = std::filesystem;

const char* kTriangleOff = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
const char* kTriangleObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
const char* kTrianglePly =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
    "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
    "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
const char* kTriangleStl =
    "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
    "endloop\nendfacet\nendsolid t\n";
const char* kBom = "\xEF\xBB\xBF";

/// A fresh directory under the test's temporary directory, removed at the end.
class ScratchDir {
 public:
  ScratchDir() {
    std::string pattern = (fs::path(testing::TempDir()) / "topofuzz-readers-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) ADD_FAILURE() << "mkdtemp: " << std::strerror(errno);
    path_ = pattern;
  }
  ~ScratchDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  [[nodiscard]] std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

void write_file(const std::string& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  ASSERT_TRUE(out.good()) << path;
}

/// The FormatError `read` throws; a test failure when it throws none. Any other exception
/// (std::bad_alloc, say) leaves the test body and fails the test.
template <class Read>
FormatError error_of(Read&& read) {
  try {
    read();
  } catch (const FormatError& e) {
    return e;
  }
  ADD_FAILURE() << "no FormatError";
  return FormatError("", -1, "(no error)");
}

bool contains(const std::string& s, std::string_view part) { return s.find(part) != std::string::npos; }

/// Checks UTF-8 on its own (not with the helper under test): true when `s` is valid.
bool valid_utf8(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    std::size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    if (n == 0 || i + n > s.size()) return false;
    std::uint32_t cp = n == 1 ? c : n == 2 ? c & 0x1Fu : n == 3 ? c & 0x0Fu : c & 0x07u;
    for (std::size_t k = 1; k < n; ++k) {
      const auto d = static_cast<unsigned char>(s[i + k]);
      if ((d & 0xC0) != 0x80) return false;
      cp = (cp << 6) | (d & 0x3Fu);
    }
    const std::uint32_t least[] = {0, 0, 0x80, 0x800, 0x10000};
    if (cp < least[n] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return false;
    i += n;
  }
  return true;
}

/// What a forked child printed, or finished == false when it did not end in time.
struct ChildResult {
  bool finished = false;
  std::string output;
};

/// Runs `work` in a forked child (its own memory, its own fate) and returns the text it
/// returned; a child that does not end within `seconds` is killed.
ChildResult run_in_child(const std::function<std::string()>& work, int seconds) {
  int out[2];
  if (::pipe(out) != 0) {
    ADD_FAILURE() << "pipe: " << std::strerror(errno);
    return {};
  }
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(out[0]);
    std::string text;
    try {
      text = work();
    } catch (const std::exception& e) {
      text = std::string("exception: ") + e.what();
    } catch (...) {
      text = "exception: unknown";
    }
    for (std::size_t done = 0; done < text.size();) {
      const ssize_t n = ::write(out[1], text.data() + done, text.size() - done);
      if (n <= 0) break;
      done += static_cast<std::size_t>(n);
    }
    ::_exit(0);
  }
  ::close(out[1]);
  ChildResult r;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    pollfd p{out[0], POLLIN, 0};
    if (left.count() <= 0 || ::poll(&p, 1, static_cast<int>(left.count())) == 0) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, nullptr, 0);
      ::close(out[0]);
      return r;  // not finished
    }
    char buffer[4096];
    const ssize_t n = ::read(out[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    r.output.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(out[0]);
  ::waitpid(pid, nullptr, 0);
  r.finished = true;
  return r;
}

/// The message of the FormatError a file read throws, or "read" when it reads.
std::string message_of_reading(const std::function<void()>& read) {
  try {
    read();
    return "read";
  } catch (const FormatError& e) {
    return "line " + std::to_string(e.line()) + ": " + e.message();
  }
}

// ---- 1. a directory --------------------------------------------------------------------------

TEST(ReaderFiles, DirectoryIsAnInputError) {
  ScratchDir dir;
  for (const char* name : {"mesh.off", "mesh.obj", "mesh.ply", "mesh.stl", "prog.ops"}) fs::create_directory(dir.file(name));
  for (const char* name : {"mesh.off", "mesh.obj", "mesh.ply", "mesh.stl"}) {
    const FormatError e = error_of([&] { read_soup_file(dir.file(name)); });
    EXPECT_TRUE(contains(e.message(), "is a directory")) << e.what();
    EXPECT_EQ(e.line(), 0) << e.what();
  }
  const FormatError ops = error_of([&] { read_ops_file(dir.file("prog.ops")); });
  EXPECT_TRUE(contains(ops.message(), "is a directory")) << ops.what();
  const FormatError bytes = error_of([&] { read_file_bytes(dir.file("mesh.off")); });
  EXPECT_TRUE(contains(bytes.message(), "is a directory")) << bytes.what();
}

// ---- 2. the OS reason; FIFOs and pipes -----------------------------------------------------

TEST(ReaderFiles, OpenErrorsNameTheReason) {
  ScratchDir dir;
  EXPECT_EQ(error_of([&] { read_soup_file(dir.file("missing.off")); }).message(),
            "cannot open the file: No such file or directory");
  EXPECT_EQ(error_of([&] { read_ops_file(dir.file("missing.ops")); }).message(),
            "cannot open the file: No such file or directory");
  write_file(dir.file("plain.off"), kTriangleOff);
  EXPECT_EQ(error_of([&] { read_soup_file(dir.file("plain.off") + "/inner.off"); }).message(),
            "cannot open the file: Not a directory");
  fs::create_symlink("loop.off", dir.file("loop.off"));
  EXPECT_EQ(error_of([&] { read_soup_file(dir.file("loop.off")); }).message(),
            "cannot open the file: Too many levels of symbolic links");
}

TEST(ReaderFiles, UnreadableFileNamesPermission) {
  ScratchDir dir;
  write_file(dir.file("secret.off"), kTriangleOff);
  fs::permissions(dir.file("secret.off"), fs::perms::none);
  // root reads any file: read as nobody, in a child
  const ChildResult r = run_in_child(
      [&] {
        if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) return std::string("skip: setuid failed");
        return message_of_reading([&] { read_soup_file(dir.file("secret.off")); });
      },
      10);
  ASSERT_TRUE(r.finished);
  if (r.output.rfind("skip", 0) == 0) GTEST_SKIP() << r.output;
  EXPECT_EQ(r.output, "line 0: cannot open the file: Permission denied");
}

TEST(ReaderFiles, FifoWithoutWriterReadsAsEmptyAndDoesNotBlock) {
  ScratchDir dir;
  for (const char* name : {"lonely.off", "lonely.ops"}) {
    ASSERT_EQ(::mkfifo(dir.file(name).c_str(), 0600), 0) << std::strerror(errno);
    const std::string path = dir.file(name);
    const bool ops = contains(name, ".ops");
    const ChildResult r = run_in_child(
        [&] {
          return message_of_reading([&] {
            if (ops) read_ops_file(path);
            else read_soup_file(path);
          });
        },
        10);
    ASSERT_TRUE(r.finished) << name << ": blocked on a FIFO that has no writer";
    EXPECT_TRUE(contains(r.output, "line 0: the file is empty")) << r.output;
    EXPECT_TRUE(contains(r.output, "no writer")) << r.output;
  }
}

/// Opens a FIFO for writing without ever blocking (retrying until a reader is there, for at
/// most five seconds), writes `bytes` and closes it.
void write_fifo_when_read(const std::string& path, std::string bytes) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  int fd = -1;
  while ((fd = ::open(path.c_str(), O_WRONLY | O_NONBLOCK)) < 0 && errno == ENXIO &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  if (fd < 0) return;
  for (std::size_t done = 0; done < bytes.size();) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n > 0) done += static_cast<std::size_t>(n);
    else if (errno != EAGAIN && errno != EINTR) break;
  }
  ::close(fd);
}

TEST(ReaderFiles, FifoAndPipeWithAWriterAreRead) {
  ScratchDir dir;
  // a FIFO whose writer opens it after the reader did (`cat cube.off > f.off & topofuzz check f.off`)
  ASSERT_EQ(::mkfifo(dir.file("fed.off").c_str(), 0600), 0) << std::strerror(errno);
  std::thread writer(write_fifo_when_read, dir.file("fed.off"), std::string(kTriangleOff));
  std::string got = message_of_reading([&] { EXPECT_EQ(read_soup_file(dir.file("fed.off")).faces.size(), 1u); });
  writer.join();
  EXPECT_EQ(got, "read");
  // a pipe with the data already in it, as bash's <(cat cube.off) gives: /proc/self/fd/N
  int p[2];
  ASSERT_EQ(::pipe(p), 0);
  ASSERT_EQ(::write(p[1], kTriangleOff, std::strlen(kTriangleOff)), static_cast<ssize_t>(std::strlen(kTriangleOff)));
  ::close(p[1]);
  fs::create_symlink("/proc/self/fd/" + std::to_string(p[0]), dir.file("substituted.off"));
  got = message_of_reading([&] { EXPECT_EQ(read_soup_file(dir.file("substituted.off")).positions.size(), 3u); });
  ::close(p[0]);
  EXPECT_EQ(got, "read");
  // /dev/stdin fed by a pipe, in a child whose standard input it is
  fs::create_symlink("/dev/stdin", dir.file("stdin.ops"));
  const ChildResult r = run_in_child(
      [&] {
        int q[2];
        if (::pipe(q) != 0) return std::string("pipe failed");
        const std::string program = "topofuzz-ops 1\nV\nV\nE v0 v1\n";
        if (::write(q[1], program.data(), program.size()) != static_cast<ssize_t>(program.size())) return std::string("write failed");
        ::close(q[1]);
        ::dup2(q[0], 0);
        return message_of_reading([&] {
          if (read_ops_file(dir.file("stdin.ops")).statements.size() != 3) throw FormatError("", 0, "wrong program");
        });
      },
      10);
  ASSERT_TRUE(r.finished);
  EXPECT_EQ(r.output, "read");
}

/// A grid of n x n quads as a soup, and the same in each format's bytes.
Soup grid_soup(int n) {
  Soup s;
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x) s.positions.push_back({double(x), double(y), 0.25 * x});
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const long long v = y * (n + 1) + x;
      s.faces.push_back({v, v + 1, v + n + 2, v + n + 1});
    }
  return s;
}

std::string grid_bytes(const Soup& s, const std::string& format) {
  std::string out;
  auto put = [&](auto v) { out.append(reinterpret_cast<const char*>(&v), sizeof v); };
  auto xyz = [](const std::array<double, 3>& p) {
    return std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]);
  };
  if (format == "off") {
    out = "OFF\n" + std::to_string(s.positions.size()) + " " + std::to_string(s.faces.size()) + " 0\n";
    for (const auto& p : s.positions) out += xyz(p) + "\n";
    for (const auto& f : s.faces) out += "4 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) + " " + std::to_string(f[3]) + "\n";
  } else if (format == "obj") {
    for (const auto& p : s.positions) out += "v " + xyz(p) + "\n";
    for (const auto& f : s.faces) out += "f " + std::to_string(f[0] + 1) + " " + std::to_string(f[1] + 1) + " " + std::to_string(f[2] + 1) + " " + std::to_string(f[3] + 1) + "\n";
  } else if (format == "ply" || format == "binary.ply") {
    out = "ply\nformat " + std::string(format == "ply" ? "ascii" : "binary_little_endian") + " 1.0\nelement vertex " +
          std::to_string(s.positions.size()) + "\nproperty double x\nproperty double y\nproperty double z\nelement face " +
          std::to_string(s.faces.size()) + "\nproperty list uchar int vertex_indices\nend_header\n";
    for (const auto& p : s.positions) {
      if (format == "ply") out += xyz(p) + "\n";
      else for (double c : p) put(c);
    }
    for (const auto& f : s.faces) {
      if (format == "ply") {
        out += "4";
        for (long long v : f) out += " " + std::to_string(v);
        out += "\n";
      } else {
        put(static_cast<unsigned char>(4));
        for (long long v : f) put(static_cast<int>(v));
      }
    }
  } else {  // binary STL, two triangles per quad
    out.assign(80, ' ');
    put(static_cast<std::uint32_t>(2 * s.faces.size()));
    for (const auto& f : s.faces)
      for (const std::array<long long, 3> t : {std::array<long long, 3>{f[0], f[1], f[2]}, std::array<long long, 3>{f[0], f[2], f[3]}}) {
        for (int k = 0; k < 3; ++k) put(0.0f);
        for (long long v : t)
          for (double c : s.positions[static_cast<std::size_t>(v)]) put(static_cast<float>(c));
        put(static_cast<std::uint16_t>(0));
      }
  }
  return out;
}

TEST(ReaderFiles, FilesReadAsTheirBytesDo) {
  // small files are read, large ones (1 MiB and more) mapped: both must give what the bytes give
  ScratchDir dir;
  for (int n : {3, 200}) {
    const Soup grid = grid_soup(n);
    for (const std::string format : {"off", "obj", "ply", "binary.ply", "stl"}) {
      const std::string bytes = grid_bytes(grid, format);
      const std::string path = dir.file("grid" + std::to_string(n) + "." + format);
      write_file(path, bytes);
      const std::string ext = format_of_path(path);
      const Soup from_file = read_soup_file(path);
      const Soup from_bytes = ext == "off"   ? read_off(bytes, path)
                              : ext == "obj" ? read_obj(bytes, path)
                              : ext == "ply" ? read_ply(bytes, path)
                                             : read_stl(bytes, path);
      EXPECT_EQ(from_file.positions, from_bytes.positions) << path;
      EXPECT_EQ(from_file.faces, from_bytes.faces) << path;
      EXPECT_EQ(from_file.face_lines, from_bytes.face_lines) << path;
      EXPECT_EQ(from_file.faces.size(), grid.faces.size() * (ext == "stl" ? 2 : 1)) << path;
      if (n == 200) {
        EXPECT_GE(bytes.size(), std::size_t{1} << 20) << path << " is too small to be mapped";
      }
      EXPECT_EQ(read_soup_file(path, ext).faces, from_file.faces) << path;  // the format given
    }
  }
  // the corpus seeds, read both ways
  std::size_t seeds = 0;
  for (const char* format : {"off", "obj", "ply", "stl"})
    for (const auto& entry : fs::directory_iterator(fs::path(TOPOFUZZ_SOURCE_DIR) / "corpus" / "seeds" / format)) {
      const std::string path = entry.path().string();
      std::ifstream in(path, std::ios::binary);
      const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      EXPECT_EQ(read_file_bytes(path), bytes);
      EXPECT_EQ(read_soup_file(path).faces, read_soup_file(path, format).faces) << path;
      ++seeds;
    }
  EXPECT_GE(seeds, 8u);
}

// ---- 3. memory independent of the file's size ---------------------------------------------------

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif
#else
constexpr bool kAddressSanitizer = false;
#endif

/// Reads `path` in a forked child with its peak resident set measured from there, and
/// returns "<peak KiB> <start KiB> <milliseconds> <error or 'read'>". The child's data
/// segment is capped at 1 GiB so that reading a 2 GB file into memory fails quickly rather
/// than taking the machine's memory.
ChildResult measured_read(const std::function<void()>& read) {
  return run_in_child(
      [&] {
        if (!kAddressSanitizer) {  // ASan's shadow memory counts as data: no cap there
          const rlimit data{rlim_t{1} << 30, rlim_t{1} << 30};
          ::setrlimit(RLIMIT_DATA, &data);
        }
        ::malloc_trim(0);  // the parent's freed heap is not the reader's
        if (FILE* f = std::fopen("/proc/self/clear_refs", "w")) {  // resets the peak to the current size
          std::fputs("5", f);
          std::fclose(f);
        }
        long pages = 0, resident = 0;
        if (FILE* f = std::fopen("/proc/self/statm", "r")) {
          if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
          std::fclose(f);
        }
        const long start_kib = resident * (::sysconf(_SC_PAGESIZE) / 1024);
        const auto t0 = std::chrono::steady_clock::now();
        const std::string what = message_of_reading(read);
        const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - t0).count();
        rusage usage{};
        ::getrusage(RUSAGE_SELF, &usage);
        return std::to_string(usage.ru_maxrss) + " " + std::to_string(start_kib) + " " + std::to_string(ms) + " " + what;
      },
      120);
}

struct Measured {
  long peak_kib = 0, start_kib = 0, ms = 0;
  std::string what;
};

Measured parse_measured(const std::string& text) {
  Measured m;
  std::istringstream in(text);
  in >> m.peak_kib >> m.start_kib >> m.ms;
  std::getline(in >> std::ws, m.what);
  return m;
}

/// Makes `path` a sparse file of `size` bytes starting with `head`; false (and `why`) when the
/// file system refuses or allocates the holes.
bool make_sparse(const std::string& path, std::string_view head, off_t size, std::string& why) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  if (fd < 0) {
    why = std::string("open: ") + std::strerror(errno);
    return false;
  }
  const bool written = ::write(fd, head.data(), head.size()) == static_cast<ssize_t>(head.size());
  const bool extended = written && ::ftruncate(fd, size) == 0;
  const int error = errno;
  ::close(fd);
  if (!extended) {
    why = std::string("cannot make a 2 GB file: ") + std::strerror(error);
    return false;
  }
  struct stat st {};
  ::stat(path.c_str(), &st);
  const long long allocated = static_cast<long long>(st.st_blocks) * 512;
  if (allocated > (64ll << 20)) {
    why = "the file system allocated " + std::to_string(allocated) + " bytes for the holes (no sparse files)";
    ::unlink(path.c_str());
    return false;
  }
  return true;
}

TEST(ReaderMemory, SparseTwoGigabyteFileFailsFastAtLine3) {
  ScratchDir dir;
  const off_t size = off_t{2} << 30;
  std::string why;
  if (!make_sparse(dir.file("big.off"), std::string_view("OFF\n3 1 0\n\0", 11), size, why) ||
      !make_sparse(dir.file("big.ops"), std::string_view("topofuzz-ops 1\nV\n\0", 18), size, why))
    GTEST_SKIP() << why;
  for (const char* name : {"big.off", "big.ops"}) {
    const std::string path = dir.file(name);
    const bool ops = contains(name, ".ops");
    const ChildResult r = measured_read([&] {
      if (ops) read_ops_file(path);
      else read_soup_file(path);
    });
    ASSERT_TRUE(r.finished) << name << ": not done in 120 s";
    const Measured m = parse_measured(r.output);
    std::cout << "[ measured ] " << name << " (2 GiB, sparse): peak RSS " << m.peak_kib / 1024.0 << " MiB (at the start "
              << m.start_kib / 1024.0 << " MiB), " << m.ms << " ms: " << m.what << "\n";
    EXPECT_TRUE(contains(m.what, "line 3: a NUL byte")) << r.output;
    // under ASan the child starts with the parent's shadow pages: only the growth is the reader's
    if (!kAddressSanitizer) {
      EXPECT_LT(m.peak_kib, 100 * 1024) << r.output;
    }
    EXPECT_LT(m.peak_kib - m.start_kib, 50 * 1024) << r.output;
    EXPECT_LT(m.ms, 5000) << r.output;
  }
}

TEST(ReaderMemory, LargeValidFileIsReadWithBoundedResidentMemory) {
  ScratchDir dir;
  const std::string path = dir.file("commented.off");
  {
    std::ofstream out(path, std::ios::binary);
    out << "OFF\n3 1 0\n";
    const std::string comment = "# " + std::string(1022, 'c') + "\n";
    for (int i = 0; i < 96 * 1024; ++i) out << comment;  // 96 MiB of comments
    out << "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  }
  const ChildResult r = measured_read([&] {
    if (read_soup_file(path).faces.size() != 1) throw FormatError(path, 0, "wrong soup");
  });
  ASSERT_TRUE(r.finished);
  const Measured m = parse_measured(r.output);
  std::cout << "[ measured ] 96 MiB valid OFF: peak RSS " << m.peak_kib / 1024.0 << " MiB (at the start "
            << m.start_kib / 1024.0 << " MiB), " << m.ms << " ms\n";
  EXPECT_EQ(m.what, "read") << r.output;
  EXPECT_LT(m.peak_kib - m.start_kib, 32 * 1024) << r.output;
}

// ---- 4, 5. clipped, valid UTF-8 messages ------------------------------------------------------

TEST(ReaderMessages, PrintableEscapesAndClips) {
  EXPECT_EQ(printable("plain text, é and ∑"), "plain text, é and ∑");
  EXPECT_EQ(printable("a\xFF" "b"), "a\\xFFb");
  EXPECT_EQ(printable("\xC3\x28"), "\\xC3(");           // a lead byte without its continuation
  EXPECT_EQ(printable("\xED\xA0\x80"), "\\xED\\xA0\\x80");  // a surrogate
  EXPECT_EQ(printable("\xC0\xAF"), "\\xC0\\xAF");         // overlong
  EXPECT_EQ(printable("bell\a esc\x1B[1m nl\n del\x7F"), "bell\\x07 esc\\x1B[1m nl\\x0A del\\x7F");
  EXPECT_EQ(printable(std::string(100, 'x'), 40), std::string(40, 'x') + "\xE2\x80\xA6 (100 bytes)");
  EXPECT_EQ(printable(std::string(39, 'x') + "é", 40), std::string(39, 'x') + "\xE2\x80\xA6 (41 bytes)");  // not cut in half
  const std::string name = "dir/\xFFname.off";
  EXPECT_EQ(printable(name, std::string::npos), "dir/\\xFFname.off");
  EXPECT_TRUE(valid_utf8(printable(std::string("\xF4\x90\x80\x80\xF8\xC2", 6))));
}

/// The messages of reading `bytes` as each format.
std::string soup_message(const std::string& format, const std::string& bytes) {
  return message_of_reading([&] {
    if (format == "off") read_off(bytes, "t.off");
    else if (format == "obj") read_obj(bytes, "t.obj");
    else if (format == "ply") read_ply(bytes, "t.ply");
    else read_stl(bytes, "t.stl");
  });
}

TEST(ReaderMessages, HugeTokensAreClipped) {
  const std::string huge(50'000'000, 'a');
  const std::string ply_head =
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  // (format, text before the token, text after it), made one at a time
  const std::array<std::array<std::string, 3>, 10> cases = {{
      {"off", "OFF\n1 0 0\n", " 0 0\n"},
      {"off", "", "\n"},
      {"obj", "v ", " 0 0\n"},
      {"obj", "v 0 0 0\nf 1 ", "\n"},
      {"obj", "", " 1 2 3\n"},  // an unknown statement
      {"ply", ply_head + "0 ", " 0\n"},
      {"ply", "ply\nformat ", " 1.0\n"},
      {"ply", "ply\n", "\n"},
      {"stl", "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 ", " 0\n"},
      {"stl", "solid t\n", "\n"},
  }};
  std::string bytes;  // one buffer for every case: 50 MB allocations are slow to touch
  for (const auto& [format, before, after] : cases) {
    bytes.assign(before).append(huge).append(after);
    const std::string m = soup_message(format, bytes);
    EXPECT_LT(m.size(), 200u) << format << ": " << m.substr(0, 300);
    EXPECT_TRUE(contains(m, "(50000000 bytes)")) << format << ": " << m.substr(0, 300);
  }
  ScratchDir dir;
  write_file(dir.file("huge.ops"), "topofuzz-ops 1\n" + huge + "\n");
  const std::string m = error_of([&] { read_ops_file(dir.file("huge.ops")); }).message();
  EXPECT_LT(m.size(), 200u) << m.substr(0, 300);
}

TEST(ReaderMessages, NonUtf8InputIsEscaped) {
  const std::pair<const char*, std::string> cases[] = {
      {"off", "OFF\n1 0 0\n\xFF\xFE 0 0\n"},
      {"off", "\xFF" "OFF\n"},
      {"obj", "v 1 2 \xC3\x28\n"},
      {"obj", "\xFF\xFE 1 2\n"},
      {"ply", "ply\nformat \xFF 1.0\n"},
      {"ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty \xC0\xAF x\n"},
      {"stl", "solid t\n\x1B[31m\xFF 1\n"},
  };
  for (const auto& [format, bytes] : cases) {
    const std::string m = soup_message(format, bytes);
    EXPECT_TRUE(valid_utf8(m)) << format << ": " << printable(m, std::string::npos);
    EXPECT_TRUE(contains(m, "\\x")) << format << ": " << printable(m, std::string::npos);
    EXPECT_FALSE(contains(m, "\x1B")) << format;
  }
}

// ---- 6. byte order marks ------------------------------------------------------------------------

TEST(ReaderFormats, ByteOrderMarkIsSkipped) {
  const std::string bom = kBom;
  const Soup off = read_off(bom + kTriangleOff, "t.off");
  EXPECT_EQ(off.faces.size(), 1u);
  EXPECT_EQ(off.face_lines[0], 6);
  EXPECT_EQ(read_obj(bom + kTriangleObj, "t.obj").faces.size(), 1u);
  EXPECT_EQ(read_ply(bom + kTrianglePly, "t.ply").faces.size(), 1u);
  EXPECT_EQ(read_stl(bom + kTriangleStl, "t.stl").faces.size(), 1u);
  ScratchDir dir;
  write_file(dir.file("bom.ops"), bom + "topofuzz-ops 1\nV\n");
  const OpsProgram p = read_ops_file(dir.file("bom.ops"));
  ASSERT_EQ(p.statements.size(), 1u);
  EXPECT_EQ(p.statements[0].line, 2);
  write_file(dir.file("bom.obj"), bom + kTriangleObj);
  EXPECT_EQ(read_soup_file(dir.file("bom.obj")).faces.size(), 1u);
  // a BOM is not an empty file's content
  EXPECT_EQ(soup_message("off", bom), "line 0: the file is empty");
}

// ---- 7, 8. OBJ: its own numbers, its statements, empty files ------------------------------------

std::vector<std::string> problem_messages(const Soup& s) {
  std::vector<std::string> out;
  for (const auto& p : analyse_soup(s).problems) out.push_back(p.kind + "@" + std::to_string(p.line) + ": " + p.message);
  return out;
}

TEST(ReaderObj, MessagesUseTheFilesOneBasedNumbers) {
  using V = std::vector<std::string>;
  EXPECT_EQ(problem_messages(read_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3 4\n", "t.obj")),
            V{"index_out_of_range@4: face 1 uses vertex index 4 but there are 3 vertices"});
  EXPECT_EQ(problem_messages(read_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 2\n", "t.obj")),
            V{"repeated_consecutive_vertex@5: face 2 repeats vertex 2 at consecutive corners"});
  EXPECT_EQ(problem_messages(read_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 1 2 4\n", "t.obj")),
            V{"inconsistent_orientation@6: directed edge 1->2 is used by faces 1 and 2: their orientations disagree"});
  const std::string bowtie = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv -1 0 0\nv 0 -1 0\nf 1 2 3\nf 1 4 5\n";
  EXPECT_EQ(problem_messages(read_obj(bowtie, "t.obj")),
            V{"non_manifold_vertex@6: vertex 1 has 2 boundary gaps (at most one)"});
  // OFF and PLY number from 0, as their files do
  EXPECT_EQ(problem_messages(read_off("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2 3\n", "t.off")),
            V{"index_out_of_range@6: face 0 uses vertex index 3 but there are 3 vertices"});
  // a relative index reaching before the first vertex is malformed, as index 0 is
  const FormatError e = error_of([] { read_obj("v 0 0 0\nv 1 0 0\nf -3 1 2\n", "t.obj"); });
  EXPECT_EQ(e.line(), 3);
  EXPECT_TRUE(contains(e.message(), "-3")) << e.what();
}

TEST(ReaderObj, UnknownStatementsAreRejected) {
  for (const char* bad : {"V 1 0 0", "F 1 2 3", "vx 1 2 3", "face 1 2 3", "usemtI m", "fo 1 2 3"}) {
    const FormatError e = error_of([&] { read_obj(std::string(kTriangleObj) + bad + "\n", "t.obj"); });
    EXPECT_EQ(e.line(), 5) << bad;
    const std::string word(bad, std::strchr(bad, ' '));
    EXPECT_TRUE(contains(e.message(), "'" + word + "'")) << e.what();
  }
  // every statement of the OBJ specification that is not a face is accepted (and ignored)
  const std::string every =
      "vt 0 0\nvn 0 0 1\nvp 0.5\nl 1 2\np 1\ng a b\no thing\ns off\nmg 1 0.5\nusemtl m\nmtllib a.mtl\n"
      "cstype bezier\ndeg 3\nbmat u 1 0 0 1\nstep 1\ncurv 0 1 1 2\ncurv2 1 2\nsurf 0 1 0 1 1 2 3\n"
      "parm u 0 1\ntrim 0 1 1\nhole 0 1 1\nscrv 0 1 1\nsp 1\nend\ncon 1 0 1 1 2 0 1 1\n"
      "ctech cparm 1\nstech cparm 1 1\nbevel off\nc_interp off\nd_interp off\nlod 1\nmaplib a.map\n"
      "usemap m\nshadow_obj s.obj\ntrace_obj t.obj\ncall x.obj\ncsh ls\nbsp 1 2\nbzp 1 2\ncdc 1 2\n"
      "cdp 1 2\nres 4 4\n";
  const Soup s = read_obj(std::string(kTriangleObj) + every, "t.obj");
  EXPECT_EQ(s.positions.size(), 3u);
  EXPECT_EQ(s.faces.size(), 1u);
}

TEST(ReaderObj, EmptyFilesAreInputErrorsInEveryFormat) {
  for (const char* format : {"off", "obj", "ply", "stl"})
    for (const char* bytes : {"", "\n\n  \n", "# only a comment\n\n"}) {
      if (std::string_view(format) != "off" && std::string_view(format) != "obj" && bytes[0] == '#') continue;
      EXPECT_EQ(soup_message(format, bytes), "line 0: the file is empty") << format << " '" << bytes << "'";
    }
  // no vertex, no face: valid; vertices only: valid
  EXPECT_EQ(read_off("OFF\n0 0 0\n", "t.off").positions.size(), 0u);
  EXPECT_EQ(read_obj("v 0 0 0\n", "t.obj").positions.size(), 1u);
  ScratchDir dir;
  write_file(dir.file("empty.ops"), "");
  EXPECT_EQ(error_of([&] { read_ops_file(dir.file("empty.ops")); }).message(), "the file is empty");
}

// ---- 9. PLY: the body line ------------------------------------------------------------------------

TEST(ReaderPly, BodyErrorsNameTheBodyLine) {
  const std::string head =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 2\nproperty list uchar int vertex_indices\nend_header\n";  // lines 1-9
  const std::string vertices = "0 0 0\n1 0 0\n0 1 0\n";                       // lines 10-12
  auto line_of = [](const std::string& bytes) {
    return error_of([&] { read_ply(bytes, "t.ply"); }).line();
  };
  EXPECT_EQ(line_of(head + vertices + "3 0 1 2\n4 0 1 2\n"), 14);  // the last list is short
  EXPECT_EQ(line_of(head + vertices + "4 0 1 2\n3 0 1 2\n"), 13);  // a short list, then more
  EXPECT_EQ(line_of(head + vertices + "3 0 1 2\n"), 13);           // the second face is missing
  EXPECT_EQ(line_of(head + "0 0 0\n1 0\n"), 11);                   // a short vertex at the end
  EXPECT_EQ(line_of(head + "0 0 0\n1 0 0\n"), 11);                 // the third vertex is missing
  const FormatError e = error_of([&] { read_ply(head + vertices + "4 0 1 2\n3 0 1 2\n", "t.ply"); });
  EXPECT_TRUE(contains(e.message(), "4")) << e.what();
}

// ---- 10, 11. short messages about huge faces and many problems -----------------------------------

Soup soup_of(Index vertices, std::vector<std::vector<long long>> faces) {
  Soup s;
  s.format = "off";
  s.positions.assign(vertices, {0, 0, 0});
  s.faces = std::move(faces);
  for (std::size_t i = 0; i < s.faces.size(); ++i) s.face_lines.push_back(static_cast<int>(10 + i));
  return s;
}

TEST(ManifoldMessages, HugeFacesGiveShortDeduplicatedMessages) {
  // one face walking the edge 0-1 back and forth: 3,000,000 corners, 3,000,000 uses of one edge
  std::vector<long long> zigzag;
  for (int i = 0; i < 1'500'000; ++i) {
    zigzag.push_back(0);
    zigzag.push_back(1);
  }
  const auto one = problem_messages(soup_of(3, {zigzag}));
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0], "non_manifold_edge@10: face 0 uses the edge 0\xE2\x80\x93" "1 3000000 times (an edge has at most two uses)");
  // a thousand triangles on one edge: a clipped list of faces
  std::vector<std::vector<long long>> fan;
  for (long long k = 0; k < 1000; ++k) fan.push_back({0, 1, 2 + k});
  const auto many = problem_messages(soup_of(1002, fan));
  ASSERT_EQ(many.size(), 1u);
  EXPECT_LT(many[0].size(), 120u) << many[0];
  EXPECT_TRUE(contains(many[0], "(faces 0, 1, 2 and 997 more)")) << many[0];
  // all of a short list: the last one after "and"
  const auto three = problem_messages(soup_of(5, {{0, 1, 2}, {0, 1, 3}, {0, 1, 4}}));
  ASSERT_EQ(three.size(), 1u);
  EXPECT_TRUE(contains(three[0], "(faces 0, 1 and 2)")) << three[0];
  // the same face twice on a directed edge says so once
  const auto twice = problem_messages(soup_of(4, {{0, 1, 2, 0, 1, 3}}));
  ASSERT_EQ(twice.size(), 1u);
  EXPECT_EQ(twice[0], "inconsistent_orientation@10: face 0 uses the directed edge 0->1 twice");
}

TEST(ManifoldMessages, StarFaceOfManyCornersIsAnalysedQuickly) {
  // one face 0 1 0 2 0 3 … 0 k: a star of k edges, each used once in each direction. Looking up
  // the reverse of each edge must not scan vertex 0's k half-edges (that is k^2 / 2 steps).
  const long long k = 300'000;
  std::vector<long long> star;
  for (long long i = 1; i <= k; ++i) {
    star.push_back(0);
    star.push_back(i);
  }
  const Soup s = soup_of(static_cast<Index>(k + 1), {star});
  const ChildResult r = run_in_child([&] { return analyse_soup(s).valid ? std::string("valid") : std::string("invalid"); }, 5);
  ASSERT_TRUE(r.finished) << "analyse_soup took more than 5 s";
  EXPECT_EQ(r.output, "valid");
}

TEST(ManifoldMessages, MisorientedMeshKeepsEveryProblemEachShort) {
  // a strip of 2000 quads, every other one reversed: one problem per inner edge
  const long long n = 2000;
  std::vector<std::vector<long long>> faces;
  for (long long i = 0; i < n; ++i) {
    std::vector<long long> quad{i, i + 1, n + 2 + i, n + 1 + i};
    if (i % 2) std::reverse(quad.begin(), quad.end());
    faces.push_back(quad);
  }
  const SoupManifold m = analyse_soup(soup_of(static_cast<Index>(2 * n + 2), faces));
  EXPECT_EQ(m.problems.size(), static_cast<std::size_t>(n - 1));
  for (const auto& p : m.problems) {
    EXPECT_EQ(p.kind, "inconsistent_orientation");
    EXPECT_LT(p.message.size(), 100u) << p.message;
  }
}

// A mapped file is unmapped when its source goes: no mapping of it is left in the process.
TEST(ReaderMemory, AMappedFileIsUnmappedAfterReading) {
  ScratchDir dir;
  const std::string path = dir.file("big-enough-to-map.off");
  write_file(path, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n" + std::string(4 << 20, '\n'));
  auto mapped = [&] {
    std::ifstream maps("/proc/self/maps");
    std::string line;
    std::size_t n = 0;
    while (std::getline(maps, line)) n += line.find("big-enough-to-map.off") != std::string::npos;
    return n;
  };
  {
    FileSource source(path);
    EXPECT_EQ(source.bytes().size(), fs::file_size(path));
    EXPECT_GE(mapped(), 1u);  // 4 MiB: mapped, not read (formats/README.md)
  }
  EXPECT_EQ(mapped(), 0u);
}

}  // namespace
}  // namespace topofuzz
