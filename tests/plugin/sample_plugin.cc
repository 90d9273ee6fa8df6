// A shared-library plugin as a user would write one: a scripted target policy and a constant
// reward shape, registered through ADVAT_PLUGIN. Compiled again with ADVAT_TEST_* or
// ADVAT_PLUGIN_API_VERSION defined it becomes the broken plugins the loader must reject.
#include <memory>
#include <string>

#include "advat/plugin.h"

namespace {

// Plays the digits of `script` in turn ("112" = right, right, stay, right, ...).
class ScriptedPolicy : public advat::Policy {
 public:
  explicit ScriptedPolicy(std::string script) : script_(std::move(script)) {}
  int act(const advat::PolicyInput& in, advat::Rng&) override {
    return script_[static_cast<size_t>(in.t) % script_.size()] - '0';
  }

 private:
  std::string script_;
};

class ConstantReward : public advat::RewardShape {
 public:
  explicit ConstantReward(double v) : v_(v) {}
  advat::JointReward operator()(const advat::Relation&) const override { return {v_, -v_}; }
  double bound() const override { return v_ < 0 ? -v_ : v_; }

 private:
  double v_;
};

void register_all(advat::Registry& r) {
  advat::PolicyEntry p;
#ifdef ADVAT_TEST_DUPLICATE
  p.name = "fake_still";  // taken by the test binary
#else
  p.name = "sample_scripted";
#endif
  p.summary = "plays a fixed action script (test plugin)";
  p.params = {advat::ParamSpec::String("script", "1", "digits, one action per step, cycled")};
  p.for_tracker = false;
  p.make = [](const advat::Params& params, const advat::PolicyContext&) {
    return std::make_unique<ScriptedPolicy>(params.get_string("script"));
  };
  r.policies.add(std::move(p));

  advat::RewardEntry w;
  w.name = "sample_constant";
  w.summary = "the same reward every step (test plugin)";
  w.params = {advat::ParamSpec::Double("value", 0.5, -1, 1, "tracker reward")};
  w.make = [](const advat::Params& params) {
    return std::make_unique<ConstantReward>(params.get_double("value"));
  };
  r.rewards.add(std::move(w));
}

}  // namespace

#ifdef ADVAT_TEST_WRONG_SIZE
// ADVAT_TEST_WRONG_SIZE names the PluginInfo size field to misreport, as if the plugin had
// been compiled against headers where that type is 8 bytes larger.
extern "C" __attribute__((visibility("default"))) const advat::PluginInfo* advat_plugin_entry() {
  static advat::PluginInfo info{advat::kPluginApiVersion, ADVAT_PLUGIN_INFO_SIZES, "broken",
                                register_all};
  info.ADVAT_TEST_WRONG_SIZE += 8;
  return &info;
}
#else
ADVAT_PLUGIN("sample", register_all)
#endif
