// `topofuzz builders`: random polygon soups through the libraries' face-by-face builders and
// file readers, against the strict reader (diff/builders.hpp, docs/builders.md).
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>

#include "adapters.hpp"
#include "commands.hpp"
#include "finding_folder.hpp"
#include "topofuzz/diff/builders.hpp"
#include "topofuzz/formats/format_error.hpp"
#include "topofuzz/formats/output.hpp"
#include "topofuzz/formats/soup.hpp"
#include "validators.hpp"

namespace topofuzz::cli {

namespace {

namespace fs = std::filesystem;

struct BuildersCommand {
  diff::BuilderOptions options;
  std::vector<std::string> against = {"all"};
  std::uint64_t soups = 0;
  double seconds = 0;
  std::string out = "build/reports/builders";
  std::vector<std::string> replay;
  std::string builder;   ///< with --replay: one builder only
  std::string baseline;  ///< a previous run's index.json
  bool no_isolate = false;
};

int replay_files(const BuildersCommand& c, const NamedAdapters& chosen) {
  int status = 0;
  for (const std::string& file : c.replay) {
    diff::PolygonSoup soup;
    try {
      const Soup s = read_soup_file(file);
      soup.positions = s.positions;
      soup.faces = s.faces;
    } catch (const FormatError& e) {
      std::cerr << "builders: " << e.what() << "\n";
      return 2;
    }
    soup.off_path = fs::absolute(file).string();
    bool ran = false;
    for (const auto& [name, make] : chosen)
      for (const diff::SoupBuilder& b : make()->soup_builders()) {
        if (!c.builder.empty() && b.name != c.builder) continue;
        if (b.reads_file && format_of_path(file) != "off") continue;  // the readers read OFF
        ran = true;
        const diff::SoupVerdict v = diff::judge_soup(make, b, soup, c.options);
        if (v.event) {
          status = 1;
          std::cout << fmt::format("{} by {} ({}): {} {} {}\n  expected: {}\n  actual:   {}\n", file,
                                   b.name, name, v.event->kind, v.event->check, v.event->rule,
                                   v.event->expected, v.event->actual);
        } else {
          std::cout << fmt::format(
              "{} by {} ({}): {}\n", file, b.name, name,
              v.outside ? "outside its documented preconditions (" + v.outside_why + "), no crash"
              : v.strict_valid ? std::string(v.built_whole ? "built whole, the strict reader's surface"
                                                           : "faces refused in this order, as documented")
                               : "the strict reader rejects it (" + v.strict_problem + "), and " +
                                     (v.accepted_invalid ? "the library reads it"
                                                         : "so does the library"));
        }
      }
    if (!ran) {
      std::cerr << fmt::format("builders: no builder named '{}' among the chosen adapters\n", c.builder);
      return 2;
    }
  }
  return status;
}

int run_builders(BuildersCommand& c) {
  // every adapter with builders: the minimal-operator ones and the native-only ones
  NamedAdapters all;
  for (const auto& a : native_adapter_registry(false))
    if (!a.second()->soup_builders().empty()) all.push_back(a);
  if (all.empty()) {
    std::cerr << "builders: this topofuzz was built without adapters (TOPOFUZZ_BUILD_ADAPTERS=OFF)\n";
    return 2;
  }
  NamedAdapters chosen;
  if (!choose_adapters(all, c.against, "builders", chosen)) return 2;
  c.options.isolate = !c.no_isolate;
  if (!c.replay.empty()) return replay_files(c, chosen);
  if (c.soups == 0 && c.seconds == 0) c.seconds = 10;
  std::set<std::string> baseline;
  try {
    check_output_dir(c.out);
    if (!c.baseline.empty()) baseline = diff::read_baseline(c.baseline);
  } catch (const std::exception& e) {
    std::cerr << "builders: " << e.what() << "\n";
    return 2;
  }
  std::vector<diff::BuilderCampaign> runs;
  for (const auto& [name, make] : chosen) {
    runs.push_back(diff::run_builder_campaign(make, c.options, c.soups, c.seconds));
    const diff::BuilderCampaign& r = runs.back();
    std::cout << fmt::format("{}: {} soups in {:.1f} s, {} findings\n", name, r.soups, r.seconds,
                             r.findings.size());
    for (const auto& [b, s] : r.stats)
      std::cout << fmt::format("  {:36} {:>6} valid {:>6} built whole {:>6} outside\n", b,
                               s.strict_valid, s.built_whole, s.outside);
  }
  std::vector<diff::Finding*> all_findings;
  for (diff::BuilderCampaign& r : runs)
    for (diff::Finding& f : r.findings) all_findings.push_back(&f);
  const std::size_t findings = all_findings.size();
  std::size_t fresh = 0;
  try {
    fresh = write_finding_folder(
        c.out, all_findings, ".off", baseline, "builders.md",
        [&] { return diff::builders_report_md(runs, c.options); },
        [](const diff::Finding& f, nlohmann::json& entry) { entry["builder"] = f.event.route; });
  } catch (const std::exception& e) {
    std::cerr << "builders: " << e.what() << "\n";
    return 2;
  }
  std::cout << fmt::format("wrote {}/builders.md and {} reproducers\n", c.out, findings);
  for (const diff::BuilderCampaign& r : runs)
    for (const diff::Finding& f : r.findings)
      std::cout << fmt::format("  {} ({}{}): {} {} by {}\n    replay: topofuzz builders --against {} "
                               "--builder '{}' --replay {}/{}\n",
                               f.id, f.classification, f.known ? ", known" : "", f.event.kind,
                               f.event.check, f.event.route, f.library, f.event.route, c.out,
                               f.reproducer);
  return finding_status("builders", findings, fresh, c.baseline);
}

}  // namespace

void add_builders(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<BuildersCommand>();
  auto* cmd = app.add_subcommand(
      "builders",
      "Random polygon soups (valid ones, and ones with each problem the strict reader names) "
      "through the libraries' face-by-face builders and file readers, against the strict reader");
  add_campaign_options(*cmd, o->against, o->options.seed, o->seconds,
                       "adapters: cgal, openmesh, openmesh-tri or all");
  cmd->add_option("-n,--soups", o->soups, "soups per adapter")->check(whole_number_in(1, 1ull << 40));
  cmd->add_option("--timeout", o->options.timeout_seconds, "seconds before a build counts as hung")
      ->capture_default_str()
      ->check(whole_number_in(1, 86400));
  cmd->add_option("-o,--out", o->out, "folder for builders.md, index.json and the reproducers")
      ->capture_default_str();
  cmd->add_option("--work", o->options.work_dir, "folder for the OFF files given to the readers")
      ->capture_default_str();
  cmd->add_option("--replay", o->replay, "judge soup files (OFF, OBJ, PLY, STL) instead of a campaign")
      ->check(CLI::ExistingFile);
  cmd->add_option("--builder", o->builder, "with --replay: only this builder (as the report names it)");
  cmd->add_option("--baseline", o->baseline,
                  "a previous run's index.json: exit 0 when every finding's signature is in it, 1 "
                  "only for a new one");
  cmd->add_flag("--no-isolate", o->no_isolate, "build in-process instead of in forked workers");
  cmd->footer("Exit status: 0 no finding, 1 a finding, 2 usage or input error.");
  cmd->callback([o, &exit_code] { exit_code = run_builders(*o); });
}

}  // namespace topofuzz::cli
