// A learner plugin that is not compiled into advat: an epsilon-greedy bandit over the
// tracker's constant actions. Each global update plays one training episode with one
// action held throughout and updates that action's mean return; the tracker it validates
// and saves always holds the best action so far. It exists to show (and test) that
// `advat train` with a test phase, `advat eval tracker.checkpoint=...` and `advat
// experiment` work for any registered learner, through the core's TrainingSession.
#include <fmt/format.h>

#include <fstream>
#include <mutex>
#include <sstream>

#include "advat/config.h"
#include "advat/csv.h"
#include "advat/error.h"
#include "advat/plugin.h"
#include "advat/training_session.h"

namespace advat::bandit {
namespace {

constexpr const char* kName = "bandit";
constexpr const char* kMagic = "advat-bandit-checkpoint v1";

class HoldAction : public Policy {
 public:
  explicit HoldAction(int action) : action_(action) {}
  int act(const PolicyInput&, Rng&) override { return action_; }

 private:
  int action_;
};

// The learner's whole state: per action, the number of episodes and their mean return.
struct Table {
  std::vector<int64_t> n;
  std::vector<double> mean;
  int best() const {
    int b = 0;
    for (size_t a = 1; a < mean.size(); ++a)
      if (n[a] > 0 && (n[b] == 0 || mean[a] > mean[b])) b = int(a);
    return b;
  }
};

bool is_bandit_checkpoint(const std::string& path) {
  std::ifstream in(path);
  std::string first;
  return std::getline(in, first) && first == kMagic;
}

void save_table(const std::string& path, const Table& t, const TrainingProgress& p) {
  std::ostringstream out;
  out << kMagic << "\n" << t.best() << "\n" << t.n.size() << "\n";
  for (size_t a = 0; a < t.n.size(); ++a) out << t.n[a] << " " << format_number(t.mean[a]) << "\n";
  out << p.global_updates << " " << p.env_steps << " " << format_number(p.wall_seconds) << " "
      << format_number(p.best_validation_ar) << " " << p.validations << "\n";
  write_file_atomic(path, out.str());
}

Table load_table(const std::string& path, TrainingProgress* p) {
  std::ifstream in(path);
  std::string magic;
  size_t actions = 0;
  int best = 0;
  Table t;
  if (!std::getline(in, magic) || magic != kMagic || !(in >> best >> actions))
    throw Error(path + ": not a bandit checkpoint");
  t.n.resize(actions);
  t.mean.resize(actions);
  for (size_t a = 0; a < actions; ++a) in >> t.n[a] >> t.mean[a];
  TrainingProgress q;
  in >> q.global_updates >> q.env_steps >> q.wall_seconds >> q.best_validation_ar >> q.validations;
  if (!in) throw Error(path + ": truncated bandit checkpoint");
  if (p) *p = q;
  return t;
}

class BanditSnapshot : public TrainingSnapshot {
 public:
  explicit BanditSnapshot(Table t) : t_(std::move(t)) {}
  std::unique_ptr<Policy> tracker_policy() const override {
    return std::make_unique<HoldAction>(t_.best());
  }
  void save(const std::string& path, const TrainingProgress& p) const override {
    save_table(path, t_, p);
  }

 private:
  Table t_;
};

class BanditLearner : public Learner {
 public:
  explicit BanditLearner(const Params& p) : explore_(p.get_double("explore")) {}

  void train(const TrainRun& run) override {
    const Component& tracker = run.train.agent.tracker;
    if (tracker.name != kName || !tracker.params.get_string("checkpoint").empty())
      throw Error(run.train.source + ": the bandit learner trains a tracker with policy: bandit");
    if (!run.warm_start.empty())
      throw Error("the bandit learner cannot start from learner.warm_start");
    const int actions = run.train.world_spec.num_actions.tracker;
    table_.n.assign(actions, 0);
    table_.mean.assign(actions, 0.0);
    TrainingProgress progress;
    if (run.resume) table_ = load_table(run.out_dir + "/last.ckpt", &progress);
    TrainingSession session(run, [this] {
      std::lock_guard<std::mutex> lock(mutex_);
      return std::make_unique<BanditSnapshot>(table_);
    });
    session.resume_from(progress);
    session.run_workers([&](int w) {
      Rng rng(derive_seed(run.seed, 1, uint64_t(w), uint64_t(progress.global_updates)));
      for (uint64_t episode = 0; !session.stopping(); ++episode) {
        int action;
        {
          std::lock_guard<std::mutex> lock(mutex_);
          action = rng.bernoulli(explore_) ? int(rng.uniform_int(int64_t(0), int64_t(actions - 1)))
                                              : table_.best();
        }
        PerRole<std::unique_ptr<Policy>> replace;
        replace.tracker = std::make_unique<HoldAction>(action);
        auto match = make_match(run.train, std::move(replace));
        const EpisodeStats e = match->play_episode(rng.next_u64());
        const int64_t update = session.claim_update(e.length);
        if (update == 0) break;
        {
          std::lock_guard<std::mutex> lock(mutex_);
          ++table_.n[action];
          table_.mean[action] += (e.tracker_return - table_.mean[action]) / double(table_.n[action]);
        }
        session.finish_update(update, &e);
      }
    });
  }

 private:
  double explore_;
  std::mutex mutex_;
  Table table_;
};

std::unique_ptr<Policy> make_policy(const Params& p, const PolicyContext& ctx) {
  const std::string& path = p.get_string("checkpoint");
  if (path.empty())
    throw Error(fmt::format("{} policy 'bandit' learns only in `advat train`; give it a "
                            "checkpoint to play",
                            role_name(ctx.role)));
  const Table t = load_table(path, nullptr);
  if (int(t.n.size()) != ctx.world->num_actions[ctx.role])
    throw Error(path + ": the bandit checkpoint's action count does not fit this world");
  return std::make_unique<HoldAction>(t.best());
}

void register_all(Registry& r) {
  PolicyEntry policy;
  policy.name = kName;
  policy.summary = "holds the best constant action a bandit learner found (test plugin)";
  policy.for_target = false;
  policy.params = {ParamSpec::String("checkpoint", "", "bandit checkpoint to play; empty: learn"),
                   ParamSpec::String("label", "", "name in result tables")};
  policy.make = make_policy;
  policy.reads_checkpoint = is_bandit_checkpoint;
  r.policies.add(std::move(policy));

  LearnerEntry learner;
  learner.name = kName;
  learner.summary = "epsilon-greedy bandit over constant tracker actions (test plugin)";
  learner.params = {ParamSpec::Double("explore", 0.3, 0, 1, "probability of a random action")};
  learner.make = [](const Params& p) { return std::make_unique<BanditLearner>(p); };
  r.learners.add(std::move(learner));
}

}  // namespace
}  // namespace advat::bandit

ADVAT_PLUGIN("bandit_learner", advat::bandit::register_all)
