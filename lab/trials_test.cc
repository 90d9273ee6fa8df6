// The sweep rules a cluster run depends on: which trials a config expands to, in which
// order and under which names, and which process trains which of them.
#include "advat/lab/trials.h"

#include <gtest/gtest.h>

#include "advat/config.h"
#include "advat/error.h"
#include "advat/lab/report.h"

namespace advat::lab {
namespace {

SweepSpec sweep_of(const std::string& yaml) {
  const ConfigDoc doc = ConfigDoc::load_string(yaml, "exp.yaml");
  return parse_sweep(doc, doc.root());
}

std::vector<std::string> names(const std::vector<Trial>& trials) {
  std::vector<std::string> n;
  for (const auto& t : trials) n.push_back(t.name);
  return n;
}

// Found by tests/fuzz/config_fuzz (corpus/config/crash_sweep_scalar_root): a config whose
// top level is a scalar made root["seeds"] throw YAML::BadSubscript past every catch.
TEST(Trials, AScalarConfigIsRefusedNotACrash) {
  const ConfigDoc doc = ConfigDoc::load_string("just some text\nover two lines\n", "exp.yaml");
  for (int which = 0; which < 2; ++which) {
    try {
      if (which == 0) parse_sweep(doc, doc.root());
      if (which == 1) parse_statistics(doc, doc.root());
      ADD_FAILURE() << "no error";
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()), "exp.yaml:1:1: an experiment config must be a map");
    }
  }
}

TEST(Trials, WithoutSeedsOrGridEveryRunIsOneTrialNamedAfterIt) {
  const auto trials = expand_trials({{"a", "a.yaml", {"x.y=1"}}, {"b", "b.yaml", {}}}, {}, "out");
  EXPECT_EQ(names(trials), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(trials[0].arm, "a");
  EXPECT_FALSE(trials[0].seed.has_value());
  EXPECT_EQ(trials[0].overrides, std::vector<std::string>{"x.y=1"});
  EXPECT_EQ(trials[1].dir, "out/b");
  EXPECT_EQ(trials[1].run_index, 1u);
}

TEST(Trials, SeedsCountFromOneAndAListIsTakenAsGiven) {
  EXPECT_EQ(sweep_of("seeds: 3\n").seeds, (std::vector<uint64_t>{1, 2, 3}));
  EXPECT_EQ(sweep_of("seeds: [7, 0, 4]\n").seeds, (std::vector<uint64_t>{7, 0, 4}));
  EXPECT_THROW(sweep_of("seeds: 0\n"), Error);
  EXPECT_THROW(sweep_of("seeds: [1, 1]\n"), Error);
  EXPECT_THROW(sweep_of("seeds: [a]\n"), Error);
  EXPECT_THROW(sweep_of("seeds: 2\ngrid: {learner.seed: [1, 2]}\n"), Error);
  EXPECT_THROW(sweep_of("grid: {mu: [1]}\n"), Error);  // not an override path
}

TEST(Trials, GridIsCartesianFirstAxisSlowestThenSeeds) {
  const SweepSpec s = sweep_of("seeds: [1, 2]\ngrid:\n  reward.mu: [0, 1]\n  learner.lr: [a, b]\n");
  const auto trials = expand_trials({{"r", "r.yaml", {"base=1"}}}, s, "out");
  ASSERT_EQ(trials.size(), 8u);
  EXPECT_EQ(trials[0].arm, "r@reward.mu=0,learner.lr=a");
  EXPECT_EQ(trials[2].arm, "r@reward.mu=0,learner.lr=b");
  EXPECT_EQ(trials[4].arm, "r@reward.mu=1,learner.lr=a");
  EXPECT_EQ(trials[1].name, "r@reward.mu=0,learner.lr=a/seed2");
  EXPECT_EQ(*trials[1].seed, 2u);
  // The run's overrides, then the grid point's, then the seed.
  EXPECT_EQ(trials[7].overrides,
            (std::vector<std::string>{"base=1", "reward.mu=1", "learner.lr=b", "learner.seed=2"}));
  EXPECT_EQ(arm_names(trials),
            (std::vector<std::string>{"r@reward.mu=0,learner.lr=a", "r@reward.mu=0,learner.lr=b",
                                      "r@reward.mu=1,learner.lr=a", "r@reward.mu=1,learner.lr=b"}));
}

TEST(Trials, AnArmNameIsOneDirectoryLevel) {
  const SweepSpec s = sweep_of("grid:\n  opponent.path: [a/b c]\n");
  const auto trials = expand_trials({{"r", "r.yaml", {}}}, s, "out");
  EXPECT_EQ(trials[0].arm, "r@opponent.path=a/b c");
  EXPECT_EQ(trials[0].name, "r@opponent.path=a_b_c");
}

TEST(Trials, SiblingIsTheOtherRunAtTheSameGridPointAndSeed) {
  const SweepSpec s = sweep_of("seeds: 2\ngrid: {reward.mu: [0, 1]}\n");
  const auto trials = expand_trials({{"a", "a.yaml", {}}, {"b", "b.yaml", {}}}, s, "out");
  const Trial& t = trials[3];  // a@reward.mu=1, seed 2
  const Trial& sib = sibling_trial(trials, t, 1);
  EXPECT_EQ(sib.name, "b@reward.mu=1/seed2");
  EXPECT_THROW(sibling_trial(trials, t, 2), Error);
}

TEST(Shares, ShardKofNTakesEveryNthTrialFromTheKth) {
  const Share s = parse_shard("2/3");
  EXPECT_EQ(s.index, 1);
  EXPECT_EQ(s.count, 3);
  EXPECT_EQ(s.source, "--shard");
  const auto trials = expand_trials({{"r", "r.yaml", {}}}, sweep_of("seeds: 7\n"), "out");
  std::vector<std::string> mine;
  for (const Trial* t : owned_trials(trials, s)) mine.push_back(t->name);
  EXPECT_EQ(mine, (std::vector<std::string>{"r/seed2", "r/seed5"}));
  // Every trial in exactly one share.
  size_t total = 0;
  for (int k = 1; k <= 3; ++k)
    total += owned_trials(trials, parse_shard(std::to_string(k) + "/3")).size();
  EXPECT_EQ(total, trials.size());
}

TEST(Shares, ShardRefusesAnythingButKofN) {
  for (const char* bad : {"0/4", "5/4", "4", "a/b", "2/4x", "/4", "2/", "-1/4", "1/0"})
    EXPECT_THROW(parse_shard(bad), Error) << bad;
  try {
    parse_shard("5/4");
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "--shard '5/4': expected K/N with 1 <= K <= N, e.g. --shard 2/4");
  }
}

TEST(Shares, SlurmTaskCountsFromTheArraysFirstId) {
  EXPECT_EQ(slurm_share(nullptr, nullptr, nullptr).source, "");
  EXPECT_EQ(slurm_share("3", nullptr, nullptr).source, "");
  const Share s = slurm_share("5", "4", "3");
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 4);
  EXPECT_EQ(s.source, "Slurm array");
  EXPECT_EQ(slurm_share("1", "2", nullptr).index, 1);
  EXPECT_THROW(slurm_share("4", "4", nullptr), Error);  // --array=0-3 has no task 4
  EXPECT_THROW(slurm_share("2", "4", "3"), Error);
}

TEST(Shares, MpiRankIsItsShare) {
  const Share s = mpi_share(1, 4);
  EXPECT_EQ(s.index, 1);
  EXPECT_EQ(s.count, 4);
  EXPECT_EQ(s.source, "MPI");
}

}  // namespace
}  // namespace advat::lab
