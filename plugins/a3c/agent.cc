#include "a3c/agent.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "a3c/builtin_specs.h"
#include "a3c/checkpoint.h"
#include "advat/error.h"
#include "advat/registry.h"

namespace advat::a3c {
namespace {

std::string default_network(Role role, const WorldSpec& world) {
  const bool grid = world.family == WorldFamily::kGrid2d;
  if (role == Role::kTarget) return grid ? "target_2d" : "target_3d";
  return grid ? "tracker_2d" : "tracker_3d";
}

std::string read_network_text(const std::string& network, const std::string& owner) {
  const auto& builtins = builtin_specs();
  if (auto it = builtins.find(network); it != builtins.end()) return it->second;
  std::ifstream in(network);
  if (!in) {
    std::vector<std::string> names;
    for (const auto& [k, v] : builtins) names.push_back(k);
    throw Error(
        fmt::format("{}: network '{}' is neither a built-in spec{} nor a readable file; "
                    "built-in: {}",
                    owner, network, did_you_mean(network, names), fmt::join(names, ", ")));
  }
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

bool learns(const Component& agent) {
  return agent.name == kPolicyName && agent.params.get_string("checkpoint").empty();
}

AgentSetup agent_setup(const Component& agent, Role role, const WorldSpec& world) {
  const Params& p = agent.params;
  const std::string owner = fmt::format("{} policy 'a3c'", role_name(role));
  AgentSetup s;
  s.role = role;
  s.network =
      p.get_string("network").empty() ? default_network(role, world) : p.get_string("network");
  s.network_yaml = read_network_text(s.network, owner);
  s.spec = nn::NetSpec::parse(s.network_yaml, s.network);
  s.spec.tracker_aware = p.get_bool("tracker_aware");
  s.spec.trp = p.get_bool("trp");
  if (role == Role::kTracker && (s.spec.tracker_aware || s.spec.trp))
    throw Error(owner +
                ": the tracker cannot be tracker-aware or predict its own reward; it "
                "acts on its own observation only (paper 3.3)");
  s.io.observation = world.observation[role];
  s.io.num_actions = world.num_actions[role];
  s.io.tracker_num_actions = world.num_actions.tracker;
  if (s.spec.tracker_aware && world.observation.tracker != world.observation.target)
    throw Error(owner +
                ": a tracker-aware target needs the tracker's observation to have the "
                "shape of its own");
  s.lr = p.get_double("lr");
  s.entropy = p.get_double("entropy");
  s.trp_weight = p.get_double("trp_weight");
  s.greedy = p.get_bool("greedy");
  s.checkpoint = p.get_string("checkpoint");
  return s;
}

std::shared_ptr<const Net> build_network(const AgentSetup& s) {
  return std::make_shared<const Net>(s.spec, s.io);
}

int greedy_action(const float* logits, int n) {
  int best = 0;
  for (int i = 1; i < n; ++i)
    if (logits[i] > logits[best]) best = i;
  return best;
}

int sample_action(const float* logits, int n, Rng& rng) {
  float mx = logits[0];
  for (int i = 1; i < n; ++i) mx = std::max(mx, logits[i]);
  double total = 0;
  double e[64];
  for (int i = 0; i < n; ++i) total += (e[i] = std::exp(double(logits[i] - mx)));
  double u = rng.uniform01() * total;
  for (int i = 0; i < n - 1; ++i) {
    if (u < e[i]) return i;
    u -= e[i];
  }
  return n - 1;
}

NetPolicy::NetPolicy(std::shared_ptr<const Net> net, FloatVec params, bool greedy)
    : net_(std::move(net)),
      params_(std::move(params)),
      greedy_(greedy),
      state_(net_->make_state()),
      scratch_(net_->make_rollout(1)) {
  if (params_.size() != net_->num_params())
    throw Error(fmt::format("network has {} parameters, weights have {}", net_->num_params(),
                            params_.size()));
}

int NetPolicy::act(const PolicyInput& in, Rng& rng) {
  nn::StepInput<float> si{in.observation, in.tracker_observation, in.tracker_action};
  auto out = net_->infer(params_.data(), si, state_, scratch_);
  return greedy_ ? greedy_action(out.logits, net_->num_actions())
                 : sample_action(out.logits, net_->num_actions(), rng);
}

LearningPolicy::LearningPolicy(std::shared_ptr<const Net> net, const float* local_params,
                               int rollout_steps)
    : net_(std::move(net)),
      params_(local_params),
      state_(net_->make_state()),
      rollout_(net_->make_rollout(rollout_steps)),
      scratch_(net_->make_rollout(1)) {
  actions_.reserve(rollout_steps);
}

int LearningPolicy::act(const PolicyInput& in, Rng& rng) {
  nn::StepInput<float> si{in.observation, in.tracker_observation, in.tracker_action};
  auto out = net_->step(params_, si, state_, rollout_);
  int a = sample_action(out.logits, net_->num_actions(), rng);
  actions_.push_back(a);
  return a;
}

void LearningPolicy::begin_rollout() {
  rollout_.clear();
  actions_.clear();
}

float LearningPolicy::bootstrap_value(const float* observation, const float* tracker_observation,
                                      int tracker_action) {
  nn::LstmState<float> s = state_;
  nn::StepInput<float> si{observation, tracker_observation, tracker_action};
  return net_->infer(params_, si, s, scratch_).value;
}

namespace {

std::unique_ptr<Policy> make_checkpoint_policy(const Params& p, const PolicyContext& ctx) {
  const std::string& path = p.get_string("checkpoint");
  const std::string who = fmt::format("{} policy 'a3c'", role_name(ctx.role));
  if (path.empty())
    throw Error(who + " has no checkpoint to play; give one (" + role_name(ctx.role) +
                ".checkpoint=RUN/best.ckpt) or train it with `advat train`");
  Checkpoint c = load_checkpoint(path);
  const AgentCheckpoint* a = c.find(role_name(ctx.role));
  if (!a) {
    std::vector<std::string> roles;
    for (const auto& x : c.agents) roles.push_back(x.role);
    throw Error(fmt::format("{}: no trained {} in this checkpoint (it holds: {})", path,
                            role_name(ctx.role), fmt::join(roles, ", ")));
  }
  const WorldSpec& w = *ctx.world;
  if (a->observation != w.observation[ctx.role] || a->num_actions != w.num_actions[ctx.role])
    throw Error(fmt::format(
        "{}: the {} network expects {}x{}x{} observations and {} actions, but world '{}' gives "
        "{}x{}x{} and {}",
        path, role_name(ctx.role), a->observation.c, a->observation.h, a->observation.w,
        a->num_actions, w.name, w.observation[ctx.role].c, w.observation[ctx.role].h,
        w.observation[ctx.role].w, w.num_actions[ctx.role]));
  nn::NetSpec spec = nn::NetSpec::parse(a->network_yaml, path);
  spec.tracker_aware = a->tracker_aware;
  spec.trp = a->trp;
  nn::NetIo io{w.observation[ctx.role], w.num_actions[ctx.role], w.num_actions.tracker};
  auto net = std::make_shared<const Net>(spec, io);
  if (net->num_params() != a->params.size())
    throw Error(fmt::format("{}: the {} weights ({} values) do not fit their network ({})", path,
                            role_name(ctx.role), a->params.size(), net->num_params()));
  return std::make_unique<NetPolicy>(net, a->params, p.get_bool("greedy"));
}

PolicyEntry a3c_entry() {
  PolicyEntry e;
  e.name = kPolicyName;
  e.summary =
      "Conv-LSTM actor-critic trained by A3C (paper 4.3); learns in `advat train` when it has "
      "no checkpoint, plays the checkpoint's weights otherwise";
  e.params = {
      ParamSpec::String("checkpoint", "", "trained weights to play (RUN/best.ckpt); empty: learn"),
      ParamSpec::String("network", "",
                        "network spec: a built-in name (tracker_2d, tracker_2d_nofc, target_2d, "
                        "tracker_3d, ...) or a YAML path; empty: the role's default"),
      ParamSpec::Bool("tracker_aware", false,
                      "target only: also sees the tracker's observation and action (TAM)"),
      ParamSpec::Bool("trp", false, "target only: tracker-reward-predictor head, L1 loss"),
      ParamSpec::Double("trp_weight", 1.0, 0, 1e9, "weight of the TRP loss"),
      ParamSpec::Double("lr", 1e-3, 0, 10, "Adam learning rate (paper: 1e-3 2D, 1e-4 3D)"),
      ParamSpec::Double("entropy", 0.01, 0, 1e9,
                        "entropy bonus weight (paper: tracker 0.01; target 0.2 2D, 0.05 3D)"),
      ParamSpec::Bool("greedy", true, "when playing a checkpoint: argmax actions (paper's eval)"),
      ParamSpec::String("label", "", "name in result tables (default: a3c)"),
  };
  e.adapt_defaults = [](const WorldSpec& w, ParamSpecs& specs) {
    if (w.family == WorldFamily::kPhysics3d) set_default(specs, "lr", 1e-4);
  };
  e.adapt_role_defaults = [](Role role, const WorldSpec& w, ParamSpecs& specs) {
    if (role != Role::kTarget) return;
    set_default(specs, "tracker_aware", true);
    set_default(specs, "trp", true);
    set_default(specs, "entropy", w.family == WorldFamily::kPhysics3d ? 0.05 : 0.2);
  };
  e.make = make_checkpoint_policy;
  e.reads_checkpoint = is_checkpoint_file;
  return e;
}

}  // namespace

ADVAT_REGISTER_POLICY(a3c_entry());

}  // namespace advat::a3c
