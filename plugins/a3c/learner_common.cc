#include "a3c/learner_common.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "advat/error.h"

namespace advat::a3c {
namespace {

namespace fs = std::filesystem;

PerRole<std::shared_ptr<const Net>> nets_of(const LearningAgents& agents) {
  PerRole<std::shared_ptr<const Net>> nets{nullptr, nullptr};
  for (const auto& a : agents) nets[a->setup.role] = a->net;
  return nets;
}

// The shared weights (and Adam moments) of every learning agent at one moment.
class AgentsSnapshot : public TrainingSnapshot {
 public:
  AgentsSnapshot(Checkpoint c, PerRole<std::shared_ptr<const Net>> nets)
      : c_(std::move(c)), nets_(std::move(nets)) {}
  std::unique_ptr<Policy> tracker_policy() const override { return policy(Role::kTracker); }
  std::unique_ptr<Policy> target_policy() const override { return policy(Role::kTarget); }
  // Sampling, as the agent played while it learned.
  std::unique_ptr<Policy> opponent_policy(Role r) const override { return policy(r, false); }
  void save(const std::string& path, const TrainingProgress& p) const override {
    Checkpoint c = c_;
    c.global_updates = p.global_updates;
    c.env_steps = p.env_steps;
    c.wall_seconds = p.wall_seconds;
    c.best_validation_ar = p.best_validation_ar;
    c.validations = p.validations;
    save_checkpoint(path, c);
  }

 private:
  std::unique_ptr<Policy> policy(Role r, bool greedy = true) const {
    const AgentCheckpoint* a = c_.find(role_name(r));
    if (!a)
      throw Error(fmt::format("this run's {} does not learn; it has no snapshot", role_name(r)));
    return std::make_unique<NetPolicy>(nets_[r], a->params, greedy);
  }

