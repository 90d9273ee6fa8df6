#include "advat/lab/train.h"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "advat/csv.h"
#include "advat/error.h"
#include "advat/evaluate.h"
#include "advat/lab/claim.h"
#include "advat/learner.h"
#include "advat/plugin.h"
#include "advat/registry.h"

namespace advat::lab {
namespace fs = std::filesystem;

namespace {

// What `advat train` was asked, so that `--resume DIR` can repeat it exactly.
void save_command(const TrainOptions& o) {
  YAML::Node n;
  n["config"] = o.config;
  for (const auto& ov : o.overrides) n["overrides"].push_back(ov);
  for (const auto& p : o.plugins) n["plugins"].push_back(fs::absolute(p).string());
  YAML::Emitter e;
  e << n;
  write_file_atomic((fs::path(o.out) / "command.yaml").string(), std::string(e.c_str()) + "\n");
}

void load_command(TrainOptions& o) {
  const std::string path = (fs::path(o.resume) / "command.yaml").string();
  if (!fs::exists(path))
    throw Error(fmt::format("{}: not a training run directory (no command.yaml)", o.resume));
  YAML::Node n = YAML::LoadFile(path);
  if (o.config.empty()) o.config = n["config"].as<std::string>();
  std::vector<std::string> extra = o.overrides;
  o.overrides.clear();
  for (const auto& ov : n["overrides"]) o.overrides.push_back(ov.as<std::string>());
  for (const auto& p : n["plugins"]) load_plugin(p.as<std::string>());
  for (const auto& ov : extra) o.overrides.push_back(ov);
  o.out = o.resume;
}

// A run continued by another build (commit or instruction-set level) computes differently
// from there on: say so, naming both, before resolved.yaml records the new one.
void warn_if_built_differently(const std::string& out, const YAML::Node& resolved,
                               std::ostream& warnings) {
  const fs::path path = fs::path(out) / "resolved.yaml";
  if (!fs::exists(path)) return;
  const YAML::Node before = YAML::LoadFile(path.string())["build"];
  const YAML::Node now = resolved["build"];
  auto text = [](const YAML::Node& build, const char* key) {
    return build && build[key] ? build[key].as<std::string>() : std::string("unrecorded");
  };
  if (text(before, "commit") == text(now, "commit") && text(before, "isa") == text(now, "isa"))
    return;
  fmt::print(warnings,
             "advat: warning: {} was trained so far by advat commit {} ({}); this is commit {} "
             "({}): from here on its numbers come from another build\n",
             out, text(before, "commit"), text(before, "isa"), text(now, "commit"),
             text(now, "isa"));
}

}  // namespace

namespace {

// train_only, leaving the run directory's claim in `claim` for the caller.
TrainRun train_claimed(TrainOptions o, std::ostream& log, std::ostream& warnings,
                       DirectoryClaim& claim) {
  if (!o.resume.empty()) load_command(o);
  if (o.config.empty() || o.more_configs)
    throw Error("advat train takes exactly one training config (then key.path=value overrides)");
  if (o.workers > 0) o.overrides.push_back(fmt::format("learner.workers={}", o.workers));
  if (o.budget > 0) o.overrides.push_back(fmt::format("learner.global_updates={}", o.budget));

  TrainRun run = load_train_config(o.config, o.overrides);
  run.out_dir = o.out;
  run.resume = !o.resume.empty();
  // One process trains a run directory at a time (a second `advat train` or a sweep's trial
  // refuses, naming the owner); train() holds the same claim through the test episodes.
  claim = claim_directory(o.out);
  if (!run.resume && fs::exists(fs::path(o.out) / "last.ckpt")) {
    if (!o.overwrite)
      throw Error(
          fmt::format("{} already holds a training run; continue it with --resume {}, "
                      "replace it with --overwrite, or choose another --out",
                      o.out, o.out));
    // Error codes: a read-only --out is one line, not a std::filesystem exception.
    std::error_code ec;
    for (const char* f : {"last.ckpt", "best.ckpt", "metrics.csv", "done", "test", "snapshots"})
      if (fs::remove_all(fs::path(o.out) / f, ec), ec)
        throw Error(fmt::format("{}/{}: cannot remove: {}", o.out, f, ec.message()));
  }
  make_dirs(o.out);
  if (!run.resume) save_command(o);
  if (run.resume) warn_if_built_differently(o.out, run.resolved, warnings);
  {
    YAML::Emitter e;
    e << run.resolved;
    write_file_atomic((fs::path(o.out) / "resolved.yaml").string(), std::string(e.c_str()) + "\n");
  }
  auto learner = Registry::global().learners.get(run.learner_name).make(run.learner);
  learner->train(run);
  const std::string best = (fs::path(o.out) / "best.ckpt").string();
  fmt::print(log, "training done: {}/metrics.csv, best {} {}\n", o.out,
             role_name(learner->validated_role(run)), best);
  return run;
}

}  // namespace

TrainRun train_only(TrainOptions o, std::ostream& log, std::ostream& warnings) {
  DirectoryClaim claim;
  return train_claimed(std::move(o), log, warnings, claim);
}

void train(const TrainOptions& o, std::ostream& log, std::ostream& warnings) {
  DirectoryClaim claim;  // held through the test episodes too
  TrainRun run = train_claimed(o, log, warnings, claim);
  const std::string best = (fs::path(run.out_dir) / "best.ckpt").string();
  const std::string out = run.out_dir;
  if (!run.test.empty()) {
    // The best checkpoint replaces each test scenario's learning role (the tracker, or a
    // target trained against a frozen tracker, which then meets that tracker), played by
    // the policy that reads the learner's checkpoints.
    const Role role =
        Registry::global().learners.get(run.learner_name).make(run.learner)->validated_role(run);
    const std::string policy = checkpoint_policy(best);
    const PolicyEntry& entry = Registry::global().policies.get(policy);
    for (auto& s : run.test) {
      const std::string owner = fmt::format("{} policy '{}'", role_name(role), policy);
      Component c{policy, Params::defaults(entry.params, owner)};
      c.params.set("checkpoint", best);
      c.params.set("label", fs::path(out).filename().string());
      s.agent[role] = c;
      if (role == Role::kTarget) s.agent.tracker = run.train.agent.tracker;
    }
    const std::string test_dir = (fs::path(out) / "test").string();
    auto results = evaluate(run.test, run.test_episodes, 1, test_dir, {.jobs = run.workers});
    log.flush();
    fmt::print(log, "\ntest of the best {}, {} episodes per setting:\n", role_name(role),
               run.test_episodes);
    log.flush();
    print_summary(results, log);
    fmt::print(log, "\nresults: {0}/eval.csv, {0}/summary.csv; training curve: {1}/metrics.csv\n",
               test_dir, out);
  }
}

}  // namespace advat::lab
