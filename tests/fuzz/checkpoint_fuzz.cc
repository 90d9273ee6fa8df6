// A3C checkpoint files: is_checkpoint_file (the policy's reads_checkpoint), load_checkpoint,
// and playing the file as the tracker of a grid scenario (its network built from the
// checkpoint's spec, its weights checked against it), a few steps. The first input byte's
// low bit appends the checksum the file format ends with, so that mutations reach the
// header and the weights instead of stopping at the checksum every time.
#include <cstdint>
#include <cstring>
#include <string>

#include "a3c/checkpoint.h"
#include "advat/config.h"
#include "advat/error.h"
#include "fuzz_support.h"

namespace {

uint64_t fnv1a(const std::string& s) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  if (data[0] & 1) {
    const uint64_t h = fnv1a(bytes);
    bytes.append(reinterpret_cast<const char*>(&h), sizeof h);
  }
  const std::string path = advat::fuzz::write_input("run.ckpt", bytes);
  try {
    if (!advat::a3c::is_checkpoint_file(path)) return 0;
    advat::a3c::load_checkpoint(path);
    const advat::Scenario s =
        advat::load_scenario(std::string(ADVAT_SOURCE_DIR) + "/scenarios/grid_block_nav.yaml",
                             {"tracker.policy=a3c", "tracker.checkpoint=" + path});
    auto match = advat::make_match(s);
    match->reset(7);
    for (int t = 0; t < 5 && !match->done(); ++t) match->step();
  } catch (const advat::Error&) {
  }
  return 0;
}
