// The `code` profile against the authors' reference 2D world: the same statistics of the
// scripted targets, the starts and a random tracker, measured on the reference code run as
// is (300-1000 episodes per setting), must come out of advat within sampling error. And each
// of the profile's five rules must matter: switched back to the paper's behaviour alone, at
// least one statistic leaves its tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "advat/config.h"
#include "advat/match.h"

namespace advat::opponents {
namespace {

// A ratio of sums over independent units (episodes) with its standard error by the delta
// method, so rates per move and means per episode share one estimator.
class RatioStat {
 public:
  void add(double num, double den = 1.0) {
    num_.push_back(num);
    den_.push_back(den);
  }
  double value() const {
    double n = 0, d = 0;
    for (size_t i = 0; i < num_.size(); ++i) n += num_[i], d += den_[i];
    return d > 0 ? n / d : 0.0;
  }
  double se() const {
    const size_t k = num_.size();
    if (k < 2) return 0.0;
    const double r = value();
    double ss = 0, d = 0;
    for (size_t i = 0; i < k; ++i) {
      ss += (num_[i] - r * den_[i]) * (num_[i] - r * den_[i]);
      d += den_[i];
    }
    return std::sqrt(ss * double(k) / double(k - 1)) / d;
  }
  size_t units() const { return num_.size(); }

