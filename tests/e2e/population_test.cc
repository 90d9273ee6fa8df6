// Snapshots of a training run (learner.snapshot_every), learned targets playing from them,
// eval.csv's target_return and penalty columns, and `advat population` on a tiny AD-VAT run.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "advat/csv.h"
#include "csv_docs.h"
#include "e2e_support.h"

namespace {
namespace fs = std::filesystem;
using namespace advat::e2e;

// Runs advat (a shell fragment of arguments) from the source root.
Result advat(const std::string& args) { return run_advat(args, scratch()); }
using advat::read_csv;


void expect_user_error(const Result& r, const std::vector<std::string>& fragments) {
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  for (const auto& f : fragments) EXPECT_NE(r.err.find(f), std::string::npos) << r.err;
}

// A checkpoint's parts (layout in plugins/a3c/checkpoint.h): the YAML header without its
// wall_seconds line (the only field that depends on timing), and the weight blobs.
std::pair<std::string, std::string> checkpoint_parts(const fs::path& p) {
  const std::string data = slurp(p);
  EXPECT_EQ(data.compare(0, 8, "ADVATCKP"), 0) << p;
  uint64_t header_size = 0;
  std::memcpy(&header_size, data.data() + 12, sizeof header_size);
  std::string header = data.substr(20, header_size), kept;
  std::istringstream lines(header);
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("wall_seconds:", 0) != 0) kept += line + "\n";
  return {kept, data.substr(20 + header_size, data.size() - 20 - header_size - 8)};
}

std::vector<std::string> snapshot_names(const fs::path& run) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(run / "snapshots"))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// One tiny AD-VAT run for the whole file: 100 updates, then resumed to 200; a snapshot every
// 50, a validation every 100 (both at 100 and 200).
const fs::path& advat_run() {
  static const fs::path run = [] {
    const fs::path r = scratch() / "advat_run";
    const std::string common =
        " --workers 1 learner.snapshot_every=50 validation.episodes=2 validation.every=100 "
        "test.episodes=1";
    Result a = advat("train configs/quick_2d.yaml --budget 100" + common + " --out " + r.string());
    EXPECT_EQ(a.code, 0) << a.err;
    fs::copy_file(r / "last.ckpt", scratch() / "last_at_100.ckpt");
    fs::copy_file(r / "snapshots" / "u0000000050.ckpt", scratch() / "snap_50_before.ckpt");
    Result b = advat("train --resume " + r.string() + " --budget 200" + common);
    EXPECT_EQ(b.code, 0) << b.err;
    return r;
  }();
  return run;
}

TEST(Snapshots, WrittenAtEveryNthUpdateAndKeptByResume) {
  const fs::path& run = advat_run();
  EXPECT_EQ(snapshot_names(run),
            (std::vector<std::string>{"u0000000050.ckpt", "u0000000100.ckpt", "u0000000150.ckpt",
                                      "u0000000200.ckpt"}));
  // The resumed part did not rewrite what the first part had written.
  EXPECT_EQ(slurp(run / "snapshots" / "u0000000050.ckpt"),
            slurp(scratch() / "snap_50_before.ckpt"));
  // A snapshot at a validated update is that validation's last.ckpt (one worker).
  EXPECT_EQ(checkpoint_parts(run / "snapshots" / "u0000000100.ckpt"),
            checkpoint_parts(scratch() / "last_at_100.ckpt"));
  EXPECT_EQ(checkpoint_parts(run / "snapshots" / "u0000000200.ckpt"),
            checkpoint_parts(run / "last.ckpt"));
  const std::string header = checkpoint_parts(run / "snapshots" / "u0000000150.ckpt").first;
  EXPECT_NE(header.find("global_updates: 150"), std::string::npos) << header;
  EXPECT_NE(checkpoint_parts(run / "snapshots" / "u0000000050.ckpt").second,
            checkpoint_parts(run / "snapshots" / "u0000000150.ckpt").second)
      << "training changed nothing between updates 50 and 150";
  // --overwrite starts afresh: no snapshot of the old run survives.
  const fs::path again = scratch() / "overwritten";
  fs::create_directories(again);
  fs::copy(run, again, fs::copy_options::recursive);
  Result o = advat(
      "train configs/quick_2d.yaml --budget 2 --workers 1 validation.episodes=1 "
      "test.episodes=1 --overwrite --out " +
      again.string());
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_FALSE(fs::exists(again / "snapshots"));
}

