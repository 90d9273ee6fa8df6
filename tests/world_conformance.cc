#include "world_conformance.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "advat/registry.h"
#include "advat/rng.h"

namespace advat {
namespace {

// Bit pattern of the guard floats around observation buffers: a NaN with a payload no world
// would write by accident.
constexpr uint32_t kGuardBits = 0x7fc0dead;

// Caller-owned observation buffer with guard regions on both sides. Before each observe()
// the payload is filled with NaN, so an element the world forgets to write fails the
// finiteness check.
class GuardedBuffer {
 public:
  GuardedBuffer() = default;
  GuardedBuffer(int size, int guard) : size_(size), guard_(guard), raw_(size + 2 * guard) {}
  float* data() { return raw_.data() + guard_; }
  const float* data() const { return raw_.data() + guard_; }
  int size() const { return size_; }

  void arm() {
    const float guard = std::bit_cast<float>(kGuardBits);
    for (int i = 0; i < guard_; ++i) raw_[i] = raw_[guard_ + size_ + i] = guard;
    for (int i = 0; i < size_; ++i) data()[i] = std::numeric_limits<float>::quiet_NaN();
  }
  // False if a guard float was overwritten; *where is its offset from data() (negative:
  // before the payload).
  bool guards_intact(int* where) const {
    for (int i = 0; i < guard_; ++i) {
      if (std::bit_cast<uint32_t>(raw_[i]) != kGuardBits) return *where = i - guard_, false;
      if (std::bit_cast<uint32_t>(raw_[guard_ + size_ + i]) != kGuardBits) {
        return *where = size_ + i, false;
      }
    }
    return true;
  }
  uint64_t hash() const {  // FNV-1a over the payload's bits
    uint64_t h = 1469598103934665603ull;
    for (int i = 0; i < size_; ++i) {
      h ^= std::bit_cast<uint32_t>(data()[i]);
      h *= 1099511628211ull;
    }
    return h;
  }

 private:
  int size_ = 0, guard_ = 0;
  std::vector<float> raw_;
};

struct ObsBuffers {
  PerRole<GuardedBuffer> buf;
  ObsBuffers(const WorldSpec& spec, int guard)
      : buf{GuardedBuffer(spec.observation.tracker.size(), guard),
            GuardedBuffer(spec.observation.target.size(), guard)} {}
};

// Observes role r into a guarded buffer and checks the writes: every declared float
// written, all finite and inside spec().observation_range, nothing outside the buffer
// touched, and observe() repeatable.
void observe_checked(const World& world, Role r, GuardedBuffer& b) {
  const ValueRange range = world.spec().observation_range[r];
  b.arm();
  world.observe(r, b.data());
  int where = 0;
  ASSERT_TRUE(b.guards_intact(&where)) << role_name(r) << " observe() wrote outside its "
                                       << b.size() << "-float buffer, at offset " << where;
  for (int i = 0; i < b.size(); ++i) {
    ASSERT_TRUE(std::isfinite(b.data()[i]))
        << role_name(r) << " observation element " << i << " of " << b.size()
        << " is not finite (or was never written): " << b.data()[i];
    ASSERT_TRUE(b.data()[i] >= range.low && b.data()[i] <= range.high)
        << role_name(r) << " observation element " << i << " = " << b.data()[i]
        << " is outside spec().observation_range [" << range.low << ", " << range.high << "]";
  }
  const uint64_t first = b.hash();
  b.arm();
  world.observe(r, b.data());
  ASSERT_EQ(first, b.hash()) << role_name(r) << " observe() is not repeatable in one state";
}

void check_spec(const WorldSpec& spec) {
  EXPECT_FALSE(spec.name.empty()) << "WorldSpec::name is empty";
  EXPECT_TRUE(spec.distance_unit == "cells" || spec.distance_unit == "m")
      << "distance_unit '" << spec.distance_unit << "', expected 'cells' or 'm'";
  EXPECT_GT(spec.max_move_per_step, 0.0);
  for (Role r : kRoles) {
    SCOPED_TRACE(role_name(r));
    const Shape s = spec.observation[r];
    EXPECT_GT(s.c, 0);
    EXPECT_GT(s.h, 0);
    EXPECT_GT(s.w, 0);
    EXPECT_GT(spec.num_actions[r], 0);
    EXPECT_EQ(static_cast<int>(spec.action_names[r].size()), spec.num_actions[r])
        << "one action name per action";
    EXPECT_GE(spec.noop_action, -1);
    EXPECT_LT(spec.noop_action, spec.num_actions[r]);
    const ValueRange range = spec.observation_range[r];
    EXPECT_TRUE(range.low <= range.high)  // false for a NaN bound too
        << "observation_range [" << range.low << ", " << range.high << "]";
    const PictureSize v = spec.view[r];
    EXPECT_TRUE((v.width == 0 && v.height == 0) || (v.width > 0 && v.height > 0))
        << "view " << v.width << " x " << v.height << ": expected 0 x 0 (no view) or positive";
  }
}

// Checks one world state: finite poses on free cells, a sane relation.
void check_state(const World& world, const ConformanceOptions& opts) {
  for (Role r : kRoles) {
    const Pose p = world.pose(r);
    ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.yaw_deg))
        << role_name(r) << " pose is not finite";
    if (opts.check_occupancy) {
      const Occupancy& occ = world.occupancy();
      const Cell c = occ.cell_of(p.x, p.y);
      ASSERT_TRUE(occ.free(c)) << role_name(r) << " at pose (" << p.x << ", " << p.y
                               << ") is in cell (" << c.x << ", " << c.y
                               << "), which occupancy() says is blocked or off-grid";
    }
  }
  const Relation rel = world.relation();
  ASSERT_TRUE(std::isfinite(rel.rho) && rel.rho >= 0) << "relation().rho = " << rel.rho;
  ASSERT_TRUE(std::isfinite(rel.theta) && rel.theta > -180.0 && rel.theta <= 180.0)
      << "relation().theta = " << rel.theta << ", expected (-180, 180]";
}

