// The plugin loader's checks of the PluginInfo block a library's entry point returns, on a
// mutated block: the input's bytes are the block's integer fields, then a name, then whether
// it has a register function. A block that passes must be exactly ours and is registered
// (into a scratch registry); plugin_info_problem must not read anything else or crash.
#include <cstdint>
#include <cstring>
#include <string>

#include "advat/error.h"
#include "advat/plugin.h"

namespace {

bool registered = false;
void register_nothing(advat::Registry&) { registered = true; }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  advat::PluginInfo info{};
  constexpr size_t kFields = 8 * sizeof(uint32_t);
  uint32_t fields[8] = {};
  std::memcpy(fields, data, size < kFields ? size : kFields);
  info.api_version = fields[0], info.info_size = fields[1], info.registry_size = fields[2],
  info.world_entry_size = fields[3], info.policy_entry_size = fields[4],
  info.reward_entry_size = fields[5], info.learner_entry_size = fields[6],
  info.params_size = fields[7];
  const std::string rest =
      size > kFields ? std::string(reinterpret_cast<const char*>(data) + kFields, size - kFields)
                     : "";
  const std::string name = rest.substr(0, rest.find('\0'));
  info.name = name.c_str();
  info.register_fn = !rest.empty() && (rest.back() & 1) ? register_nothing : nullptr;
  const std::string problem = advat::plugin_info_problem(info);
  const advat::PluginInfo ours{advat::kPluginApiVersion, ADVAT_PLUGIN_INFO_SIZES, "", nullptr};
  const bool same = std::memcmp(fields, &ours, kFields) == 0 && info.register_fn;
  // The checks accept exactly our block; a refusal is one line.
  if (problem.empty() != same) __builtin_trap();
  if (problem.find('\n') != std::string::npos) __builtin_trap();
  if (problem.empty()) {
    advat::Registry scratch;
    info.register_fn(scratch);
  }
  return 0;
}
