// A network spec (plugins/a3c/nn/spec.h) parsed and built, as a policy builds it, for the 2D
// grid's default view and the 3D world's default and largest images. Building allocates
// nothing of the weights' size, so the target checks the layer limit itself: no network it
// builds may need more weights than the limit allows every layer.
#include <cstdint>
#include <string>
#include <vector>

#include "a3c/nn/network.h"
#include "a3c/nn/spec.h"
#include "advat/error.h"
#include "advat/rng.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto spec = advat::a3c::nn::NetSpec::parse(text, "spec.yaml");
    // The observation shapes of the shipped worlds (grid 13x13 views, ODE 80x80 grey, the
    // largest ODE image 512x512 RGB).
    for (const advat::a3c::nn::NetIo io :
         {advat::a3c::nn::NetIo{{3, 13, 13}, 4, 4}, advat::a3c::nn::NetIo{{1, 80, 80}, 7, 7},
          advat::a3c::nn::NetIo{{3, 512, 512}, 7, 7}}) {
      try {
        const advat::a3c::nn::Network<float> net(spec, io);
        // The network's limit on all its weights (network.cc).
        if (net.num_params() > (size_t(1) << 28)) __builtin_trap();
        if (net.num_params() < (size_t(1) << 20)) {
          std::vector<float> params(net.num_params());
          advat::Rng rng(1);
          net.init_params(params.data(), rng);
        }
      } catch (const advat::Error&) {
      }
    }
  } catch (const advat::Error&) {
  }
  return 0;
}
