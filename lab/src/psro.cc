// `advat psro`: the PSRO loop (psro_loop.cc) with cross-play as its payoff oracle and
// trainings of the trial runner as its best-response oracle, everything kept on disk so that
// the same command resumes a killed run.
#include "advat/lab/psro.h"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>

#include "advat/config.h"
#include "advat/csv.h"
#include "advat/error.h"
#include "advat/evaluate.h"
#include "advat/lab/best_response.h"
#include "advat/lab/crossplay.h"
#include "advat/lab/html_report.h"
#include "advat/lab/report.h"
#include "advat/lab/trials.h"
#include "advat/learner.h"
#include "advat/registry.h"

namespace advat::lab {
namespace fs = std::filesystem;
namespace {

using Clock = std::chrono::steady_clock;

struct PsroPlan {
  CrossplaySpec population;  // the initial one; episodes, seed and scenarios of every cell
  int iterations = 10;
  MetaSolver solver = MetaSolver::kNash;
  PerRole<std::string> br_config;  // the training config of each role's best responses
  bool warm_start = false;         // warm_start: previous
  // best_response.overrides, then the command line's training keys this role's config accepts
  PerRole<std::vector<std::string>> br_overrides;
  StatsOptions stats;
  std::string record;  // the resolved config, iterations aside (a run may be extended)
};

std::string best_response_label(int iteration) { return fmt::format("BR{}", iteration); }

YAML::Node string_seq(const std::vector<std::string>& v) {
  YAML::Node n(YAML::NodeType::Sequence);
  for (const auto& s : v) n.push_back(s);
  return n;
}

YAML::Node agents_yaml(const std::vector<CrossplayAgent>& agents) {
  YAML::Node n(YAML::NodeType::Sequence);
  for (const auto& a : agents) {
    YAML::Node e;
    e["label"] = a.label;
    e["overrides"] = string_seq(a.overrides);
    n.push_back(e);
  }
  return n;
}

std::string resolved_record(const PsroPlan& p, const Params& top, int64_t budget) {
  YAML::Node root;
  root["description"] = top.get_string("description");
  root["episodes"] = p.population.episodes;
  root["seed"] = p.population.seed;
  root["meta_solver"] = meta_solver_names()[size_t(p.solver)];
  YAML::Node scenarios(YAML::NodeType::Sequence);
  for (const auto& s : p.population.settings) {
    YAML::Node e;
    e["label"] = s.label, e["scenario"] = s.scenario, e["overrides"] = string_seq(s.overrides);
    scenarios.push_back(e);
  }
  root["scenarios"] = scenarios;
  root["trackers"] = agents_yaml(p.population.trackers);
  root["targets"] = agents_yaml(p.population.targets);
  YAML::Node br;
  br["tracker"] = p.br_config.tracker, br["target"] = p.br_config.target;
  br["warm_start"] = p.warm_start ? "previous" : "scratch";
  br["overrides"]["tracker"] = string_seq(p.br_overrides.tracker);
  br["overrides"]["target"] = string_seq(p.br_overrides.target);
  br["budget"] = budget;  // --budget: global updates of each best response (0: the config's)
  root["best_response"] = br;
  YAML::Node st;
  st["bootstrap"] = p.stats.bootstrap.samples, st["seed"] = p.stats.bootstrap.seed,
  st["level"] = p.stats.bootstrap.level;
  root["statistics"] = st;
  YAML::Emitter y;
  y << root;
  return std::string(y.c_str()) + "\n";
}

// Every initial agent plays its role in the first scenario, or the error names its entry.
void check_population(const ConfigDoc& doc, const CrossplaySpec& spec) {
  const CrossplaySetting& setting = spec.settings.front();
  for (Role r : kRoles) {
    const std::string key = std::string(role_name(r)) + "s";
    const YAML::Node list = doc.root()[key];
    for (const auto& a : r == Role::kTracker ? spec.trackers : spec.targets) {
      YAML::Node entry = list;
      for (const auto& e : list)  // a checkpoint pattern's agents are label@stem
        if (e["label"].IsScalar() &&
            (a.label == e["label"].Scalar() || a.label.rfind(e["label"].Scalar() + "@", 0) == 0))
          entry.reset(e);
      std::vector<std::string> overrides = setting.overrides;
      overrides.insert(overrides.end(), a.overrides.begin(), a.overrides.end());
      try {
        make_policy(load_scenario(setting.scenario, overrides), r);
      } catch (const Error& e) {
        throw Error(fmt::format("{}{} '{}' cannot play in {}: {}", doc.where(entry, key),
                                role_name(r), a.label, setting.label, e.what()));
      }
    }
  }
}

// A population entry as a policy block: its role.key=value overrides as a map.
YAML::Node agent_block(const CrossplayAgent& a, Role role) {
  const std::string prefix = std::string(role_name(role)) + ".";
  YAML::Node block(YAML::NodeType::Map);
  for (const auto& ov : a.overrides) {
    const size_t eq = ov.find('=');
    if (eq == prefix.size() - 1 && ov.compare(0, eq, role_name(role)) == 0) {
      block = YAML::Load(ov.substr(eq + 1));  // a whole block (a mixture entry)
      continue;
    }
    if (ov.rfind(prefix, 0) != 0 || eq == std::string::npos)
      throw Error(fmt::format("psro: {} '{}': cannot make a mixture member of '{}'",
                              role_name(role), a.label, ov));
    std::string key = ov.substr(prefix.size(), eq - prefix.size());
    YAML::Node cur = block;
    for (size_t dot; (dot = key.find('.')) != std::string::npos; key = key.substr(dot + 1)) {
      YAML::Node next = cur[key.substr(0, dot)];
      if (!next.IsMap()) cur[key.substr(0, dot)] = YAML::Node(YAML::NodeType::Map);
      cur.reset(cur[key.substr(0, dot)]);
    }
    cur[key] = YAML::Load(ov.substr(eq + 1));
  }
  return block;
}

constexpr double kSupportFloor = 1e-9;

// The meta-strategy `p` over `agents` as a `mixture` policy block: its support only.
YAML::Node mixture_block(const std::vector<CrossplayAgent>& agents, const Eigen::VectorXd& p,
                         Role role, const std::string& label) {
  YAML::Node block, weights(YAML::NodeType::Sequence), members(YAML::NodeType::Sequence);
  block["policy"] = "mixture";
  block["label"] = label;
  for (size_t i = 0; i < agents.size(); ++i) {
    // A solver's round-off (1e-17) is no strategy: such members would only be loaded.
    if (!(p(Eigen::Index(i)) > kSupportFloor)) continue;
    weights.push_back(format_number(p(Eigen::Index(i))));
    YAML::Node m = agent_block(agents[i], role);
    // eval.csv's member column names it, where the policy takes a label.
    const ParamSpecs& params = Registry::global().policies.get(m["policy"].Scalar()).params;
    if (std::any_of(params.begin(), params.end(),
                    [](const ParamSpec& s) { return s.name == "label"; }))
      m["label"] = agents[i].label;
    members.push_back(m);
  }
  block["weights"] = weights;
  block["members"] = members;
  return block;
}

std::vector<std::string> labels_of(const std::vector<CrossplayAgent>& agents) {
  std::vector<std::string> out;
  for (const auto& a : agents) out.push_back(a.label);
  return out;
}

std::string block_text(const YAML::Node& n) {
  YAML::Emitter y;
  y << n;
  return std::string(y.c_str()) + "\n";
}

// Iteration k's training of a `learning` best response against the mixture `opponent`.
Trial best_response_trial(const PsroPlan& plan, const std::string& out, int k, Role learning,
                          const YAML::Node& opponent) {
  Trial t;
  t.run = fmt::format("iter{}", k);
  t.name = t.arm = fmt::format("iter{}/{}", k, role_name(learning));
  t.config = plan.br_config[learning];
  t.dir = (fs::path(out) / "train" / t.name).string();
  t.overrides = plan.br_overrides[learning];
  // The cross-play evaluates every best response: its test phase would be wasted.
  if (ConfigDoc::load_file(t.config).root()["test"].IsDefined())
    t.overrides.insert(t.overrides.begin(), "test.scenarios=[]");
  t.overrides.push_back(agent_override(role_name(other(learning)), opponent));
  t.overrides.push_back("validation.opponent=training");
  t.overrides.push_back(fmt::format("learner.seed={}", k));
  if (plan.warm_start && k > 1)
    t.overrides.push_back(fmt::format(
        "learner.warm_start={}",
        (fs::path(out) / "train" / fmt::format("iter{}", k - 1) / role_name(learning) / "best.ckpt")
            .string()));
  return t;
}

// Both roles' first trainings, against uniform mixtures of the initial populations: a
// training config that does not train its role fails here, before anything runs.
// Iteration 1's training of a `learning` best response, against the uniform mixture of the
// initial population's other role.
Trial first_best_response_trial(const PsroPlan& plan, const std::string& out, Role learning) {
  const Role frozen = other(learning);
  const auto& agents =
      frozen == Role::kTracker ? plan.population.trackers : plan.population.targets;
  const Eigen::VectorXd uniform = Eigen::VectorXd::Constant(Eigen::Index(agents.size()), 1.0);
  return best_response_trial(plan, out, 1, learning,
                             mixture_block(agents, uniform, frozen, "check"));
}

void check_best_response_configs(const ConfigDoc& doc, const PsroPlan& plan,
                                 const std::string& out) {
  for (Role learning : kRoles) {
    const Trial t = first_best_response_trial(plan, out, learning);
    const std::string key = fmt::format("best_response.{}", role_name(learning));
    try {
      check_trials({t});
      check_best_response_trial(t, learning);
    } catch (const Error& e) {
      throw Error(fmt::format("{}{}: {}",
                              doc.where(doc.root()["best_response"][role_name(learning)], key), key,
                              e.what()));
    }
  }
}

PsroPlan read_plan(const PsroOptions& o, std::ostream& log) {
  ParamSpecs specs = crossplay_params();
  specs.push_back(ParamSpec::Int("iterations", 10, 1, 100000,
                                 "PSRO iterations (each adds one tracker and one target)"));
  specs.push_back(ParamSpec::Choice("meta_solver", "nash", meta_solver_names(),
                                    "how the meta-strategies are chosen from the table"));
  const std::vector<std::string> blocks = {"trackers", "targets", "scenarios", "best_response",
                                           "statistics"};
  std::vector<std::string> config_keys = blocks;
  for (const auto& spec : specs) config_keys.push_back(spec.name);
  // Keys of the psro config change it; every other one (learner.*, validation.*, ...) goes
  // to the best responses' trainings, as in experiment and exploit.
  CommandOverrides overrides = split_command_overrides(o.overrides, config_keys);
  if (o.iterations > 0) overrides.config.push_back(fmt::format("iterations={}", o.iterations));
  ConfigDoc doc = ConfigDoc::load_file(o.config);
  doc.apply_overrides(overrides.config);
  const Params top = resolve_params(doc, doc.root(), "psro", specs, "psro config", blocks);
  PsroPlan plan;
  plan.iterations = int(top.get_int("iterations"));
  plan.solver = meta_solver_from_name(top.get_string("meta_solver"));
  plan.population = read_crossplay_spec(doc, top);
  for (const auto* agents : {&plan.population.trackers, &plan.population.targets})
    for (const auto& a : *agents)
      if (a.label.size() > 2 && a.label.rfind("BR", 0) == 0 &&
          a.label.find_first_not_of("0123456789", 2) == std::string::npos)
        throw Error(fmt::format("{}: the label '{}' is reserved for PSRO's best responses",
                                o.config, a.label));

  check_population(doc, plan.population);

  const YAML::Node br = doc.root()["best_response"];
  if (!br.IsDefined() || !br.IsMap())
    throw Error(doc.where(br.IsDefined() ? br : doc.root(), "best_response") +
                "best_response must be a map {tracker: CONFIG, target: CONFIG, warm_start, "
                "overrides}");
  const Params b = resolve_params(
      doc, br, "best_response",
      {ParamSpec::String("tracker", "", "training config of the tracker best responses"),
       ParamSpec::String("target", "", "training config of the target best responses"),
       ParamSpec::Choice("warm_start", "scratch", {"scratch", "previous"},
                         "previous: a best response starts from the weights of the previous "
                         "one of its role")},
      "best_response", {"overrides"});
  for (Role r : kRoles) {
    const std::string c = b.get_string(role_name(r));
    if (c.empty())
      throw Error(doc.where(br, "best_response") +
                  fmt::format("best_response.{} is required: the training config of the {} "
                              "best responses (relative to this file)",
                              role_name(r), role_name(r)));
    plan.br_config[r] = resolve_relative(o.config, c);
  }
  plan.warm_start = b.get_string("warm_start") == "previous";
  const std::vector<std::string> common =
      string_list(doc, br["overrides"], "best_response.overrides");
  std::vector<RunSpec> runs;
  for (Role r : kRoles) runs.push_back({role_name(r), plan.br_config[r], common});
  add_training_overrides(runs, overrides.training, log);
  for (Role r : kRoles) plan.br_overrides[r] = runs[size_t(r)].overrides;
  plan.stats = parse_statistics(doc, doc.root());
  plan.record = resolved_record(plan, top, o.pool.budget);
  check_best_response_configs(doc, plan, o.out);
  return plan;
}

// The options with o.out absolute (mixture files name the best responses' checkpoints, so
// they work from anywhere), the plan read and checked before anything runs:
// check_psro_config and run_psro share it.
PsroPlan read_checked_plan(PsroOptions& o, std::ostream& log) {
  o.out = fs::absolute(o.out).lexically_normal().string();
  PsroPlan plan = read_plan(o, log);
  check_crossplay(plan.population);
  return plan;
}

// Cross-play cells and best-response trainings, on disk under the run's directory.
class DiskOracle : public PsroOracle {
 public:
  DiskOracle(const PsroPlan& plan, const PsroOptions& o, Clock::time_point start, std::ostream& log)
      : plan_(plan), o_(o), start_(start), log_(log), runner_(child_process_runner(o.pool)) {
    agents_.tracker = plan.population.trackers;
    agents_.target = plan.population.targets;
  }