// One step's record for trajectory comparisons.
struct StepRecord {
  JointAction action;
  JointReward reward;
  PerRole<Pose> pose;
  Relation relation;
  PerRole<uint64_t> obs_hash;
  bool terminated = false, truncated = false;
};

bool same_bits(double a, double b) {
  return std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b);
}

bool same(const StepRecord& a, const StepRecord& b) {
  bool eq =
      a.action.tracker == b.action.tracker && a.action.target == b.action.target &&
      same_bits(a.reward.tracker, b.reward.tracker) &&
      same_bits(a.reward.target, b.reward.target) && same_bits(a.relation.rho, b.relation.rho) &&
      same_bits(a.relation.theta, b.relation.theta) && a.relation.in_view == b.relation.in_view &&
      a.terminated == b.terminated && a.truncated == b.truncated;
  for (Role r : kRoles) {
    eq = eq && same_bits(a.pose[r].x, b.pose[r].x) && same_bits(a.pose[r].y, b.pose[r].y) &&
         same_bits(a.pose[r].yaw_deg, b.pose[r].yaw_deg) && a.obs_hash[r] == b.obs_hash[r];
  }
  return eq;
}

std::unique_ptr<Match> make_random_match(const WorldFactory& make_world,
                                         const RewardFactory& make_reward,
                                         const EpisodeRules& rules) {
  std::unique_ptr<World> world = make_world();
  const WorldSpec spec = world->spec();
  return std::make_unique<Match>(
      std::move(world), make_reward(),
      std::make_unique<ConformanceRandomPolicy>(spec.num_actions.tracker),
      std::make_unique<ConformanceRandomPolicy>(spec.num_actions.target), rules);
}

