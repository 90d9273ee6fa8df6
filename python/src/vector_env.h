// N matches of one scenario stepped together in worker threads, writing observations,
// rewards and episode ends into buffers allocated once (the Python side wraps them as numpy
// arrays without copying). Finished episodes reset at once (auto-reset). No Python here, so
// the caller can release the GIL around step().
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

namespace advat::python {

// The scenario with the built-in `random` policy standing in for the roles Python plays:
// their scenario policy is never asked, and a learner without a checkpoint (a training
// scenario) could not even be built.
Scenario with_stand_ins(Scenario s, const std::vector<Role>& from_python);

class VectorEnv {
 public:
  // learner: which roles take actions from the caller; an unset role is played by the
  // scenario's policy. Both unset is not allowed (that is `advat eval`).
  VectorEnv(const std::string& scenario, const std::vector<std::string>& overrides, int num_envs,
            int threads, std::optional<Role> learner);
  ~VectorEnv();
  VectorEnv(const VectorEnv&) = delete;
  VectorEnv& operator=(const VectorEnv&) = delete;

  // Env i starts episode i of `advat eval --seed seed`; its next episodes are i + N, i + 2N...
  void reset(uint64_t seed);
  // actions: num_envs x 2 (tracker, target) when both roles learn, else num_envs values.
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
  std::vector<float> episode_return;  // tracker's summed reward
  std::vector<int32_t> episode_length;
  // learner == target: the tracker's action already chosen for the next step.
  std::vector<int32_t> tracker_action;

 private:
  void run_chunks();
  void step_env(int i);
  void after_reset(int i);
  void write_obs(int i);
  void worker();

  Scenario scenario_;
  std::vector<std::unique_ptr<Match>> matches_;
  std::optional<Role> learner_;
  uint64_t seed_ = 1;
  std::vector<uint64_t> episode_;  // episode index each env is playing
  const int64_t* actions_ = nullptr;

  int threads_ = 1;
  std::vector<std::thread> workers_;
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

}  // namespace advat::python
