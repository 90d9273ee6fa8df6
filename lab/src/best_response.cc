#include "advat/lab/best_response.h"

#include <fmt/format.h>

#include <filesystem>

#include "advat/config.h"
#include "advat/error.h"
#include "advat/learner.h"
#include "advat/registry.h"

namespace advat::lab {
namespace fs = std::filesystem;

void check_best_response_trial(const Trial& t, Role learning) {
  const TrainRun run = load_train_config(t.config, t.overrides);
  Role r = learning;
  try {
    r = Registry::global().learners.get(run.learner_name).make(run.learner)->validated_role(run);
  } catch (const Error& e) {
    throw Error(fmt::format("trial {} of {}: {}", t.name, t.config, e.what()));
  }
  const Role frozen = other(learning);
  if (r != learning)
    throw Error(fmt::format(
        "{}: with {} '{}' frozen the {} must learn, but this training config trains the {}; "
        "give `train:` a config whose {} is a learning agent",
        t.config, role_name(frozen), t.run, role_name(learning), role_name(r),
        role_name(learning)));
  make_policy(run.train, frozen);  // loads its checkpoint: a missing role fails here
}

CrossplayAgent best_response_agent(const std::string& label, Role role, const Trial& t) {
  const std::string ckpt = (fs::path(t.dir) / "best.ckpt").string();
  const std::string r = role_name(role);
  return {label, {r + ".policy=" + checkpoint_policy(ckpt), r + ".checkpoint=" + ckpt}};
}

}  // namespace advat::lab
