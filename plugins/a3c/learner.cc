// The A3C learner (paper 4.3, Mnih et al. 2016): N worker threads, each with its own world
// and local copy of the weights, play 20-step rollouts and apply their gradients to the
// shared weights through shared Adam without a global lock (Hogwild). The tracker learns
// when it is an a3c agent without a checkpoint; the target learns too when it is one
// (AD-VAT), else it plays its scripted policy or checkpoint (the paper's Ram / Nav
// baselines). A frozen tracker (a checkpoint or a scripted policy) with a learning target
// trains a best response to that tracker (`advat exploit`): the target is then the
// validated role, and nothing of the tracker is ever saved. A "global update" is one worker's
// rollout update (of every learning agent at once). Validation, checkpoint rotation,
// metrics.csv, progress and the clean stop are the core's TrainingSession.
#include "advat/learner.h"

#include <fmt/format.h>

#include <cmath>
#include <cstring>
#include <filesystem>

#include "a3c/agent.h"
#include "a3c/checkpoint.h"
#include "a3c/nn/a3c_loss.h"
#include "a3c/shared_adam.h"
#include "advat/error.h"
#include "advat/registry.h"
#include "advat/training_session.h"

namespace advat::a3c {
namespace {

namespace fs = std::filesystem;

// Seed streams: workers' episodes, network init (the session validates on stream 2).
constexpr uint64_t kWorkerStream = 1, kInitStream = 3;
static_assert(kValidationSeedStream != kWorkerStream && kValidationSeedStream != kInitStream);

// The squared L2 norm in double, as 8 interleaved partial sums: the same order whatever the
// vector width, and vectorisable. (Eigen's cast<double>().squaredNorm() ran one scalar
// dependency chain: 19% of a 2D AD-VAT training's CPU time in perf.)
double squared_norm(const float* g, size_t n) {
  constexpr size_t kParts = 8;
  double part[kParts] = {};
  size_t i = 0;
  for (; i + kParts <= n; i += kParts)
    for (size_t j = 0; j < kParts; ++j) part[j] += double(g[i + j]) * double(g[i + j]);
  double sum = 0;
  for (const double p : part) sum += p;
  for (; i < n; ++i) sum += double(g[i]) * double(g[i]);
  return sum;
}

struct LearnerConfig {
  int rollout_steps = 20;
  nn::A3cLossConfig loss;
  AdamConfig adam;
  double grad_clip = 0;

  static LearnerConfig from(const Params& p) {
    LearnerConfig c;
    c.rollout_steps = int(p.get_int("rollout_steps"));
    c.loss.gamma = p.get_double("gamma");
    c.loss.tau = p.get_double("tau");
    c.loss.value_weight = p.get_double("value_weight");
    c.adam.beta1 = p.get_double("adam_beta1");
    c.adam.beta2 = p.get_double("adam_beta2");
    c.adam.eps = p.get_double("adam_eps");
    c.adam.amsgrad = p.get_bool("amsgrad");
    c.grad_clip = p.get_double("grad_clip");
    return c;
  }
};

// A learning agent's network, settings and shared state.
struct LearningAgent {
  AgentSetup setup;
  std::shared_ptr<const Net> net;
  std::unique_ptr<SharedParams> shared;
  AdamConfig adam;
};

struct WorkerAgent {
  LearningAgent* agent = nullptr;
  FloatVec local, rewards, trp_targets;
  FloatVec grads;  // zero between updates: the backward adds into it, adam_update zeroes it
  LearningPolicy* policy = nullptr;  // owned by the worker's match
};

// The shared weights (and Adam moments) of every learning agent at one moment.
class A3cSnapshot : public TrainingSnapshot {
 public:
  A3cSnapshot(Checkpoint c, PerRole<std::shared_ptr<const Net>> nets)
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

class A3cLearner : public Learner {
 public:
  explicit A3cLearner(const Params& p) : cfg_(LearnerConfig::from(p)) {}
  void train(const TrainRun& run) override;
  Role validated_role(const TrainRun& run) const override;

 private:
  TrainingProgress setup(const TrainRun& run);
  void worker_loop(TrainingSession& session, int w);
  bool update_agent(TrainingSession& session, WorkerAgent& wa, bool done, const Match& match, int w,
                    int64_t update);
  std::unique_ptr<TrainingSnapshot> snapshot() const;
  std::unique_ptr<TrainingSnapshot> load_pool_entry(const std::string& path) const;

