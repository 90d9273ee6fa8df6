// What the a3c and a2c learners share: their learning agents (built, resumed and
// snapshotted the same way, so that both write the same a3c checkpoints), the rule for which
// role is validated, the loss's and Adam's settings, and the per-update statistics.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "a3c/agent.h"
#include "a3c/checkpoint.h"
#include "a3c/nn/a3c_loss.h"
#include "a3c/shared_adam.h"
#include "advat/learner.h"
#include "advat/training_session.h"

namespace advat::a3c {

// Network init's seed stream: the same in both learners, so the same seed starts them from
// the same weights.
inline constexpr uint64_t kInitStream = 3;
static_assert(kValidationSeedStream != kInitStream);

// A learning agent's network, settings and shared state (weights and Adam moments).
struct LearningAgent {
  AgentSetup setup;
  std::shared_ptr<const Net> net;
  std::unique_ptr<SharedParams> shared;
  AdamConfig adam;
};
using LearningAgents = std::vector<std::unique_ptr<LearningAgent>>;  // tracker first

// The learning agent of role r; null when r does not learn.
LearningAgent* find_agent(const LearningAgents& agents, Role r);

// gamma, tau, value_weight and Adam's settings: the params both learners declare alike.
ParamSpecs loss_and_adam_params();
void read_loss_and_adam(const Params& p, nn::A3cLossConfig& loss, AdamConfig& adam);

// The tracker when it learns, else the target; throws when nothing learns, or when only the
// target learns but is not validated against the frozen tracker it trains against.
Role validated_role(const TrainRun& run);

// The run's learning agents with their initial weights (stream kInitStream).
LearningAgents make_learning_agents(const TrainRun& run, const AdamConfig& adam);
// On resume, loads RUN/last.ckpt into the agents and returns its counters; else zeros.
TrainingProgress resume_agents(const TrainRun& run, LearningAgents& agents);

// The agents' weights and Adam moments as a checkpoint; throws on NaN or inf weights.
Checkpoint agents_checkpoint(const TrainRun& run, const LearningAgents& agents);
// A snapshot playing checkpoint c with the agents' networks.
std::unique_ptr<TrainingSnapshot> make_snapshot(Checkpoint c, const LearningAgents& agents);
// An opponent-pool snapshot read back (learner.opponent_pool): only the weights (the pool
// plays them, never resumes their training; the Adam moments are dropped), checked against
// the run's networks. Throws advat::Error naming the file.
Checkpoint load_pool_checkpoint(const std::string& path, const LearningAgents& agents);

// "tracker: ...; target ...": what learns, for the line a training starts with.
std::string agents_summary(const TrainRun& run, const LearningAgents& agents);

// The factor that clips a gradient of squared norm norm2 to grad_clip (0: off).
float clip_scale(double grad_clip, double norm2);
// The role's entropy, value (and TRP) losses of one update, per step, into metrics.csv.
void add_loss_statistics(TrainingSession& session, Role role, bool trp,
                         const nn::A3cLossTerms& terms, double steps);

}  // namespace advat::a3c
