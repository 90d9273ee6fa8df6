// The A2C learner: synchronous advantage actor-critic next to A3C. B episodes (the core's
// VectorEnv) play T-step rollouts through the batched networks (one matrix product per
// layer over the episodes); the loss is A3C's (GAE, entropy bonus, critic, TRP) per
// episode segment, averaged over the B episodes; one Adam step per rollout (ppo:
// `ppo_epochs` x `ppo_minibatches`, each minibatch whole episodes of every shard). W threads
// (`learner.workers`) each step a fixed shard of the episodes and compute its gradient;
// thread 0 sums the shards' gradients in shard order and takes the Adam step while the
// others wait, so a run is bit-identical for the same seed, B and W (no Hogwild). It trains
// the same `a3c` agents as the a3c learner (which roles learn, frozen opponents, validated
// role: the same rules, from a3c/learner_common.h) and writes a3c checkpoints, so its
// runs play through eval and crossplay as `policy: a3c, checkpoint: RUN/best.ckpt`. A
// global update is one rollout of all B episodes (B x T env steps). With
// learner.opponent_pool, an episode may seat a frozen pool snapshot in one role: the
// snapshots' networks act batched over the episodes that meet them, and those episodes'
// steps give that role no gradient.
#include "advat/learner.h"

#include <fmt/format.h>

#include <Eigen/Core>
#include <algorithm>
#include <atomic>
#include <barrier>
#include <cmath>
#include <cstring>
#include <memory>
#include <optional>

#include "a3c/agent.h"
#include "a3c/checkpoint.h"
#include "a3c/learner_common.h"
#include "a3c/nn/a3c_loss.h"
#include "a3c/shared_adam.h"
#include "advat/error.h"
#include "advat/registry.h"
#include "advat/training_session.h"
#include "advat/vector_env.h"

namespace advat::a2c {
namespace {

using a3c::FloatVec;
using a3c::LearningAgent;
using a3c::Net;

// Seed streams of the shards' episodes and action draws (network init: a3c's kInitStream;
// the session validates on stream 2).
// The opponent pool's draws take their episode seeds from a stream of their own, so that a
// pool shifts no action draw (latest_share 1 gives the run without a pool).
// ppo's minibatches are drawn from one more (so that M = 1 draws nothing and is ppo as before).
constexpr uint64_t kEpisodeStream = 11, kActionStream = 12, kPoolStream = 13, kMinibatchStream = 14;
static_assert(kValidationSeedStream != kEpisodeStream && kValidationSeedStream != kActionStream &&
              kValidationSeedStream != kPoolStream && kValidationSeedStream != kMinibatchStream);
static_assert(a3c::kInitStream != kEpisodeStream && a3c::kInitStream != kActionStream &&
              a3c::kInitStream != kPoolStream && a3c::kInitStream != kMinibatchStream);

// The registered policy the vector env holds in the learning roles; it is never asked (the
// learner's networks choose those actions).
constexpr const char* kStandIn = "random";

struct LearnerConfig {
  int rollout_steps = 20, num_envs = 64;
  bool ppo = false;  // learner.algorithm: ppo
  int ppo_epochs = 1;
  int ppo_minibatches = 1;  // M: Adam steps per epoch, each on 1/M of every shard's episodes
  double ppo_clip = 0.2;
  a3c::nn::A3cLossConfig loss;
  a3c::AdamConfig adam;
  double grad_clip = 0;

  static LearnerConfig from(const Params& p) {
    LearnerConfig c;
    c.rollout_steps = int(p.get_int("rollout_steps"));
    c.num_envs = int(p.get_int("num_envs"));
    c.ppo = p.get_string("algorithm") == "ppo";
    c.ppo_epochs = c.ppo ? int(p.get_int("ppo_epochs")) : 1;
    c.ppo_minibatches = int(p.get_int("ppo_minibatches"));
    c.ppo_clip = p.get_double("ppo_clip");
    a3c::read_loss_and_adam(p, c.loss, c.adam);
    c.grad_clip = p.get_double("grad_clip");
    return c;
  }
};

ParamSpecs learner_params() {
  ParamSpecs p = {
      ParamSpec::Choice("algorithm", "a2c", {"a2c", "ppo"},
                        "a2c: one Adam step per rollout; ppo: ppo_epochs steps on the clipped "
                        "surrogate of the same rollout"),
      ParamSpec::Int("ppo_epochs", 4, 1, 100, "ppo: Adam steps (epochs) per rollout"),
      ParamSpec::Int("ppo_minibatches", 1, 1, 65536,
                     "ppo: M, Adam steps per epoch, each on whole episode sequences of 1/M of "
                     "every worker's episodes (M must divide them)"),
      ParamSpec::Double("ppo_clip", 0.2, 0, 10, "ppo: the ratio's clip range epsilon"),
      ParamSpec::Int("num_envs", 64, 1, 65536,
                     "B: episodes played side by side, one matrix product per layer over them"),
      ParamSpec::Int("rollout_steps", 20, 1, 10000, "T: steps per rollout (paper: n = 20)"),
  };
  const ParamSpecs shared = a3c::loss_and_adam_params();
  p.insert(p.end(), shared.begin(), shared.end());
  p.push_back(
      ParamSpec::Double("grad_clip", 0, 0, 1e9,
                        "clip each agent's (episode-averaged) gradient to this L2 norm; 0: off"));
  return p;
}

// An opponent-pool entry read back (load_pool_entry): the snapshot (saved and validated as
// any) and its weights by role, which TrainingSession::draw_opponent hands back as the
// snapshot itself and the learner's batched networks play (ShardAgent::seat), shared with
// the episodes that meet it (no copy per episode).
class PoolEntry : public TrainingSnapshot {
 public:
  PoolEntry(std::unique_ptr<TrainingSnapshot> snapshot,
            PerRole<std::shared_ptr<const FloatVec>> weights)
      : snapshot_(std::move(snapshot)), weights_(std::move(weights)) {}
  std::unique_ptr<Policy> tracker_policy() const override { return snapshot_->tracker_policy(); }
  std::unique_ptr<Policy> target_policy() const override { return snapshot_->target_policy(); }
  void save(const std::string& path, const TrainingProgress& p) const override {
    snapshot_->save(path, p);
  }
  std::unique_ptr<Policy> opponent_policy(Role r) const override {
    return snapshot_->opponent_policy(r);
  }
  const std::shared_ptr<const FloatVec>& weights(Role r) const { return weights_[r]; }