 private:
  std::vector<double> num_, den_;
};

using Stats = std::map<std::string, RatioStat>;

constexpr int kWalkSteps = 100;
constexpr float kCodeSharedCell = 6;  // tracker 2 + target 4: the target is visible

// The target's walk over kWalkSteps steps with nothing ending the episode: how often it
// moves, how far it gets, how its direction changes from one move to the next.
void measure_walks(const std::string& scenario, std::vector<std::string> overrides, int walks,
                   Stats& out) {
  overrides.insert(overrides.end(), {"tracker.policy=random", "episode.lost_distance=1e9",
                                     "episode.max_steps=" + std::to_string(kWalkSteps)});
  auto m = make_match(load_scenario(scenario, overrides));
  for (int w = 0; w < walks; ++w) {
    m->reset(uint64_t(5000 + w));
    const Pose start = m->last().pose.target;
    Pose prev = start;
    int moves = 0, pairs = 0, reversals = 0, turns = 0, runs = 0;
    int last_dx = 0, last_dy = 0;
    while (!m->done()) {
      const Transition& tr = m->step();
      const Pose p = tr.pose.target;
      const int dx = int(std::lround(p.x - prev.x)), dy = int(std::lround(p.y - prev.y));
      prev = p;
      if (tr.t + 1 == 50) out["displacement_50"].add(std::hypot(p.x - start.x, p.y - start.y));
      if (dx == 0 && dy == 0) continue;
      ++moves;
      if (moves > 1) {
        ++pairs;
        // A turn is any change of direction, a reversal included (the table's reading:
        // its reversal and turn rates keep the 1 : 3 ratio of uniformly random moves).
        reversals += dx == -last_dx && dy == -last_dy;
        turns += dx != last_dx || dy != last_dy;
      }
      if (moves == 1 || dx != last_dx || dy != last_dy) ++runs;
      last_dx = dx, last_dy = dy;
    }
    out["displacement_100"].add(std::hypot(prev.x - start.x, prev.y - start.y));
    out["move_fraction"].add(moves, kWalkSteps);
    out["reversal_rate"].add(reversals, pairs);
    out["turn_rate"].add(turns, pairs);
    out["straight_run"].add(moves, runs);
  }
}

// Episodes of the scenario against a random tracker: starts, AR, EL, the tracker's view of a
// shared cell, and how many far steps in a row end an episode.
void measure_episodes(const std::string& scenario, std::vector<std::string> overrides, int episodes,
                      Stats& out) {
  overrides.push_back("tracker.policy=random");
  const Scenario s = load_scenario(scenario, overrides);
  auto m = make_match(s);
  const int side = int(s.world.params.get_int("view")), centre = (side / 2) * side + side / 2;
  const double far = s.episode.params.get_double("lost_distance");
  for (int e = 0; e < episodes; ++e) {
    m->reset(uint64_t(9000 + e));
    out["start_distance"].add(m->last().relation.rho);
    out["colocated_start"].add(m->last().relation.rho == 0 ? 1 : 0);
    int shared = 0, seen = 0, far_run = 0;
    for (bool first = true; first || !m->done(); first = false) {
      if (!first) {
        const Transition& tr = m->step();
        far_run = tr.relation.rho > far ? far_run + 1 : 0;
      }
      if (m->world().relation().rho == 0) {
        ++shared;
        seen += m->observation(Role::kTracker)[centre] == kCodeSharedCell;
      }
    }
    out["target_seen_on_shared_cell"].add(seen, shared);
    if (m->stats().terminated) out["far_steps_at_loss"].add(far_run);
    out["random_tracker_ar"].add(m->stats().tracker_return);
    out["random_tracker_el"].add(m->stats().length);
  }
}

// The statistics, in the order of the reference rows below.
const std::vector<std::string> kStatistics = {"random_tracker_ar",
                                              "random_tracker_el",
                                              "move_fraction",
                                              "displacement_50",
                                              "displacement_100",
                                              "reversal_rate",
                                              "turn_rate",
                                              "straight_run",
                                              "start_distance",
                                              "colocated_start",
                                              "target_seen_on_shared_cell",
                                              "far_steps_at_loss"};

struct Setting {
  const char* scenario;
  std::vector<double> reference;  // the reference code's value of each of kStatistics
};

// Each setting's statistics (kStatistics order) measured on the reference code run as is,
// rounded to two digits; the last two values are rules of its code that no sampling blurs
// (its tracker's own code overwrites a shared cell; an episode ends when `C_far > 10`).
const std::vector<Setting>& settings() {
  static const std::vector<Setting> s = {
      {"scenarios/grid_block_ram.yaml",
       {-17.3, 42.3, .79, 9.1, 12.0, .18, .48, 2.1, .85, .26, 0, 11}},
      {"scenarios/grid_block_nav.yaml",
       {-11.8, 17.4, 1.0, 33.9, 43.2, .007, .45, 2.2, .81, .31, 0, 11}},
      {"scenarios/grid_maze_ram.yaml",
       {-16.9, 42.9, .86, 9.5, 13.7, .17, .45, 2.2, .82, .28, 0, 11}},
      {"scenarios/grid_maze_nav.yaml",
       {-12.0, 17.8, 1.0, 34.4, 42.4, .007, .39, 2.6, .82, .29, 0, 11}},
  };
  return s;
}

constexpr int kWalks = 300, kEpisodes = 1500;
// The reference column rests on at least this many episodes per setting.
constexpr double kReferenceUnits = 300;
// Four standard errors of the difference of two independent estimates: a correct profile
// fails about once in 15000 statistics, while each reverted rule moves some statistic by 6 or
// more of these tolerances (Ram's turn rate 15, Nav's 10, the start distance 6) or breaks one
// of the exact rules (the view of a shared cell, the far streak that ends an episode).
constexpr double kTolerance = 4;
// The references are rounded to two digits: off by up to half their last digit.
double rounding(double ref) { return std::fabs(ref) >= 10 ? 0.05 : 0.005; }

Stats measure(const Setting& s, const std::vector<std::string>& overrides) {
  std::vector<std::string> ov = {"profile=code"};
  ov.insert(ov.end(), overrides.begin(), overrides.end());
  Stats st;
  measure_walks(s.scenario, ov, kWalks, st);
  measure_episodes(s.scenario, ov, kEpisodes, st);
  return st;
}

// The statistics outside their tolerance, one line each; printed so a run shows the table.
std::vector<std::string> misses(const Setting& s, const Stats& st, const std::string& label) {
  std::vector<std::string> out;
  std::cout << label << " " << s.scenario << "\n";
  for (size_t i = 0; i < kStatistics.size(); ++i) {
    const std::string& name = kStatistics[i];
    const double ref = s.reference.at(i);
    const RatioStat& r = st.at(name);
    // The reference's own sampling error, taken as ours scaled to its fewer episodes.
    const double se = r.se() * std::sqrt(1.0 + double(r.units()) / kReferenceUnits);
    const double tol = kTolerance * se + rounding(ref);
    const bool ok = std::fabs(r.value() - ref) <= tol;
    std::cout << "  " << name << ": " << r.value() << " (reference " << ref << ", tolerance " << tol
              << ")" << (ok ? "" : "  <-- out") << "\n";
    if (!ok) out.push_back(name);
  }
  return out;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

TEST(Fidelity, CodeProfileMatchesTheReferenceCode) {
  for (const Setting& s : settings()) {
    const std::vector<std::string> out = misses(s, measure(s, {}), "code profile");
    EXPECT_TRUE(out.empty()) << s.scenario << ": " << joined(out);
  }
}

struct Reverted {
  const char* rule;
  std::vector<std::string> overrides;  // the paper's behaviour for that rule alone
  const char* scenario;                // a setting the rule acts in
};

void PrintTo(const Reverted& r, std::ostream* os) { *os << r.rule; }

class FidelityReverted : public ::testing::TestWithParam<Reverted> {};

TEST_P(FidelityReverted, SomeStatisticLeavesItsTolerance) {
  const Reverted& r = GetParam();
  for (const Setting& s : settings()) {
    if (std::string(s.scenario) != r.scenario) continue;
    const std::vector<std::string> out = misses(s, measure(s, r.overrides), r.rule);
    EXPECT_FALSE(out.empty()) << "with the paper's " << r.rule
                              << " the code profile still matches the reference";
    return;
  }
  FAIL() << "no setting " << r.scenario;
}

INSTANTIATE_TEST_SUITE_P(
    EachRule, FidelityReverted,
    ::testing::Values(
        Reverted{
            "ram_plan",
            {"target.sequence_prob=0", "target.hold_overlap=false", "target.first_sequence=false"},
            "scenarios/grid_block_ram.yaml"},
        Reverted{"shared_cell_view", {"world.shared_cell=sum"}, "scenarios/grid_block_ram.yaml"},
        Reverted{"nav_heuristic", {"target.heuristic=manhattan"}, "scenarios/grid_block_nav.yaml"},
        Reverted{"start", {"world.start=paper"}, "scenarios/grid_block_ram.yaml"},
        Reverted{"lost_steps", {"episode.lost_steps=10"}, "scenarios/grid_block_nav.yaml"}),
    [](const ::testing::TestParamInfo<Reverted>& i) { return std::string(i.param.rule); });

}  // namespace
}  // namespace advat::opponents