  const std::vector<CrossplayAgent>& agents(Role r) const { return agents_[r]; }

  std::vector<std::vector<double>> play(const std::string& batch, const std::vector<CellRef>& cells,
                                        const std::vector<std::string>&,
                                        const std::vector<std::string>&) override {
    // Trackers with the same set of targets are one cross-play (a row or a column).
    std::map<std::vector<size_t>, std::vector<size_t>> groups;  // targets -> trackers
    std::map<size_t, std::vector<size_t>> targets_of;
    for (const auto& c : cells) targets_of[c.tracker].push_back(c.target);
    for (auto& [i, js] : targets_of) groups[js].push_back(i);
    std::map<std::pair<std::string, std::string>, std::vector<double>> episodes;
    int g = 0;
    for (const auto& [js, is] : groups) {
      CrossplaySpec spec = plan_.population;
      spec.trackers.clear(), spec.targets.clear();
      for (size_t i : is) spec.trackers.push_back(agents_.tracker.at(i));
      for (size_t j : js) spec.targets.push_back(agents_.target.at(j));
      const std::string dir =
          (fs::path(o_.out) / "cells" / fmt::format("{}_{}", batch, g++)).string();
      run_crossplay_spec(spec, dir, o_.pool.jobs, log_);
      read_episodes((fs::path(dir) / "crossplay.csv").string(), episodes);
    }
    std::vector<std::vector<double>> out;
    for (const auto& c : cells)
      out.push_back(
          episodes.at({agents_.tracker.at(c.tracker).label, agents_.target.at(c.target).label}));
    return out;
  }

