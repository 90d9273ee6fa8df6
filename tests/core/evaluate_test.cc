// evaluate(): scenarios played on several threads give the files of one thread; a resumable
// evaluation reads back the scenarios it finished (and only while their inputs are the same),
// and a stop request ends it between episodes, every finished scenario kept.
#include "advat/evaluate.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "advat/csv.h"
#include "advat/learner.h"
#include "fakes.h"

namespace advat::testing {
namespace {
namespace fs = std::filesystem;

class Evaluate : public TempDirTest {
 protected:
  void TearDown() override {
    clear_training_stop();
    TempDirTest::TearDown();
  }
  // Two settings that differ in the target's action, so in their rows.
  std::vector<Scenario> scenarios() {
    const std::string path = write("s.yaml", fake_scenario_text() + "episode: {max_steps: 7}\n");
    return {load_scenario(path, {"target.action=0"}), load_scenario(path, {"target.action=1"})};
  }
  std::string out(const char* name) { return (dir_ / name).string(); }
};

TEST_F(Evaluate, SeveralJobsWriteTheFilesOfOne) {
  const auto s = scenarios();
  evaluate(s, 4, 3, out("one"), {.jobs = 1});
  evaluate(s, 4, 3, out("two"), {.jobs = 2});
  for (const char* f : {"eval.csv", "summary.csv"}) {
    SCOPED_TRACE(f);
    EXPECT_EQ(read_file(out("one") + "/" + f), read_file(out("two") + "/" + f));
  }
  const auto rows = read_csv(out("one") + "/eval.csv");
  ASSERT_EQ(rows.size(), 9u);
  EXPECT_NE(rows[1][7], rows[5][7]) << "the two settings should score differently";
}

// Rewrites one AR of a finished scenario's rows.
void edit_first_ar(const std::string& dir, const std::string& value) {
  const std::string file = dir + "/settings/0/episodes.csv";
  auto rows = read_csv(file);
  rows[1][7] = value;
  CsvWriter w(file, rows[0]);
  for (size_t r = 1; r < rows.size(); ++r) w.write(rows[r]);
}

TEST_F(Evaluate, ResumeReadsBackFinishedScenariosWhileTheirInputsAreTheSame) {
  const auto s = scenarios();
  const std::string dir = out("ev");
  evaluate(s, 2, 1, dir, {.resume = true});
  const std::string played = read_file(dir + "/eval.csv");

  // Read back, not played: an edit of its rows shows in the results.
  edit_first_ar(dir, "12345");
  auto results = evaluate(s, 2, 1, dir, {.resume = true});
  EXPECT_EQ(read_csv(dir + "/eval.csv")[1][7], "12345");
  EXPECT_GT(results[0].stats.ar.mean(), 1000);

  // Other inputs, or no resume: played again.
  std::ofstream(dir + "/settings/0/inputs.yaml") << "episodes: 2\n";
  evaluate(s, 2, 1, dir, {.resume = true});
  EXPECT_EQ(read_file(dir + "/eval.csv"), played);
  edit_first_ar(dir, "12345");
  evaluate(s, 2, 1, dir, {});
  EXPECT_EQ(read_file(dir + "/eval.csv"), played);
  edit_first_ar(dir, "12345");
  results = evaluate(s, 3, 1, dir, {.resume = true});  // more episodes
  EXPECT_EQ(read_csv(dir + "/eval.csv").size(), 7u);
  EXPECT_LT(results[0].stats.ar.mean(), 1000);
}

TEST_F(Evaluate, StopRequestEndsAResumableEvaluationAndKeepsFinishedScenarios) {
  const auto s = scenarios();
  const std::string dir = out("ev");
  evaluate(s, 2, 1, dir, {.resume = true});
  fs::remove(dir + "/settings/1/done");
  fs::remove(dir + "/eval.csv");

  request_training_stop();
  try {
    evaluate(s, 2, 1, dir, {.jobs = 2, .resume = true});
    ADD_FAILURE() << "a resumable evaluation went on after a stop request";
  } catch (const TrainingStopped& e) {
    EXPECT_NE(std::string(e.what()).find("1 of 2 settings done"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir + "/eval.csv"));
  EXPECT_TRUE(fs::exists(dir + "/settings/0/done"));
  EXPECT_FALSE(fs::exists(dir + "/settings/1/done"));
  // One that cannot resume plays to the end.
  EXPECT_EQ(evaluate(s, 2, 1, out("plain"), {}).size(), 2u);

  clear_training_stop();
  evaluate(s, 2, 1, dir, {.resume = true});
  EXPECT_EQ(read_file(dir + "/eval.csv"), read_file(out("plain") + "/eval.csv"));
}

}  // namespace
}  // namespace advat::testing
