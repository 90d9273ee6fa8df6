#include "opponents/mixture.h"

#include <fmt/format.h>

#include <numeric>

#include "advat/error.h"
#include "advat/registry.h"

namespace advat::opponents {

MixturePolicy::MixturePolicy(std::vector<std::unique_ptr<Policy>> members,
                             const std::vector<double>& weights, std::vector<std::string> labels)
    : members_(std::move(members)), labels_(std::move(labels)) {
  const double total = std::accumulate(weights.begin(), weights.end(), 0.0);
  if (members_.empty() || weights.size() != members_.size() || labels_.size() != members_.size() ||
      !(total > 0))
    throw Error("policy 'mixture': needs members with as many weights, summing to more than 0");
  double sum = 0;
  for (double w : weights) cumulative_.push_back((sum += w) / total);
  cumulative_.back() = 1.0;
}

void MixturePolicy::start_episode(Rng& episode_rng) {
  // One draw per episode even for a single member, so a nested mixture's own draw sits at
  // the same place of the stream whatever the weights.
  const double u = episode_rng.uniform01();
  current_ = 0;
  while (cumulative_[current_] <= u) ++current_;  // a zero weight (empty interval) is skipped
  members_[current_]->start_episode(episode_rng);
}

std::string MixturePolicy::played() const {
  const std::string inner = members_[current_]->played();
  if (!inner.empty()) return fmt::format("{}/{}", current_, inner);
  return fmt::format("{}:{}", current_, labels_[current_]);
}

namespace {

PolicyEntry mixture_entry() {
  PolicyEntry e;
  e.name = "mixture";
  e.summary =
      "a mixed strategy: each episode one of `members:` (policy blocks) plays, drawn by "
      "`weights:`";
  e.params = {
      ParamSpec::Numbers("weights", 0, 1e300,
                         "one non-negative weight per member, positive sum (normalised)"),
      ParamSpec::String("label", "", "name in result tables (default: mixture)"),
  };
  e.has_members = true;
  e.check = [](const Params& p, size_t members) {
    const std::vector<double>& w = p.get_numbers("weights");
    if (w.size() != members)
      throw Error(fmt::format("weights has {} number(s) for {} member(s); expected one per member",
                              w.size(), members));
    if (!(std::accumulate(w.begin(), w.end(), 0.0) > 0))
      throw Error("weights sum to 0; expected a positive sum");
  };
  e.make = [](const Params& p, const PolicyContext& ctx) -> std::unique_ptr<Policy> {
    std::vector<std::unique_ptr<Policy>> members;
    for (size_t i = 0; i < ctx.member_labels.size(); ++i) members.push_back(ctx.make_member(i));
    return std::make_unique<MixturePolicy>(std::move(members), p.get_numbers("weights"),
                                           ctx.member_labels);
  };
  return e;
}

}  // namespace

ADVAT_REGISTER_POLICY(mixture_entry());

}  // namespace advat::opponents
