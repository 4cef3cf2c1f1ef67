// Writing a campaign's findings folder (`native`, `builders`): one reproducer per finding,
// index.json and the report, and the exit status against a baseline.
#pragma once

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <filesystem>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "topofuzz/diff/campaign.hpp"
#include "validators.hpp"
#include "topofuzz/formats/output.hpp"

namespace topofuzz::cli {

/// Writes into `out` (made or emptied of earlier results) each finding's reproducer
/// (`id` + `extension`, Finding::ops), index.json (id, library, signature, classification,
/// reproducer, and `extra` keys) and `report_name` with `report()`'s text; marks the findings
/// `baseline` lists as known. Returns how many findings are not known; throws on a write error.
inline std::size_t write_finding_folder(
    const std::string& out, const std::vector<diff::Finding*>& findings,
    const std::string& extension, const std::set<std::string>& baseline,
    const std::string& report_name, const std::function<std::string()>& report,
    const std::function<void(const diff::Finding&, nlohmann::json&)>& extra = {}) {
  namespace fs = std::filesystem;
  prepare_output_dir(out);
  nlohmann::json index = {{"findings", nlohmann::json::array()}};
  std::size_t fresh = 0;
  for (diff::Finding* f : findings) {
    f->reproducer = f->id + extension;
    f->known = baseline.count(f->signature) > 0;
    fresh += !f->known;
    write_file_atomically((fs::path(out) / f->reproducer).string(), f->ops);
    nlohmann::json entry = {{"id", f->id},
                            {"library", f->library},
                            {"signature", f->signature},
                            {"classification", f->classification},
                            {"reproducer", f->reproducer}};
    if (extra) extra(*f, entry);
    index["findings"].push_back(std::move(entry));
  }
  write_file_atomically((fs::path(out) / "index.json").string(), index.dump(2) + "\n");
  write_file_atomically((fs::path(out) / report_name).string(), report());
  return fresh;
}

/// The options every adapter campaign (`native`, `builders`) has: --against, --seed, --seconds.
inline void add_campaign_options(CLI::App& cmd, std::vector<std::string>& against,
                                 std::uint64_t& seed, double& seconds,
                                 const char* adapters = "adapters: cgal, openmesh or all") {
  cmd.add_option("-a,--against", against, adapters)
      ->delimiter(',')
      ->capture_default_str();
  cmd.add_option("-s,--seed", seed, "seed (the campaign is deterministic for a seed)")
      ->capture_default_str()
      ->check(whole_number());
  cmd.add_option("-t,--seconds", seconds,
                 "time budget per adapter in seconds (default 10 when no budget is given)")
      ->check(positive());
}

/// A campaign command's exit status: with a baseline, 1 only for a finding it does not list
/// (printed as a summary naming `command`); without one, 1 for any finding.
inline int finding_status(const char* command, std::size_t findings, std::size_t fresh,
                          const std::string& baseline) {
  if (baseline.empty()) return findings ? 1 : 0;
  std::cout << fmt::format("{}: {} finding{}, {} new (not in {})\n", command, findings,
                           findings == 1 ? "" : "s", fresh, baseline);
  return fresh ? 1 : 0;
}

}  // namespace topofuzz::cli
