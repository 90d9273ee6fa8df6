// A scenario YAML and key=value overrides (after a line "#--") through load_scenario and
// make_match, then a few steps of the match. advat::Error is the expected way to refuse
// anything; every other exception, a crash, a hang or a huge allocation is a finding.
#include <cstdint>
#include <string>

#include "advat/config.h"
#include "advat/error.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto [yaml, overrides] =
      advat::fuzz::split_overrides(std::string(reinterpret_cast<const char*>(data), size));
  const std::string path = advat::fuzz::write_input("configs/scenario.yaml", yaml);
  try {
    const advat::Scenario s = advat::load_scenario(path, overrides);
    auto match = advat::make_match(s);
    match->reset(7);
    for (int t = 0; t < 20 && !match->done(); ++t) match->step();
  } catch (const advat::Error&) {
  }
  return 0;
}