TEST(Snapshots, PlayAsTrackerAndAsTarget) {
  const std::string snap = (advat_run() / "snapshots" / "u0000000150.ckpt").string();
  for (const std::string role : {"tracker", "target"}) {
    Result r = advat("eval scenarios/grid_block_nav.yaml episode.max_steps=30 --episodes 2 " +
                     role + ".checkpoint=" + snap + " --out " + (scratch() / role).string());
    ASSERT_EQ(r.code, 0) << r.err;
    const auto eval = read_csv((scratch() / role / "eval.csv").string());
    ASSERT_EQ(eval.size(), 3u);
    EXPECT_EQ(eval[1][role == "tracker" ? 3 : 4], "a3c");
  }
  // A run whose target is scripted has no target to play.
  const fs::path ram = scratch() / "ram_run";
  ASSERT_EQ(advat("train configs/ram_2d.yaml --budget 2 --workers 1 learner.snapshot_every=2 "
                  "validation.episodes=1 validation.every=2 --out " +
                  ram.string())
                .code,
            0);
  const std::string ram_snap = (ram / "snapshots" / "u0000000002.ckpt").string();
  expect_user_error(advat("eval scenarios/grid_block_nav.yaml --episodes 1 target.checkpoint=" +
                          ram_snap + " --out " + (scratch() / "bad").string()),
                    {ram_snap, "no trained target in this checkpoint (it holds: tracker)"});
}

// Columns by name, rows of eval.csv as maps.
std::vector<std::map<std::string, std::string>> table(const fs::path& p) {
  const auto rows = read_csv(p.string());
  std::vector<std::map<std::string, std::string>> out;
  for (size_t r = 1; r < rows.size(); ++r) {
    std::map<std::string, std::string> m;
    for (size_t c = 0; c < rows[0].size(); ++c) m[rows[0][c]] = rows[r][c];
    out.push_back(m);
  }
  return out;
}

TEST(EvalColumns, ZeroSumTargetReturnIsMinusArAndNoPenalty) {
  const fs::path out = scratch() / "zero_sum";
  ASSERT_EQ(advat("eval scenarios/grid_block_nav.yaml reward.name=zero_sum tracker.policy=random "
                  "--episodes 3 --out " +
                  out.string())
                .code,
            0);
  advat::testing::expect_documented_header("eval.csv", read_csv((out / "eval.csv").string())[0]);
  advat::testing::expect_documented_header("summary.csv",
                                           read_csv((out / "summary.csv").string())[0]);
  for (const auto& r : table(out / "eval.csv")) {
    EXPECT_EQ(std::stod(r.at("target_return")), -std::stod(r.at("ar")));
    EXPECT_EQ(r.at("penalty"), "0");
  }
  const auto s = table(out / "summary.csv").at(0);
  EXPECT_EQ(std::stod(s.at("target_return_mean")), -std::stod(s.at("ar_mean")));
  EXPECT_EQ(s.at("penalty_mean"), "0");
}

// PZR (2D defaults: A 1, zeta 2, rho_max 6, mu 1, nu 0): the penalty of an episode is the sum
// over its steps of max(rho - 6, 0), from the trace of the same episode, and the target's
// reward each step is clip(-r1 - that, -1, 1).
TEST(EvalColumns, PzrPenaltyIsTheSummedOutOfRangeDistance) {
  const fs::path ev = scratch() / "pzr_eval", tr = scratch() / "pzr_trace";
  ASSERT_EQ(advat("eval scenarios/grid_block_nav.yaml tracker.policy=random --episodes 4 --seed 5 "
                  "--out " +
                  ev.string())
                .code,
            0);
  ASSERT_EQ(advat("trace scenarios/grid_block_nav.yaml tracker.policy=random --seed 5 "
                  "--episode 3 --out " +
                  tr.string())
                .code,
            0);
  const auto episode = table(ev / "eval.csv").at(3);
  double penalty = 0, target_return = 0;
  for (const auto& s : table(tr / "steps.csv")) {
    const double pen = std::max(std::stod(s.at("rho")) - 6.0, 0.0);
    penalty += pen;
    target_return += std::stod(s.at("r_target"));
    EXPECT_NEAR(std::stod(s.at("r_target")),
                std::clamp(-std::stod(s.at("r_tracker")) - pen, -1.0, 1.0), 1e-12);
  }
  EXPECT_GT(penalty, 0) << "a random tracker loses the target, beyond rho_max";
  EXPECT_NEAR(std::stod(episode.at("penalty")), penalty, 1e-9);
  EXPECT_NEAR(std::stod(episode.at("target_return")), target_return, 1e-9);
}

