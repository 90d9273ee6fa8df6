#include "advat/registry.h"

#include <fmt/format.h>

#include "advat/error.h"

namespace advat {

template <typename Entry>
void Table<Entry>::add(Entry e) {
  if (e.name.empty()) throw Error("cannot register a " + kind_ + " without a name");
  if (has(e.name)) throw Error(fmt::format("{} '{}' is registered twice", kind_, e.name));
  std::string name = e.name;
  entries_.emplace(std::move(name), std::move(e));
}

template <typename Entry>
const Entry& Table<Entry>::get(const std::string& name) const {
  auto it = entries_.find(name);
  if (it != entries_.end()) return it->second;
  auto known = names();
  throw Error(fmt::format("unknown {} '{}'{}; known: {}", kind_, name, did_you_mean(name, known),
                          fmt::join(known, ", ")));
}

template <typename Entry>
std::vector<std::string> Table<Entry>::names() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : entries_) out.push_back(k);
  return out;
}

template class Table<WorldEntry>;
template class Table<RewardEntry>;
template class Table<PolicyEntry>;
template class Table<LearnerEntry>;

Registry& Registry::global() {
  static Registry registry;
  return registry;
}

}  // namespace advat
