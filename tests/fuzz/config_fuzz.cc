// The config readers of the commands: the first input byte picks one, the rest is the file
// (written into a folder next to links to the shipped configs and the source tree's
// scenarios/, so that the shipped configs' relative paths resolve), with key=value overrides
// after a line "#--" (applied to the file, or for 3-5 given as the command line's are).
//   0 training (load_train_config: `advat train`)
//   1 experiment sweep and statistics (parse_sweep, parse_statistics: `advat experiment`)
//   2 crossplay (the top parameters, read_crossplay_spec, check_crossplay: `advat crossplay`)
//   3 exploit (check_exploit_config: `advat exploit`)
//   4 tune (check_tune_config: `advat tune`)
//   5 psro (check_psro_config: `advat psro`)
// 3-5 make every check their command makes before it trains, which loads the training
// configs they name (the shipped ones, through the links) but trains nothing.
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>

#include "advat/config.h"
#include "advat/error.h"
#include "advat/lab/crossplay.h"
#include "advat/lab/exploit.h"
#include "advat/lab/psro.h"
#include "advat/lab/report.h"
#include "advat/lab/trials.h"
#include "advat/lab/tune_search.h"
#include "advat/learner.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const int which = data[0] % 6;
  const auto [yaml, overrides] =
      advat::fuzz::split_overrides(std::string(reinterpret_cast<const char*>(data) + 1, size - 1));
  const std::string path = advat::fuzz::write_input("configs/config.yaml", yaml);
  // The notes of the readers that print (a command-line key only some trainings accept).
  std::ostringstream discarded;
  // The readers only make paths under it: one that creates it is a finding (they write nothing).
  const std::string out = (advat::fuzz::scratch() / "out").string();
  try {
    if (which == 0) {
      advat::load_train_config(path, overrides);
    } else if (which == 3) {
      advat::lab::check_exploit_config({.config = path, .overrides = overrides, .out = out},
                                       discarded);
    } else if (which == 4) {
      advat::lab::check_tune_config({.config = path, .overrides = overrides, .out = out},
                                    discarded);
    } else if (which == 5) {
      advat::lab::check_psro_config({.config = path, .overrides = overrides, .out = out},
                                    discarded);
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
  if (std::filesystem::exists(out)) std::abort();
  return 0;
}
