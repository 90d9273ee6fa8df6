// The A3C learner (paper 4.3, Mnih et al. 2016): N worker threads, each with its own world
// and local copy of the weights, play 20-step rollouts and apply their gradients to the
// shared weights through shared Adam without a global lock (Hogwild). The tracker always
// learns; the target learns too when it is an a3c agent (AD-VAT), else it plays its
// scripted policy (the paper's Ram / Nav baselines). A "global update" is one worker's
// rollout update (of every learning agent at once).
#include "advat/learner.h"

#include <fmt/format.h>
#include <unistd.h>

#include <Eigen/Core>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <thread>

#include "a3c/agent.h"
#include "a3c/checkpoint.h"
#include "a3c/nn/a3c_loss.h"
#include "a3c/shared_adam.h"
#include "advat/csv.h"
#include "advat/error.h"
#include "advat/metrics.h"
#include "advat/registry.h"

namespace advat::a3c {
namespace {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Seed streams: workers' episodes, validation episodes, network init.
constexpr uint64_t kWorkerStream = 1, kValidationStream = 2, kInitStream = 3;

struct LearnerConfig {
  int workers = 16;
  int64_t global_updates = 150000;
  int rollout_steps = 20;
  nn::A3cLossConfig loss;
  AdamConfig adam;
  double grad_clip = 0;
  uint64_t seed = 1;
  double progress_seconds = 2;

  static LearnerConfig from(const Params& p) {
    LearnerConfig c;
    c.workers = int(p.get_int("workers"));
    c.global_updates = p.get_int("global_updates");
    c.rollout_steps = int(p.get_int("rollout_steps"));
    c.loss.gamma = p.get_double("gamma");
    c.loss.tau = p.get_double("tau");
    c.loss.value_weight = p.get_double("value_weight");
    c.adam.beta1 = p.get_double("adam_beta1");
    c.adam.beta2 = p.get_double("adam_beta2");
    c.adam.eps = p.get_double("adam_eps");
    c.adam.amsgrad = p.get_bool("amsgrad");
    c.grad_clip = p.get_double("grad_clip");
    c.seed = uint64_t(p.get_int("seed"));
    c.progress_seconds = p.get_double("progress_seconds");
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
  FloatVec local, grads, rewards, trp_targets;
  LearningPolicy* policy = nullptr;  // owned by the worker's match
};

class A3cLearner : public Learner {
 public:
  void train(const TrainRun& run) override;

 private:
  void setup(const TrainRun& run);
  void worker_loop(int w);
  bool update_agent(WorkerAgent& wa, bool done, const Match& match, int w, int64_t update);
  void validate_and_checkpoint(int64_t update);
  Checkpoint snapshot(int64_t update) const;
  void fail(const std::string& message);
  void progress_line(bool final);

  const TrainRun* run_ = nullptr;
  LearnerConfig cfg_;
  std::vector<std::unique_ptr<LearningAgent>> agents_;  // tracker first
  LearningAgent* tracker_ = nullptr;
  LearningAgent* target_ = nullptr;

  std::atomic<int64_t> updates_{0}, env_steps_{0};
  int64_t start_updates_ = 0, start_env_steps_ = 0;
  double wall_offset_ = 0;
  Clock::time_point start_;
  std::atomic<bool> stop_{false};
  std::mutex fail_mutex_;
  std::string failure_;

  // Training returns and per-step losses since the last metrics row; entropy and value
  // loss per learning role (tracker, target), to tell a collapsing policy from a slow one.
  std::mutex stats_mutex_;
  RunningStat train_tracker_return_, train_target_return_, trp_loss_;
  PerRole<RunningStat> entropy_, value_loss_;