 private:
  std::unique_ptr<TrainingSnapshot> snapshot_;
  PerRole<std::shared_ptr<const FloatVec>> weights_;
};

// With an opponent pool: which episodes a snapshot plays in one agent's seat, and what its
// batched forward needs. Allocated once per shard; empty without a pool.
struct PoolSeat {
  std::vector<std::shared_ptr<const FloatVec>> weights;  // n: of the running episode; null: live
  a3c::nn::BatchState<float> state;                      // n: the snapshots' LSTM states
  // One snapshot's sub-batch, gathered contiguous: its episodes, their inputs and states.
  std::vector<int> envs;
  std::vector<uint8_t> gathered;  // n: episode already in a sub-batch this step
  std::vector<float> obs, tracker_obs;
  std::vector<int32_t> tracker_action;
  a3c::nn::BatchState<float> sub_state;
  a3c::nn::Rollout<float> scratch;  // capacity 1, batch n
};

// What one agent's network keeps for one shard's rollout.
struct ShardAgent {
  LearningAgent* agent = nullptr;
  a3c::nn::Rollout<float> rollout, scratch;
  a3c::nn::BatchState<float> state, bootstrap_state;
  FloatVec grads;
  std::vector<int> actions;                 // T x n, column t * n + j
  std::vector<int32_t> now;                 // this step's actions, n
  std::vector<float> rewards, trp_targets;  // T x n
  // One episode segment, gathered contiguous for a3c_loss, and its output gradients.
  std::vector<float> seg_logits, seg_values, seg_rewards, seg_trp, seg_trp_target;
  std::vector<float> seg_d_logits, seg_d_values, seg_d_trp;
  std::vector<int> seg_actions;
  a3c::nn::A3cLossTerms terms;        // of the coming Adam step's columns
  a3c::nn::A3cLossTerms acted_terms;  // of the whole rollout as acted (the statistics)
  // ppo: the state before the rollout (each epoch replays it from there), the action's
  // log-probability when it was drawn, GAE advantages and n-step returns (T x n).
  a3c::nn::BatchState<float> state0, replay_state;
  std::vector<float> old_logp;
  std::vector<double> advantages, returns;
  // ppo with M > 1 minibatches: the replay of one minibatch (T x n/M) from its episodes'
  // states before the rollout.
  a3c::nn::Rollout<float> minibatch;
  a3c::nn::BatchState<float> minibatch_state;
  // With an opponent pool: per column (T x n) whether this agent acted there (0: a snapshot
  // did, and the column gives no gradient), and how many did this rollout.
  PoolSeat seat;
  std::vector<uint8_t> learns;
  int64_t learned_columns = 0;  // of the rollout
  int64_t step_columns = 0;     // of the coming Adam step's minibatch (M > 1)
};

// An episode that ended during a rollout: its statistics, and whether it met a snapshot.
struct FinishedEpisode {
  EpisodeStats stats;
  bool met_pool = false;
};

// A fixed slice of the B episodes, stepped and differentiated by one thread.
struct Shard {
  std::unique_ptr<VectorEnv> env;
  Rng rng;
  std::vector<ShardAgent> agents;  // tracker first
  std::vector<uint8_t> starts;     // n: an episode starts at the coming step
  std::vector<uint8_t> dones;      // T x n: the episode ended at that step
  std::vector<int64_t> env_actions;
  std::vector<int32_t> tracker_acted;  // n: the tracker's action at the latest step
  // ppo: each step's inputs, to replay the rollout (observations T x n x size per role).
  PerRole<std::vector<float>> saved_obs;
  std::vector<int32_t> saved_tracker_action;  // T x n
  std::vector<uint8_t> saved_starts;          // T x n
  // ppo with M > 1 minibatches: this epoch's permutation of the episodes (minibatch m is
  // its entries [m n/M, (m+1) n/M)), drawn from the stream kMinibatchStream; the coming
  // minibatch's episodes (ascending), its columns in the rollout (T x n/M) and its inputs.
  Rng minibatch_rng;
  std::vector<int> order, minibatch_envs, minibatch_columns;
  PerRole<std::vector<float>> minibatch_obs;
  std::vector<int32_t> minibatch_tracker_action;
  std::vector<uint8_t> minibatch_starts;
  std::vector<double> tracker_return, target_return;  // of the running episodes
  std::vector<FinishedEpisode> finished;              // during this rollout
  // With an opponent pool: whether env j's running episode met a snapshot; the seeds of the
  // pool's draws, one per episode start.
  std::vector<uint8_t> met_pool;
  uint64_t pool_seed = 0, pool_draws = 0;
  int n() const { return env->num_envs(); }
};

class A2cLearner : public Learner {
 public:
  explicit A2cLearner(const Params& p) : cfg_(LearnerConfig::from(p)) {}
  void train(const TrainRun& run) override;
  Role validated_role(const TrainRun& run) const override { return a3c::validated_role(run); }

 private:
  TrainingProgress setup(const TrainRun& run);
  Shard make_shard(int w, int count) const;
  void rollout(Shard& s, TrainingSession& session) const;
  // Pool: at env j's episode start, the session's draw seats a snapshot (or none).
  void draw_seats(Shard& s, TrainingSession& session, int j) const;
  // Pool: the snapshots in sa's seat act for their episodes, batched per snapshot.
  void play_seats(Shard& s, ShardAgent& sa, int t) const;
  std::unique_ptr<TrainingSnapshot> load_pool_entry(const std::string& path) const;
  void gradients(Shard& s, int epoch) const;
  void segment_loss(ShardAgent& sa, int n, int j, int t0, int t1, float bootstrap) const;
  // ppo: the rollout's advantages and returns (a3c's GAE and n-step returns per segment).
  void segment_targets(ShardAgent& sa, int n, int j, int t0, int t1, float bootstrap) const;
  // ppo's loss of `count` columns of ro, column i being the rollout's column columns[i]
  // (null: i); returns how many of them this agent played (a snapshot played the others).
  int64_t ppo_loss(ShardAgent& sa, a3c::nn::Rollout<float>& ro, const int* columns, size_t count,
                   float scale) const;
  void replay(Shard& s) const;
  // ppo with M > 1: this epoch's split of the shard's episodes; minibatch m's replay from
  // the rollout's start and its gradient into each agent's grads.
  void draw_minibatches(Shard& s) const;
  void minibatch_gradients(Shard& s, int m) const;
  // Thread 0, between the shards' passes: the summed gradient's Adam step and, around
  // them, the session's bookkeeping (claim at the first step, finish at the last). Returns
  // false when training ends.
  bool update(TrainingSession& session, int epoch, int minibatch);
  void worker(TrainingSession& session, int w);
  std::unique_ptr<TrainingSnapshot> snapshot() const;

