#include "advat/vector_env.h"

#include <algorithm>
#include <cstring>
#include <utility>

#include "advat/error.h"
#include "advat/registry.h"
#include "advat/rng.h"

namespace advat {

Scenario with_stand_ins(Scenario s, const std::vector<Role>& from_caller,
                        const std::string& stand_in) {
  const PolicyEntry& entry = Registry::global().policies.get(stand_in);
  for (Role r : from_caller)
    s.agent[r] = Component{stand_in, Params::defaults(entry.params, role_name(r))};
  return s;
}

int default_vector_threads(int num_envs) {
  const int cores = int(std::max(1u, std::thread::hardware_concurrency()));
  return std::clamp(num_envs / kEnvsPerThread, 1, cores);
}

VectorEnv::VectorEnv(const Scenario& scenario, int num_envs, int threads,
                     std::optional<Role> learner, const std::string& stand_in)
    : scenario_(scenario), learner_(learner) {
  if (num_envs < 1)
    throw Error("vector_env: num_envs must be at least 1, got " + std::to_string(num_envs));
  if (threads < 0)
    throw Error("vector_env: threads must be at least 1 (0: by num_envs), got " +
                std::to_string(threads));
  threads_ = std::min(threads == 0 ? default_vector_threads(num_envs) : threads, num_envs);
  const Scenario played = with_stand_ins(
      scenario_,
      learner ? std::vector<Role>{*learner} : std::vector<Role>{kRoles.begin(), kRoles.end()},
      stand_in);
  for (int i = 0; i < num_envs; ++i) matches_.push_back(make_match(played));
  const size_t n = size_t(num_envs);
  for (Role r : kRoles) {
    obs[r].assign(n * spec().observation[r].size(), 0.0f);
    final_obs[r].assign(obs[r].size(), 0.0f);
  }
  reward.assign(2 * n, 0.0f);
  terminated.assign(n, 0);
  truncated.assign(n, 0);
  visible.assign(n, 0);
  distance.assign(n, 0.0f);
  angle.assign(n, 0.0f);
  lost_steps.assign(n, 0);
  t.assign(n, 0);
  episode_return.assign(n, 0.0f);
  episode_length.assign(n, 0);
  tracker_action.assign(n, -1);
  episode_.assign(n, 0);
  chunk_ = std::max(1, num_envs / (4 * threads_));
  num_chunks_ = (num_envs + chunk_ - 1) / chunk_;
  next_chunk_ = num_chunks_;  // nothing to do until the first step
  for (int k = 1; k < threads_; ++k) workers_.emplace_back(&VectorEnv::worker, this);
}

VectorEnv::~VectorEnv() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  start_.notify_all();
  for (auto& w : workers_) w.join();
}

void VectorEnv::reset(uint64_t seed) {
  std::lock_guard<std::mutex> call(call_);
  seed_ = seed;
  for (int i = 0; i < num_envs(); ++i) {
    episode_[i] = uint64_t(i);
    matches_[i]->reset(derive_seed(seed_, episode_[i]));
    reward[2 * i] = reward[2 * i + 1] = 0.0f;
    terminated[i] = truncated[i] = 0;
    after_reset(i);
  }
}

void VectorEnv::after_reset(int i) {
  Match& m = *matches_[i];
  const Transition& tr = m.last();
  distance[i] = float(tr.relation.rho);
  angle[i] = float(tr.relation.theta);
  visible[i] = tr.relation.in_view;
  lost_steps[i] = 0;
  t[i] = 0;
  if (learner_ == Role::kTarget) tracker_action[i] = m.act(Role::kTracker);
  write_obs(i, obs);
}

void VectorEnv::write_obs(int i, PerRole<std::vector<float>>& to) {
  for (Role r : kRoles) {
    const size_t size = size_t(spec().observation[r].size());
    std::memcpy(to[r].data() + size * i, matches_[i]->observation(r), sizeof(float) * size);
  }
}

void VectorEnv::step_env(int i) {
  Match& m = *matches_[i];
  JointAction a;
  if (!learner_) {
    a.tracker = int(actions_[2 * i]);
    a.target = int(actions_[2 * i + 1]);
  } else if (*learner_ == Role::kTracker) {
    a.tracker = int(actions_[i]);
    a.target = m.act(Role::kTarget, a.tracker);
  } else {
    a.tracker = tracker_action[i];
    a.target = int(actions_[i]);
  }
  const Transition& tr = m.step(a);
  reward[2 * i] = float(tr.reward.tracker);
  reward[2 * i + 1] = float(tr.reward.target);
  terminated[i] = tr.terminated;
  truncated[i] = tr.truncated;
  if (!tr.done()) {
    distance[i] = float(tr.relation.rho);
    angle[i] = float(tr.relation.theta);
    visible[i] = tr.relation.in_view;
    lost_steps[i] = tr.lost_steps;
    t[i] = tr.t + 1;
    if (learner_ == Role::kTarget) tracker_action[i] = m.act(Role::kTracker);
    write_obs(i, obs);
    return;
  }
  write_obs(i, final_obs);  // before the reset replaces the world's state
  episode_return[i] = float(m.stats().tracker_return);
  episode_length[i] = m.stats().length;
  episode_[i] += uint64_t(num_envs());
  m.reset(derive_seed(seed_, episode_[i]));
  after_reset(i);
}

void VectorEnv::run_chunks() {
  for (;;) {
    // Counted before taking a chunk, so step() cannot return while one is being stepped.
    in_flight_.fetch_add(1);
    const int64_t c = next_chunk_.fetch_add(1);
    if (c < num_chunks_) {
      const int begin = int(c) * chunk_, end = std::min(num_envs(), begin + chunk_);
      try {
        for (int i = begin; i < end; ++i) step_env(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex_);
        if (!error_) error_ = std::current_exception();
      }
    }
    if (in_flight_.fetch_sub(1) == 1) {
      std::lock_guard<std::mutex> lock(mutex_);
      finished_.notify_one();
    }
    if (c >= num_chunks_) return;
  }
}

void VectorEnv::worker() {
  uint64_t seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
    }
    run_chunks();
  }
}

void VectorEnv::step(const int64_t* actions) {
  // Two steps at once would hand the same chunks and matches to two pools' worth of
  // threads (a double free in the matches): callers take turns.
  std::lock_guard<std::mutex> call(call_);
  // Checked here, not in the workers, so that a bad action leaves every env unstepped.
  const int per_env = learner_ ? 1 : 2;
  for (int i = 0; i < num_envs(); ++i) {
    for (int j = 0; j < per_env; ++j) {
      const Role r = learner_ ? *learner_ : kRoles[j];
      const int64_t a = actions[per_env * i + j];
      if (a < 0 || a >= spec().num_actions[r])
        throw Error("vector_env: env " + std::to_string(i) + "'s " + role_name(r) + " action " +
                    std::to_string(a) + " is out of range: the world has " +
                    std::to_string(spec().num_actions[r]) + " actions");
    }
  }
  actions_ = actions;
  next_chunk_.store(0);
  if (threads_ > 1) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++generation_;
    }
    start_.notify_all();
  }
  run_chunks();
  {
    std::unique_lock<std::mutex> lock(mutex_);
    finished_.wait(lock, [&] { return in_flight_.load() == 0; });
  }
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

}  // namespace advat