// Plays one episode with every per-step check; the first record describes the reset state.
void play_checked(Match& match, uint64_t seed, const ConformanceOptions& opts,
                  std::vector<StepRecord>& out) {
  out.clear();
  const World& world = match.world();
  const WorldSpec& spec = world.spec();
  const EpisodeRules& rules = match.rules();
  const double bound = match.reward().bound();
  ASSERT_TRUE(std::isfinite(bound) && bound > 0) << "RewardShape::bound() = " << bound;
  ObsBuffers obs(spec, opts.guard_floats);

  match.reset(seed);
  ASSERT_FALSE(match.done()) << "a fresh episode is already done";
  ASSERT_NO_FATAL_FAILURE(check_state(world, opts));
  StepRecord rec;
  for (Role r : kRoles) {
    ASSERT_NO_FATAL_FAILURE(observe_checked(world, r, obs.buf[r]));
    rec.pose[r] = world.pose(r);
    rec.obs_hash[r] = obs.buf[r].hash();
  }
  rec.relation = world.relation();
  out.push_back(rec);
  ASSERT_FALSE(world.map_kind().empty()) << "map_kind() is empty";

  double tracker_return = 0, target_return = 0;
  for (int t = 0; !match.done(); ++t) {
    SCOPED_TRACE("step " + std::to_string(t));
    ASSERT_LT(t, rules.max_steps) << "episode ran past max_steps without ending";
    const PerRole<Pose> before = {world.pose(Role::kTracker), world.pose(Role::kTarget)};
    const Transition& tr = match.step();
    ASSERT_EQ(tr.t, t);
    ASSERT_FALSE(tr.terminated && tr.truncated) << "terminated and truncated both set";
    ASSERT_NO_FATAL_FAILURE(check_state(world, opts));
    for (Role r : kRoles) {
      SCOPED_TRACE(role_name(r));
      ASSERT_GE(tr.action[r], 0);
      ASSERT_LT(tr.action[r], spec.num_actions[r]);
      const Pose p = world.pose(r);
      ASSERT_TRUE(same_bits(p.x, tr.pose[r].x) && same_bits(p.y, tr.pose[r].y))
          << "Transition::pose differs from world.pose()";
      const double moved = std::hypot(p.x - before[r].x, p.y - before[r].y);
      ASSERT_LE(moved, spec.max_move_per_step + opts.move_tolerance)
          << "moved " << moved << " " << spec.distance_unit << " in one step from (" << before[r].x
          << ", " << before[r].y << ") to (" << p.x << ", " << p.y << ")";
      const double rew = tr.reward[r];
      ASSERT_TRUE(std::isfinite(rew)) << "reward is not finite";
      ASSERT_LE(std::abs(rew), bound + opts.move_tolerance)
          << "reward " << rew << " outside [-" << bound << ", " << bound << "]";
      ASSERT_NO_FATAL_FAILURE(observe_checked(world, r, obs.buf[r]));
      ASSERT_EQ(0, std::memcmp(match.observation(r), obs.buf[r].data(),
                               sizeof(float) * obs.buf[r].size()))
          << "Match::observation() differs from a fresh observe() after the step";
      rec.pose[r] = p;
      rec.obs_hash[r] = obs.buf[r].hash();
    }
    const Relation rel = world.relation();
    ASSERT_TRUE(same_bits(rel.rho, tr.relation.rho) && same_bits(rel.theta, tr.relation.theta) &&
                rel.in_view == tr.relation.in_view)
        << "Transition::relation differs from world.relation()";
    ASSERT_LE(tr.lost_steps, t + 1);
    if (tr.truncated) {
      ASSERT_EQ(t + 1, rules.max_steps) << "truncated before max_steps";
    }
    if (tr.terminated) {
      ASSERT_GE(tr.lost_steps, rules.lost_steps) << "terminated before lost_steps lost steps";
    }
    tracker_return += tr.reward.tracker;
    target_return += tr.reward.target;
    rec.action = tr.action;
    rec.reward = tr.reward;
    rec.relation = rel;
    rec.terminated = tr.terminated;
    rec.truncated = tr.truncated;
    out.push_back(rec);
  }
  const EpisodeStats& stats = match.stats();
  const int steps = static_cast<int>(out.size()) - 1;
  ASSERT_EQ(stats.length, steps);
  ASSERT_LE(stats.length, rules.max_steps);
  ASSERT_EQ(stats.terminated, out.back().terminated);
  ASSERT_EQ(stats.truncated, out.back().truncated);
  ASSERT_NEAR(stats.tracker_return, tracker_return, 1e-9 * (1 + std::abs(tracker_return)));
  ASSERT_NEAR(stats.target_return, target_return, 1e-9 * (1 + std::abs(target_return)));
}