  const TrainRun* run_ = nullptr;
  LearnerConfig cfg_;
  std::vector<std::unique_ptr<LearningAgent>> agents_;  // tracker first
  LearningAgent* tracker_ = nullptr;
  LearningAgent* target_ = nullptr;
  int64_t start_updates_ = 0;
};

ParamSpecs learner_params() {
  return {
      ParamSpec::Int("rollout_steps", 20, 1, 10000, "steps per rollout (paper: n = 20)"),
      ParamSpec::Double("gamma", 0.9, 0, 1, "discount factor"),
      ParamSpec::Double("tau", 1.0, 0, 1, "GAE parameter"),
      ParamSpec::Double("value_weight", 0.5, 0, 1e9,
                        "weight of the critic loss sum 0.5 * adv^2 (reference: 0.5)"),
      ParamSpec::Double("adam_beta1", 0.9, 0, 1, "Adam beta1"),
      ParamSpec::Double("adam_beta2", 0.999, 0, 1, "Adam beta2"),
      ParamSpec::Double("adam_eps", 1e-3, 0, 1, "Adam epsilon (reference: 1e-3)"),
      ParamSpec::Bool("amsgrad", true, "AMSGrad variant of Adam (reference: on)"),
      ParamSpec::Double("grad_clip", 0, 0, 1e9,
                        "clip each agent's gradient to this L2 norm; 0: off (the reference's "
                        "norm-50 clip is in effect never reached)"),
  };
}

Role A3cLearner::validated_role(const TrainRun& run) const {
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

// Builds the learning agents' networks and shared state; on resume loads RUN/last.ckpt and
// returns its counters.
TrainingProgress A3cLearner::setup(const TrainRun& run) {
  run_ = &run;
  const Scenario& s = run.train;
  validated_role(run);  // throws when there is nothing sensible to train
  for (Role r : kRoles) {
    if (!learns(s.agent[r])) continue;
    auto a = std::make_unique<LearningAgent>();
    a->setup = agent_setup(s.agent[r], r, s.world_spec);
    a->net = build_network(a->setup);
    a->shared = std::make_unique<SharedParams>(a->net->num_params());
    Rng init(derive_seed(run.seed, kInitStream, uint64_t(index(r))));
    a->net->init_params(a->shared->params.data(), init);
    a->adam = cfg_.adam;
    a->adam.lr = a->setup.lr;
    (r == Role::kTracker ? tracker_ : target_) = a.get();
    agents_.push_back(std::move(a));
  }
  TrainingProgress progress;
  if (!run.resume) return progress;
  const std::string path = (fs::path(run.out_dir) / "last.ckpt").string();
  Checkpoint c = load_checkpoint(path);
  for (auto& a : agents_) {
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

std::unique_ptr<TrainingSnapshot> A3cLearner::snapshot() const {
  Checkpoint c;
  c.config = run_->resolved;
  for (const auto& a : agents_) {
    AgentCheckpoint ac;
    ac.role = role_name(a->setup.role);
    ac.network_yaml = a->setup.network_yaml;
    ac.observation = a->setup.io.observation;
    ac.num_actions = a->setup.io.num_actions;
    ac.tracker_aware = a->setup.spec.tracker_aware;
    ac.trp = a->setup.spec.trp;
    ac.params = a->shared->params, ac.m = a->shared->m, ac.v = a->shared->v,
    ac.vmax = a->shared->vmax;
    ac.adam_step = a->shared->step.load();
    for (float x : ac.params)
      if (!std::isfinite(x))
        throw Error(fmt::format("the {}'s weights hold NaN or inf; not saved", ac.role));
    c.agents.push_back(std::move(ac));
  }
  return std::make_unique<A3cSnapshot>(
      std::move(c), PerRole<std::shared_ptr<const Net>>{tracker_ ? tracker_->net : nullptr,
                                                        target_ ? target_->net : nullptr});
}

// An opponent-pool snapshot read back: only the weights (the pool plays them, never
// resumes their training), checked against this run's networks.
std::unique_ptr<TrainingSnapshot> A3cLearner::load_pool_entry(const std::string& path) const {
  Checkpoint c = load_checkpoint(path);
  for (const auto& a : agents_) {
    AgentCheckpoint* ac = nullptr;
    for (auto& x : c.agents)
      if (x.role == role_name(a->setup.role)) ac = &x;
    if (!ac || ac->params.size() != a->shared->params.size())
      throw Error(
          fmt::format("{}: does not match this run's {} network", path, role_name(a->setup.role)));
    FloatVec().swap(ac->m), FloatVec().swap(ac->v), FloatVec().swap(ac->vmax);
  }
  return std::make_unique<A3cSnapshot>(
      std::move(c), PerRole<std::shared_ptr<const Net>>{tracker_ ? tracker_->net : nullptr,
                                                        target_ ? target_->net : nullptr});
}

// One agent's A3C update from the rollout its policy just recorded. Returns false (after
// session.fail()) on a non-finite loss or gradient.
bool A3cLearner::update_agent(TrainingSession& session, WorkerAgent& wa, bool done,
                              const Match& match, int w, int64_t update) {
  LearningPolicy& pol = *wa.policy;
  nn::Rollout<float>& ro = pol.rollout();
  const int T = ro.size();
  if (T == 0) return true;
  const Role role = wa.agent->setup.role;
  const Net& net = pol.net();
  float bootstrap = 0;
  if (!done) {
    const bool aware = net.tracker_aware();
    bootstrap = pol.bootstrap_value(match.observation(role),
                                    aware ? match.observation(Role::kTracker) : nullptr,
                                    aware ? match.last().action.tracker : -1);
  }
  nn::A3cLossConfig lc = cfg_.loss;
  lc.entropy_weight = wa.agent->setup.entropy;
  lc.trp_weight = wa.agent->setup.trp_weight;
  const bool trp = net.has_trp();
  nn::A3cLossTerms terms = nn::a3c_loss<float>(
      lc, T, net.num_actions(), ro.logits(), pol.actions().data(), ro.values(), wa.rewards.data(),
      bootstrap, trp ? ro.trp() : nullptr, trp ? wa.trp_targets.data() : nullptr, ro.d_logits(),
      ro.d_values(), trp ? ro.d_trp() : nullptr);
  net.backward(wa.local.data(), ro, ro.d_logits(), ro.d_values(), trp ? ro.d_trp() : nullptr,
               wa.grads.data());
  const double norm2 = squared_norm(wa.grads.data(), wa.grads.size());
  if (!std::isfinite(terms.total) || !std::isfinite(norm2)) {
    session.fail(fmt::format(
        "the {}'s {} became {} at global update {} (worker {}); stopped. The last "
        "good checkpoint is {}/last.ckpt and every finished row of metrics.csv is "
        "kept",
        role_name(role), std::isfinite(terms.total) ? "gradient" : "loss",
        std::isnan(terms.total) || std::isnan(norm2) ? "NaN" : "inf", update, w, run_->out_dir));
    return false;
  }
  const float clip = cfg_.grad_clip > 0 && norm2 > cfg_.grad_clip * cfg_.grad_clip
                         ? float(cfg_.grad_clip / std::sqrt(norm2))
                         : 1.f;
  wa.agent->shared->adam_update(wa.grads.data(), wa.agent->adam, clip);  // zeroes the grads
  const std::string r = role_name(role);
  if (trp) session.add_statistic("target_trp_loss", terms.trp_loss / T);
  session.add_statistic(r + "_entropy", terms.entropy / T);
  session.add_statistic(r + "_value_loss", terms.value_loss / T);
  return true;
}

void A3cLearner::worker_loop(TrainingSession& session, int w) {
  std::vector<WorkerAgent> was;
  PerRole<std::unique_ptr<Policy>> policies;
  PerRole<SeatPolicy*> seats;  // with an opponent pool: where a snapshot may sit
  for (auto& a : agents_) {
    WorkerAgent wa;
    wa.agent = a.get();
    wa.local = a->shared->params;
    wa.grads.assign(wa.local.size(), 0.f);
    wa.rewards.reserve(cfg_.rollout_steps);
    wa.trp_targets.reserve(cfg_.rollout_steps);
    // The local weights' buffer stays put when wa moves, so the policy may point at it.
    auto p = std::make_unique<LearningPolicy>(a->net, wa.local.data(), cfg_.rollout_steps);
    wa.policy = p.get();
    const Role r = a->setup.role;
    if (run_->opponent_pool.on()) {
      auto seat = std::make_unique<SeatPolicy>(std::move(p));
      seats[r] = seat.get();
      policies[r] = std::move(seat);
    } else {
      policies[r] = std::move(p);
    }
    was.push_back(std::move(wa));
  }
  auto match = make_match(run_->train, std::move(policies));

  uint64_t episode = 0;
  const uint64_t resume_round = uint64_t(start_updates_);
  bool met_pool = false;  // this episode, one agent is a pool snapshot (and does not learn)
  auto next_episode = [&] {
    const uint64_t seed =
        derive_seed(run_->seed, kWorkerStream, uint64_t(w) * 1000003 + resume_round, episode++);
    if (run_->opponent_pool.on()) {
      PoolOpponent o = session.draw_opponent(seed);
      met_pool = o.policy != nullptr;
      for (Role r : kRoles) seats[r]->seat(r == o.role ? std::move(o.policy) : nullptr);
    }
    match->reset(seed);
  };
  next_episode();
  int64_t physics_warnings = 0;  // of this worker's world, counted into metrics.csv
  while (!session.stopping()) {
    for (auto& wa : was) {
      std::memcpy(wa.local.data(), wa.agent->shared->params.data(),
                  wa.local.size() * sizeof(float));
      wa.policy->begin_rollout();
      wa.rewards.clear();
      wa.trp_targets.clear();
    }
    int steps = 0;
    while (steps < cfg_.rollout_steps && !match->done()) {
      const Transition& tr = match->step();
      ++steps;
      for (auto& wa : was) {
        wa.rewards.push_back(float(tr.reward[wa.agent->setup.role]));
        wa.trp_targets.push_back(float(tr.reward.tracker));
      }
    }
    const bool done = match->done();
    session.count_physics_warnings(match->world().physics_warnings() - physics_warnings);
    physics_warnings = match->world().physics_warnings();
    const int64_t update = session.claim_update(steps);
    if (update == 0) break;
    for (auto& wa : was)
      if (!update_agent(session, wa, done, *match, w, update)) return;
    EpisodeStats finished;
    const bool finished_met_pool = done && met_pool;
    if (done) {
      finished = match->stats();
      next_episode();
    }
    session.finish_update(update, done ? &finished : nullptr, finished_met_pool);
  }
}

void A3cLearner::train(const TrainRun& run) {
  const TrainingProgress progress = setup(run);
  start_updates_ = progress.global_updates;
  fmt::print(stderr, "training {} with {} worker(s), {} global updates; tracker: {}{}\n",
             run.train.source, run.workers, run.global_updates,
             tracker_ ? fmt::format("{} ({} weights)", tracker_->setup.network,
                                    tracker_->net->num_params())
                      : fmt::format("{} (frozen)", run.train.agent.tracker.name),
             target_ ? fmt::format("; target learns: {} ({} weights, tracker_aware={}, trp={})",
                                   target_->setup.network, target_->net->num_params(),
                                   target_->setup.spec.tracker_aware, target_->setup.spec.trp)
                     : fmt::format("; target: {} (scripted)", run.train.agent.target.name));
  const Role validated = validated_role(run);
  TrainingSession session(
      run, [this] { return snapshot(); }, validated);
  session.resume_from(progress);
  session.use_opponent_pool([this](const std::string& path) { return load_pool_entry(path); },
                            {tracker_ != nullptr, target_ != nullptr});
  session.run_workers([this, &session](int w) { worker_loop(session, w); });
}

LearnerEntry a3c_learner_entry() {
  LearnerEntry e;
  e.name = "a3c";
  e.summary = "A3C with shared Adam (Hogwild), GAE, entropy bonus, TRP auxiliary loss (paper 4.3)";
  e.params = learner_params();
  e.make = [](const Params& p) { return std::make_unique<A3cLearner>(p); };
  return e;
}

}  // namespace

ADVAT_REGISTER_LEARNER(a3c_learner_entry());

}  // namespace advat::a3c
