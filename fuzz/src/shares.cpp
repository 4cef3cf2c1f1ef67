#include "topofuzz/fuzz/shares.hpp"

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <stdexcept>

namespace topofuzz::shares {

void write_line(int fd, const std::string& s) {
  std::size_t done = 0;
  while (done < s.size()) {
    const ssize_t w = ::write(fd, s.data() + done, s.size() - done);
    if (w <= 0) return;
    done += static_cast<std::size_t>(w);
  }
}

std::vector<int> run_shares(unsigned shares, const std::function<void(unsigned, int)>& work,
                            const std::function<void(unsigned, const std::string&)>& on_line) {
  std::vector<int> fds;
  std::vector<pid_t> pids;
  for (unsigned w = 0; w < shares; ++w) {
    int p[2];
    if (::pipe(p) != 0) throw std::runtime_error("pipe failed");
    std::fflush(nullptr);
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error("fork failed");
    if (pid == 0) {
      ::close(p[0]);
      for (int fd : fds) ::close(fd);  // the earlier shares' pipes: theirs to close
      work(w, p[1]);
      ::close(p[1]);
      ::_exit(0);
    }
    ::close(p[1]);
    fds.push_back(p[0]);
    pids.push_back(pid);
  }
  std::vector<std::string> buffers(shares);
  std::size_t open = shares;
  while (open > 0) {
    std::vector<pollfd> polls;
    std::vector<unsigned> which;
    for (unsigned w = 0; w < shares; ++w)
      if (fds[w] >= 0) {
        polls.push_back(pollfd{fds[w], POLLIN, 0});
        which.push_back(w);
      }
    if (::poll(polls.data(), polls.size(), -1) < 0) continue;
    for (std::size_t k = 0; k < polls.size(); ++k) {
      if (!(polls[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      const unsigned w = which[k];
      char buf[65536];
      const ssize_t n = ::read(fds[w], buf, sizeof buf);
      if (n <= 0) {
        ::close(fds[w]);
        fds[w] = -1;
        --open;
        continue;
      }
      buffers[w].append(buf, static_cast<std::size_t>(n));
      for (std::size_t eol; (eol = buffers[w].find('\n')) != std::string::npos;) {
        on_line(w, buffers[w].substr(0, eol));
        buffers[w].erase(0, eol + 1);
      }
    }
  }
  std::vector<int> status(shares, 0);
  for (unsigned w = 0; w < shares; ++w) ::waitpid(pids[w], &status[w], 0);
  return status;
}

}  // namespace topofuzz::shares
