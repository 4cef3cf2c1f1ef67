// Forked shares: a job split over processes that report to the parent line by line (the
// exhaustive check and differential, `topofuzz fuzz --jobs` and `topofuzz diff --jobs`).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace topofuzz::shares {

/// Runs `work(share, fd)` in `shares` forked processes at once; the parent calls
/// `on_line(share, line)` for every line a share writes to its `fd`, as they arrive, until every
/// share has closed. Returns each share's wait status (0: it returned and exited 0).
std::vector<int> run_shares(unsigned shares, const std::function<void(unsigned, int)>& work,
                            const std::function<void(unsigned, const std::string&)>& on_line);

/// Share `share`'s part of a budget `total` split over `shares` (the first ones get the
/// remainder): they add up to `total`.
inline std::uint64_t part_of(std::uint64_t total, unsigned shares, unsigned share) {
  return total / shares + (share < total % shares ? 1 : 0);
}

/// Writes all of `s` to `fd` (a share's pipe).
void write_line(int fd, const std::string& s);

}  // namespace topofuzz::shares
