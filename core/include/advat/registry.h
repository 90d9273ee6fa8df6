// One registry, one table per extension point: worlds, reward shapes, policies, learners.
// In-tree plugins register with the ADVAT_REGISTER_* macros at the bottom of their .cc;
// shared-library plugins register through their entry point (plugin.h).
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "advat/params.h"
#include "advat/policy.h"
#include "advat/reward.h"
#include "advat/world.h"

namespace advat {

class Learner;  // learner.h

struct WorldEntry {
  std::string name, summary;
  ParamSpecs params;
  std::function<std::unique_ptr<World>(const Params&)> make;
};

struct RewardEntry {
  std::string name, summary;
  ParamSpecs params;  // defaults for the 2D family
  // Optional: adjusts defaults for the world the reward will score (e.g. Table 2's 3D row).
  std::function<void(const WorldSpec&, ParamSpecs&)> adapt_defaults;
  std::function<std::unique_ptr<RewardShape>(const Params&)> make;
};

struct PolicyEntry {
  std::string name, summary;
  ParamSpecs params;
  bool for_tracker = true, for_target = true;                         // which roles it may play
  std::function<void(const WorldSpec&, ParamSpecs&)> adapt_defaults;  // optional
  // Optional: role-dependent defaults (e.g. a learned target's higher entropy weight);
  // applied after adapt_defaults.
  std::function<void(Role, const WorldSpec&, ParamSpecs&)> adapt_role_defaults;
  std::function<std::unique_ptr<Policy>(const Params&, const PolicyContext&)> make;
  // Optional, for policies that play trained checkpoints: true if the file at `path` is one
  // of theirs (e.g. its magic bytes). Such a policy declares a `checkpoint` parameter (the
  // path) and a `label` parameter (its name in result tables); `advat eval
  // tracker.checkpoint=PATH`, the test phase of `advat train` and `advat experiment` find
  // the policy for a checkpoint this way, so they work for every learner.
  std::function<bool(const std::string& path)> reads_checkpoint;
  // Optional, for a policy made of policies (a mixture): its block has `members:`, a
  // non-empty list of agent blocks, each resolved like the same role's block, and make()
  // builds them with PolicyContext::make_member.
  bool has_members = false;
  // Optional: checks the resolved parameters (and the number of members) as the scenario is
  // read, so that a bad combination is reported at the block's file:line. Throws
  // advat::Error saying what is wrong.
  std::function<void(const Params&, size_t members)> check;
};

struct LearnerEntry {
  std::string name, summary;
  ParamSpecs params;
  std::function<std::unique_ptr<Learner>(const Params&)> make;
};

template <typename Entry>
class Table {
 public:
  explicit Table(std::string kind) : kind_(std::move(kind)) {}
  // Throws advat::Error if the name is taken (a plugin must not silently replace another).
  void add(Entry e);
  bool has(const std::string& name) const { return entries_.count(name) != 0; }
  // Throws advat::Error "unknown <kind> 'x' (did you mean 'y'?); known: a, b, c".
  const Entry& get(const std::string& name) const;
  std::vector<std::string> names() const;
  const std::string& kind() const { return kind_; }

 private:
  std::string kind_;
  std::map<std::string, Entry> entries_;
};

class Registry {
 public:
  static Registry& global();
  Table<WorldEntry> worlds{"world"};
  Table<RewardEntry> rewards{"reward"};
  Table<PolicyEntry> policies{"policy"};
  Table<LearnerEntry> learners{"learner"};
};

namespace detail {
struct Registrar {
  template <typename F>
  explicit Registrar(F&& f) {
    f(Registry::global());
  }
};
}  // namespace detail

#define ADVAT_CONCAT_INNER(a, b) a##b
#define ADVAT_CONCAT(a, b) ADVAT_CONCAT_INNER(a, b)
// Usage: ADVAT_REGISTER(worlds, WorldEntry{...});  at namespace scope in a .cc file.
#define ADVAT_REGISTER(table, ...)                      \
  static const ::advat::detail::Registrar ADVAT_CONCAT( \
      advat_registrar_, __LINE__)([](::advat::Registry& r) { r.table.add(__VA_ARGS__); })
#define ADVAT_REGISTER_WORLD(...) ADVAT_REGISTER(worlds, __VA_ARGS__)
#define ADVAT_REGISTER_REWARD(...) ADVAT_REGISTER(rewards, __VA_ARGS__)
#define ADVAT_REGISTER_POLICY(...) ADVAT_REGISTER(policies, __VA_ARGS__)
#define ADVAT_REGISTER_LEARNER(...) ADVAT_REGISTER(learners, __VA_ARGS__)

}  // namespace advat
