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

#include "a3c/agent.h"
#include "a3c/checkpoint.h"
#include "a3c/learner_common.h"
#include "a3c/nn/a3c_loss.h"
#include "a3c/shared_adam.h"
#include "advat/error.h"
#include "advat/registry.h"
#include "advat/training_session.h"

namespace advat::a3c {
namespace {

// Seed stream of the workers' episodes (network init: kInitStream; the session validates
// on stream 2).
constexpr uint64_t kWorkerStream = 1;
static_assert(kValidationSeedStream != kWorkerStream && kWorkerStream != kInitStream);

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
    read_loss_and_adam(p, c.loss, c.adam);
    c.grad_clip = p.get_double("grad_clip");
    return c;
  }
};

struct WorkerAgent {
  LearningAgent* agent = nullptr;
  FloatVec local, rewards, trp_targets;
  FloatVec grads;  // zero between updates: the backward adds into it, adam_update zeroes it
  LearningPolicy* policy = nullptr;  // owned by the worker's match
};

class A3cLearner : public Learner {
 public:
  explicit A3cLearner(const Params& p) : cfg_(LearnerConfig::from(p)) {}
  void train(const TrainRun& run) override;
  Role validated_role(const TrainRun& run) const override { return a3c::validated_role(run); }

 private:
  TrainingProgress setup(const TrainRun& run);
  void worker_loop(TrainingSession& session, int w);
  bool update_agent(TrainingSession& session, WorkerAgent& wa, bool done, const Match& match, int w,
                    int64_t update);
  std::unique_ptr<TrainingSnapshot> snapshot() const;
  std::unique_ptr<TrainingSnapshot> load_pool_entry(const std::string& path) const;

  const TrainRun* run_ = nullptr;
  LearnerConfig cfg_;
  LearningAgents agents_;  // tracker first
  int64_t start_updates_ = 0;
};

ParamSpecs learner_params() {
  ParamSpecs p = {
      ParamSpec::Int("rollout_steps", 20, 1, 10000, "steps per rollout (paper: n = 20)")};
  const ParamSpecs shared = loss_and_adam_params();
  p.insert(p.end(), shared.begin(), shared.end());
  p.push_back(
      ParamSpec::Double("grad_clip", 0, 0, 1e9,
                        "clip each agent's gradient to this L2 norm; 0: off (the reference's "
                        "norm-50 clip is in effect never reached)"));
  return p;
}

// Builds the learning agents' networks and shared state; on resume loads RUN/last.ckpt and
// returns its counters.
TrainingProgress A3cLearner::setup(const TrainRun& run) {
  run_ = &run;
  validated_role(run);  // throws when there is nothing sensible to train
  agents_ = make_learning_agents(run, cfg_.adam);
  return resume_agents(run, agents_);
}

std::unique_ptr<TrainingSnapshot> A3cLearner::snapshot() const {
  return make_snapshot(agents_checkpoint(*run_, agents_), agents_);
}

std::unique_ptr<TrainingSnapshot> A3cLearner::load_pool_entry(const std::string& path) const {
  return make_snapshot(load_pool_checkpoint(path, agents_), agents_);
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
  const float clip = clip_scale(cfg_.grad_clip, norm2);
  wa.agent->shared->adam_update(wa.grads.data(), wa.agent->adam, clip);  // zeroes the grads
  add_loss_statistics(session, role, trp, terms, T);
  return true;
}

void A3cLearner::worker_loop(TrainingSession& session, int w) {
  std::vector<WorkerAgent> was;
  PerRole<std::unique_ptr<Policy>> policies;
  PerRole<SeatPolicy*> seats;  // with an opponent pool: where a snapshot may sit
  for (auto& a : agents_) {
    WorkerAgent wa;
    wa.agent = a.get();
    wa.local.resize(a->shared->params.size());
    a->shared->copy_params(wa.local.data());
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
      const PoolOpponent o = session.draw_opponent(seed);
      met_pool = o.snapshot != nullptr;
      std::unique_ptr<Policy> frozen = o.snapshot ? o.snapshot->opponent_policy(o.role) : nullptr;
      for (Role r : kRoles) seats[r]->seat(r == o.role ? std::move(frozen) : nullptr);
    }
    match->reset(seed);
  };
  next_episode();
  int64_t physics_warnings = 0;  // of this worker's world, counted into metrics.csv
  while (!session.stopping()) {
    for (auto& wa : was) {
      wa.agent->shared->copy_params(wa.local.data());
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
  fmt::print(stderr, "training {} with {} worker(s), {} global updates; {}\n", run.train.source,
             run.workers, run.global_updates, agents_summary(run, agents_));
  const Role validated = validated_role(run);
  TrainingSession session(
      run, [this] { return snapshot(); }, validated);
  session.resume_from(progress);
  session.use_opponent_pool([this](const std::string& path) { return load_pool_entry(path); },
                            {find_agent(agents_, Role::kTracker) != nullptr,
                             find_agent(agents_, Role::kTarget) != nullptr});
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
