// What the lockstep (engine.cpp) shares with the native lockstep (native.cpp): events as JSON
// for a worker's pipe, and the event of a worker that died.
#pragma once

#include <fmt/format.h>

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "topofuzz/diff/campaign.hpp"
#include "topofuzz/diff/engine.hpp"
#include "worker.hpp"

namespace topofuzz::diff {

nlohmann::json to_json(const Event& e);
Event event_of(const nlohmann::json& j);
/// The crash, hang or leak event of a worker that did not finish (statement and op unset);
/// `phase` says what it was doing.
Event death_event(const WorkerExit& w, unsigned timeout_seconds, const std::string& phase);
/// What a builder or a subdivision made, as JSON for a worker's pipe, and back.
nlohmann::json build_json(const SoupBuild& b);
SoupBuild build_of(const nlohmann::json& j);
/// A finding and an adapter's statistics as JSON, and back: what a forked share reports.
nlohmann::json finding_json(const Finding& f);
Finding finding_of(const nlohmann::json& j);
nlohmann::json stats_json(const AdapterStats& a);
/// Adds the statistics `j` (stats_json) to `into`.
void add_stats(AdapterStats& into, const nlohmann::json& j);

/// What a parent collects from its forked shares (shares::run_shares): adapter statistics,
/// summed; one finding per signature, the earliest sequence's; which shares finished.
struct ShareResults {
  ShareResults(std::size_t adapter_count, unsigned shares)
      : adapters(adapter_count), finished(shares, false), stats_seen(shares, 0) {}
  std::vector<AdapterStats> adapters;
  std::map<std::string, Finding> by_signature;
  std::vector<bool> finished;
  std::vector<std::size_t> stats_seen;
  /// Takes a share's "stats", "finding" or "done" line; false for another (its progress).
  bool take(unsigned share, const nlohmann::json& line);
  /// Throws std::runtime_error naming `what` unless every share finished and exited 0.
  void check(const std::vector<int>& status, const std::string& what) const;
  /// The findings, by adapter, then sequence, then id.
  [[nodiscard]] std::vector<Finding> findings() const;
};
/// A share's result lines for ShareResults: its statistics, its findings, "done".
void send_share_result(int fd, const std::vector<AdapterStats>& adapters,
                       const std::vector<Finding>& findings);
/// `findings` by the position of their library in `adapters`, then sequence, then id: the same
/// order for any number of shares.
void order_findings(std::vector<Finding>& findings, const std::vector<AdapterStats>& adapters);

/// Eight hex digits of a signature (FNV-1a): the stable part of a finding's id.
inline std::string hex8(const std::string& s) {
  std::uint32_t h = 2166136261u;
  for (unsigned char c : s) h = (h ^ c) * 16777619u;
  return fmt::format("{:08x}", h);
}

}  // namespace topofuzz::diff