  BestResponses best_responses(int k, const MetaStrategies& mix, const std::vector<std::string>&,
                               const std::vector<std::string>&) override {
    const PerRole<const Eigen::VectorXd*> p{&mix.tracker, &mix.target};
    std::vector<Trial> trials;
    for (Role learning : kRoles) {
      const Role frozen = other(learning);
      const YAML::Node opponent = mixture_block(agents_[frozen], *p[frozen], frozen,
                                                fmt::format("{}_meta{}", role_name(frozen), k));
      make_dirs((fs::path(o_.out) / "mixtures").string());
      write_file_atomic(
          (fs::path(o_.out) / "mixtures" / fmt::format("iter{}_{}.yaml", k, role_name(frozen)))
              .string(),
          block_text(opponent));
      trials.push_back(best_response_trial(plan_, o_.out, k, learning, opponent));
    }
    check_trials(trials);
    for (Role r : kRoles) check_best_response_trial(trials[size_t(index(r))], r);
    train(trials);
    BestResponses br{best_response_label(k), best_response_label(k), 0};
    for (Role r : kRoles) {
      const Trial& t = trials[size_t(index(r))];
      agents_[r].push_back(best_response_agent(best_response_label(k), r, t));
      const auto curve = read_validation_curve((fs::path(t.dir) / "metrics.csv").string());
      if (curve.empty()) throw Error(t.dir + "/metrics.csv: no validation row");
      br.env_steps += curve.back().env_steps;
    }
    return br;
  }

