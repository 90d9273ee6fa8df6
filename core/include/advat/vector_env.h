// B matches of one scenario stepped together by a fixed pool of threads, writing
// observations, rewards and episode ends into buffers allocated once (Python wraps them as
// numpy arrays without copying; a batched learner reads them in place). Finished episodes
// reset at once (auto-reset). Results do not depend on the number of threads.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "advat/config.h"
#include "advat/match.h"

namespace advat {

// The scenario with the registry's policy `stand_in` (default parameters) in the roles the
// caller plays: their scenario policy is never asked, and a learner without a checkpoint (a
// training scenario) could not even be built. Throws Error if stand_in is not registered.
Scenario with_stand_ins(Scenario s, const std::vector<Role>& from_caller,
                        const std::string& stand_in);

// Worker threads for B envs when the caller does not say: one per kEnvsPerThread envs, at
// most one per core. Handing a few envs to a second thread costs more than it saves.
inline constexpr int kEnvsPerThread = 128;
int default_vector_threads(int num_envs);

class VectorEnv {
 public:
  // learner: the role that takes actions from the caller, the other one played by the
  // scenario's policy; unset: both roles take actions from the caller. stand_in: a
  // registered policy built in the caller's roles and never asked (see with_stand_ins).
  // threads: 0 picks default_vector_threads(num_envs). Throws Error on bad arguments.
  VectorEnv(const Scenario& scenario, int num_envs, int threads, std::optional<Role> learner,
            const std::string& stand_in);
  ~VectorEnv();
  VectorEnv(const VectorEnv&) = delete;
  VectorEnv& operator=(const VectorEnv&) = delete;

  // Env i starts episode i of `advat eval --seed seed`; its next episodes are i + N, i + 2N...
  void reset(uint64_t seed);
  // actions: num_envs x 2 (tracker, target) when both roles learn, else num_envs values.
  // Throws Error (every env left unstepped) if an action is out of range.
  // reset() and step() may be called from several threads: the calls take turns (a lock
  // held across each), since the pool and the matches serve one step at a time.
  void step(const int64_t* actions);

  int num_envs() const { return int(matches_.size()); }
  int threads() const { return threads_; }
  std::optional<Role> learner() const { return learner_; }
  const Scenario& scenario() const { return scenario_; }
  const WorldSpec& spec() const { return matches_[0]->world().spec(); }

  // Per-env outputs of the last reset/step; after an episode end they hold the ended step's
  // reward and flags but the new episode's observation.
  PerRole<std::vector<float>> obs;
  std::vector<float> reward;  // num_envs x 2
  std::vector<uint8_t> terminated, truncated, visible;
  std::vector<float> distance, angle;
  std::vector<int32_t> lost_steps, t;
  // Of the episode that ended at the last step (valid where terminated or truncated).
  PerRole<std::vector<float>> final_obs;  // its last observation, laid out as obs
  std::vector<float> episode_return;      // tracker's summed reward
  std::vector<int32_t> episode_length;
  // learner == target: the tracker's action already chosen for the next step.
  std::vector<int32_t> tracker_action;

 private:
  void run_chunks();
  void step_env(int i);
  void after_reset(int i);
  void write_obs(int i, PerRole<std::vector<float>>& to);  // env i's observations
  void worker();

  Scenario scenario_;
  std::vector<std::unique_ptr<Match>> matches_;
  std::optional<Role> learner_;
  uint64_t seed_ = 1;
  std::vector<uint64_t> episode_;  // episode index each env is playing
  const int64_t* actions_ = nullptr;

  int threads_ = 1;
  std::vector<std::thread> workers_;
  std::mutex call_;  // held across a whole reset() or step()
  std::mutex mutex_;
  std::condition_variable start_, finished_;
  uint64_t generation_ = 0;
  bool stop_ = false;
  // A step is cut into chunks of contiguous envs that every thread, the caller's included,
  // takes in turn until none is left, so that a worker the OS schedules late (a loaded
  // machine) delays nothing: the others do its share.
  int chunk_ = 1, num_chunks_ = 1;
  std::atomic<int64_t> next_chunk_{0};
  std::atomic<int> in_flight_{0};
  std::exception_ptr error_;  // the first one of this step
};

}  // namespace advat
