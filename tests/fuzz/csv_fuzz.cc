// The CSV reader (CsvTable) and the payoff tables `advat nash` reads (load_payoff_table,
// load_episode_table), on one input file.
#include <cstdint>
#include <string>

#include "advat/csv.h"
#include "advat/error.h"
#include "advat/lab/meta_game.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = advat::fuzz::write_input(
      "payoff.csv", std::string(reinterpret_cast<const char*>(data), size));
  try {
    const advat::CsvTable t(path);
    for (size_t r = 1; r < t.size(); ++r)
      for (size_t c = 0; c < t.header().size(); ++c) {
        try {
          t.number(r, c);
        } catch (const advat::Error&) {
        }
        try {
          t.integer(r, c);
        } catch (const advat::Error&) {
        }
      }
  } catch (const advat::Error&) {
  }
  advat::lab::TableQuery zero_sum;
  advat::lab::TableQuery general_sum;
  general_sum.target_metric = "target_return";
  general_sum.where = {{"scenario", "grid_block_nav"}};
  for (const auto& q : {zero_sum, general_sum}) {
    try {
      advat::lab::load_payoff_table(path, q);
    } catch (const advat::Error&) {
    }
    try {
      advat::lab::load_episode_table(path, q);
    } catch (const advat::Error&) {
    }
  }
  return 0;
}