  const TrainRun* run_ = nullptr;
  LearnerConfig cfg_;
  // Only thread 0 writes their weights, between rollouts.
  a3c::LearningAgents agents_;  // tracker first
  LearningAgent* tracker_ = nullptr;
  std::optional<Role> only_learner_;  // unset: both roles learn
  bool pool_ = false;                 // learner.opponent_pool is on
  int64_t start_updates_ = 0;
  std::vector<Shard> shards_;
  std::unique_ptr<std::barrier<>> sync_;
  std::atomic<bool> go_on_{true};    // thread 0's verdict between the barriers
  std::atomic<bool> failed_{false};  // a worker threw
  int64_t update_ = 0;               // the global update being applied
};

TrainingProgress A2cLearner::setup(const TrainRun& run) {
  run_ = &run;
  validated_role(run);  // throws when there is nothing sensible to train
  if (run.workers > cfg_.num_envs)
    throw Error(fmt::format(
        "{}: learner.workers={} exceeds learner.num_envs={}: each worker steps a share of "
        "the episodes",
        run.config_path, run.workers, cfg_.num_envs));
  if (cfg_.ppo_minibatches > 1) {
    const int B = cfg_.num_envs, W = run.workers, M = cfg_.ppo_minibatches;
    if (!cfg_.ppo)
      throw Error(fmt::format("{}: learner.ppo_minibatches={} needs learner.algorithm=ppo",
                              run.config_path, M));
    if (B % W != 0 || (B / W) % M != 0)
      throw Error(fmt::format(
          "{}: learner.ppo_minibatches={} does not divide the episodes of each worker "
          "(learner.num_envs={} over learner.workers={}): a minibatch takes the same number of "
          "whole episodes from every worker",
          run.config_path, M, B, W));
  }
  agents_ = a3c::make_learning_agents(run, cfg_.adam);
  tracker_ = a3c::find_agent(agents_, Role::kTracker);
  if (agents_.size() == 1) only_learner_ = agents_[0]->setup.role;
  pool_ = run.opponent_pool.on();
  return a3c::resume_agents(run, agents_);
}

Shard A2cLearner::make_shard(int w, int count) const {
  Shard s;
  s.env = std::make_unique<VectorEnv>(run_->train, count, 1, only_learner_, kStandIn);
  // A resumed run plays new episodes rather than the first ones again.
  const uint64_t round = uint64_t(start_updates_);
  s.env->reset(derive_seed(run_->seed, kEpisodeStream, uint64_t(w), round));
  s.rng.reseed(derive_seed(run_->seed, kActionStream, uint64_t(w), round));
  const size_t n = size_t(count), cols = n * cfg_.rollout_steps;
  const int M = cfg_.ppo_minibatches, per_minibatch = count / M;
  for (const auto& a : agents_) {
    ShardAgent sa;
    sa.agent = a.get();
    sa.rollout = a->net->make_rollout(cfg_.rollout_steps, count);
    sa.scratch = a->net->make_rollout(1, count);
    sa.state = a->net->make_batch_state(count);
    sa.bootstrap_state = sa.state;
    sa.grads.assign(a->net->num_params(), 0.f);
    sa.actions.assign(cols, 0);
    sa.now.assign(n, 0);
    sa.rewards.assign(cols, 0.f);
    sa.trp_targets.assign(cols, 0.f);
    const size_t A = size_t(a->net->num_actions()), T = size_t(cfg_.rollout_steps);
    for (auto* v : {&sa.seg_values, &sa.seg_rewards, &sa.seg_trp, &sa.seg_trp_target,
                    &sa.seg_d_values, &sa.seg_d_trp})
      v->assign(T, 0.f);
    sa.seg_logits.assign(A * T, 0.f);
    sa.seg_d_logits.assign(A * T, 0.f);
    sa.seg_actions.assign(T, 0);
    if (cfg_.ppo) {
      sa.state0 = sa.replay_state = sa.state;
      sa.old_logp.assign(cols, 0.f);
      sa.advantages.assign(cols, 0.0);
      sa.returns.assign(cols, 0.0);
      if (M > 1) {
        sa.minibatch = a->net->make_rollout(cfg_.rollout_steps, per_minibatch);
        sa.minibatch_state = a->net->make_batch_state(per_minibatch);
      }
    }
    if (pool_) {
      PoolSeat& seat = sa.seat;
      const size_t obs = run_->train.world_spec.observation[a->setup.role].size();
      seat.weights.assign(n, nullptr);
      seat.state = seat.sub_state = a->net->make_batch_state(count);
      seat.envs.reserve(n);
      seat.gathered.assign(n, 0);
      seat.obs.assign(n * obs, 0.f);
      if (a->net->tracker_aware()) {
        seat.tracker_obs.assign(n * run_->train.world_spec.observation.tracker.size(), 0.f);
        seat.tracker_action.assign(n, 0);
      }
      seat.scratch = a->net->make_rollout(1, count);
      sa.learns.assign(cols, 1);
    }
    s.agents.push_back(std::move(sa));
  }
  s.starts.assign(n, 1);
  s.dones.assign(cols, 0);
  s.env_actions.assign(only_learner_ ? n : 2 * n, 0);
  s.tracker_acted.assign(n, 0);
  if (cfg_.ppo) {
    for (Role r : kRoles)
      s.saved_obs[r].assign(cols * run_->train.world_spec.observation[r].size(), 0.f);
    s.saved_tracker_action.assign(cols, 0);
    s.saved_starts.assign(cols, 0);
    if (M > 1) {
      const size_t minibatch_cols = size_t(per_minibatch) * cfg_.rollout_steps;
      s.minibatch_rng.reseed(derive_seed(run_->seed, kMinibatchStream, uint64_t(w), round));
      s.order.resize(n);
      for (size_t j = 0; j < n; ++j) s.order[j] = int(j);
      s.minibatch_envs.assign(size_t(per_minibatch), 0);
      s.minibatch_columns.assign(minibatch_cols, 0);
      for (Role r : kRoles)
        s.minibatch_obs[r].assign(minibatch_cols * run_->train.world_spec.observation[r].size(),
                                  0.f);
      s.minibatch_tracker_action.assign(minibatch_cols, 0);
      s.minibatch_starts.assign(minibatch_cols, 0);
    }
  }
  s.tracker_return.assign(n, 0.0);
  s.target_return.assign(n, 0.0);
  if (pool_) {
    s.met_pool.assign(n, 0);
    s.pool_seed = derive_seed(run_->seed, kPoolStream, uint64_t(w), round);
  }
  return s;
}

void A2cLearner::draw_seats(Shard& s, TrainingSession& session, int j) const {
  PoolOpponent o = session.draw_opponent(derive_seed(s.pool_seed, s.pool_draws++));
  std::shared_ptr<const FloatVec> weights;
  if (o.snapshot) {
    // The session's pool holds what load_pool_entry made.
    const auto* entry = dynamic_cast<const PoolEntry*>(o.snapshot.get());
    if (!entry) throw Error("a2c: an opponent-pool entry that is not the a2c learner's");
    weights = entry->weights(o.role);
  }
  s.met_pool[j] = weights != nullptr;
  for (ShardAgent& sa : s.agents) {
    PoolSeat& seat = sa.seat;
    seat.weights[j] = weights && sa.agent->setup.role == o.role ? weights : nullptr;
    if (seat.weights[j]) seat.state.reset(j);
  }
}

// Each snapshot in the seat acts once for the sub-batch of episodes that meet it (in order
// of their first episode, so a run stays bit-identical), drawing from the shard's stream
// after the live network; its actions replace the live ones there.
void A2cLearner::play_seats(Shard& s, ShardAgent& sa, int t) const {
  const int n = s.n();
  PoolSeat& seat = sa.seat;
  uint8_t* learns = sa.learns.data() + size_t(t) * n;
  for (int j = 0; j < n; ++j) {
    learns[j] = seat.weights[j] == nullptr;
    sa.learned_columns += learns[j];
  }
  const Net& net = *sa.agent->net;
  const Role role = sa.agent->setup.role;
  const VectorEnv& env = *s.env;
  const size_t obs = env.obs[role].size() / size_t(n);
  const size_t tracker_obs = env.obs[Role::kTracker].size() / size_t(n);
  const int A = net.num_actions();
  const int32_t* tracker_now = tracker_ ? s.agents[0].now.data() : env.tracker_action.data();
  std::fill(seat.gathered.begin(), seat.gathered.end(), 0);
  for (int first = 0; first < n; ++first) {
    const FloatVec* weights = seat.weights[first].get();
    if (!weights || seat.gathered[first]) continue;
    seat.envs.clear();
    for (int j = first; j < n; ++j)
      if (seat.weights[j].get() == weights) seat.envs.push_back(j), seat.gathered[j] = 1;
    const int k = int(seat.envs.size());
    for (int i = 0; i < k; ++i) {
      const int j = seat.envs[i];
      std::copy_n(env.obs[role].begin() + ptrdiff_t(j * obs), obs, seat.obs.begin() + i * obs);
      if (net.tracker_aware()) {
        std::copy_n(env.obs[Role::kTracker].begin() + ptrdiff_t(j * tracker_obs), tracker_obs,
                    seat.tracker_obs.begin() + i * tracker_obs);
        seat.tracker_action[i] = tracker_now[j];
      }
      if (net.has_lstm()) {
        seat.sub_state.h.col(i) = seat.state.h.col(j);
        seat.sub_state.c.col(i) = seat.state.c.col(j);
      }
    }
    a3c::nn::BatchInput<float> in{seat.obs.data(), nullptr, nullptr, nullptr};
    if (net.tracker_aware()) {
      in.tracker_observation = seat.tracker_obs.data();
      in.tracker_action = seat.tracker_action.data();
    }
    const auto out = net.infer_sub_batch(weights->data(), in, k, seat.sub_state.h.data(),
                                         seat.sub_state.c.data(), seat.scratch);
    for (int i = 0; i < k; ++i) {
      const int j = seat.envs[i];
      if (net.has_lstm()) {
        seat.state.h.col(j) = seat.sub_state.h.col(i);
        seat.state.c.col(j) = seat.sub_state.c.col(i);
      }
      sa.now[j] = a3c::sample_action(out.logits + size_t(i) * A, A, s.rng);
      sa.actions[size_t(t) * n + j] = sa.now[j];
    }
  }
}

// T steps of the shard's episodes: each learning network acts on all of them at once (the
// tracker first, so that a tracker-aware target sees the tracker's action of the step).
void A2cLearner::rollout(Shard& s, TrainingSession& session) const {
  const int n = s.n(), T = cfg_.rollout_steps;
  VectorEnv& env = *s.env;
  s.finished.clear();
  for (ShardAgent& sa : s.agents) {
    sa.rollout.clear();
    sa.learned_columns = 0;
    if (cfg_.ppo) sa.state0.h = sa.state.h, sa.state0.c = sa.state.c;
  }
  for (int t = 0; t < T; ++t) {
    if (pool_)
      for (int j = 0; j < n; ++j)
        if (s.starts[j]) draw_seats(s, session, j);
    if (cfg_.ppo) {
      for (Role r : kRoles)
        std::copy(env.obs[r].begin(), env.obs[r].end(),
                  s.saved_obs[r].begin() + ptrdiff_t(t) * ptrdiff_t(env.obs[r].size()));
      std::copy(s.starts.begin(), s.starts.end(), s.saved_starts.begin() + ptrdiff_t(t) * n);
    }
    for (ShardAgent& sa : s.agents) {
      const Net& net = *sa.agent->net;
      const Role role = sa.agent->setup.role;
      a3c::nn::BatchInput<float> in{env.obs[role].data(), nullptr, nullptr, s.starts.data()};
      if (net.tracker_aware()) {
        in.tracker_observation = env.obs[Role::kTracker].data();
        in.tracker_action = tracker_ ? s.agents[0].now.data() : env.tracker_action.data();
      }
      const auto out = net.step_batch(sa.agent->shared->params.data(), in, sa.state, sa.rollout);
      const int A = net.num_actions();
      for (int j = 0; j < n; ++j) {
        sa.now[j] = a3c::sample_action(out.logits + size_t(j) * A, A, s.rng);
        sa.actions[size_t(t) * n + j] = sa.now[j];
      }
      // Before the target acts: a tracker-aware one sees the tracker's action as played.
      if (pool_) play_seats(s, sa, t);
    }
    const int32_t* tracker_now = tracker_ ? s.agents[0].now.data() : env.tracker_action.data();
    std::copy(tracker_now, tracker_now + n, s.tracker_acted.begin());
    if (cfg_.ppo)
      std::copy(tracker_now, tracker_now + n, s.saved_tracker_action.begin() + ptrdiff_t(t) * n);
    for (int j = 0; j < n; ++j) {
      if (only_learner_) {
        s.env_actions[j] = s.agents[0].now[j];
      } else {
        s.env_actions[2 * j] = s.agents[0].now[j];
        s.env_actions[2 * j + 1] = s.agents[1].now[j];
      }
    }
    env.step(s.env_actions.data());
    for (int j = 0; j < n; ++j) {
      const size_t k = size_t(t) * n + j;
      const float r_tracker = env.reward[2 * j], r_target = env.reward[2 * j + 1];
      for (ShardAgent& sa : s.agents) {
        sa.rewards[k] = sa.agent->setup.role == Role::kTracker ? r_tracker : r_target;
        sa.trp_targets[k] = r_tracker;
      }
      s.tracker_return[j] += r_tracker;
      s.target_return[j] += r_target;
      const bool done = env.terminated[j] || env.truncated[j];
      s.dones[k] = done;
      s.starts[j] = done;
      if (!done) continue;
      FinishedEpisode f;
      EpisodeStats& e = f.stats;
      e.tracker_return = s.tracker_return[j];
      e.target_return = s.target_return[j];
      e.length = env.episode_length[j];
      e.terminated = env.terminated[j];
      e.truncated = env.truncated[j];
      f.met_pool = pool_ && s.met_pool[j];
      s.finished.push_back(f);
      s.tracker_return[j] = s.target_return[j] = 0;
    }
  }
}

// A3C's loss of episode j's steps [t0, t1) of the rollout (one segment: the rollout's
// steps of one episode), its output gradients scattered back into the rollout's columns,
// scaled by 1/B so that the shards' sum is the mean over the B episodes. A segment a pool
// snapshot played in this agent's seat has no loss: its output gradients are zero.
void A2cLearner::segment_loss(ShardAgent& sa, int n, int j, int t0, int t1, float bootstrap) const {
  const Net& net = *sa.agent->net;
  const int A = net.num_actions(), len = t1 - t0;
  const bool trp = net.has_trp();
  auto& ro = sa.rollout;
  if (!sa.learns.empty() && !sa.learns[size_t(t0) * n + j]) {
    for (int t = t0; t < t1; ++t) {
      const size_t k = size_t(t) * n + j;
      std::fill_n(ro.d_logits() + k * A, A, 0.f);
      ro.d_values()[k] = 0;
      if (trp) ro.d_trp()[k] = 0;
    }
    return;
  }
  for (int t = t0; t < t1; ++t) {
    const size_t k = size_t(t) * n + j, s = size_t(t - t0);
    std::memcpy(sa.seg_logits.data() + s * A, ro.logits() + k * A, sizeof(float) * A);
    sa.seg_values[s] = ro.values()[k];
    sa.seg_rewards[s] = sa.rewards[k];
    sa.seg_actions[s] = sa.actions[k];
    if (trp) {
      sa.seg_trp[s] = ro.trp()[k];
      sa.seg_trp_target[s] = sa.trp_targets[k];
    }
  }
  a3c::nn::A3cLossConfig lc = cfg_.loss;
  lc.entropy_weight = sa.agent->setup.entropy;
  lc.trp_weight = sa.agent->setup.trp_weight;
  const a3c::nn::A3cLossTerms terms = a3c::nn::a3c_loss<float>(
      lc, len, A, sa.seg_logits.data(), sa.seg_actions.data(), sa.seg_values.data(),
      sa.seg_rewards.data(), bootstrap, trp ? sa.seg_trp.data() : nullptr,
      trp ? sa.seg_trp_target.data() : nullptr, sa.seg_d_logits.data(), sa.seg_d_values.data(),
      trp ? sa.seg_d_trp.data() : nullptr);
  sa.terms.policy_loss += terms.policy_loss;
  sa.terms.value_loss += terms.value_loss;
  sa.terms.entropy += terms.entropy;
  sa.terms.trp_loss += terms.trp_loss;
  sa.terms.total += terms.total;
  const float scale = 1.0f / float(cfg_.num_envs);
  for (int t = t0; t < t1; ++t) {
    const size_t k = size_t(t) * n + j, s = size_t(t - t0);
    for (int a = 0; a < A; ++a) ro.d_logits()[k * A + a] = scale * sa.seg_d_logits[s * A + a];
    ro.d_values()[k] = scale * sa.seg_d_values[s];
    if (trp) ro.d_trp()[k] = scale * sa.seg_d_trp[s];
  }
}

// The shard's loss (segment by segment) and its gradient into each agent's grads. ppo:
// epoch 0 also fixes the advantages and returns for the later epochs; with minibatches it
// computes only those and the statistics (each minibatch differentiates its own replay).
void A2cLearner::gradients(Shard& s, int epoch) const {
  const int n = s.n(), T = cfg_.rollout_steps;
  const size_t cols = size_t(T) * n;
  const float scale = 1.0f / float(cfg_.num_envs);
  VectorEnv& env = *s.env;
  for (ShardAgent& sa : s.agents) {
    const Net& net = *sa.agent->net;
    const float* params = sa.agent->shared->params.data();
    sa.terms = {};
    if (epoch > 0) {
      ppo_loss(sa, sa.rollout, nullptr, cols, scale);
      std::fill(sa.grads.begin(), sa.grads.end(), 0.f);
      net.backward(params, sa.rollout, sa.rollout.d_logits(), sa.rollout.d_values(),
                   net.has_trp() ? sa.rollout.d_trp() : nullptr, sa.grads.data());
      continue;
    }
    // V of the observation each running episode acts on next, from a copy of the state.
    sa.bootstrap_state.h = sa.state.h;
    sa.bootstrap_state.c = sa.state.c;
    const Role role = sa.agent->setup.role;
    a3c::nn::BatchInput<float> in{env.obs[role].data(), nullptr, nullptr, s.starts.data()};
    if (net.tracker_aware()) {
      // With the tracker's action of the last step, as the a3c learner bootstraps.
      in.tracker_observation = env.obs[Role::kTracker].data();
      in.tracker_action = s.tracker_acted.data();
    }
    const auto boot = net.infer_batch(params, in, sa.bootstrap_state, sa.scratch);
    for (int j = 0; j < n; ++j) {
      int t0 = 0;
      for (int t = 0; t < T; ++t) {
        const bool done = s.dones[size_t(t) * n + j];
        if (!done && t + 1 < T) continue;
        const float bootstrap = done ? 0.f : boot.values[j];
        if (cfg_.ppo) {
          segment_targets(sa, n, j, t0, t + 1, bootstrap);
        } else {
          segment_loss(sa, n, j, t0, t + 1, bootstrap);
        }
        t0 = t + 1;
      }
    }
    if (cfg_.ppo) ppo_loss(sa, sa.rollout, nullptr, cols, scale);
    sa.acted_terms = sa.terms;
    if (cfg_.ppo_minibatches > 1) continue;
    std::fill(sa.grads.begin(), sa.grads.end(), 0.f);
    net.backward(params, sa.rollout, sa.rollout.d_logits(), sa.rollout.d_values(),
                 net.has_trp() ? sa.rollout.d_trp() : nullptr, sa.grads.data());
  }
}

// a3c_loss's targets for one segment: GAE advantages from the values when acting and
// n-step returns; the log-probability of each drawn action.
void A2cLearner::segment_targets(ShardAgent& sa, int n, int j, int t0, int t1,
                                 float bootstrap) const {
  const a3c::nn::A3cLossConfig& c = cfg_.loss;
  const auto& ro = sa.rollout;
  const int A = sa.agent->net->num_actions();
  double ret = bootstrap, gae = 0, next_value = bootstrap;
  float logp[a3c::nn::kMaxActions];
  for (int t = t1 - 1; t >= t0; --t) {
    const size_t k = size_t(t) * n + j;
    const double v = double(ro.values()[k]), r = double(sa.rewards[k]);
    ret = c.gamma * ret + r;
    gae = gae * c.gamma * c.tau + (r + c.gamma * next_value - v);
    next_value = ro.values()[k];
    sa.returns[k] = ret;
    sa.advantages[k] = gae;
    a3c::nn::log_softmax(ro.logits() + k * A, A, logp);
    sa.old_logp[k] = logp[sa.actions[k]];
  }
}

// PPO's clipped surrogate, critic and TRP losses of the columns of ro as it stands (epoch 0
// of the whole rollout: as acted, ratio 1: a3c's policy gradient), output gradients scaled
// by `scale`; none for the columns a pool snapshot played in this agent's seat.
int64_t A2cLearner::ppo_loss(ShardAgent& sa, a3c::nn::Rollout<float>& ro, const int* columns,
                             size_t count, float scale) const {
  const Net& net = *sa.agent->net;
  const int A = net.num_actions();
  const double ew = sa.agent->setup.entropy, vw = cfg_.loss.value_weight, eps = cfg_.ppo_clip;
  const double tw = sa.agent->setup.trp_weight;
  float logp[a3c::nn::kMaxActions], dent[a3c::nn::kMaxActions];
  int64_t played = 0;
  for (size_t i = 0; i < count; ++i) {
    // i: the column in ro; k: the rollout's (actions, targets, who played it).
    const size_t k = columns ? size_t(columns[i]) : i;
    if (!sa.learns.empty() && !sa.learns[k]) {
      std::fill_n(ro.d_logits() + i * A, A, 0.f);
      ro.d_values()[i] = 0;
      if (net.has_trp()) ro.d_trp()[i] = 0;
      continue;
    }
    ++played;
    const float* z = ro.logits() + i * A;
    const int a = sa.actions[k];
    a3c::nn::log_softmax(z, A, logp);
    const double h = a3c::nn::softmax_entropy(z, A, dent);
    const double adv = sa.advantages[k];
    const double ratio = std::exp(double(logp[a]) - double(sa.old_logp[k]));
    const double clipped = std::clamp(ratio, 1 - eps, 1 + eps);
    // min(ratio A, clipped A): where the clipped term is the smaller it has no gradient.
    const bool open = ratio * adv <= clipped * adv;
    const double coef = open ? adv * ratio : 0.0;
    sa.terms.policy_loss -= std::min(ratio * adv, clipped * adv) + ew * h;
    sa.terms.entropy += h;
    for (int j = 0; j < A; ++j) {
      const double p = std::exp(double(logp[j]));
      ro.d_logits()[i * A + j] = scale * float(coef * (p - (j == a ? 1.0 : 0.0)) - ew * dent[j]);
    }
    const double critic = sa.returns[k] - double(ro.values()[i]);
    sa.terms.value_loss += 0.5 * critic * critic;
    ro.d_values()[i] = scale * float(vw * -critic);
    if (net.has_trp()) {
      const double diff = double(ro.trp()[i]) - double(sa.trp_targets[k]);
      sa.terms.trp_loss += std::abs(diff);
      ro.d_trp()[i] = scale * float(tw * (diff > 0 ? 1.0 : diff < 0 ? -1.0 : 0.0));
    }
  }
  sa.terms.total = sa.terms.policy_loss + vw * sa.terms.value_loss + tw * sa.terms.trp_loss;
  return played;
}

// ppo: the rollout's forward again with the updated weights, from the state before it and
// on the same inputs and actions.
void A2cLearner::replay(Shard& s) const {
  const int n = s.n(), T = cfg_.rollout_steps;
  const PerRole<Shape>& shapes = run_->train.world_spec.observation;
  for (ShardAgent& sa : s.agents) {
    sa.rollout.clear();
    sa.replay_state.h = sa.state0.h;
    sa.replay_state.c = sa.state0.c;
  }
  for (int t = 0; t < T; ++t) {
    const size_t col = size_t(t) * n;
    for (ShardAgent& sa : s.agents) {
      const Net& net = *sa.agent->net;
      const Role role = sa.agent->setup.role;
      a3c::nn::BatchInput<float> in{s.saved_obs[role].data() + col * shapes[role].size(), nullptr,
                                    nullptr, s.saved_starts.data() + col};
      if (net.tracker_aware()) {
        in.tracker_observation =
            s.saved_obs[Role::kTracker].data() + col * shapes[Role::kTracker].size();
        in.tracker_action = s.saved_tracker_action.data() + col;
      }
      net.step_batch(sa.agent->shared->params.data(), in, sa.replay_state, sa.rollout);
    }
  }
}

// A permutation of the shard's episodes, continuing the stream (Fisher-Yates).
void A2cLearner::draw_minibatches(Shard& s) const {
  for (int i = s.n() - 1; i > 0; --i)
    std::swap(s.order[size_t(i)], s.order[s.minibatch_rng.uniform_int(uint64_t(i) + 1)]);
}

// Minibatch m of the shard: its n/M episodes' whole T-step sequences replayed through the
// current weights from their states before the rollout (as replay() does for all), PPO's
// loss on them scaled by M/B (the mean over the minibatch's B/M episodes, so that a step's
// size does not shrink with M), and its gradient.
void A2cLearner::minibatch_gradients(Shard& s, int m) const {
  const int n = s.n(), T = cfg_.rollout_steps, k = n / cfg_.ppo_minibatches;
  const PerRole<Shape>& shapes = run_->train.world_spec.observation;
  std::copy_n(s.order.begin() + ptrdiff_t(m) * k, k, s.minibatch_envs.begin());
  std::sort(s.minibatch_envs.begin(), s.minibatch_envs.end());
  for (int t = 0; t < T; ++t)
    for (int i = 0; i < k; ++i) {
      const size_t from = size_t(t) * n + size_t(s.minibatch_envs[i]), to = size_t(t) * k + i;
      s.minibatch_columns[to] = int(from);
      for (Role r : kRoles) {
        const size_t size = shapes[r].size();
        std::copy_n(s.saved_obs[r].begin() + ptrdiff_t(from * size), size,
                    s.minibatch_obs[r].begin() + ptrdiff_t(to * size));
      }
      s.minibatch_tracker_action[to] = s.saved_tracker_action[from];
      s.minibatch_starts[to] = s.saved_starts[from];
    }
  const float scale = 1.0f / float(cfg_.num_envs / cfg_.ppo_minibatches);
  for (ShardAgent& sa : s.agents) {
    const Net& net = *sa.agent->net;
    const Role role = sa.agent->setup.role;
    const float* params = sa.agent->shared->params.data();
    auto& ro = sa.minibatch;
    ro.clear();
    if (net.has_lstm())
      for (int i = 0; i < k; ++i) {
        sa.minibatch_state.h.col(i) = sa.state0.h.col(s.minibatch_envs[i]);
        sa.minibatch_state.c.col(i) = sa.state0.c.col(s.minibatch_envs[i]);
      }
    for (int t = 0; t < T; ++t) {
      const size_t col = size_t(t) * k;
      a3c::nn::BatchInput<float> in{s.minibatch_obs[role].data() + col * shapes[role].size(),
                                    nullptr, nullptr, s.minibatch_starts.data() + col};
      if (net.tracker_aware()) {
        in.tracker_observation =
            s.minibatch_obs[Role::kTracker].data() + col * shapes[Role::kTracker].size();
        in.tracker_action = s.minibatch_tracker_action.data() + col;
      }
      net.step_batch(params, in, sa.minibatch_state, ro);
    }
    sa.terms = {};
    sa.step_columns = ppo_loss(sa, ro, s.minibatch_columns.data(), size_t(T) * k, scale);
    std::fill(sa.grads.begin(), sa.grads.end(), 0.f);
    net.backward(params, ro, ro.d_logits(), ro.d_values(), net.has_trp() ? ro.d_trp() : nullptr,
                 sa.grads.data());
  }
}

bool A2cLearner::update(TrainingSession& session, int epoch, int minibatch) {
  const int B = cfg_.num_envs, T = cfg_.rollout_steps, M = cfg_.ppo_minibatches;
  const bool first = epoch == 0 && minibatch == 0;
  if (failed_) return false;
  if (first) {
    if (session.stopping()) return false;
    update_ = session.claim_update(B * T);
    if (update_ == 0) return false;
  }
  const int64_t update = update_;
  // The columns one Adam step learns from without a pool: the rollout's, or a minibatch's.
  const int64_t step_columns = int64_t(B / M) * T;
  for (size_t a = 0; a < agents_.size(); ++a) {
    LearningAgent& agent = *agents_[a];
    // Shard 0's buffer takes the sum, in shard order.
    using Map = Eigen::Map<Eigen::VectorXf>;
    FloatVec& g = shards_[0].agents[a].grads;
    Map sum(g.data(), Eigen::Index(g.size()));
    a3c::nn::A3cLossTerms terms = shards_[0].agents[a].terms;
    for (size_t w = 1; w < shards_.size(); ++w) {
      const ShardAgent& sa = shards_[w].agents[a];
      sum += Map(const_cast<float*>(sa.grads.data()), Eigen::Index(sa.grads.size()));
      terms.total += sa.terms.total;
      terms.entropy += sa.terms.entropy;
      terms.value_loss += sa.terms.value_loss;
      terms.trp_loss += sa.terms.trp_loss;
    }
    const Role role = agent.setup.role;
    if (first) {
      // The statistics of the rollout as acted (ppo: ratio 1), per step this agent played.
      a3c::nn::A3cLossTerms acted = shards_[0].agents[a].acted_terms;
      int64_t played = int64_t(B) * T;
      if (pool_) played = shards_[0].agents[a].learned_columns;
      for (size_t w = 1; w < shards_.size(); ++w) {
        const ShardAgent& sa = shards_[w].agents[a];
        acted.entropy += sa.acted_terms.entropy;
        acted.value_loss += sa.acted_terms.value_loss;
        acted.trp_loss += sa.acted_terms.trp_loss;
        if (pool_) played += sa.learned_columns;
      }
      if (played > 0)
        a3c::add_loss_statistics(session, role, agent.net->has_trp(), acted, double(played));
    }
    // With a pool, the gradient is the mean over the steps this agent played in the step's
    // columns (step_columns / the columns it learned from, times the 1/B or M/B of the
    // shards), so its scale does not depend on how many episodes met a snapshot; with none
    // at all it takes no Adam step (as in a3c).
    if (pool_) {
      int64_t columns = 0;
      for (const Shard& s : shards_)
        columns += M > 1 ? s.agents[a].step_columns : s.agents[a].learned_columns;
      if (columns == 0) continue;
      if (columns < step_columns) sum *= float(double(step_columns) / double(columns));
    }
    const double norm2 = double(sum.cast<double>().squaredNorm());
    if (!std::isfinite(terms.total) || !std::isfinite(norm2)) {
      session.fail(fmt::format(
          "the {}'s {} became {} at global update {}; stopped. The last good checkpoint is "
          "{}/last.ckpt and every finished row of metrics.csv is kept",
          role_name(role), std::isfinite(terms.total) ? "gradient" : "loss",
          std::isnan(terms.total) || std::isnan(norm2) ? "NaN" : "inf", update, run_->out_dir));
      return false;
    }
    agent.shared->adam_update(g.data(), agent.adam, a3c::clip_scale(cfg_.grad_clip, norm2));
  }
  // The epochs of an update run whole, whatever stop is requested meanwhile.
  if (epoch + 1 < cfg_.ppo_epochs || minibatch + 1 < M) return true;
  for (const Shard& s : shards_)
    for (const FinishedEpisode& f : s.finished) session.count_episode(f.stats, f.met_pool);
  session.finish_update(update, nullptr);
  return !session.stopping();
}

void A2cLearner::worker(TrainingSession& session, int w) {
  try {
    for (;;) {
      Shard& s = shards_[w];
      const int M = cfg_.ppo_minibatches;
      rollout(s, session);
      for (int epoch = 0; epoch < cfg_.ppo_epochs; ++epoch) {
        if (M > 1) {
          if (epoch == 0) gradients(s, 0);  // the targets and the statistics
          draw_minibatches(s);
        }
        for (int m = 0; m < M; ++m) {
          if (M > 1) {
            minibatch_gradients(s, m);
          } else {
            if (epoch > 0) replay(s);
            gradients(s, epoch);
          }
          sync_->arrive_and_wait();
          if (w == 0) go_on_ = update(session, epoch, m);
          sync_->arrive_and_wait();
          if (!go_on_) return;
        }
      }
    }
  } catch (...) {
    // Leave the barrier so that the other threads end too instead of waiting for this one.
    try {
      throw;
    } catch (const std::exception& e) {
      session.fail(fmt::format("worker {}: {}", w, e.what()));
    }
    failed_ = true;
    go_on_ = false;
    sync_->arrive_and_drop();
  }
}

std::unique_ptr<TrainingSnapshot> A2cLearner::snapshot() const {
  return a3c::make_snapshot(a3c::agents_checkpoint(*run_, agents_), agents_);
}

// An opponent-pool snapshot read back (a3c::load_pool_checkpoint), its weights shared with
// the episodes that meet it.
std::unique_ptr<TrainingSnapshot> A2cLearner::load_pool_entry(const std::string& path) const {
  a3c::Checkpoint c = a3c::load_pool_checkpoint(path, agents_);
  PerRole<std::shared_ptr<const FloatVec>> weights;
  for (const auto& a : agents_)
    weights[a->setup.role] =
        std::make_shared<const FloatVec>(c.find(role_name(a->setup.role))->params);
  return std::make_unique<PoolEntry>(a3c::make_snapshot(std::move(c), agents_), std::move(weights));
}

void A2cLearner::train(const TrainRun& run) {
  const TrainingProgress progress = setup(run);
  start_updates_ = progress.global_updates;
  const int W = run.workers, B = cfg_.num_envs;
  for (int w = 0; w < W; ++w) shards_.push_back(make_shard(w, B / W + (w < B % W ? 1 : 0)));
  sync_ = std::make_unique<std::barrier<>>(W);
  fmt::print(stderr,
             "training {} with a2c: {} episodes x {} steps per update on {} thread(s), {} "
             "global updates; {}\n",
             run.train.source, B, cfg_.rollout_steps, W, run.global_updates,
             a3c::agents_summary(run, agents_));
  TrainingSession session(
      run, [this] { return snapshot(); }, validated_role(run));
  session.resume_from(progress);
  session.use_opponent_pool(
      [this](const std::string& path) { return load_pool_entry(path); },
      {tracker_ != nullptr, a3c::find_agent(agents_, Role::kTarget) != nullptr});
  session.run_workers([this, &session](int w) { worker(session, w); });
}

LearnerEntry a2c_learner_entry() {
  LearnerEntry e;
  e.name = "a2c";
  e.summary =
      "synchronous advantage actor-critic: B episodes through batched networks, A3C's loss "
      "(GAE, entropy, TRP), one Adam step per rollout, bit-identical for a seed, B and W";
  e.params = learner_params();
  e.make = [](const Params& p) { return std::make_unique<A2cLearner>(p); };
  return e;
}

}  // namespace

ADVAT_REGISTER_LEARNER(a2c_learner_entry());

}  // namespace advat::a2c