  Checkpoint c_;
  PerRole<std::shared_ptr<const Net>> nets_;
};

}  // namespace

LearningAgent* find_agent(const LearningAgents& agents, Role r) {
  for (const auto& a : agents)
    if (a->setup.role == r) return a.get();
  return nullptr;
}

ParamSpecs loss_and_adam_params() {
  return {
      ParamSpec::Double("gamma", 0.9, 0, 1, "discount factor"),
      ParamSpec::Double("tau", 1.0, 0, 1, "GAE parameter"),
      ParamSpec::Double("value_weight", 0.5, 0, 1e9,
                        "weight of the critic loss sum 0.5 * adv^2 (reference: 0.5)"),
      ParamSpec::Double("adam_beta1", 0.9, 0, 1, "Adam beta1"),
      ParamSpec::Double("adam_beta2", 0.999, 0, 1, "Adam beta2"),
      ParamSpec::Double("adam_eps", 1e-3, 0, 1, "Adam epsilon (reference: 1e-3)"),
      ParamSpec::Bool("amsgrad", true, "AMSGrad variant of Adam (reference: on)"),
  };
}

void read_loss_and_adam(const Params& p, nn::A3cLossConfig& loss, AdamConfig& adam) {
  loss.gamma = p.get_double("gamma");
  loss.tau = p.get_double("tau");
  loss.value_weight = p.get_double("value_weight");
  adam.beta1 = p.get_double("adam_beta1");
  adam.beta2 = p.get_double("adam_beta2");
  adam.eps = p.get_double("adam_eps");
  adam.amsgrad = p.get_bool("amsgrad");
}

Role validated_role(const TrainRun& run) {
  const Scenario& s = run.train;
  if (learns(s.agent.tracker)) return Role::kTracker;
  if (!learns(s.agent.target))
    throw Error(fmt::format(
        "{}: nothing to train: neither the tracker ('{}') nor the target ('{}') is an a3c "
        "agent without a checkpoint",
        s.source, s.agent.tracker.name, s.agent.target.name));
  // Validating the target against the validation scenario's own tracker would pick the
  // target that beats some other tracker, not the frozen one it trains against.
  if (!run.validate_against_training_opponent)
    throw Error(fmt::format(
        "{}: the tracker is frozen ('{}' does not learn) and only the target learns; validate "
        "the target against that tracker with validation.opponent=training",
        s.source, s.agent.tracker.name));
  return Role::kTarget;
}

namespace {

// learner.warm_start: the role's weights from a checkpoint, with a fresh optimiser.
void warm_start(const std::string& path, Role r, SharedParams& shared) {
  const Checkpoint c = load_checkpoint(path);
  const AgentCheckpoint* ac = c.find(role_name(r));
  if (!ac || ac->params.size() != shared.params.size())
    throw Error(
        fmt::format("learner.warm_start {}: {}; expected a checkpoint of this run's {} "
                    "network ({} weights)",
                    path,
                    ac ? fmt::format("its {} has {} weights", role_name(r), ac->params.size())
                       : fmt::format("holds no {}", role_name(r)),
                    role_name(r), shared.params.size()));
  shared.params = ac->params;
}

}  // namespace

LearningAgents make_learning_agents(const TrainRun& run, const AdamConfig& adam) {
  const Scenario& s = run.train;
  LearningAgents agents;
  for (Role r : kRoles) {
    if (!learns(s.agent[r])) continue;
    auto a = std::make_unique<LearningAgent>();
    a->setup = agent_setup(s.agent[r], r, s.world_spec);
    a->net = build_network(a->setup);
    a->shared = std::make_unique<SharedParams>(a->net->num_params());
    Rng init(derive_seed(run.seed, kInitStream, uint64_t(index(r))));
    a->net->init_params(a->shared->params.data(), init);
    if (!run.warm_start.empty() && !run.resume) warm_start(run.warm_start, r, *a->shared);
    a->adam = adam;
    a->adam.lr = a->setup.lr;
    agents.push_back(std::move(a));
  }
  return agents;
}

TrainingProgress resume_agents(const TrainRun& run, LearningAgents& agents) {
  TrainingProgress progress;
  if (!run.resume) return progress;
  const std::string path = (fs::path(run.out_dir) / "last.ckpt").string();
  Checkpoint c = load_checkpoint(path);
  for (auto& a : agents) {
    const AgentCheckpoint* ac = c.find(role_name(a->setup.role));
    if (!ac || ac->params.size() != a->shared->params.size())
      throw Error(
          fmt::format("{}: does not match this run's {} network; resume needs the same config",
                      path, role_name(a->setup.role)));
    a->shared->params = ac->params, a->shared->m = ac->m, a->shared->v = ac->v,
    a->shared->vmax = ac->vmax;
    a->shared->step = ac->adam_step;
  }
  progress.global_updates = c.global_updates;
  progress.env_steps = c.env_steps;
  progress.wall_seconds = c.wall_seconds;
  progress.best_validation_ar = c.best_validation_ar;
  progress.validations = c.validations;
  return progress;
}

Checkpoint agents_checkpoint(const TrainRun& run, const LearningAgents& agents) {
  Checkpoint c;
  c.config = run.resolved;
  for (const auto& a : agents) {
    AgentCheckpoint ac;
    ac.role = role_name(a->setup.role);
    ac.network_yaml = a->setup.network_yaml;
    ac.observation = a->setup.io.observation;
    ac.num_actions = a->setup.io.num_actions;
    ac.tracker_aware = a->setup.spec.tracker_aware;
    ac.trp = a->setup.spec.trp;
    a->shared->copy_state(ac.params, ac.m, ac.v, ac.vmax);
    ac.adam_step = a->shared->step.load();
    for (float x : ac.params)
      if (!std::isfinite(x))
        throw Error(fmt::format("the {}'s weights hold NaN or inf; not saved", ac.role));
    c.agents.push_back(std::move(ac));
  }
  return c;
}

Checkpoint load_pool_checkpoint(const std::string& path, const LearningAgents& agents) {
  Checkpoint c = load_checkpoint(path);
  for (const auto& a : agents) {
    AgentCheckpoint* ac = nullptr;
    for (auto& x : c.agents)
      if (x.role == role_name(a->setup.role)) ac = &x;
    if (!ac || ac->params.size() != a->shared->params.size())
      throw Error(
          fmt::format("{}: does not match this run's {} network", path, role_name(a->setup.role)));
    FloatVec().swap(ac->m), FloatVec().swap(ac->v), FloatVec().swap(ac->vmax);
  }
  return c;
}

std::unique_ptr<TrainingSnapshot> make_snapshot(Checkpoint c, const LearningAgents& agents) {
  return std::make_unique<AgentsSnapshot>(std::move(c), nets_of(agents));
}

std::string agents_summary(const TrainRun& run, const LearningAgents& agents) {
  const LearningAgent* tracker = find_agent(agents, Role::kTracker);
  const LearningAgent* target = find_agent(agents, Role::kTarget);
  return fmt::format(
      "tracker: {}{}",
      tracker ? fmt::format("{} ({} weights)", tracker->setup.network, tracker->net->num_params())
              : fmt::format("{} (frozen)", run.train.agent.tracker.name),
      target ? fmt::format("; target learns: {} ({} weights, tracker_aware={}, trp={})",
                           target->setup.network, target->net->num_params(),
                           target->setup.spec.tracker_aware, target->setup.spec.trp)
             : fmt::format("; target: {} (scripted)", run.train.agent.target.name));
}

float clip_scale(double grad_clip, double norm2) {
  return grad_clip > 0 && norm2 > grad_clip * grad_clip ? float(grad_clip / std::sqrt(norm2)) : 1.f;
}

void add_loss_statistics(TrainingSession& session, Role role, bool trp,
                         const nn::A3cLossTerms& terms, double steps) {
  const std::string r = role_name(role);
  if (trp) session.add_statistic("target_trp_loss", terms.trp_loss / steps);
  session.add_statistic(r + "_entropy", terms.entropy / steps);
  session.add_statistic(r + "_value_loss", terms.value_loss / steps);
}

}  // namespace advat::a3c