// Random episodes under the given rules, then the same seeds again on a second Match:
// trajectories must be bit-identical; different seeds must give different episodes.
void check_rollouts(const WorldFactory& make_world, const RewardFactory& make_reward,
                    const ConformanceOptions& opts) {
  auto a = make_random_match(make_world, make_reward, opts.rules);
  auto b = make_random_match(make_world, make_reward, opts.rules);
  std::vector<StepRecord> ra, rb;
  std::vector<std::vector<StepRecord>> episodes;
  for (int i = 0; i < opts.episodes; ++i) {
    const uint64_t seed = derive_seed(opts.seed, uint64_t(i));
    SCOPED_TRACE("episode " + std::to_string(i) + " seed " + std::to_string(seed));
    ASSERT_NO_FATAL_FAILURE(play_checked(*a, seed, opts, ra));
    ASSERT_NO_FATAL_FAILURE(play_checked(*b, seed, opts, rb));
    ASSERT_EQ(ra.size(), rb.size()) << "same seed, different episode lengths";
    for (size_t s = 0; s < ra.size(); ++s) {
      ASSERT_TRUE(same(ra[s], rb[s]))
          << "same seed, trajectories differ at record " << s << " (0 = after reset)";
    }
    episodes.push_back(ra);
  }
  if (episodes.size() >= 2) {
    for (size_t i = 1; i < episodes.size(); ++i) {
      const auto& x = episodes[0];
      const auto& y = episodes[i];
      bool identical = x.size() == y.size();
      for (size_t s = 0; identical && s < x.size(); ++s) identical = same(x[s], y[s]);
      EXPECT_FALSE(identical) << "episodes 0 and " << i << " (different seeds) are identical";
    }
  }
  // Replaying an earlier seed after other episodes reproduces it: reset forgets history.
  ASSERT_NO_FATAL_FAILURE(play_checked(*a, derive_seed(opts.seed, 0), opts, ra));
  ASSERT_EQ(ra.size(), episodes[0].size());
  for (size_t s = 0; s < ra.size(); ++s) {
    ASSERT_TRUE(same(ra[s], episodes[0][s])) << "replayed seed differs at record " << s;
  }
}

// The episode flags: a target that is always lost terminates after exactly lost_steps
// steps; a target that is never lost is truncated at max_steps.
void check_episode_rules(const WorldFactory& make_world, const RewardFactory& make_reward,
                         const ConformanceOptions& opts) {
  std::vector<StepRecord> rec;
  EpisodeRules never = opts.rules;
  never.max_steps = opts.short_max_steps;
  never.lost_distance = 1e300;
  never.lost_reward = -1e300;
  auto m = make_random_match(make_world, make_reward, never);
  {
    SCOPED_TRACE("never-lost rules");
    ASSERT_NO_FATAL_FAILURE(play_checked(*m, derive_seed(opts.seed, 101), opts, rec));
    ASSERT_EQ(m->stats().length, never.max_steps);
    ASSERT_TRUE(m->stats().truncated);
    ASSERT_FALSE(m->stats().terminated);
    ASSERT_TRUE(m->stats().success);
  }
  EpisodeRules always = opts.rules;
  always.max_steps = opts.short_max_steps;
  always.lost_steps = std::min(always.lost_steps, opts.short_max_steps - 1);
  always.lost_distance = -1;
  always.lost_reward = 1e300;
  m = make_random_match(make_world, make_reward, always);
  {
    SCOPED_TRACE("always-lost rules");
    ASSERT_NO_FATAL_FAILURE(play_checked(*m, derive_seed(opts.seed, 102), opts, rec));
    ASSERT_EQ(m->stats().length, always.lost_steps);
    ASSERT_TRUE(m->stats().terminated);
    ASSERT_FALSE(m->stats().truncated);
    ASSERT_FALSE(m->stats().success);
  }
}

