// The `a3c` policy: a Conv-LSTM actor-critic agent (paper 4.3). In a training scenario an
// a3c agent without a checkpoint is one that learns; with `checkpoint:` it plays the
// trained weights (greedy by default, as the paper's evaluation).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "a3c/nn/network.h"
#include "a3c/shared_adam.h"
#include "advat/config.h"
#include "advat/policy.h"

namespace advat::a3c {

using Net = nn::Network<float>;

// One a3c agent's resolved settings: its network and its learning hyper-parameters.
struct AgentSetup {
  Role role = Role::kTracker;
  std::string network;       // built-in spec name or YAML path, as configured
  std::string network_yaml;  // the spec text
  nn::NetSpec spec;          // with tracker_aware / trp switches applied
  nn::NetIo io;
  double lr = 1e-3, entropy = 0.01, trp_weight = 1.0;
  bool greedy = true;
  std::string checkpoint;
};

inline constexpr const char* kPolicyName = "a3c";

// True if this scenario agent is an a3c agent that learns (no checkpoint).
bool learns(const Component& agent);
// Reads an a3c agent's params; checks the tracker is not made tracker-aware.
AgentSetup agent_setup(const Component& agent, Role role, const WorldSpec& world);
std::shared_ptr<const Net> build_network(const AgentSetup& s);

int greedy_action(const float* logits, int n);
int sample_action(const float* logits, int n, Rng& rng);

// Plays fixed weights (validation and evaluation); keeps only the LSTM state.
class NetPolicy : public Policy {
 public:
  NetPolicy(std::shared_ptr<const Net> net, FloatVec params, bool greedy);
  void reset() override { state_.reset(); }
  int act(const PolicyInput& in, Rng& rng) override;

 private:
  std::shared_ptr<const Net> net_;
  FloatVec params_;
  bool greedy_;
  nn::LstmState<float> state_;
  nn::Rollout<float> scratch_;
};

// Acts during training with a worker's local weights, recording each step for BPTT.
class LearningPolicy : public Policy {
 public:
  LearningPolicy(std::shared_ptr<const Net> net, const float* local_params, int rollout_steps);
  void reset() override { state_.reset(); }
  int act(const PolicyInput& in, Rng& rng) override;

  // Starts a new rollout (keeps the LSTM state: it carries across updates).
  void begin_rollout();
  nn::Rollout<float>& rollout() { return rollout_; }
  const std::vector<int>& actions() const { return actions_; }
  // V(s) of the observation the agent will act on next, without recording (bootstrap).
  float bootstrap_value(const float* observation, const float* tracker_observation,
                        int tracker_action);
  const Net& net() const { return *net_; }

 private:
  std::shared_ptr<const Net> net_;
  const float* params_;
  nn::LstmState<float> state_;
  nn::Rollout<float> rollout_, scratch_;
  std::vector<int> actions_;
};

}  // namespace advat::a3c