 private:
  // Per-episode AR of every cell of a crossplay.csv, averaged over its scenarios.
  void read_episodes(const std::string& path,
                     std::map<std::pair<std::string, std::string>, std::vector<double>>& out) {
    const CsvTable t(path);
    const size_t tr = t.column("tracker", "PSRO"), tg = t.column("target", "PSRO"),
                 ep = t.column("episode", "PSRO"), ar = t.column("tracker_return", "PSRO");
    const double scenarios = double(plan_.population.settings.size());
    for (size_t r = 1; r < t.size(); ++r) {
      auto& v = out[{t.field(r, tr), t.field(r, tg)}];
      const long long e = t.integer(r, ep);
      if (e < 0 || e >= plan_.population.episodes)
        throw Error(t.where(r) + ": episode out of range");
      v.resize(size_t(plan_.population.episodes), 0.0);
      v[size_t(e)] += t.number(r, ar) / scenarios;
    }
  }

  // Trains what is not done; an interrupted training starts again from scratch, since a
  // resumed one is not bit-identical to one trained in one go.
  void train(const std::vector<Trial>& trials) {
    std::vector<const Trial*> todo;
    for (const auto& t : trials) {
      if (trial_done(t)) continue;
      std::error_code ec;
      fs::remove_all(t.dir, ec);
      todo.push_back(&t);
    }
    if (todo.empty()) return;
    PoolOptions pool = o_.pool;
    if (pool.time_limit_minutes > 0) {
      pool.time_limit_minutes -= std::chrono::duration<double>(Clock::now() - start_).count() / 60;
      if (pool.time_limit_minutes <= 0)
        throw TrainingStopped("psro stopped at its time limit; rerun the same command to continue",
                              0);
    }
    const PoolResult r = run_trials(todo, pool, *runner_, log_);
    if (r.stopped)
      throw TrainingStopped(
          "psro stopped; finished cells and best responses are kept, rerun the same command to "
          "continue (an interrupted best response is trained again)",
          0);
    if (!r.failed.empty())
      throw Error(fmt::format("best response(s) failed: {} (see their train.log)",
                              fmt::join(r.failed, ", ")));
  }