// World-level determinism without Match: two worlds, the same reset seed and the same
// actions give bit-identical observations and poses; resetting one instance again with the
// same seed gives the same start; a different seed gives a different start.
void check_world_replay(const WorldFactory& make_world, const ConformanceOptions& opts) {
  auto w1 = make_world();
  auto w2 = make_world();
  const WorldSpec& spec = w1->spec();
  ObsBuffers o1(spec, opts.guard_floats), o2(spec, opts.guard_floats);
  const uint64_t seed = derive_seed(opts.seed, 7);
  Rng r1(seed), r2(seed), actions(derive_seed(opts.seed, 8));
  w1->reset(r1);
  w2->reset(r2);
  for (int t = 0; t <= opts.determinism_steps; ++t) {
    SCOPED_TRACE("replay step " + std::to_string(t));
    for (Role r : kRoles) {
      ASSERT_NO_FATAL_FAILURE(observe_checked(*w1, r, o1.buf[r]));
      ASSERT_NO_FATAL_FAILURE(observe_checked(*w2, r, o2.buf[r]));
      ASSERT_EQ(0,
                std::memcmp(o1.buf[r].data(), o2.buf[r].data(), sizeof(float) * o1.buf[r].size()))
          << role_name(r) << " observations differ between two same-seed worlds";
      const Pose p1 = w1->pose(r), p2 = w2->pose(r);
      ASSERT_TRUE(same_bits(p1.x, p2.x) && same_bits(p1.y, p2.y) &&
                  same_bits(p1.yaw_deg, p2.yaw_deg))
          << role_name(r) << " poses differ between two same-seed worlds";
    }
    if (t == opts.determinism_steps) break;
    JointAction a;
    for (Role r : kRoles)
      a[r] = static_cast<int>(actions.uniform_int(uint64_t(spec.num_actions[r])));
    w1->step(a);
    w2->step(a);
  }

  // Reset forgets history; a different seed gives a different start state.
  auto start_signature = [&](World& w, uint64_t s) {
    Rng rng(s);
    w.reset(rng);
    std::vector<uint64_t> sig;
    for (Role r : kRoles) {
      o1.buf[r].arm();
      w.observe(r, o1.buf[r].data());
      sig.push_back(o1.buf[r].hash());
      sig.push_back(std::bit_cast<uint64_t>(w.pose(r).x));
      sig.push_back(std::bit_cast<uint64_t>(w.pose(r).y));
      sig.push_back(std::bit_cast<uint64_t>(w.pose(r).yaw_deg));
    }
    return sig;
  };
  const auto fresh = start_signature(*w2, seed);
  EXPECT_EQ(start_signature(*w1, seed), fresh) << "reset(seed) after an episode differs from "
                                                  "reset(seed) on a fresh world";
  int differing = 0;
  for (uint64_t k = 1; k <= 4; ++k) {
    differing += start_signature(*w1, derive_seed(opts.seed, 7, k)) != fresh;
  }
  EXPECT_EQ(differing, 4) << "different reset seeds gave the same start state";
}

// Odds and ends of the WorldView contract.
void check_view_hooks(const WorldFactory& make_world, const ConformanceOptions& opts) {
  auto w = make_world();
  const WorldSpec& spec = w->spec();
  Rng rng(derive_seed(opts.seed, 9));
  w->reset(rng);

  const TopDown td = w->top_down();
  EXPECT_GT(td.image.width, 0);
  EXPECT_GT(td.image.height, 0);
  EXPECT_EQ(td.image.pixels.size(), size_t(td.image.width) * td.image.height * 3);
  EXPECT_GT(td.pixels_per_unit, 0);
  for (Role r : kRoles) {
    const Pose p = w->pose(r);
    EXPECT_TRUE(td.image.inside(int(std::floor(td.px(p.x))), int(std::floor(td.py(p.y)))))
        << role_name(r) << " pose maps outside the top-down picture";
  }

  const Occupancy& occ = w->occupancy();
  ASSERT_GT(occ.width(), 0);
  ASSERT_GT(occ.height(), 0);
  for (int i = 0; i < 50; ++i) {
    const double x = occ.center_x({int(rng.uniform_int(uint64_t(occ.width()))), 0});
    const double y = occ.center_y({0, int(rng.uniform_int(uint64_t(occ.height())))});
    for (Role r : kRoles) {
      const int a = w->action_toward(r, x, y);
      EXPECT_GE(a, 0);
      EXPECT_LT(a, spec.num_actions[r]);
    }
  }

  if (spec.noop_action >= 0) {
    for (int i = 0; i < 20; ++i) {
      const PerRole<Pose> before = {w->pose(Role::kTracker), w->pose(Role::kTarget)};
      w->step({spec.noop_action, spec.noop_action});
      for (Role r : kRoles) {
        const Pose p = w->pose(r);
        EXPECT_NEAR(p.x, before[r].x, opts.noop_tolerance) << "noop moved the " << role_name(r);
        EXPECT_NEAR(p.y, before[r].y, opts.noop_tolerance) << "noop moved the " << role_name(r);
      }
    }
  }
}

