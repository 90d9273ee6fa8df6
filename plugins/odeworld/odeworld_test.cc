#include "odeworld/odeworld.h"

#include <gtest/gtest.h>
#include <ode/ode.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <new>
#include <numbers>
#include <thread>
#include <vector>

#include "advat/error.h"
#include "advat/registry.h"
#include "allocation_counter.h"
#include "odeworld/renderer.h"
#include "world_conformance.h"

namespace advat::odeworld {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

std::unique_ptr<RewardShape> make_reward() { return registered_reward("pzr", OdeWorld().spec()); }

OdeWorldConfig config(SceneKind kind, bool randomize = false) {
  OdeWorldConfig c;
  c.scene.kind = kind;
  c.randomize = randomize;
  return c;
}

void run_conformance(const OdeWorldConfig& c) {
  ConformanceOptions opts;
  opts.episodes = 3;
  opts.rules =
      EpisodeRules::from(Params::defaults(EpisodeRules::specs(WorldFamily::kPhysics3d), "episode"));
  opts.rules.max_steps = 40;
  opts.short_max_steps = 30;
  opts.determinism_steps = 60;
  check_world_conformance([c] { return std::make_unique<OdeWorld>(c); }, make_reward, opts);
}

TEST(OdeWorldConformance, DrRoomRandomized) { run_conformance(config(SceneKind::kDrRoom, true)); }
TEST(OdeWorldConformance, DrRoomObstaclesPerEpisodeLayout) {
  OdeWorldConfig c = config(SceneKind::kDrRoom, true);
  c.scene.obstacles = 6;
  c.layout = OdeWorldConfig::Layout::kPerEpisode;
  run_conformance(c);
}
TEST(OdeWorldConformance, UrbanStreet) { run_conformance(config(SceneKind::kUrbanStreet)); }
TEST(OdeWorldConformance, SnowVillage) { run_conformance(config(SceneKind::kSnowVillage)); }
TEST(OdeWorldConformance, ParkingLot) { run_conformance(config(SceneKind::kParkingLot)); }
TEST(OdeWorldConformance, ReferenceRenderPathInColour) {
  OdeWorldConfig c = config(SceneKind::kDrRoom, true);
  c.render = OdeWorldConfig::RenderPath::kReference;
  c.color = true;
  c.obs_size = 40;
  run_conformance(c);
}

TEST(OdeWorld, SpecFollowsTheReferenceActionsAndObservation) {
  OdeWorld w;
  const WorldSpec& s = w.spec();
  EXPECT_EQ(s.name, "odeworld");
  EXPECT_EQ(s.family, WorldFamily::kPhysics3d);
  EXPECT_EQ(s.distance_unit, "m");
  EXPECT_EQ(s.observation.tracker, (Shape{1, 80, 80}));
  EXPECT_EQ(s.num_actions.tracker, 7);
  EXPECT_EQ(s.noop_action, 6);
  EXPECT_EQ(s.action_names.target[0], "forward");
  EXPECT_TRUE(Registry::global().worlds.has("odeworld"));
}

TEST(OdeWorld, ActionsMoveAndTurnAsTheReferenceCodeSays) {
  OdeWorld w(config(SceneKind::kDrRoom));
  w.set_poses_for_test({5, 5, 0}, {2, 2, 0});
  w.step({kForward, kNoop});
  EXPECT_NEAR(w.pose(Role::kTracker).x, 5.1, 1e-9);  // 100 cm/s for 0.1 s
  EXPECT_NEAR(w.pose(Role::kTracker).y, 5.0, 1e-9);
  w.step({kTurnLeft, kNoop});
  EXPECT_NEAR(w.pose(Role::kTracker).yaw_deg, 30, 1e-9);
  w.step({kTurnRight, kNoop});
  w.step({kTurnRight, kNoop});
  EXPECT_NEAR(w.pose(Role::kTracker).yaw_deg, -30, 1e-9);
  w.step({kBackward, kNoop});
  EXPECT_NEAR(w.pose(Role::kTracker).x, 5.1 - 0.1 * std::cos(30 * kDeg), 1e-9);
  w.set_poses_for_test({5, 5, 0}, {2, 2, 0});
  w.step({kForwardLeft, kNoop});
  EXPECT_NEAR(w.pose(Role::kTracker).yaw_deg, 15, 1e-9);
  // 5 cm along an arc of 15 degrees: the chord is a little shorter.
  EXPECT_NEAR(std::hypot(w.pose(Role::kTracker).x - 5, w.pose(Role::kTracker).y - 5), 0.05, 2e-4);
  EXPECT_GT(w.pose(Role::kTracker).y, 5);
}

TEST(OdeWorld, AgentDrivenIntoWallsStaysOutOfThem) {
  OdeWorld w(config(SceneKind::kDrRoom));
  const double r = w.config().agent_radius, size = w.scene().size_x;
  for (double yaw : {0.0, 90.0, 180.0, -90.0, 20.0, 135.0}) {
    SCOPED_TRACE("yaw " + std::to_string(yaw));
    w.set_poses_for_test({5, 5, yaw}, {1, 1, 0});
    double closest = 1e9;
    for (int t = 0; t < 100; ++t) {
      w.step({kForward, kNoop});
      const Pose p = w.pose(Role::kTracker);
      ASSERT_GE(p.x, r) << "step " << t;
      ASSERT_LE(p.x, size - r) << "step " << t;
      ASSERT_GE(p.y, r) << "step " << t;
      ASSERT_LE(p.y, size - r) << "step " << t;
      closest = std::min({closest, p.x, p.y, size - p.x, size - p.y});
    }
    EXPECT_LT(closest, r + 0.1) << "never reached the wall";
  }
  // At 20 degrees into the east wall it slides north along it (frictionless contact).
  w.set_poses_for_test({8, 2, 20}, {1, 8, 0});
  for (int t = 0; t < 40; ++t) w.step({kForward, kNoop});
  EXPECT_GT(w.pose(Role::kTracker).y, 2 + 40 * 0.1 * std::sin(20 * kDeg) - 0.05);
}

TEST(OdeWorld, AgentsDoNotPassThroughPillarsOrEachOther) {
  OdeWorld w(config(SceneKind::kParkingLot));
  const Solid* pillar = nullptr;
  for (const Solid& s : w.scene().solids) {
    if (s.material == kObstacleA) pillar = &s;
  }
  ASSERT_NE(pillar, nullptr);
  const double r = w.config().agent_radius;
  w.set_poses_for_test({pillar->x - 2, pillar->y + 0.1, 0}, {pillar->x + 2, pillar->y - 0.1, 180});
  for (int t = 0; t < 60; ++t) {
    w.step({kForward, kForward});
    for (Role role : kRoles) {
      const Pose p = w.pose(role);
      const double qx = std::fabs(p.x - pillar->x) - pillar->sx / 2;
      const double qy = std::fabs(p.y - pillar->y) - pillar->sy / 2;
      const double d = std::hypot(std::max(qx, 0.0), std::max(qy, 0.0));
      ASSERT_GE(d, r) << role_name(role) << " inside the pillar at step " << t;
    }
  }
  // Head-on in the open: they push against each other but never overlap.
  w.set_poses_for_test({pillar->x + 0.5, pillar->y + 3, 0}, {pillar->x + 3.5, pillar->y + 3, 180});
  for (int t = 0; t < 40; ++t) {
    w.step({kForward, kForward});
    ASSERT_GE(w.relation().rho, 2 * r) << "agents overlap at step " << t;
  }
}

// Agents that stop while touching a wall or each other leave contacts of (nearly) zero depth
// and zero speed; given to ODE's Dantzig solver they made it print "LCP internal error, s <=
// 0" at every sub-step. The poses are ones that driving there produced, to the last bit.
TEST(OdeWorld, AgentsRestingInContactRaiseNoLcpMessages) {
  OdeWorld w(config(SceneKind::kDrRoom));
  // The tracker turning on the spot against the east wall, touching the target; then the
  // target standing in the south-west corner, touching both walls.
  w.set_poses_for_test({9.7125000000000004, 2.8107298093608182, -127.8},
                       {9.3727509371966047, 2.3468380393064074, -122.5});
  for (int t = 0; t < 10; ++t) w.step({kTurnRight, kTurnLeft});
  const Pose corner{0.28749999999999992, 0.28749999999999998, -123.4};
  w.set_poses_for_test({5, 5, 0}, corner);
  for (int t = 0; t < 10; ++t) w.step({kForward, kNoop});
  EXPECT_EQ(w.lcp_messages(), 0);  // 80 before resting contacts were left out
  EXPECT_EQ(w.pose(Role::kTarget).x, corner.x);
  EXPECT_EQ(w.pose(Role::kTarget).y, corner.y);
  // Resting contacts are left out only while nothing drives into them: the target still
  // stops at the walls when it pushes into the corner.
  w.set_poses_for_test({5, 5, 0}, {corner.x, corner.y, -135});
  for (int t = 0; t < 20; ++t) w.step({kNoop, kForward});
  EXPECT_GE(w.pose(Role::kTarget).x, w.config().agent_radius);
  EXPECT_GE(w.pose(Role::kTarget).y, w.config().agent_radius);
  EXPECT_EQ(w.lcp_messages(), 0);
}

// Held actions (as learned policies hold them) drive agents into corners and against each
// other for many steps: before resting contacts were left out these 40000 steps produced 103
// LCP messages. Two worlds with the same seed stay identical.
TEST(OdeWorld, HeldActionsRaiseNoLcpMessagesAndStayDeterministic) {
  const OdeWorldConfig c = config(SceneKind::kDrRoom);
  OdeWorld a(c), b(c);
  Rng ra(7), rb(7), actions(3);
  a.reset(ra);
  b.reset(rb);
  JointAction act{kNoop, kNoop};
  for (int t = 0; t < 40000; ++t) {
    if (t % 500 == 0) {
      a.reset(ra);
      b.reset(rb);
    }
    if (t % 23 == 0) act.tracker = int(actions.uniform_int(uint64_t(kNumActions)));
    if (t % 37 == 0) act.target = int(actions.uniform_int(uint64_t(kNumActions)));
    a.step(act);
    b.step(act);
    for (Role r : kRoles) {
      ASSERT_EQ(std::bit_cast<uint64_t>(a.pose(r).x), std::bit_cast<uint64_t>(b.pose(r).x));
      ASSERT_EQ(std::bit_cast<uint64_t>(a.pose(r).y), std::bit_cast<uint64_t>(b.pose(r).y));
    }
  }
  EXPECT_EQ(a.lcp_messages(), 0);
  EXPECT_EQ(b.lcp_messages(), 0);
}

// ODE's handler is process-wide: a message from outside any world's step, on this thread or
// another, is attributed to no world and printed nowhere.
TEST(OdeWorld, LcpMessagesOutsideAStepArePrintedNowhere) {
  OdeWorld w(config(SceneKind::kDrRoom));
  Rng rng(1);
  w.reset(rng);  // installs the handler
  ::testing::internal::CaptureStderr();
  dMessage(d_ERR_LCP, "LCP internal error, s <= 0 (s=%.4e)", 0.0);
  std::thread other([] { dMessage(d_ERR_LCP, "LCP internal error, s <= 0 (s=%.4e)", 0.0); });
  other.join();
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  EXPECT_EQ(w.lcp_messages(), 0);
}

TEST(OdeWorld, RelationIsInTheTrackersFrame) {
  OdeWorld w(config(SceneKind::kDrRoom));
  w.set_poses_for_test({5, 5, 90}, {5, 7.5, 0});
  EXPECT_NEAR(w.relation().rho, 2.5, 1e-12);
  EXPECT_NEAR(w.relation().theta, 0, 1e-9);
  EXPECT_TRUE(w.relation().in_view);
  w.set_poses_for_test({5, 5, 0}, {5 + 2 * std::cos(30 * kDeg), 5 + 2 * std::sin(30 * kDeg), 0});
  EXPECT_NEAR(w.relation().theta, 30, 1e-9);
  EXPECT_TRUE(w.relation().in_view);
  w.set_poses_for_test({5, 5, 0}, {5, 3, 0});
  EXPECT_NEAR(w.relation().theta, -90, 1e-9);
  EXPECT_FALSE(w.relation().in_view) << "outside the 90 degree field of view";
  w.set_poses_for_test({5, 5, 0}, {3, 5, 0});
  EXPECT_NEAR(w.relation().theta, 180, 1e-9);
  w.set_poses_for_test({1, 1, 45}, {8.5, 8.5, 0});
  EXPECT_FALSE(w.relation().in_view) << "beyond view_distance (10 m)";
}

TEST(OdeWorld, PillarsOccludeTheTarget) {
  OdeWorld w(config(SceneKind::kParkingLot));
  const Solid* pillar = nullptr;
  for (const Solid& s : w.scene().solids) {
    if (s.material == kObstacleA) pillar = &s;
  }
  ASSERT_NE(pillar, nullptr);
  w.set_poses_for_test({pillar->x - 2, pillar->y, 0}, {pillar->x + 2, pillar->y, 0});
  EXPECT_FALSE(w.relation().in_view);
  w.set_poses_for_test({pillar->x - 2, pillar->y + 1.2, 0}, {pillar->x + 2, pillar->y + 1.2, 0});
  EXPECT_TRUE(w.relation().in_view);
}

TEST(OdeWorld, OccupancyBlocksObstaclesAndFreesOpenFloor) {
  OdeWorld w(config(SceneKind::kParkingLot));
  const Occupancy& occ = w.occupancy();
  EXPECT_NEAR(occ.width() * occ.cell_size(), w.scene().size_x, occ.cell_size());
  EXPECT_TRUE(occ.blocked(occ.cell_of(0.05, 0.05))) << "against the walls";
  for (const Solid& s : w.scene().solids) {
    if (s.material != kObstacleA && s.material != kObstacleB) continue;
    EXPECT_TRUE(occ.blocked(occ.cell_of(s.x, s.y))) << "obstacle at " << s.x << ", " << s.y;
  }
  // Every cell it calls free can hold an agent's centre somewhere inside it, and every
  // cell whose centre is far from all obstacles is free.
  int free = 0;
  for (int y = 0; y < occ.height(); ++y) {
    for (int x = 0; x < occ.width(); ++x) free += occ.free({x, y});
  }
  EXPECT_GT(free, occ.width() * occ.height() / 2);
  OdeWorld room(config(SceneKind::kDrRoom));
  EXPECT_TRUE(room.occupancy().free(room.occupancy().cell_of(5, 5)));
  EXPECT_TRUE(room.occupancy().free(room.occupancy().cell_of(0.3, 5)));
}

TEST(OdeWorld, ActionTowardReachesPointsFromAnyHeading) {
  OdeWorld w(config(SceneKind::kDrRoom));
  for (double yaw : {-170.0, -90.0, 0.0, 45.0, 120.0}) {
    w.set_poses_for_test({2, 2, yaw}, {9, 1, 0});
    int t = 0;
    for (; t < 300; ++t) {
      const Pose p = w.pose(Role::kTracker);
      if (std::hypot(p.x - 7, p.y - 8) < 0.1) break;
      w.step({w.action_toward(Role::kTracker, 7, 8), kNoop});
    }
    EXPECT_LT(t, 120) << "from yaw " << yaw << " it took too long (" << t << " steps)";
  }
  w.set_poses_for_test({5, 5, 0}, {1, 1, 0});
  EXPECT_EQ(w.action_toward(Role::kTracker, 7, 5), kForward);
  EXPECT_EQ(w.action_toward(Role::kTracker, 5, 7), kTurnLeft);
  EXPECT_EQ(w.action_toward(Role::kTracker, 5, 3), kTurnRight);
  EXPECT_EQ(w.action_toward(Role::kTracker, 7, 5.5), kForwardLeft);
  EXPECT_EQ(w.action_toward(Role::kTracker, 5.01, 5), kNoop);
}

// Columns where two grey frames differ.
std::vector<int> differing_columns(const std::vector<float>& a, const std::vector<float>& b,
                                   int n) {
  std::vector<int> cols;
  for (int x = 0; x < n; ++x) {
    for (int y = 0; y < n; ++y) {
      if (a[size_t(y) * n + x] != b[size_t(y) * n + x]) {
        cols.push_back(x);
        break;
      }
    }
  }
  return cols;
}

TEST(OdeWorld, TargetAppearsWhereTheRelationSaysInTheTrackersImage) {
  OdeWorld w(config(SceneKind::kDrRoom, true));
  Rng rng(3);
  w.reset(rng);
  const int n = 80;
  std::vector<float> ahead(n * n), left(n * n), behind(n * n), behind2(n * n);
  const Pose tracker{5, 5, 0};
  w.set_poses_for_test(tracker, {7.5, 5, 0});
  w.observe(Role::kTracker, ahead.data());
  w.set_poses_for_test(tracker, {5 + 2.5 * std::cos(30 * kDeg), 5 + 2.5 * std::sin(30 * kDeg), 0});
  ASSERT_TRUE(w.relation().in_view);
  w.observe(Role::kTracker, left.data());
  w.set_poses_for_test(tracker, {2.5, 5, 0});
  w.observe(Role::kTracker, behind.data());
  w.set_poses_for_test(tracker, {3.5, 6, 0});
  w.observe(Role::kTracker, behind2.data());

  EXPECT_EQ(0, std::memcmp(behind.data(), behind2.data(), behind.size() * sizeof(float)))
      << "a target behind the tracker must not show in its view";
  const std::vector<int> c_ahead = differing_columns(ahead, behind, n);
  ASSERT_FALSE(c_ahead.empty()) << "target straight ahead is invisible";
  EXPECT_GE(c_ahead.front(), 30);
  EXPECT_LE(c_ahead.back(), 50);
  const std::vector<int> c_left = differing_columns(left, behind, n);
  ASSERT_FALSE(c_left.empty()) << "target at 30 degrees left is invisible";
  EXPECT_LT(c_left.back(), n / 2) << "target at +30 degrees must be in the left half";
  EXPECT_GT(c_left.front(), 5);
}

TEST(OdeWorld, SameStateRendersTheSameBytes) {
  OdeWorld w(config(SceneKind::kSnowVillage, true));
  Rng rng(5);
  w.reset(rng);
  const int n = 80 * 80;
  std::vector<float> a(n), b(n), c(n);
  const Pose t = w.pose(Role::kTracker), g = w.pose(Role::kTarget);
  w.observe(Role::kTracker, a.data());
  w.set_poses_for_test({t.x + 0.3, t.y, t.yaw_deg + 20}, g);
  w.observe(Role::kTracker, b.data());
  EXPECT_NE(0, std::memcmp(a.data(), b.data(), n * sizeof(float)));
  w.set_poses_for_test(t, g);
  w.observe(Role::kTracker, c.data());
  EXPECT_EQ(0, std::memcmp(a.data(), c.data(), n * sizeof(float)));
  for (float v : a) ASSERT_TRUE(v >= -1 && v <= 1) << v;
}

TEST(OdeWorld, SnowflakesChangeEveryStepButNotTheState) {
  OdeWorld w(config(SceneKind::kSnowVillage));
  Rng rng(6);
  w.reset(rng);
  const int n = 80 * 80;
  std::vector<float> a(n), b(n);
  w.observe(Role::kTracker, a.data());
  const Pose before = w.pose(Role::kTracker);
  w.step({kNoop, kNoop});
  w.observe(Role::kTracker, b.data());
  EXPECT_EQ(before.x, w.pose(Role::kTracker).x);
  int changed = 0;
  for (int i = 0; i < n; ++i) changed += a[i] != b[i];
  EXPECT_GT(changed, 0);
  EXPECT_LT(changed, n / 20) << "only the snowflakes should change";
}

TEST(OdeWorld, DomainRandomizationChangesTexturesAndLightsPerEpisode) {
  OdeWorld dr(config(SceneKind::kDrRoom, true));
  Rng r1(1), r2(2);
  dr.reset(r1);
  const std::vector<uint8_t> tex1 = dr.scene().look.texels;
  const size_t lights1 = dr.scene().look.lights.size();
  const float x1 = dr.scene().look.lights[0].x;
  dr.reset(r2);
  EXPECT_NE(tex1, dr.scene().look.texels);
  EXPECT_TRUE(lights1 != dr.scene().look.lights.size() || x1 != dr.scene().look.lights[0].x);
  EXPECT_GE(dr.scene().look.lights.size(), 1u);
  EXPECT_LE(dr.scene().look.lights.size(), 4u);

  OdeWorld fixed(config(SceneKind::kDrRoom, false));
  fixed.reset(r1);
  const std::vector<uint8_t> tex2 = fixed.scene().look.texels;
  fixed.reset(r2);
  EXPECT_EQ(tex2, fixed.scene().look.texels);
}

uint64_t fnv(uint64_t h, const void* data, size_t bytes) {
  const auto* p = static_cast<const uint8_t*>(data);
  for (size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}

// Poses and both views over `steps` random steps, hashed.
uint64_t trajectory_hash(const OdeWorldConfig& c, uint64_t seed, int steps, bool perturb_drand) {
  OdeWorld w(c);
  Rng rng(seed), actions(seed + 1);
  w.reset(rng);
  std::vector<float> obs(size_t(w.spec().observation.tracker.size()));
  uint64_t h = 1469598103934665603ull;
  for (int t = 0; t < steps; ++t) {
    if (perturb_drand) {
      dRandSetSeed(static_cast<unsigned long>(t * 7919 + 13));
      for (int k = 0; k < 5; ++k) (void)dRand();
    }
    w.step({int(actions.uniform_int(uint64_t(kNumActions))),
            int(actions.uniform_int(uint64_t(kNumActions)))});
    for (Role r : kRoles) {
      const Pose p = w.pose(r);
      h = fnv(h, &p, sizeof p);
      if (t % 10 == 0) {
        w.observe(r, obs.data());
        h = fnv(h, obs.data(), obs.size() * sizeof(float));
      }
    }
  }
  return h;
}

TEST(OdeWorld, TwoWorldsWithTheSameSeedAreBitIdentical) {
  OdeWorldConfig c = config(SceneKind::kDrRoom, true);
  c.scene.obstacles = 5;
  c.layout = OdeWorldConfig::Layout::kPerEpisode;
  OdeWorld a(c), b(c);
  Rng ra(77), rb(77), actions(78);
  a.reset(ra);
  b.reset(rb);
  std::vector<float> oa(80 * 80), ob(80 * 80);
  for (int t = 0; t < 200; ++t) {
    // ODE's global random state is stirred between the two worlds' steps: dWorldStep does not
    // read it, so the worlds stay identical.
    dRandSetSeed(static_cast<unsigned long>(t));
    (void)dRand();
    const JointAction act{int(actions.uniform_int(uint64_t(kNumActions))),
                          int(actions.uniform_int(uint64_t(kNumActions)))};
    a.step(act);
    dRandSetSeed(static_cast<unsigned long>(t * 31 + 5));
    b.step(act);
    for (Role r : kRoles) {
      ASSERT_EQ(std::bit_cast<uint64_t>(a.pose(r).x), std::bit_cast<uint64_t>(b.pose(r).x));
      ASSERT_EQ(std::bit_cast<uint64_t>(a.pose(r).y), std::bit_cast<uint64_t>(b.pose(r).y));
      ASSERT_EQ(std::bit_cast<uint64_t>(a.pose(r).yaw_deg),
                std::bit_cast<uint64_t>(b.pose(r).yaw_deg));
      if (t % 20 == 0) {
        a.observe(r, oa.data());
        b.observe(r, ob.data());
        ASSERT_EQ(0, std::memcmp(oa.data(), ob.data(), oa.size() * sizeof(float))) << "t " << t;
      }
    }
  }
  EXPECT_EQ(trajectory_hash(c, 9, 100, false), trajectory_hash(c, 9, 100, true));
}

// Training runs one world per worker thread: worlds stepping at the same time in different
// threads must neither crash (ODE's shared default threading object did) nor change each
// other's trajectories.
TEST(OdeWorld, WorldsInConcurrentThreadsMatchASequentialRun) {
  OdeWorldConfig c = config(SceneKind::kParkingLot);
  c.obs_size = 16;
  auto run = [&](uint64_t seed) {
    OdeWorld w(c);
    Rng r(seed), actions(seed + 1);
    uint64_t h = 1469598103934665603ull;
    for (int t = 0; t < 6000; ++t) {
      if (t % 300 == 0) w.reset(r);
      w.step({int(actions.uniform_int(uint64_t(kNumActions))),
              int(actions.uniform_int(uint64_t(kNumActions)))});
      for (Role role : kRoles)
        h = (h ^ std::bit_cast<uint64_t>(w.pose(role).x + 7 * w.pose(role).y)) * 1099511628211ull;
    }
    return h;
  };
  const uint64_t sequential_a = run(5), sequential_b = run(6);
  uint64_t a = 0, b = 0;
  std::thread ta([&] { a = run(5); }), tb([&] { b = run(6); });
  ta.join();
  tb.join();
  EXPECT_EQ(a, sequential_a);
  EXPECT_EQ(b, sequential_b);
}

TEST(OdeWorld, SameSeedGivesTheSameTrajectoryInAnotherProcess) {
  // Fork before this process creates any GL context, so each child starts Mesa afresh.
  OdeWorldConfig c = config(SceneKind::kSnowVillage, true);
  uint64_t child_hash[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    int fds[2];
    ASSERT_EQ(0, pipe(fds));
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      close(fds[0]);
      uint64_t h = 0;
      try {
        h = trajectory_hash(c, 4242, 150, false);
      } catch (...) {
        _exit(3);
      }
      const bool ok = write(fds[1], &h, sizeof h) == sizeof h;
      _exit(ok ? 0 : 2);
    }
    close(fds[1]);
    ASSERT_EQ(ssize_t(sizeof(uint64_t)), read(fds[0], &child_hash[k], sizeof(uint64_t)));
    close(fds[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "child failed: " << status;
  }
  const uint64_t mine = trajectory_hash(c, 4242, 150, false);
  EXPECT_EQ(child_hash[0], mine);
  EXPECT_EQ(child_hash[1], mine);
  EXPECT_NE(mine, trajectory_hash(c, 4243, 150, false));
}

TEST(OdeWorld, StepAndObserveDoNotAllocate) {
  for (SceneKind kind : {SceneKind::kDrRoom, SceneKind::kSnowVillage}) {
    OdeWorld w(config(kind, true));
    Rng rng(11);
    w.reset(rng);
    std::vector<float> obs(80 * 80);
    for (int t = 0; t < 5; ++t) {  // warm up: context, uploads, shader variants
      w.step({t % 7, (t + 3) % 7});
      w.observe(Role::kTracker, obs.data());
      w.observe(Role::kTarget, obs.data());
    }
    const long before = advat::testing::allocations();
    for (int t = 0; t < 100; ++t) {
      w.step({t % 7, (t + 3) % 7});
      w.observe(Role::kTracker, obs.data());
      w.observe(Role::kTarget, obs.data());
      (void)w.relation();
    }
    EXPECT_EQ(advat::testing::allocations(), before) << scene_kind_name(kind);
  }
}

TEST(OdeWorld, TopDownShowsTheScene) {
  OdeWorld w(config(SceneKind::kUrbanStreet));
  Rng rng(2);
  w.reset(rng);
  const TopDown td = w.top_down();
  // The picture spans the scene plus the outer walls, which stand outside [0, size].
  EXPECT_EQ(td.origin_x, -kWallThickness);
  EXPECT_EQ(td.origin_y, -kWallThickness);
  EXPECT_EQ(td.image.width,
            int(std::lround((w.scene().size_x + 2 * kWallThickness) * td.pixels_per_unit)));
  EXPECT_EQ(td.image.height,
            int(std::lround((w.scene().size_y + 2 * kWallThickness) * td.pixels_per_unit)));
  // Not a blank picture: buildings, street and agents give many colours.
  std::vector<uint32_t> colours;
  for (int i = 0; i < td.image.width * td.image.height; i += 7) {
    const Rgb c = td.image.get(i % td.image.width, i / td.image.width);
    colours.push_back(uint32_t(c.r) << 16 | uint32_t(c.g) << 8 | c.b);
  }
  std::sort(colours.begin(), colours.end());
  EXPECT_GT(std::unique(colours.begin(), colours.end()) - colours.begin(), 20);
}

TEST(OdeWorld, TopDownDrawsTheRoomsWalls) {
  // The DR room's walls are drawn in the margin: its mean colour differs from the floor's
  // just inside the wall.
  OdeWorld w(config(SceneKind::kDrRoom));
  Rng rng(4);
  w.reset(rng);
  const TopDown td = w.top_down();
  auto mean_grey = [&](double x0, double x1) {
    double sum = 0;
    int n = 0;
    for (int px = int(td.px(x0)); px < int(td.px(x1)); ++px)
      for (int py = td.image.height / 4; py < 3 * td.image.height / 4; ++py, ++n) {
        const Rgb c = td.image.get(px, py);
        sum += (c.r + c.g + c.b) / 3.0;
      }
    return sum / std::max(n, 1);
  };
  const double wall = mean_grey(-kWallThickness + 0.05, -0.05);
  const double floor = mean_grey(0.05, kWallThickness - 0.05);
  EXPECT_GT(std::abs(wall - floor), 10) << "wall " << wall << " floor " << floor;
}

TEST(OdeWorld, CoreProfileContext) {
  OdeWorld w;
  EXPECT_EQ(w.renderer_profile(), "core");
}

TEST(OdeWorld, BadParametersAreReportedClearly) {
  const WorldEntry& e = Registry::global().worlds.get("odeworld");
  Params p = Params::defaults(e.params, "world 'odeworld'");
  EXPECT_NO_THROW(e.make(p));
  p.set("size_x", 1.0);
  try {
    e.make(p);
    FAIL() << "a 1 m room was accepted";
  } catch (const Error& err) {
    EXPECT_NE(std::string(err.what()).find("size_x"), std::string::npos) << err.what();
  }
  p = Params::defaults(e.params, "world 'odeworld'");
  p.set("agent_height", 0.5);
  p.set("agent_radius", 0.4);
  EXPECT_THROW(e.make(p), Error);
}

}  // namespace
}  // namespace advat::odeworld
