#include "rewards/rewards.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "advat/error.h"
#include "advat/registry.h"

namespace advat::rewards {
namespace {

// Builds a registered reward with the defaults of `family` plus overrides.
std::unique_ptr<RewardShape> make_reward(
    const std::string& name, WorldFamily family = WorldFamily::kGrid2d,
    const std::vector<std::pair<std::string, ParamValue>>& overrides = {}) {
  const RewardEntry& e = Registry::global().rewards.get(name);
  ParamSpecs specs = e.params;
  WorldSpec ws;
  ws.family = family;
  if (e.adapt_defaults) e.adapt_defaults(ws, specs);
  Params p = Params::defaults(specs, "reward '" + name + "'");
  for (const auto& [k, v] : overrides) p.set(k, v);
  return e.make(p);
}

Relation rel(double rho, double theta = 0) { return {rho, theta, true}; }

bool declares(const ParamSpecs& specs, const std::string& name) {
  return std::any_of(specs.begin(), specs.end(),
                     [&](const ParamSpec& s) { return s.name == name; });
}

TEST(Pzr, Registered2dDefaultsAreTable2) {
  const RewardEntry& e = Registry::global().rewards.get("pzr");
  Params p = Params::defaults(e.params, "pzr");
  EXPECT_EQ(p.get_double("A"), 1.0);
  EXPECT_EQ(p.get_double("zeta"), 2.0);
  EXPECT_EQ(p.get_double("xi"), 0.0);
  EXPECT_EQ(p.get_double("mu"), 1.0);
  EXPECT_EQ(p.get_double("nu"), 0.0);
  EXPECT_EQ(p.get_double("rho_star"), 0.0);
  EXPECT_EQ(p.get_double("rho_max"), 6.0);
  EXPECT_EQ(p.get_double("theta_max"), 360.0);
  EXPECT_EQ(p.get_string("target_penalty"), "paper");
}

TEST(Pzr, Hand2dValuesInsideZeroSumZone) {
  auto r = make_reward("pzr");
  EXPECT_DOUBLE_EQ((*r)(rel(0)).tracker, 1.0);
  EXPECT_DOUBLE_EQ((*r)(rel(0)).target, -1.0);
  EXPECT_DOUBLE_EQ((*r)(rel(1.5)).tracker, 0.5);  // 1 - 2 * 1.5 / 6
  EXPECT_DOUBLE_EQ((*r)(rel(1.5)).target, -0.5);
  EXPECT_DOUBLE_EQ((*r)(rel(4.5, 120)).tracker, -0.5);  // xi = 0: theta does not matter
  EXPECT_DOUBLE_EQ((*r)(rel(4.5, 120)).target, 0.5);
  EXPECT_DOUBLE_EQ((*r)(rel(6)).tracker, -1.0);  // edge of the zone
  EXPECT_DOUBLE_EQ((*r)(rel(6)).target, 1.0);
}

TEST(Pzr, Hand2dValuesBeyondRhoMaxAndAtTheClip) {
  auto r = make_reward("pzr");
  // rho 7: r1 = 1 - 14/6 clips to -1; r2 = 1 - 1 * (7 - 6) = 0.
  EXPECT_DOUBLE_EQ((*r)(rel(7)).tracker, -1.0);
  EXPECT_DOUBLE_EQ((*r)(rel(7)).target, 0.0);
  EXPECT_DOUBLE_EQ((*r)(rel(7.5)).target, -0.5);
  EXPECT_DOUBLE_EQ((*r)(rel(8)).target, -1.0);
  EXPECT_DOUBLE_EQ((*r)(rel(10)).target, -1.0);  // 1 - 4 clips to -A
  EXPECT_DOUBLE_EQ((*r)(rel(50)).tracker, -1.0);
  EXPECT_DOUBLE_EQ(r->bound(), 1.0);
}

TEST(Pzr, NormalizedTargetPenalty2dIsReferenceCodeForm) {
  auto r =
      make_reward("pzr", WorldFamily::kGrid2d, {{"target_penalty", std::string("normalized")}});
  // r2 = max(-r1 - max(d - 6, 0) / 6, -1)
  EXPECT_DOUBLE_EQ((*r)(rel(3)).target, 0.0);
  EXPECT_DOUBLE_EQ((*r)(rel(7)).target, 1.0 - 1.0 / 6);
  EXPECT_DOUBLE_EQ((*r)(rel(10)).target, 1.0 - 4.0 / 6);
  EXPECT_DOUBLE_EQ((*r)(rel(18)).target, -1.0);  // 1 - 12/6 = -1
  EXPECT_DOUBLE_EQ((*r)(rel(30)).target, -1.0);  // clipped
}

TEST(Pzr, AdaptDefaultsGives3dColumn) {
  const RewardEntry& e = Registry::global().rewards.get("pzr");
  ParamSpecs specs = e.params;
  WorldSpec ws;
  ws.family = WorldFamily::kPhysics3d;
  ASSERT_TRUE(e.adapt_defaults);
  e.adapt_defaults(ws, specs);
  Params p = Params::defaults(specs, "pzr");
  EXPECT_EQ(p.get_double("A"), 1.0);
  EXPECT_EQ(p.get_double("zeta"), 2.0);
  EXPECT_EQ(p.get_double("xi"), 2.0);
  EXPECT_EQ(p.get_double("mu"), 2.0);
  EXPECT_EQ(p.get_double("nu"), 2.0);
  EXPECT_EQ(p.get_double("rho_star"), 2.5);
  EXPECT_EQ(p.get_double("rho_max"), 5.0);
  EXPECT_EQ(p.get_double("theta_star"), 0.0);
  EXPECT_EQ(p.get_double("theta_max"), 90.0);
  // Adapting back to 2D restores the 2D column.
  ws.family = WorldFamily::kGrid2d;
  e.adapt_defaults(ws, specs);
  EXPECT_EQ(Params::defaults(specs, "pzr").get_double("rho_max"), 6.0);
}

TEST(Pzr, Hand3dValues) {
  auto r = make_reward("pzr", WorldFamily::kPhysics3d);
  EXPECT_DOUBLE_EQ((*r)(rel(2.5, 0)).tracker, 1.0);
  EXPECT_DOUBLE_EQ((*r)(rel(2.5, 0)).target, -1.0);
  // r1 = 1 - 2 * 1 / 5 - 2 * 9 / 90 = 0.4, inside the sector: r2 = -r1.
  EXPECT_DOUBLE_EQ((*r)(rel(3.5, 9)).tracker, 0.4);
  EXPECT_DOUBLE_EQ((*r)(rel(3.5, 9)).target, -0.4);
  EXPECT_DOUBLE_EQ((*r)(rel(1.5, -9)).tracker, 0.4);  // symmetric in rho and theta
  // theta -54: r1 = 1 - 0.4 - 1.2 = -0.6; paper r2 = 0.6 - 2 * 9 clips to -1.
  EXPECT_DOUBLE_EQ((*r)(rel(3.5, -54)).tracker, -0.6);
  EXPECT_DOUBLE_EQ((*r)(rel(3.5, -54)).target, -1.0);
  // rho 5.5 (0.5 beyond rho_max): r1 = 1 - 2 * 3 / 5 = -0.2; r2 = 0.2 - 2 * 0.5 = -0.8.
  EXPECT_NEAR((*r)(rel(5.5, 0)).tracker, -0.2, 1e-12);
  EXPECT_NEAR((*r)(rel(5.5, 0)).target, -0.8, 1e-12);

  auto n =
      make_reward("pzr", WorldFamily::kPhysics3d, {{"target_penalty", std::string("normalized")}});
  // Normalized: the angle excess is divided by theta_max/2 = 45: 0.6 - 2 * 9 / 45 = 0.2.
  EXPECT_NEAR((*n)(rel(3.5, -54)).target, 0.2, 1e-12);
  // and the distance excess by rho_max: 0.2 - 2 * 0.5 / 5 = 0.
  EXPECT_NEAR((*n)(rel(5.5, 0)).target, 0.0, 1e-12);
}

TEST(Pzr, PenaltyIsEq6sTermBeforeTheClip) {
  auto r = make_reward("pzr");
  EXPECT_EQ(r->penalty(rel(3)), 0.0);  // inside the observable zone
  EXPECT_DOUBLE_EQ(r->penalty(rel(7.5)), 1.5);
  EXPECT_DOUBLE_EQ(r->penalty(rel(10)), 4.0);  // r2 clips at -A; the penalty does not
  // Where the clip does not bite, r2 = -r1 - penalty.
  EXPECT_DOUBLE_EQ((*r)(rel(7.5)).target, -(*r)(rel(7.5)).tracker - r->penalty(rel(7.5)));
  auto n =
      make_reward("pzr", WorldFamily::kGrid2d, {{"target_penalty", std::string("normalized")}});
  EXPECT_DOUBLE_EQ(n->penalty(rel(10)), 4.0 / 6);
  // 3D: mu 2 per unit beyond rho_max 5, nu 2 per degree beyond theta_max/2 = 45.
  auto d3 = make_reward("pzr", WorldFamily::kPhysics3d);
  EXPECT_NEAR(d3->penalty(rel(5.5, -54)), 2 * 0.5 + 2 * 9, 1e-12);
  auto z = make_reward("zero_sum");
  EXPECT_EQ(z->penalty(rel(50, 170)), 0.0);
}

TEST(Pzr, AngleErrorGoesTheShortWayRound) {
  auto r = make_reward("pzr", WorldFamily::kPhysics3d, {{"theta_star", 170.0}});
  // -170 is 20 deg from 170: r1 = 1 - 2 * 0 - 2 * 20 / 90.
  EXPECT_DOUBLE_EQ((*r)(rel(2.5, -170)).tracker, 1.0 - 40.0 / 90);
}

TEST(Pzr, ClipFollowsA) {
  auto r = make_reward("pzr", WorldFamily::kGrid2d, {{"A", 2.0}, {"mu", 0.1}});
  EXPECT_DOUBLE_EQ(r->bound(), 2.0);
  EXPECT_DOUBLE_EQ((*r)(rel(3)).tracker, 1.0);  // 2 - 2 * 3 / 6
  EXPECT_DOUBLE_EQ((*r)(rel(12)).tracker, -2.0);
  EXPECT_DOUBLE_EQ((*r)(rel(12)).target, 2.0 - 0.1 * 6);  // -r1 is the clipped r1's negation
  EXPECT_DOUBLE_EQ((*r)(rel(50)).target, -2.0);           // 2 - 4.4 clips to -A
}

TEST(Pzr, RejectsNonPositiveScales) {
  EXPECT_THROW(make_reward("pzr", WorldFamily::kGrid2d, {{"rho_max", 0.0}}), Error);
  EXPECT_THROW(make_reward("zero_sum", WorldFamily::kGrid2d, {{"theta_max", -1.0}}), Error);
}

// Grid of relations covering both zones, both families.
template <typename F>
void sweep(F&& f) {
  for (double rho = 0; rho <= 20; rho += 0.25) {
    for (double theta = -179.5; theta <= 180; theta += 4.5) f(rel(rho, theta));
  }
}

TEST(ZeroSum, IsExactlyZeroSumEverywhere) {
  for (WorldFamily fam : {WorldFamily::kGrid2d, WorldFamily::kPhysics3d}) {
    auto r = make_reward("zero_sum", fam);
    auto pzr = make_reward("pzr", fam);
    sweep([&](const Relation& x) {
      JointReward j = (*r)(x);
      ASSERT_EQ(j.tracker + j.target, 0.0) << x.rho << " " << x.theta;
      // Same tracker reward as pzr: one implementation of eq. 5.
      ASSERT_EQ(j.tracker, (*pzr)(x).tracker);
      ASSERT_LE(std::abs(j.tracker), r->bound());
    });
  }
}

TEST(ZeroSum, DeclaresNoTargetPenaltyParams) {
  const RewardEntry& e = Registry::global().rewards.get("zero_sum");
  EXPECT_FALSE(declares(e.params, "mu"));
  EXPECT_FALSE(declares(e.params, "target_penalty"));
  EXPECT_TRUE(declares(e.params, "rho_max"));
  ParamSpecs specs = e.params;
  WorldSpec ws;
  ws.family = WorldFamily::kPhysics3d;
  e.adapt_defaults(ws, specs);
  EXPECT_EQ(Params::defaults(specs, "zero_sum").get_double("theta_max"), 90.0);
}

TEST(Pzr, ExactlyZeroSumInsideObservableZoneAndNotBeyond) {
  for (WorldFamily fam : {WorldFamily::kGrid2d, WorldFamily::kPhysics3d}) {
    for (const char* tp : {"paper", "normalized"}) {
      auto r = make_reward("pzr", fam, {{"target_penalty", std::string(tp)}});
      const auto& pp = static_cast<const PzrReward&>(*r).params();
      int outside_negative = 0;
      sweep([&](const Relation& x) {
        JointReward j = (*r)(x);
        ASSERT_LE(std::abs(j.tracker), pp.A);
        ASSERT_LE(std::abs(j.target), pp.A);
        const double sum = j.tracker + j.target;
        if (x.rho <= pp.rho_max && std::abs(x.theta) <= pp.theta_max / 2) {
          ASSERT_EQ(sum, 0.0) << tp << " rho " << x.rho << " theta " << x.theta;
        } else {
          ASSERT_LE(sum, 0.0);  // penalties only ever take from the target
          outside_negative += sum < 0;
        }
      });
      EXPECT_GT(outside_negative, 100) << tp;
    }
  }
}

}  // namespace
}  // namespace advat::rewards
