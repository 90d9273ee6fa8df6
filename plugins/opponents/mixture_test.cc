// The `mixture` policy through scenarios, the game loop and evaluate(): its draws follow
// its weights, do not depend on --jobs, a one-member mixture plays exactly its member, and
// every bad block is one line naming the file position.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "advat/config.h"
#include "advat/csv.h"
#include "advat/error.h"
#include "advat/evaluate.h"
#include "advat/rng.h"
#include "csv_docs.h"

namespace advat::opponents {
namespace {
namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  fs::path d =
      fs::temp_directory_path() / ("advat_mixture_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A gridworld scenario file with the given target block; returns its path.
std::string write_scenario(const fs::path& dir, const std::string& name,
                           const std::string& target_block,
                           const std::string& tracker_block = "{policy: oracle}") {
  const fs::path p = dir / (name + ".yaml");
  std::ofstream(p) << "world: {name: gridworld, map: block}\n"
                      "reward: {name: pzr}\n"
                      "tracker: "
                   << tracker_block << "\ntarget: " << target_block
                   << "\nepisode: {max_steps: 40}\n";
  return p.string();
}

const std::string kThree =
    "{policy: mixture, weights: [1, 2, 5], members: [{policy: random}, {policy: rambler}, "
    "{policy: navigator}]}";

// Pearson's chi-square of counts against probabilities.
double chi_square(const std::vector<double>& counts, const std::vector<double>& p) {
  double n = 0, chi = 0;
  for (double c : counts) n += c;
  for (size_t i = 0; i < counts.size(); ++i)
    chi += (counts[i] - n * p[i]) * (counts[i] - n * p[i]) / (n * p[i]);
  return chi;
}

TEST(Mixture, DrawsFollowTheWeights) {
  auto dir = temp_dir("weights");
  Scenario s = load_scenario(write_scenario(dir, "mix", kThree));
  auto match = make_match(s);
  std::vector<double> counts(3, 0);
  const std::map<std::string, size_t> member = {
      {"0:random", 0}, {"1:rambler", 1}, {"2:navigator", 2}};
  for (uint64_t i = 0; i < 10000; ++i) {
    match->reset(derive_seed(11, i));
    counts[member.at(match->policy(Role::kTarget).played())] += 1;
  }
  // 2 degrees of freedom: P(chi2 > 13.8) = 0.001 for the right weights.
  const double kThreshold = 13.8;
  EXPECT_LT(chi_square(counts, {1 / 8., 2 / 8., 5 / 8.}), kThreshold)
      << counts[0] << " " << counts[1] << " " << counts[2];
  // The test's power: near-miss weightings fail it.
  EXPECT_GT(chi_square(counts, {1 / 3., 1 / 3., 1 / 3.}), kThreshold);
  EXPECT_GT(chi_square(counts, {1 / 8., 5 / 8., 2 / 8.}), kThreshold);
  EXPECT_GT(chi_square(counts, {0.14, 0.24, 0.62}), kThreshold);
  fs::remove_all(dir);
}

TEST(Mixture, ZeroWeightMembersNeverPlay) {
  auto dir = temp_dir("zero");
  Scenario s = load_scenario(write_scenario(
      dir, "mix",
      "{policy: mixture, weights: [0, 3, 0], members: [{policy: random}, {policy: rambler}, "
      "{policy: navigator}]}"));
  auto match = make_match(s);
  for (uint64_t i = 0; i < 500; ++i) {
    match->reset(derive_seed(3, i));
    ASSERT_EQ(match->policy(Role::kTarget).played(), "1:rambler");
  }
  fs::remove_all(dir);
}

std::vector<std::vector<std::string>> eval_rows(const std::vector<Scenario>& scenarios,
                                                const fs::path& out, int jobs, int episodes = 30) {
  EvaluateOptions o;
  o.jobs = jobs;
  evaluate(scenarios, episodes, 5, out.string(), o);
  return read_csv((out / "eval.csv").string());
}

std::vector<std::string> column(const std::vector<std::vector<std::string>>& rows,
                                const std::string& name) {
  const auto it = std::find(rows[0].begin(), rows[0].end(), name);
  EXPECT_NE(it, rows[0].end()) << name;
  std::vector<std::string> out;
  for (size_t r = 1; r < rows.size() && it != rows[0].end(); ++r)
    out.push_back(rows[r][it - rows[0].begin()]);
  return out;
}

TEST(Mixture, EvalCsvNamesTheMemberOfEachEpisodeWhateverTheJobs) {
  auto dir = temp_dir("jobs");
  const std::vector<Scenario> scenarios = {
      load_scenario(write_scenario(dir, "a", kThree)),
      load_scenario(write_scenario(
          dir, "b", "{policy: rambler}",
          "{policy: mixture, label: mixed, weights: [1, 1], members: [{policy: oracle}, "
          "{policy: mixture, weights: [1, 1], members: [{policy: random}, {policy: rambler}]}]}")),
  };
  const auto one = eval_rows(scenarios, dir / "j1", 1), two = eval_rows(scenarios, dir / "j2", 2);
  EXPECT_EQ(one, two);
  advat::testing::expect_documented_header("eval.csv", one[0]);
  const auto target = column(one, "target_member"), tracker = column(one, "tracker_member");
  const auto labels = column(one, "tracker");
  std::map<std::string, int> seen;
  for (size_t i = 0; i < target.size(); ++i) {
    ++seen[target[i]];
    ++seen[tracker[i]];
  }
  for (const char* m :
       {"0:random", "1:rambler", "2:navigator", "0:oracle", "1/0:random", "1/1:rambler", ""})
    EXPECT_GT(seen[m], 0) << m;
  EXPECT_EQ(seen.size(), 7u);
  // Non-mixtures leave the column empty; the mixture's label names it in the tracker column.
  for (size_t i = 0; i < 30; ++i) EXPECT_EQ(tracker[i], "") << i;
  for (size_t i = 30; i < 60; ++i) {
    EXPECT_EQ(target[i], "") << i;
    EXPECT_EQ(labels[i], "mixed") << i;
  }
  fs::remove_all(dir);
}

TEST(Mixture, OfOneMemberPlaysExactlyThatMember) {
  auto dir = temp_dir("one");
  const auto alone = eval_rows(
      {load_scenario(write_scenario(dir, "alone", "{policy: rambler}", "{policy: navigator}"))},
      dir / "alone", 1, 40);
  const auto mixed = eval_rows(
      {load_scenario(write_scenario(
          dir, "mixed", "{policy: mixture, weights: [0.3], members: [{policy: rambler}]}",
          "{policy: mixture, weights: [2], members: [{policy: mixture, weights: [1], members: "
          "[{policy: navigator}]}]}"))},
      dir / "mixed", 1, 40);
  for (const char* c : {"ar", "el", "terminated", "target_return", "penalty"})
    EXPECT_EQ(column(alone, c), column(mixed, c)) << c;
  EXPECT_EQ(column(mixed, "target_member"), std::vector<std::string>(40, "0:rambler"));
  EXPECT_EQ(column(mixed, "tracker_member"), std::vector<std::string>(40, "0/0:navigator"));
  fs::remove_all(dir);
}

// The message of the error load_scenario throws.
std::string load_error(const std::string& path, const std::vector<std::string>& overrides = {}) {
  try {
    load_scenario(path, overrides);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Mixture, BadBlocksAreOneLineAtTheirFilePosition) {
  auto dir = temp_dir("bad");
  struct Case {
    std::string block, where, fragment;
  };
  const std::vector<Case> cases = {
      {"{policy: mixture, weights: [1], members: [{policy: oracle}]}",
       ":4:", "target.members.0: policy 'oracle' cannot play the target"},
      {"{policy: mixture, weights: [1, 1], members: [{policy: rambler}, {policy: oracle}]}",
       ":4:", "target.members.1: policy 'oracle' cannot play the target"},
      {"{policy: mixture, weights: [1, 2], members: [{policy: rambler}]}",
       ":4:", "weights has 2 number(s) for 1 member(s)"},
      {"{policy: mixture, weights: [0, 0], members: [{policy: rambler}, {policy: still}]}",
       ":4:", "weights sum to 0"},
      {"{policy: mixture, weights: [1, -1], members: [{policy: rambler}, {policy: still}]}",
       ":4:", "must be a list of numbers in [0,"},
      {"{policy: mixture, weights: [], members: []}", ":4:", "non-empty list of policy blocks"},
      {"{policy: mixture, weights: [1]}", ":4:", "needs 'members:'"},
      {"{policy: mixture, weight: [1], members: [{policy: rambler}]}",
       ":4:", "unknown key 'weight'"},
      {"{policy: mixture, weights: [1], members: [{policy: rambler, hold: 3}]}",
       ":4:", "unknown key 'hold' in target.members.0 policy 'rambler'"},
      {"{policy: rambler, members: [{policy: rambler}]}", ":4:", "unknown key 'members'"},
      {"{policy: mixture, weights: [1], members: [{policy: ramblr}]}",
       ":4:", "unknown policy 'ramblr'"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.block);
    const std::string path = write_scenario(dir, "bad", c.block);
    const std::string msg = load_error(path);
    EXPECT_EQ(msg.rfind(path + c.where, 0), 0u) << c.block << " -> " << msg;
    EXPECT_NE(msg.find(c.fragment), std::string::npos) << c.block << " -> " << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
  // Set from the command line: an override's own error names it.
  const std::string ok = write_scenario(dir, "ok", "{policy: rambler}");
  std::string msg = load_error(
      ok, {"target.policy=mixture", "target.members=[{policy: rambler}]", "target.weights=[1, x]"});
  EXPECT_EQ(msg.rfind("command line 'target.weights=[1, x]': ", 0), 0u) << msg;
  msg = load_error(
      ok, {"target.policy=mixture", "target.members=[{policy: oracle}]", "target.weights=[1]"});
  EXPECT_EQ(msg.rfind("command line 'target.members=", 0), 0u) << msg;
  EXPECT_NE(msg.find("target.members.0: policy 'oracle' cannot play the target"), std::string::npos)
      << msg;
  fs::remove_all(dir);
}

TEST(Mixture, ResolvedYamlLoadsBackToTheSameScenario) {
  auto dir = temp_dir("resolved");
  Scenario s = load_scenario(write_scenario(dir, "mix", kThree));
  write_resolved(s, (dir / "resolved.yaml").string());
  Scenario again = load_scenario((dir / "resolved.yaml").string());
  EXPECT_EQ(to_yaml_string(again), to_yaml_string(s));
  ASSERT_EQ(again.agent.target.members.size(), 3u);
  EXPECT_EQ(again.agent.target.members[2].name, "navigator");
  EXPECT_EQ(again.agent.target.params.get_numbers("weights"), (std::vector<double>{1, 2, 5}));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace advat::opponents
