// The campaign's crash and hang isolation (fuzz/src/campaign.cpp), with faults planted through
// CampaignOptions::after_operator: a crash (raise(SIGSEGV)) or an endless loop once the mesh
// reaches a chosen state. Every budget is an operator budget; the only time limits are the
// hang limits, generous, and nothing asserts how long anything took.
#include <gtest/gtest.h>

#include <csignal>
#include <cstdint>
#include <cstdlib>

#include "test_helpers.hpp"
#include "topofuzz/fuzz/campaign.hpp"
#include "topofuzz/oracles/violation.hpp"

namespace topofuzz::gen {
namespace {

/// The planted state: a small, dense mesh; the campaign reaches it after a few sequences.
bool planted_state(const RotationSystem& rs) {
  return rs.edge_count() >= 7 && rs.vertex_count() <= 3;
}

[[noreturn]] void spin_forever() {
  volatile bool forever = true;
  while (forever) {
  }
  std::abort();
}

CampaignOptions options() {
  CampaignOptions o;
  o.seed = 3;
  o.max_operators = 20000;
  // wall-clock limits far above what a sequence takes even under ASan on a loaded machine:
  // only a planted loop reaches them (the hang tests set their own, shorter, ones)
  o.timeout_seconds = 60;
  o.trial_timeout_seconds = 30;
  // shrinking runs to its end: what it gives is then the same on every machine and load
  o.max_shrink_seconds = 600;
  return o;
}

/// True when the last statement of `choices`, replayed in-process, reaches the planted state.
bool reaches_planted_state(const std::vector<Choice>& choices, const CampaignOptions& with) {
  CampaignOptions o = with;
  bool reached = false;
  o.after_operator = [&](std::size_t i, const Statement&, const RotationSystem& rs) {
    if (i + 1 == choices.size()) reached = planted_state(rs);
  };
  return !run_choices(choices, o) && reached;
}

TEST(CampaignIsolation, ACrashIsAFindingWithAReproducer) {
  CampaignOptions o = options();
  o.after_operator = [](std::size_t, const Statement&, const RotationSystem& rs) {
    if (planted_state(rs)) std::raise(SIGSEGV);
  };
  const CampaignResult r = run_campaign(o);
  ASSERT_EQ(r.findings.size(), 1u);
  const auto& f = r.findings[0];
  EXPECT_EQ(f.failure.kind, FailureKind::crash);
  EXPECT_EQ(f.failure.oracle.rfind("crash/", 0), 0u) << f.failure.oracle;
  EXPECT_EQ(r.crashes, 1u);
  // "died of signal SIGSEGV", or under a sanitizer "exited with status 1" after its report
  EXPECT_NE(f.ops.find("# crash: the worker "), std::string::npos) << f.ops;
  EXPECT_EQ(f.statements, f.choices.size());
  // shrunk, and the planted state is what its last statement reaches
  EXPECT_TRUE(f.shrunk);
  EXPECT_LT(f.statements, 40u) << f.ops;
  EXPECT_TRUE(reaches_planted_state(f.choices, o)) << f.ops;
  // deterministic for a seed
  const CampaignResult again = run_campaign(o);
  ASSERT_EQ(again.findings.size(), 1u);
  EXPECT_EQ(again.findings[0].ops, f.ops);
  EXPECT_EQ(again.operators, r.operators);
}

TEST(CampaignIsolation, TheCampaignGoesOnAfterACrash) {
  CampaignOptions o = options();
  o.max_operators = 300;       // a few sequences, most of them crash
  o.max_shrink_seconds = 0.5;  // not what this test is about
  o.stop_at_first_failure = false;
  o.after_operator = [](std::size_t, const Statement&, const RotationSystem& rs) {
    if (planted_state(rs)) std::raise(SIGSEGV);
  };
  const CampaignResult r = run_campaign(o);
  EXPECT_GE(r.operators, o.max_operators);
  EXPECT_GE(r.findings.size(), 2u);
  for (const auto& f : r.findings) EXPECT_EQ(f.failure.kind, FailureKind::crash) << f.ops;
}

TEST(CampaignIsolation, AHangIsAFindingWithAReproducer) {
  CampaignOptions o = options();
  o.timeout_seconds = 5;  // a sequence that does not loop ends well within this
  o.trial_timeout_seconds = 5;
  o.max_shrink_seconds = 10;  // each hanging trial costs the 5 s limit
  o.after_operator = [](std::size_t, const Statement&, const RotationSystem& rs) {
    if (planted_state(rs)) spin_forever();
  };
  const CampaignResult r = run_campaign(o);
  ASSERT_EQ(r.findings.size(), 1u);
  const auto& f = r.findings[0];
  EXPECT_EQ(f.failure.kind, FailureKind::hang);
  EXPECT_EQ(f.failure.oracle, "hang/timeout");
  EXPECT_EQ(r.hangs, 1u);
  EXPECT_NE(f.ops.find("# hang: the worker was stopped after 5 s"), std::string::npos) << f.ops;
  EXPECT_TRUE(reaches_planted_state(f.choices, o)) << f.ops;
}

/// The first statement of sequence 0 at which the mesh reaches the planted state.
std::size_t first_planted_statement(const CampaignOptions& with) {
  CampaignOptions o = with;
  std::size_t first = SIZE_MAX;
  o.after_operator = [&](std::size_t i, const Statement&, const RotationSystem& rs) {
    if (first == SIZE_MAX && planted_state(rs)) first = i;
  };
  run_choices(random_choices(sequence_seed(o.seed, 0), o.sequence_length), o);
  return first;
}

// A failure whose shrinking meets trials that hang: the planted state is a failure where
// sequence 0 first reaches it, and an endless loop wherever else a trial reaches it.
TEST(CampaignIsolation, ShrinkingSurvivesTrialsThatHang) {
  for (const bool crash : {false, true}) {
    CampaignOptions o = options();
    o.trial_timeout_seconds = 4;  // each trial that hangs costs this; the others end well within it
    o.max_shrink_seconds = 300;
    // the first seed from 3 on whose sequence 0 reaches the planted state (the decoder's mix
    // decides which one)
    std::size_t k = SIZE_MAX;
    for (; o.seed < 100 && (k = first_planted_statement(o)) >= o.sequence_length; ++o.seed) {
    }
    ASSERT_LT(k, o.sequence_length) << "no sequence 0 of seeds 3 to 99 reaches the planted state";
    o.after_operator = [k, crash](std::size_t i, const Statement&, const RotationSystem& rs) {
      if (!planted_state(rs)) return;
      if (i != k) spin_forever();
      if (crash) std::raise(SIGSEGV);
      throw OracleFailure(Violation{"planted", "state", "the planted state"});
    };
    const CampaignResult r = run_campaign(o);
    ASSERT_EQ(r.findings.size(), 2u) << (r.findings.empty() ? "" : r.findings[0].ops);
    EXPECT_EQ(r.findings[0].failure.kind, crash ? FailureKind::crash : FailureKind::oracle);
    if (!crash) {
      EXPECT_EQ(r.findings[0].failure.oracle, "planted/state");
    }
    EXPECT_EQ(r.findings[0].failure.statement, k);  // nothing shorter fails the same way
    // the first trial that hung is a finding too, met while shrinking
    EXPECT_EQ(r.findings[1].failure.kind, FailureKind::hang);
    EXPECT_NE(r.findings[1].ops.find("met while shrinking"), std::string::npos);
    EXPECT_TRUE(reaches_planted_state(r.findings[1].choices, o));
  }
}

TEST(CampaignIsolation, InProcessRunsAgreeWithTheWorker) {
  CampaignOptions o = options();
  o.max_operators = test_scale::kSanitized ? 1000 : 3000;
  const CampaignResult isolated = run_campaign(o);
  o.isolate = false;
  const CampaignResult in_process = run_campaign(o);
  EXPECT_EQ(isolated.operators, in_process.operators);
  EXPECT_EQ(isolated.sequences, in_process.sequences);
  EXPECT_EQ(isolated.failures, 0u);
  EXPECT_EQ(in_process.failures, 0u);
}

TEST(CampaignIsolation, AnOracleFailureIsShrunkAsBefore) {
  // the same finding, in the worker and in-process
  CampaignOptions o = options();
  o.after_operator = [](std::size_t, const Statement&, const RotationSystem& rs) {
    if (planted_state(rs)) throw OracleFailure(Violation{"planted", "state", "reached"});
  };
  const CampaignResult isolated = run_campaign(o);
  o.isolate = false;
  const CampaignResult in_process = run_campaign(o);
  ASSERT_EQ(isolated.findings.size(), 1u);
  ASSERT_EQ(in_process.findings.size(), 1u);
  EXPECT_EQ(isolated.findings[0].failure.oracle, "planted/state");
  EXPECT_EQ(isolated.findings[0].ops, in_process.findings[0].ops);
}

TEST(CampaignIsolation, ParallelSharesSplitTheSequencesAndMerge) {
  // Two processes: the operator budget is shared, nothing fails on the kernel, and the run is
  // deterministic for a seed.
  CampaignOptions o = options();
  o.max_operators = 4000;
  o.jobs = 2;
  const CampaignResult a = run_campaign(o), b = run_campaign(o);
  EXPECT_EQ(a.failures, 0u);
  EXPECT_GE(a.operators, o.max_operators);
  EXPECT_EQ(a.operators, b.operators);
  EXPECT_EQ(a.sequences, b.sequences);
  // A planted crash: each process stops at its first failure; the earliest sequence that fails
  // is the one a single process finds, with the same reproducer.
  o.max_operators = 20000;
  o.after_operator = [](std::size_t, const Statement&, const RotationSystem& rs) {
    if (planted_state(rs)) std::raise(SIGSEGV);
  };
  const CampaignResult parallel = run_campaign(o);
  o.jobs = 1;
  const CampaignResult single = run_campaign(o);
  ASSERT_EQ(single.findings.size(), 1u);
  ASSERT_GE(parallel.findings.size(), 1u);
  ASSERT_LE(parallel.findings.size(), 2u);
  EXPECT_EQ(parallel.findings[0].sequence, single.findings[0].sequence);
  EXPECT_EQ(parallel.findings[0].ops, single.findings[0].ops);
  EXPECT_EQ(parallel.findings[0].failure.kind, FailureKind::crash);
}

}  // namespace
}  // namespace topofuzz::gen