  const PsroPlan& plan_;
  const PsroOptions& o_;
  Clock::time_point start_;
  std::ostream& log_;
  std::unique_ptr<TrialRunner> runner_;
  PerRole<std::vector<CrossplayAgent>> agents_;
};

const std::vector<std::string> kPsroHeader = {
    "iteration",  "trackers",      "targets",       "env_steps",        "wall_seconds",
    "meta_value", "meta_value_lo", "meta_value_hi", "br_tracker_value", "br_target_value",
    "nash_conv",  "nash_conv_lo",  "nash_conv_hi"};

// wall_seconds of the iterations an earlier sitting finished, from its psro.csv.
std::map<long long, double> earlier_wall_seconds(const std::string& path) {
  std::map<long long, double> out;
  if (!fs::exists(path)) return out;
  const CsvTable t(path);
  const size_t it = t.column("iteration", "resuming"), w = t.column("wall_seconds", "resuming");
  for (size_t r = 1; r < t.size(); ++r) out[t.integer(r, it)] = t.number(r, w);
  return out;
}

void write_tables(const std::string& out, const std::vector<PsroIteration>& rows) {
  const std::string psro = (fs::path(out) / "psro.csv").string();
  const std::string meta = (fs::path(out) / "meta_strategies.csv").string();
  {
    CsvWriter w(psro + ".tmp", kPsroHeader);
    for (const auto& r : rows)
      w.row() << r.iteration << r.trackers << r.targets << r.env_steps << r.wall_seconds
              << r.meta_value.mean << r.meta_value.lo << r.meta_value.hi << r.br_tracker_value
              << r.br_target_value << r.nash_conv.mean << r.nash_conv.lo << r.nash_conv.hi;
    CsvWriter m(meta + ".tmp", {"iteration", "role", "strategy", "probability"});
    for (const auto& r : rows)
      for (Role role : kRoles) {
        const auto& labels = role == Role::kTracker ? r.tracker_labels : r.target_labels;
        const auto& p = role == Role::kTracker ? r.mix.tracker : r.mix.target;
        for (size_t i = 0; i < labels.size(); ++i)
          m.row() << r.iteration << role_name(role) << labels[i] << p(Eigen::Index(i));
      }
  }
  for (const std::string& f : {psro, meta}) {
    std::error_code ec;
    fs::rename(f + ".tmp", f, ec);
    if (ec) throw Error(fmt::format("{}: cannot move into place: {}", f, ec.message()));
  }
}

}  // namespace

void check_psro_config(const PsroOptions& given, std::ostream& log) {
  PsroOptions o = given;
  read_checked_plan(o, log);
}

PerRole<Trial> psro_first_best_response_trials(const PsroOptions& given, std::ostream& log) {
  PsroOptions o = given;
  const PsroPlan plan = read_checked_plan(o, log);
  PerRole<Trial> trials;
  for (Role r : kRoles) trials[r] = first_best_response_trial(plan, o.out, r);
  return trials;
}

void run_psro(const PsroOptions& given, std::ostream& log) {
  const auto start = Clock::now();
  PsroOptions o = given;
  const PsroPlan plan = read_checked_plan(o, log);
  const fs::path record = fs::path(o.out) / "resolved.yaml";
  if (fs::exists(record) && read_file(record.string()) != plan.record)
    throw Error(fmt::format("{}: holds a PSRO run of another config; use another --out", o.out));
  make_dirs(o.out);
  write_file_atomic(record.string(), plan.record);
  fmt::print(log, "psro: {} iterations, meta solver {}, from {} tracker(s) x {} target(s)\n",
             plan.iterations, meta_solver_names()[size_t(plan.solver)],
             plan.population.trackers.size(), plan.population.targets.size());
  log.flush();

  const auto earlier = earlier_wall_seconds((fs::path(o.out) / "psro.csv").string());
  const double offset = earlier.empty() ? 0.0 : earlier.rbegin()->second;
  std::vector<PsroIteration> rows;
  DiskOracle oracle(plan, o, start, log);
  PsroLoopOptions lo;
  lo.iterations = plan.iterations;
  lo.solver = plan.solver;
  lo.bootstrap = plan.stats.bootstrap;
  lo.on_iteration = [&](const PsroIteration& it) {
    rows.push_back(it);
    const auto w = earlier.find(it.iteration);
    rows.back().wall_seconds = w != earlier.end() ? w->second : offset + it.wall_seconds;
    write_tables(o.out, rows);
    fmt::print(log,
               "psro iteration {}/{}: {} x {}, meta value {:.2f} [{:.2f}, {:.2f}], best "
               "responses {:.2f} (tracker) {:.2f} (target), NashConv {:.2f} [{:.2f}, {:.2f}], "
               "{} env steps\n",
               it.iteration, plan.iterations, it.trackers, it.targets, it.meta_value.mean,
               it.meta_value.lo, it.meta_value.hi, it.br_tracker_value, it.br_target_value,
               it.nash_conv.mean, it.nash_conv.lo, it.nash_conv.hi, it.env_steps);
    log.flush();
  };
  const PsroLoopResult r = run_psro_loop(oracle, labels_of(plan.population.trackers),
                                         labels_of(plan.population.targets), lo);
  for (Role role : kRoles) {
    const auto& p = role == Role::kTracker ? r.final_nash.tracker : r.final_nash.target;
    const std::string label = fmt::format("psro_{}", role_name(role));
    write_file_atomic(
        (fs::path(o.out) / fmt::format("{}_mixture.yaml", role_name(role))).string(),
        fmt::format("# The zero-sum Nash {} mixture over the final PSRO population of {}.\n"
                    "# advat eval SCENARIO \"{}=$(cat {}_mixture.yaml)\"\n",
                    role_name(role), o.out, role_name(role), role_name(role)) +
            block_text(mixture_block(oracle.agents(role), p, role, label)));
  }
  if (o.draw_plots) {
    log.flush();
    o.draw_plots(o.out, (fs::path(o.out) / "psro.png").string(),
                 (fs::path(o.out) / "psro.ipynb").string(), "psro.png");
  }
  fmt::print(log,
             "\nresults: {0}/psro.csv (per iteration), {0}/meta_strategies.csv, "
             "{0}/tracker_mixture.yaml and {0}/target_mixture.yaml (the final Nash mixtures), "
             "{0}/psro.png (NashConv and meta-strategies)\n",
             o.out);
  fmt::print(log, "report: {} (open it in a browser)\n", write_html_report(o.out));
}

}  // namespace advat::lab