TEST(Population, SnapshotMatrixNashOverTimeAndVerdict) {
  const fs::path& run = advat_run();
  const fs::path out = scratch() / "pop";
  Result r = advat("population " + run.string() + " --episodes 3 --jobs 2 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  const auto pay = read_csv((out / "payoff.csv").string());
  ASSERT_EQ(pay.size(), 1u + 4 * 4) << "every tracker snapshot x every target snapshot";
  EXPECT_EQ(pay[1][0], "u0000000050");
  EXPECT_EQ(pay[16][1], "u0000000200");
  EXPECT_EQ(read_csv((out / "crossplay.csv").string()).size(), 1u + 16 * 3);

  const auto nash = read_csv((out / "nash_over_time.csv").string());
  advat::testing::expect_documented_header("nash_over_time.csv", nash[0]);
  ASSERT_EQ(nash.size(), 1u + 2 * (1 + 2 + 3 + 4));
  std::map<std::pair<std::string, std::string>, double> mass;
  std::map<std::pair<std::string, std::string>, int> count;
  for (size_t i = 1; i < nash.size(); ++i) {
    mass[{nash[i][0], nash[i][1]}] += std::stod(nash[i][3]);
    ++count[{nash[i][0], nash[i][1]}];
    EXPECT_LE(std::stod(nash[i][5]), 1e-6) << "gap of k = " << nash[i][0];
  }
  for (int k = 1; k <= 4; ++k)
    for (const char* role : {"tracker", "target"}) {
      EXPECT_NEAR((mass[{std::to_string(k), role}]), 1.0, 1e-9) << k << " " << role;
      EXPECT_EQ((count[{std::to_string(k), role}]), k);
    }

  const auto cyc = read_csv((out / "cycling.csv").string());
  advat::testing::expect_documented_header("cycling.csv", cyc[0]);
  ASSERT_EQ(cyc.size(), 1u + 6);  // pairs j < i of 4 snapshots
  int cycling = 0;
  for (size_t i = 1; i < cyc.size(); ++i) {
    const double d = std::stod(cyc[i][4]), se = std::stod(cyc[i][5]);
    EXPECT_NEAR(d, std::stod(cyc[i][2]) - std::stod(cyc[i][3]), 1e-9);
    EXPECT_EQ(cyc[i][6], d < -2 * se ? "1" : "0");
    cycling += cyc[i][6] == "1";
  }
  const std::string last = r.out.substr(r.out.rfind('\n', r.out.size() - 2) + 1);
  const std::string expected = cycling ? "cycling: " + std::to_string(cycling) + " of 6 pairs"
                                       : "no cycling detected: 0 of 6 pairs";
  EXPECT_EQ(last.rfind(expected, 0), 0u) << last;
  EXPECT_TRUE(fs::exists(out / "population.png"));
  EXPECT_TRUE(fs::exists(out / "population.ipynb"));

  // Resumable: a second run replays no cell; --every 2 is a different population.
  Result again = advat("population " + run.string() + " --episodes 3 --out " + out.string());
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.out.find("16 done before"), std::string::npos) << again.out;
  // ... and overrides change the scenario the snapshots meet in.
  Result every = advat("population " + run.string() + " episode.max_steps=7 --episodes 2 " +
                       "--every 2 --out " + (scratch() / "pop2").string());
  ASSERT_EQ(every.code, 0) << every.err;
  EXPECT_EQ(read_csv((scratch() / "pop2" / "payoff.csv").string()).size(), 1u + 2 * 2);
  EXPECT_EQ(read_csv((scratch() / "pop2" / "payoff.csv").string())[3][0], "u0000000150");
  const auto short_eps = read_csv((scratch() / "pop2" / "crossplay.csv").string());
  const size_t el = size_t(std::find(short_eps[0].begin(), short_eps[0].end(), "el") -
                           short_eps[0].begin());
  ASSERT_LT(el, short_eps[0].size());
  for (size_t i = 1; i < short_eps.size(); ++i) EXPECT_LE(std::stoi(short_eps[i][el]), 7);
}

TEST(Population, BadInputsAreOneLineErrors) {
  expect_user_error(advat("population " + (scratch() / "ram_nothing").string()),
                    {"no snapshots/ folder", "learner.snapshot_every"});
  const fs::path one = scratch() / "one_snapshot";
  fs::create_directories(one / "snapshots");
  fs::copy_file(advat_run() / "snapshots" / "u0000000050.ckpt",
                one / "snapshots" / "u0000000050.ckpt");
  expect_user_error(advat("population " + one.string()), {"1 snapshot(s)", "at least 2"});
  expect_user_error(advat("population " + advat_run().string() + " --every 4"),
                    {"1 with --every 4", "at least 2"});
  expect_user_error(advat("population " + advat_run().string() + " " + one.string()),
                    {one.string(), "not a key.path=value override"});
  expect_user_error(advat("population " + advat_run().string() + " episode.max_step=7"),
                    {"max_step"});
}

}  // namespace
