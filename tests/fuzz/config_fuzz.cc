// The config readers of the commands: the first input byte picks one, the rest is the file
// (written into a folder next to links to the source tree's scenarios/, so that the shipped
// configs' relative paths resolve), with key=value overrides after a line "#--".
//   0 training (load_train_config: `advat train`)
//   1 experiment sweep and statistics (parse_sweep, parse_statistics: `advat experiment`)
//   2 crossplay (the top parameters, read_crossplay_spec, check_crossplay: `advat crossplay`)
// Not yet: the exploit, tune and psro readers (internal to their run_* functions).
#include <cstdint>
#include <string>

#include "advat/config.h"
#include "advat/error.h"
#include "advat/lab/crossplay.h"
#include "advat/lab/report.h"
#include "advat/lab/trials.h"
#include "advat/learner.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const int which = data[0] % 3;
  const auto [yaml, overrides] =
      advat::fuzz::split_overrides(std::string(reinterpret_cast<const char*>(data) + 1, size - 1));
  const std::string path = advat::fuzz::write_input("configs/config.yaml", yaml);
  try {
    if (which == 0) {
      advat::load_train_config(path, overrides);
    } else {
      advat::ConfigDoc doc = advat::ConfigDoc::load_file(path);
      doc.apply_overrides(overrides);
      if (which == 1) {
        advat::lab::parse_sweep(doc, doc.root());
        advat::lab::parse_statistics(doc, doc.root());
      } else {
        const advat::Params top =
            advat::resolve_params(doc, doc.root(), "crossplay", advat::lab::crossplay_params(),
                                  "crossplay config", {"trackers", "targets", "scenarios"});
        advat::lab::check_crossplay(advat::lab::read_crossplay_spec(doc, top));
      }
    }
  } catch (const advat::Error&) {
  }
  return 0;
}