// render_view of a world that declares a view: exactly width x height x 3 bytes written,
// every one (two fills of the buffer give the same picture) and none outside (guard bytes).
void check_pictures(const WorldFactory& make_world, const ConformanceOptions& opts) {
  auto w = make_world();
  const WorldSpec& spec = w->spec();
  Rng rng(derive_seed(opts.seed, 10));
  w->reset(rng);
  constexpr uint8_t kGuardByte = 0xa5;
  for (int t = 0; t < 6; ++t) {
    for (Role r : kRoles) {
      if (!w->has_view(r)) continue;
      SCOPED_TRACE(std::string(role_name(r)) + " render_view after " + std::to_string(t) +
                   " steps");
      const size_t size = size_t(spec.view[r].width) * spec.view[r].height * 3;
      const size_t guard = size_t(opts.guard_bytes);
      std::vector<uint8_t> first;
      for (uint8_t fill : {uint8_t(0x00), uint8_t(0xff)}) {
        std::vector<uint8_t> raw(size + 2 * guard, kGuardByte);
        std::fill(raw.begin() + guard, raw.begin() + guard + size, fill);
        w->render_view(r, raw.data() + guard);
        for (size_t i = 0; i < guard; ++i) {
          ASSERT_EQ(raw[i], kGuardByte)
              << "render_view wrote " << guard - i << " bytes before its buffer";
          ASSERT_EQ(raw[guard + size + i], kGuardByte)
              << "render_view wrote past its " << size << "-byte buffer, at offset " << size + i;
        }
        std::vector<uint8_t> picture(raw.begin() + guard, raw.begin() + guard + size);
        if (first.empty()) {
          first = std::move(picture);
          continue;
        }
        size_t i = 0;
        while (i < size && first[i] == picture[i]) ++i;
        ASSERT_EQ(i, size) << "byte " << i << " of the " << spec.view[r].width << " x "
                           << spec.view[r].height << " picture is left unwritten or differs "
                           << "between two calls in one state";
      }
    }
    JointAction a;
    for (Role r : kRoles) a[r] = int(rng.uniform_int(uint64_t(spec.num_actions[r])));
    w->step(a);
  }
}

}  // namespace

void check_world_conformance(const WorldFactory& make_world, const RewardFactory& make_reward,
                             const ConformanceOptions& opts) {
  ASSERT_GE(opts.episodes, 1);
  ASSERT_GE(opts.short_max_steps, 2);
  {
    auto w = make_world();
    ASSERT_NE(w, nullptr);
    SCOPED_TRACE("world '" + w->spec().name + "'");
    ASSERT_NO_FATAL_FAILURE(check_spec(w->spec()));
  }
  ASSERT_NO_FATAL_FAILURE(check_rollouts(make_world, make_reward, opts));
  ASSERT_NO_FATAL_FAILURE(check_episode_rules(make_world, make_reward, opts));
  ASSERT_NO_FATAL_FAILURE(check_world_replay(make_world, opts));
  ASSERT_NO_FATAL_FAILURE(check_view_hooks(make_world, opts));
  ASSERT_NO_FATAL_FAILURE(check_pictures(make_world, opts));
}

std::unique_ptr<RewardShape> registered_reward(const std::string& name, const WorldSpec& world) {
  const RewardEntry& e = Registry::global().rewards.get(name);
  ParamSpecs specs = e.params;
  if (e.adapt_defaults) e.adapt_defaults(world, specs);
  return e.make(Params::defaults(specs, "reward '" + name + "'"));
}

}  // namespace advat
