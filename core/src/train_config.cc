#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <map>

#include "advat/build.h"
#include "advat/csv.h"
#include "advat/error.h"
#include "advat/learner.h"
#include "advat/registry.h"

namespace advat {
namespace fs = std::filesystem;
namespace {

const std::vector<std::string> kTopKeys = {"description", "scenario", "learner", "validation",
                                           "test"};

bool goes_to_config(const std::string& assignment) {
  for (const char* p : {"learner.", "validation.", "test.",
                        "learner=", "validation=", "test=", "scenario=", "description="})
    if (assignment.rfind(p, 0) == 0) return true;
  return false;
}

// `profile=X` picks the profile of every scenario of the run: training, validation and test.
std::vector<std::string> profile_overrides(const std::vector<std::string>& scenario_overrides) {
  std::vector<std::string> out;
  for (const auto& o : scenario_overrides)
    if (o.rfind("profile=", 0) == 0) out.push_back(o);
  return out;
}

std::string scalar_string(const ConfigDoc& doc, const YAML::Node& n, const std::string& path,
                          const std::string& what) {
  if (!n.IsDefined() || !n.IsScalar())
    throw Error(doc.where(n, path) + "'" + path + "' must be " + what);
  return n.Scalar();
}

}  // namespace

ParamSpecs learner_common_params() {
  return {
      ParamSpec::Int("workers", 16, 1, 1024, "worker threads (paper 2D: 16)"),
      ParamSpec::Int("global_updates", 150000, 1, int64_t(1) << 50,
                     "training budget in global updates (paper: 150K)"),
      ParamSpec::Int("seed", 1, 0, int64_t(1) << 62, "seed of init, episodes and actions"),
      ParamSpec::Double("progress_seconds", 2, 0.05, 3600, "seconds between progress lines"),
      ParamSpec::Int("snapshot_every", 0, 0, int64_t(1) << 50,
                     "keep the weights every N global updates in RUN/snapshots/; 0: off"),
      ParamSpec::String("warm_start", "",
                        "a checkpoint the learning agents' weights start from (optimiser and "
                        "counters fresh); empty: initialised from the seed"),
  };
}

ParamSpecs learner_opponent_pool_params() {
  return {
      ParamSpec::Int("size", 8, 1, 100000, "frozen snapshots kept in the pool"),
      ParamSpec::Int("every", 1000, 1, int64_t(1) << 50,
                     "global updates between snapshots entering the pool"),
      ParamSpec::Double("latest_share", 0.5, 0, 1,
                        "share of episodes against the opponent's live weights; the others "
                        "meet a pool snapshot"),
  };
}

TrainRun load_train_config(const std::string& path, const std::vector<std::string>& overrides) {
  ConfigDoc doc = ConfigDoc::load_file(path);
  std::map<std::string, bool> file_had;
  for (const char* block : {"validation", "test"})
    file_had[block] =
        doc.root().IsMap() && doc.root()[block].IsDefined() && !doc.root()[block].IsNull();
  std::vector<std::string> scenario_overrides;
  for (const auto& o : overrides)
    if (goes_to_config(o))
      doc.apply_override(o);
    else
      scenario_overrides.push_back(o);
  const YAML::Node& root = doc.root();
  if (!root.IsMap()) throw Error(doc.where(root, "") + "a training config must be a map");
  check_keys(doc, root, "", "a training config", kTopKeys);
  // An override can only change a block the config has (else it names a typo or a
  // config without that block, e.g. test.episodes=1 on a config with no test phase).
  for (const char* block : {"validation", "test"})
    if (!file_had[block])
      for (const auto& o : overrides)
        if (o.rfind(std::string(block) + ".", 0) == 0)
          throw Error(
              fmt::format("command line '{}': {} has no '{}' block to override; add "
                          "one to the config first",
                          o, path, block));
  TrainRun run;
  run.config_path = path;
  run.train = load_scenario(resolve_relative(path, scalar_string(doc, root["scenario"], "scenario",
                                                                 "a scenario file path")),
                            scenario_overrides);

  const YAML::Node learner = root["learner"];
  const auto& learners = Registry::global().learners;
  // IsDefined first: a missing key of a const map is a node that throws on IsMap().
  if (!learner.IsDefined() || !learner.IsMap() || !learner["name"].IsDefined())
    throw Error(fmt::format("{}learner.name is required (registered learners: {})",
                            doc.where(learner.IsDefined() ? learner : root, "learner"),
                            fmt::join(learners.names(), ", ")));
  run.learner_name = scalar_string(doc, learner["name"], "learner.name", "a learner name");
  if (!learners.has(run.learner_name))
    throw Error(doc.where(learner["name"], "learner.name") +
                fmt::format("unknown learner '{}'{}; known: {}", run.learner_name,
                            did_you_mean(run.learner_name, learners.names()),
                            fmt::join(learners.names(), ", ")));
  ParamSpecs learner_specs = learner_common_params();
  for (const auto& spec : learners.get(run.learner_name).params) learner_specs.push_back(spec);
  run.learner = resolve_params(doc, learner, "learner", learner_specs,
                               "learner '" + run.learner_name + "'", {"name", "opponent_pool"});
  const YAML::Node pool = learner["opponent_pool"];
  if (pool.IsDefined() && !pool.IsNull()) {
    const Params p = resolve_params(doc, pool, "learner.opponent_pool",
                                    learner_opponent_pool_params(), "learner.opponent_pool", {});
    run.opponent_pool.size = int(p.get_int("size"));
    run.opponent_pool.every = p.get_int("every");
    run.opponent_pool.latest_share = p.get_double("latest_share");
  }
  run.workers = int(run.learner.get_int("workers"));
  run.global_updates = run.learner.get_int("global_updates");
  run.seed = uint64_t(run.learner.get_int("seed"));
  run.progress_seconds = run.learner.get_double("progress_seconds");
  run.snapshot_every = run.learner.get_int("snapshot_every");
  run.warm_start = run.learner.get_string("warm_start");

  const ParamSpecs validation_specs = {
      ParamSpec::String("scenario", "", "validation scenario (paper: block maps, Nav target)"),
      ParamSpec::Int("episodes", 100, 1, 1000000, "greedy episodes per validation"),
      ParamSpec::Int("every", 1000, 1, int64_t(1) << 50, "global updates between validations"),
      ParamSpec::Choice("opponent", "scenario", {"scenario", "training"},
                        "who the learning side meets in validation: the validation scenario's "
                        "agent, or the training scenario's (frozen) one"),
  };
  Params v =
      resolve_params(doc, root["validation"], "validation", validation_specs, "validation", {});
  if (v.get_string("scenario").empty())
    throw Error(doc.where(root["validation"], "validation") +
                "validation.scenario is required (paper: block maps against the Nav target)");
  const std::vector<std::string> profile = profile_overrides(scenario_overrides);
  run.validation = load_scenario(resolve_relative(path, v.get_string("scenario")), profile);
  run.validation_episodes = int(v.get_int("episodes"));
  run.validation_every = v.get_int("every");
  run.validate_against_training_opponent = v.get_string("opponent") == "training";
  // Both roles: the learning one is replaced by the learner's snapshot anyway.
  if (run.validate_against_training_opponent) run.validation.agent = run.train.agent;

  const YAML::Node test = root["test"];
  if (test.IsDefined() && !test.IsNull()) {
    check_keys(doc, test, "test", "test", {"scenarios", "episodes"});
    const YAML::Node list = test["scenarios"];
    if (!list.IsDefined() || !list.IsSequence())
      throw Error(doc.where(test, "test.scenarios") +
                  "test.scenarios must be a list of scenario files");
    for (size_t i = 0; i < list.size(); ++i)
      run.test.push_back(load_scenario(
          resolve_relative(path,
                           scalar_string(doc, list[i], "test.scenarios", "a scenario file path")),
          profile));
    if (test["episodes"].IsDefined()) {
      try {
        run.test_episodes = test["episodes"].as<int>();
      } catch (const YAML::Exception&) {
        throw Error(doc.where(test["episodes"], "test.episodes") +
                    "test.episodes must be a positive integer");
      }
      if (run.test_episodes < 1)
        throw Error(doc.where(test["episodes"], "test.episodes") +
                    "test.episodes must be a positive integer");
    }
  }

  // The resolved config: every default filled in, scenarios inlined.
  YAML::Node r;
  r["scenario"] = to_yaml(run.train);
  r["scenario_source"] = run.train.source;
  r["learner"]["name"] = run.learner_name;
  for (const auto& [k, val] : run.learner.values()) r["learner"][k] = format_param_value(val);
  if (run.opponent_pool.on()) {  // absent stays absent: the resolved config of a run without
    YAML::Node pool_node;        // a pool is what it was before pools existed
    pool_node["size"] = run.opponent_pool.size;
    pool_node["every"] = run.opponent_pool.every;
    pool_node["latest_share"] = format_number(run.opponent_pool.latest_share);
    r["learner"]["opponent_pool"] = pool_node;
  }
  r["validation"]["scenario"] = to_yaml(run.validation);
  r["validation"]["scenario_source"] = run.validation.source;
  r["validation"]["episodes"] = run.validation_episodes;
  r["validation"]["every"] = run.validation_every;
  r["validation"]["opponent"] = v.get_string("opponent");
  for (const auto& t : run.test) r["test"]["scenarios"].push_back(t.source);
  r["test"]["episodes"] = run.test_episodes;
  // What the numbers also depend on: training is bit-reproducible only for the same
  // commit and instruction-set level.
  const BuildInfo b = build_info();
  r["build"]["version"] = b.version;
  r["build"]["commit"] = b.commit;
  r["build"]["isa"] = b.isa;
  run.resolved = r;
  return run;
}

}  // namespace advat
