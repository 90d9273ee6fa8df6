// `advat list`: every registered name with its parameters and defaults.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <type_traits>

#include "advat/config.h"
#include "advat/match.h"
#include "advat/registry.h"
#include "commands.h"

namespace advat::cli {
namespace {

// "10 (code: 11)": the plain default and the default under each profile that declares one.
std::string defaults_of(const ParamSpec& p, bool md) {
  const char* q = md ? "`" : "";
  std::string s = fmt::format("{}{}{}", q, format_param_value(p.default_value), q);
  for (const auto& [profile, v] : p.profile_defaults)
    s += fmt::format(" ({}: {}{}{})", profile, q, format_param_value(v), q);
  return s;
}

void print_params(const ParamSpecs& specs, bool md) {
  for (const auto& p : specs) {
    std::string range;
    if (p.type == ParamType::kInt || p.type == ParamType::kDouble)
      range = fmt::format("[{}, {}]", format_param_value(ParamValue(p.min)),
                          format_param_value(ParamValue(p.max)));
    else if (p.type == ParamType::kChoice)
      range = fmt::format("{}", fmt::join(p.choices, "|"));
    if (md)
      fmt::print("| `{}` | {} | {} | {} | {} |\n", p.name, param_type_name(p.type),
                 defaults_of(p, md), range, p.help);
    else
      fmt::print("    {:<18} {:<7} {:<10} {:<20} {}\n", p.name, param_type_name(p.type),
                 defaults_of(p, md), range, p.help);
  }
}

// Defaults that differ when the policy plays the target (e.g. a learned target's entropy).
void print_role_defaults(const PolicyEntry& e, bool md) {
  if (!e.adapt_role_defaults) return;
  for (WorldFamily family : {WorldFamily::kGrid2d, WorldFamily::kPhysics3d}) {
    WorldSpec w;
    w.family = family;
    ParamSpecs base = e.params, target = e.params;
    if (e.adapt_defaults) e.adapt_defaults(w, base), e.adapt_defaults(w, target);
    e.adapt_role_defaults(Role::kTarget, w, target);
    std::vector<std::string> diff;
    for (size_t i = 0; i < base.size(); ++i)
      if (base[i].default_value != target[i].default_value)
        diff.push_back(target[i].name + "=" + format_param_value(target[i].default_value));
    if (diff.empty()) continue;
    const char* fam = family == WorldFamily::kGrid2d ? "2D" : "3D";
    if (md)
      fmt::print("\nAs the target in {} worlds: {}\n", fam, fmt::join(diff, ", "));
    else
      fmt::print("    (as the target in {} worlds: {})\n", fam, fmt::join(diff, ", "));
  }
}

template <typename Table, typename Extra>
void print_table(const Table& table, const char* title, bool md, Extra extra) {
  fmt::print(fmt::runtime(md ? "\n## {}\n" : "\n{}:\n"), title);
  for (const auto& name : table.names()) {
    const auto& e = table.get(name);
    if (md) {
      fmt::print("\n### `{}`{}\n\n{}\n\n", name, extra(e), e.summary);
      if (!e.params.empty())
        fmt::print("| param | type | default | range | meaning |\n|---|---|---|---|---|\n");
    } else {
      fmt::print("  {}{} - {}\n", name, extra(e), e.summary);
    }
    print_params(e.params, md);
    if constexpr (std::is_same_v<std::decay_t<decltype(e)>, PolicyEntry>)
      print_role_defaults(e, md);
  }
}

auto no_extra = [](const auto&) { return std::string(); };

}  // namespace

int run_list(bool md) {
  const Registry& r = Registry::global();
  print_table(r.worlds, "worlds", md, no_extra);
  print_table(r.rewards, "rewards (defaults shown for 2D worlds; 3D worlds use Table 2's 3D row)",
              md, no_extra);
  print_table(r.policies, "policies", md, [](const PolicyEntry& e) {
    if (e.for_tracker && e.for_target) return std::string();
    return std::string(e.for_tracker ? " [tracker only]" : " [target only]");
  });
  print_table(r.learners, "learners", md, no_extra);
  fmt::print(
      "{}",
      md ? "\n## episode\n\n| param | type | default | range | meaning |\n|---|---|---|---|---|\n"
         : "\nepisode (2D defaults):\n");
  print_params(EpisodeRules::specs(WorldFamily::kGrid2d), md);
  fmt::print(
      fmt::runtime(md ? "\n## profiles\n\n{}\n" : "\nprofiles:\n  {}\n"),
      fmt::format("A scenario's `profile:` (default {}) picks the defaults of the parameters "
                  "it does not set; \"(code: x)\" above is a default under `code`. Known: {}",
                  kDefaultProfile, fmt::join(known_profiles(), ", ")));
  return 0;
}

Command add_list_command(CLI::App& app, Context&) {
  auto markdown = std::make_shared<bool>(false);
  auto* list = app.add_subcommand("list", "show every registered world, reward, policy, learner");
  list->add_flag("--markdown", *markdown, "print as Markdown tables");
  return {list, [markdown] { return run_list(*markdown); }};
}

}  // namespace advat::cli
