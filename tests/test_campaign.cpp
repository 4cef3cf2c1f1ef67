// The in-process campaign's pieces: decoding is always valid, the shrinker finds minimal
// failing subsequences, the campaign is deterministic for a seed.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "test_helpers.hpp"
#include "topofuzz/formats/ops.hpp"
#include "topofuzz/fuzz/campaign.hpp"
#include "topofuzz/oracles/violation.hpp"

namespace topofuzz::gen {
namespace {

std::vector<Choice> random_choices(std::uint64_t seed, std::size_t n) {
  std::mt19937_64 rng(seed);
  std::vector<Choice> c(n);
  for (auto& x : c) {
    const auto r = rng();
    x = Choice{static_cast<std::uint8_t>(r),        static_cast<std::uint16_t>(r >> 8),
               static_cast<std::uint8_t>(r >> 24),  static_cast<std::uint8_t>(r >> 32),
               static_cast<std::uint16_t>(r >> 40), static_cast<std::uint8_t>(r >> 56)};
  }
  return c;
}

TEST(Campaign, EveryChoiceListRunsCleanOnTheKernel) {
  const CampaignOptions o;
  const std::uint64_t seeds = test_scale::kSanitized ? 6 : 20;
  for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
    const auto c = random_choices(seed, 300);
    const auto f = run_choices(c, o);
    EXPECT_FALSE(f.has_value()) << (f ? f->oracle + ": " + f->message : "");
    EXPECT_EQ(decode_all(c, o).size(), c.size());
  }
}

// Composite statements are drawn among the minimal operators (weight C of the mix), of most
// catalog entries, and run under every policy and oracle with their own postconditions; with
// weight 0 the campaign makes minimal operators only.
TEST(Campaign, CompositeStatementsAreDrawnAndChecked) {
  CampaignOptions o;
  std::set<CompositeKind> kinds;
  std::size_t composites = 0, statements = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const auto c = random_choices(seed, 300);
    for (const Statement& st : decode_all(c, o)) {
      ++statements;
      if (st.composite) ++composites, kinds.insert(st.composite->kind);
    }
    if (seed <= 4) {
      const auto f = run_choices(c, o);
      EXPECT_FALSE(f.has_value()) << (f ? f->oracle + ": " + f->message : "");
    }
  }
  EXPECT_GT(composites * 20, statements);  // more than 5 %
  EXPECT_GE(kinds.size(), 16u) << kinds.size() << " of " << kCompositeKinds << " kinds drawn";
  o.mix.composite = 0;
  for (const Statement& st : decode_all(random_choices(1, 300), o))
    EXPECT_FALSE(st.composite.has_value());
}

// A failure after a composite statement is shrunk to a version 2 reproducer that holds the
// composite statement, and reads back as such.
TEST(Campaign, AFindingAfterACompositeHasAVersion2Reproducer) {
  CampaignOptions o;
  o.isolate = false;
  o.max_operators = 20000;
  o.after_operator = [](std::size_t, const Statement& st, const RotationSystem&) {
    if (st.composite && st.composite->kind == CompositeKind::split_edge)
      throw OracleFailure(Violation{"planted", "split_edge", "a split_edge statement ran"});
  };
  const CampaignResult r = run_campaign(o);
  ASSERT_EQ(r.findings.size(), 1u);
  const auto& f = r.findings[0];
  EXPECT_EQ(f.failure.oracle, "planted/split_edge");
  EXPECT_EQ(f.ops.rfind("topofuzz-ops 2\n", 0), 0u) << f.ops;
  const OpsProgram p = parse_ops(f.ops, "finding.ops");
  ASSERT_FALSE(p.statements.empty());
  EXPECT_TRUE(p.has_composites());
  EXPECT_EQ(p.statements.size(), f.statements) << f.ops;
  EXPECT_LE(f.statements, 6u) << f.ops;  // shrunk: a few statements before the split_edge
}

TEST(Campaign, InvalidChoicesAreMadeAndRejected) {
  CampaignOptions o;
  std::size_t rejected = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    ImplicitMesh m;
    for (const Choice& c : random_choices(seed, 400)) {
      bool must_reject = false;
      const Op op = decode(c, m.rotations(), o, &must_reject);
      try {
        apply_op(m, op);
        EXPECT_FALSE(must_reject) << to_string(op);
      } catch (const TopologyError&) {
        EXPECT_TRUE(must_reject) << to_string(op);
        ++rejected;
      }
    }
  }
  EXPECT_GT(rejected, 20u);
}

TEST(Campaign, ShrinkerFindsTheMinimalPair) {
  // fails when a choice with kind 200 comes before one with first 7, anywhere
  auto fails = [](const std::vector<Choice>& c) {
    bool seen = false;
    for (const auto& x : c) {
      if (seen && x.first == 7) return true;
      if (x.kind == 200) seen = true;
    }
    return false;
  };
  auto c = random_choices(3, 500);
  for (auto& x : c) {
    if (x.kind == 200) x.kind = 1;
    if (x.first == 7) x.first = 8;
  }
  c[40].kind = 200;
  c[400].first = 7;
  ASSERT_TRUE(fails(c));
  const auto small = shrink(c, fails);
  ASSERT_EQ(small.size(), 2u);
  EXPECT_EQ(small[0].kind, 200);
  EXPECT_EQ(small[1].first, 7);
  EXPECT_EQ(small[0].first, 0);  // lowered towards simpler choices
  EXPECT_EQ(small[1].kind, 0);
}

TEST(Campaign, DeterministicForASeed) {
  CampaignOptions o;
  o.seed = 9;
  o.max_operators = test_scale::kSanitized ? 600 : 2000;
  const auto a = run_campaign(o), b = run_campaign(o);
  EXPECT_EQ(a.operators, b.operators);
  EXPECT_EQ(a.sequences, b.sequences);
  EXPECT_EQ(a.failures, 0u);
  EXPECT_GE(a.operators, o.max_operators);
}

}  // namespace
}  // namespace topofuzz::gen
