// The in-process campaign's pieces: decoding is always valid, the shrinker finds minimal
// failing subsequences, the campaign is deterministic for a seed.
#include <gtest/gtest.h>

#include <random>

#include "topofuzz/fuzz/campaign.hpp"

namespace topofuzz::gen {
namespace {

std::vector<Choice> random_choices(std::uint64_t seed, std::size_t n) {
  std::mt19937_64 rng(seed);
  std::vector<Choice> c(n);
  for (auto& x : c) {
    const auto r = rng();
    x = Choice{static_cast<std::uint8_t>(r), static_cast<std::uint16_t>(r >> 8), static_cast<std::uint8_t>(r >> 24),
               static_cast<std::uint8_t>(r >> 32), static_cast<std::uint16_t>(r >> 40), static_cast<std::uint8_t>(r >> 56)};
  }
  return c;
}

TEST(Campaign, EveryChoiceListRunsCleanOnTheKernel) {
  const CampaignOptions o;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const auto c = random_choices(seed, 300);
    const auto f = run_choices(c, o);
    EXPECT_FALSE(f.has_value()) << (f ? f->oracle + ": " + f->message : "");
    EXPECT_EQ(decode_all(c, o).size(), c.size());
  }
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
  o.max_operators = 2000;
  const auto a = run_campaign(o), b = run_campaign(o);
  EXPECT_EQ(a.operators, b.operators);
  EXPECT_EQ(a.sequences, b.sequences);
  EXPECT_EQ(a.failures, 0u);
  EXPECT_GE(a.operators, 2000u);
}

}  // namespace
}  // namespace topofuzz::gen