  std::mutex validation_mutex_;
  int64_t validations_ = 0;
  int64_t last_validated_ = -1;  // global update of metrics.csv's last row
  double best_ar_ = -1e300;
  std::unique_ptr<CsvWriter> metrics_;
  std::atomic<double> last_val_ar_{NAN}, last_val_el_{NAN};
  bool tty_ = false;
};

ParamSpecs learner_params() {
  return {
      ParamSpec::Int("workers", 16, 1, 1024, "worker threads (paper 2D: 16)"),
      ParamSpec::Int("global_updates", 150000, 1, int64_t(1) << 50,
                     "training budget in global updates (one worker rollout each; paper: 150K)"),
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
      ParamSpec::Int("seed", 1, 0, int64_t(1) << 62, "seed of init, episodes and actions"),
      ParamSpec::Double("progress_seconds", 2, 0.05, 3600, "seconds between progress lines"),
  };
}

void A3cLearner::fail(const std::string& message) {
  std::lock_guard<std::mutex> lock(fail_mutex_);
  if (failure_.empty()) failure_ = message;
  stop_ = true;
}

void A3cLearner::setup(const TrainRun& run) {
  run_ = &run;
  cfg_ = LearnerConfig::from(run.learner);
  const Scenario& s = run.train;
  if (!learns(s.agent.tracker))
    throw Error(
        fmt::format("{}: the tracker must learn: set tracker.policy to a3c without a "
                    "checkpoint (it is '{}')",
                    s.source, s.agent.tracker.name));
  for (Role r : kRoles) {
    if (!learns(s.agent[r])) continue;
    auto a = std::make_unique<LearningAgent>();
    a->setup = agent_setup(s.agent[r], r, s.world_spec);
    a->net = build_network(a->setup);
    a->shared = std::make_unique<SharedParams>(a->net->num_params());
    Rng init(derive_seed(cfg_.seed, kInitStream, uint64_t(index(r))));
    a->net->init_params(a->shared->params.data(), init);
    a->adam = cfg_.adam;
    a->adam.lr = a->setup.lr;
    (r == Role::kTracker ? tracker_ : target_) = a.get();
    agents_.push_back(std::move(a));
  }
  if (run.resume) {
    const std::string path = (fs::path(run.out_dir) / "last.ckpt").string();
    Checkpoint c = load_checkpoint(path);
    for (auto& a : agents_) {
      const AgentCheckpoint* ac = c.find(role_name(a->setup.role));
      if (!ac || ac->params.size() != a->shared->params.size())
        throw Error(
            fmt::format("{}: does not match this run's {} network; resume needs the "
                        "same config",
                        path, role_name(a->setup.role)));
      a->shared->params = ac->params, a->shared->m = ac->m, a->shared->v = ac->v,
      a->shared->vmax = ac->vmax;
      a->shared->step = ac->adam_step;
    }
    start_updates_ = c.global_updates;
    start_env_steps_ = c.env_steps;
    wall_offset_ = c.wall_seconds;
    best_ar_ = c.best_validation_ar;
    validations_ = c.validations;
  }
  updates_ = start_updates_;
  env_steps_ = start_env_steps_;
}

Checkpoint A3cLearner::snapshot(int64_t update) const {
  Checkpoint c;
  c.global_updates = update;
  c.env_steps = env_steps_.load();
  c.wall_seconds = wall_offset_ + std::chrono::duration<double>(Clock::now() - start_).count();
  c.best_validation_ar = best_ar_;
  c.validations = validations_;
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
        throw Error(fmt::format("the {}'s weights hold NaN or inf at update {}; not saved", ac.role,
                                update));
    c.agents.push_back(std::move(ac));
  }
  return c;
}

// Greedy validation of a snapshot of the shared tracker against the validation scenario's
// target, on fixed episode seeds so validations are comparable.
void A3cLearner::validate_and_checkpoint(int64_t update) {
  std::lock_guard<std::mutex> lock(validation_mutex_);
  Checkpoint c = snapshot(update);
  EvalSummary val;
  {
    const Scenario& vs = run_->validation;
    auto policy = std::make_unique<NetPolicy>(tracker_->net, c.find("tracker")->params, true);
    Match m(Registry::global().worlds.get(vs.world.name).make(vs.world.params),
            Registry::global().rewards.get(vs.reward.name).make(vs.reward.params),
            std::move(policy), make_policy(vs, Role::kTarget),
            EpisodeRules::from(vs.episode.params));
    for (int i = 0; i < run_->validation_episodes; ++i)
      val.add(m.play_episode(derive_seed(cfg_.seed, kValidationStream, uint64_t(i))));
  }
  ++validations_;
  last_validated_ = update;
  c.validations = validations_;
  const bool best = val.ar.mean() > best_ar_;
  if (best) best_ar_ = val.ar.mean();
  c.best_validation_ar = best_ar_;
  if (best) save_checkpoint((fs::path(run_->out_dir) / "best.ckpt").string(), c);
  save_checkpoint((fs::path(run_->out_dir) / "last.ckpt").string(), c);
  last_val_ar_ = val.ar.mean();
  last_val_el_ = val.el.mean();

  RunningStat tr, tg, trp;
  PerRole<RunningStat> entropy, value_loss;
  {
    std::lock_guard<std::mutex> s(stats_mutex_);
    std::swap(tr, train_tracker_return_);
    std::swap(tg, train_target_return_);
    std::swap(trp, trp_loss_);
    std::swap(entropy, entropy_);
    std::swap(value_loss, value_loss_);
  }
  auto mean_or_nan = [](const RunningStat& s) { return s.count() ? s.mean() : NAN; };
  metrics_->row() << static_cast<long long>(update) << static_cast<long long>(c.env_steps)
                  << c.wall_seconds << mean_or_nan(tr) << mean_or_nan(tg)
                  << static_cast<long long>(tr.count()) << val.ar.mean() << val.ar.std()
                  << val.el.mean() << val.el.std() << val.success.mean()
                  << (target_ && target_->setup.spec.trp ? mean_or_nan(trp) : NAN)
                  << mean_or_nan(entropy.tracker) << mean_or_nan(value_loss.tracker)
                  << mean_or_nan(entropy.target) << mean_or_nan(value_loss.target)
                  << (best ? 1 : 0);
}

// One agent's A3C update from the rollout its policy just recorded. Returns false (after
// fail()) on a non-finite loss or gradient.
bool A3cLearner::update_agent(WorkerAgent& wa, bool done, const Match& match, int w,
                              int64_t update) {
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
  std::fill(wa.grads.begin(), wa.grads.end(), 0.f);
  net.backward(wa.local.data(), ro, ro.d_logits(), ro.d_values(), trp ? ro.d_trp() : nullptr,
               wa.grads.data());
  const double norm2 =
      Eigen::Map<const Eigen::VectorXf>(wa.grads.data(), Eigen::Index(wa.grads.size()))
          .cast<double>()
          .squaredNorm();
  if (!std::isfinite(terms.total) || !std::isfinite(norm2)) {
    fail(fmt::format(
        "the {}'s {} became {} at global update {} (worker {}); stopped. The last "
        "good checkpoint is {}/last.ckpt and every finished row of metrics.csv is "
        "kept",
        role_name(role), std::isfinite(terms.total) ? "gradient" : "loss",
        std::isnan(terms.total) || std::isnan(norm2) ? "NaN" : "inf", update, w, run_->out_dir));
    return false;
  }
  if (cfg_.grad_clip > 0 && norm2 > cfg_.grad_clip * cfg_.grad_clip) {
    Eigen::Map<Eigen::VectorXf>(wa.grads.data(), Eigen::Index(wa.grads.size())) *=
        float(cfg_.grad_clip / std::sqrt(norm2));
  }
  wa.agent->shared->adam_update(wa.grads.data(), wa.agent->adam);
  {
    std::lock_guard<std::mutex> s(stats_mutex_);
    if (trp) trp_loss_.add(terms.trp_loss / T);
    entropy_[role].add(terms.entropy / T);
    value_loss_[role].add(terms.value_loss / T);
  }
  return true;
}

void A3cLearner::worker_loop(int w) {
  try {
    const Scenario& s = run_->train;
    std::vector<WorkerAgent> was;
    PerRole<std::unique_ptr<Policy>> policies;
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
      policies[a->setup.role] = std::move(p);
      was.push_back(std::move(wa));
    }
    for (Role r : kRoles)
      if (!policies[r]) policies[r] = make_policy(s, r);
    Match match(Registry::global().worlds.get(s.world.name).make(s.world.params),
                Registry::global().rewards.get(s.reward.name).make(s.reward.params),
                std::move(policies.tracker), std::move(policies.target),
                EpisodeRules::from(s.episode.params));

    uint64_t episode = 0;
    const uint64_t resume_round = uint64_t(start_updates_);
    auto next_episode = [&] {
      match.reset(
          derive_seed(cfg_.seed, kWorkerStream, uint64_t(w) * 1000003 + resume_round, episode++));
    };
    next_episode();
    const int64_t validate_every = run_->validation_every;
    while (!stop_) {
      for (auto& wa : was) {
        std::memcpy(wa.local.data(), wa.agent->shared->params.data(),
                    wa.local.size() * sizeof(float));
        wa.policy->begin_rollout();
        wa.rewards.clear();
        wa.trp_targets.clear();
      }
      int steps = 0;
      while (steps < cfg_.rollout_steps && !match.done()) {
        const Transition& tr = match.step();
        ++steps;
        for (auto& wa : was) {
          wa.rewards.push_back(float(tr.reward[wa.agent->setup.role]));
          wa.trp_targets.push_back(float(tr.reward.tracker));
        }
      }
      const bool done = match.done();
      env_steps_ += steps;
      const int64_t update = updates_.fetch_add(1) + 1;
      if (update > cfg_.global_updates) break;
      for (auto& wa : was)
        if (!update_agent(wa, done, match, w, update)) return;
      if (done) {
        const EpisodeStats& e = match.stats();
        {
          std::lock_guard<std::mutex> lock(stats_mutex_);
          train_tracker_return_.add(e.tracker_return);
          train_target_return_.add(e.target_return);
        }
        next_episode();
      }
      if ((validate_every > 0 && update % validate_every == 0) || update == cfg_.global_updates)
        validate_and_checkpoint(update);
    }
  } catch (const std::exception& e) {
    fail(fmt::format("worker {}: {}", w, e.what()));
  }
}

void A3cLearner::progress_line(bool final) {
  const double secs = std::chrono::duration<double>(Clock::now() - start_).count();
  const int64_t u = std::min(updates_.load(), cfg_.global_updates);
  const int64_t done_u = u - start_updates_, steps = env_steps_.load() - start_env_steps_;
  const double frac = double(u) / double(cfg_.global_updates);
  const double eta = done_u > 0 ? secs * double(cfg_.global_updates - u) / double(done_u) : 0;
  const double ar = last_val_ar_.load(), el = last_val_el_.load();
  std::string val =
      std::isnan(ar) ? "val AR -   EL -  " : fmt::format("val AR {:6.1f} EL {:5.1f}", ar, el);
  std::string line = fmt::format(
      "updates {:>8}/{} ({:3.0f}%)  env steps {:>10}  {:>7.0f} steps/s  "
      "{}  ETA {:.0f}s",
      u, cfg_.global_updates, 100 * frac, env_steps_.load(), secs > 0 ? steps / secs : 0.0, val,
      final ? 0.0 : eta);
  if (tty_)
    std::fprintf(stderr, "\r%s%s", line.c_str(), final ? "\n" : "");
  else
    std::fprintf(stderr, "%s\n", line.c_str());
  std::fflush(stderr);
}

void A3cLearner::train(const TrainRun& run) {
  setup(run);
  metrics_ = std::make_unique<CsvWriter>(
      (fs::path(run.out_dir) / "metrics.csv").string(),
      std::vector<std::string>{"global_updates", "env_steps", "wall_seconds",
                               "train_tracker_return", "train_target_return", "train_episodes",
                               "val_ar_mean", "val_ar_std", "val_el_mean", "val_el_std",
                               "val_success_rate", "target_trp_loss", "tracker_entropy",
                               "tracker_value_loss", "target_entropy", "target_value_loss", "best"},
      run.resume);
  if (run.resume) {
    const auto rows = read_csv((fs::path(run.out_dir) / "metrics.csv").string());
    if (rows.size() > 1) last_validated_ = std::stoll(rows.back()[0]);
  }
  tty_ = ::isatty(2);
  fmt::print(stderr,
             "training {} with {} worker(s), {} global updates; tracker: {} ({} weights){}\n",
             run.train.source, cfg_.workers, cfg_.global_updates, tracker_->setup.network,
             tracker_->net->num_params(),
             target_ ? fmt::format("; target learns: {} ({} weights, tracker_aware={}, trp={})",
                                   target_->setup.network, target_->net->num_params(),
                                   target_->setup.spec.tracker_aware, target_->setup.spec.trp)
                     : fmt::format("; target: {} (scripted)", run.train.agent.target.name));
  start_ = Clock::now();
  if (updates_ < cfg_.global_updates) {
    std::vector<std::thread> threads;
    for (int w = 0; w < cfg_.workers; ++w) threads.emplace_back([this, w] { worker_loop(w); });
    auto next = Clock::now();
    auto running = [&] {
      if (training_stop_requested()) stop_ = true;  // workers end after their rollout
      return updates_.load() < cfg_.global_updates && !stop_;
    };
    while (running()) {
      next += std::chrono::duration_cast<Clock::duration>(
          std::chrono::duration<double>(cfg_.progress_seconds));
      while (Clock::now() < next && running())
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      progress_line(false);
    }
    for (auto& t : threads) t.join();
  }
  progress_line(true);
  if (!failure_.empty()) throw Error(failure_);
  // Workers may count past the budget before they see it; a run resumed past its budget
  // (stopped early, continued with a smaller one) did no update here at all.
  const int64_t done = std::max(start_updates_, std::min(updates_.load(), cfg_.global_updates));
  if (done >= cfg_.global_updates && last_validated_ < done) {
    // No worker reached the final validation: do it, so best.ckpt and metrics.csv end here.
    validate_and_checkpoint(done);
    return;
  }
  if (done < cfg_.global_updates && training_stop_requested()) {
    const fs::path last = fs::path(run.out_dir) / "last.ckpt";
    save_checkpoint(last.string(), snapshot(done));
    throw TrainingStopped(
        fmt::format("training stopped ({}) at global update {} of {}; {} holds its weights and "
                    "every finished row of metrics.csv is kept; continue with: advat train "
                    "--resume {}",
                    training_stopped_by_time_limit() ? "time limit" : "interrupted", done,
                    cfg_.global_updates, last.string(), run.out_dir),
        done);
  }
}

LearnerEntry a3c_learner_entry() {
  LearnerEntry e;
  e.name = "a3c";
  e.summary = "A3C with shared Adam (Hogwild), GAE, entropy bonus, TRP auxiliary loss (paper 4.3)";
  e.params = learner_params();
  e.make = [](const Params&) { return std::make_unique<A3cLearner>(); };
  return e;
}

}  // namespace

ADVAT_REGISTER_LEARNER(a3c_learner_entry());

}  // namespace advat::a3c
