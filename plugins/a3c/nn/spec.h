// The YAML description of an A3C network (see README.md): an encoder applied to each
// observation, optional body layers after the features are concatenated, an optional
// tracker-action embedding (tracker-aware target, paper eq. 7), an optional LSTM, and the
// policy / value / TRP heads. Input shape and action counts come from the world at build
// time, so one spec serves any world.
#pragma once

#include <string>
#include <vector>

namespace advat {
class ConfigDoc;
}  // namespace advat

namespace advat::a3c::nn {

struct LayerSpec {
  enum class Kind { kConv, kMaxPool, kRelu, kFc };
  Kind kind = Kind::kRelu;
  int size = 0;  // conv: output channels; fc: output features; maxpool: unused
  int kernel = 0, stride = 1, padding = 0;
  std::string where;  // "FILE:LINE:COL: " of the entry, for build-time shape errors
};

const char* kind_name(LayerSpec::Kind k);

struct NetSpec {
  std::string source;
  std::vector<LayerSpec> encoder;  // per observation; weights shared between observations
  std::vector<LayerSpec> body;     // after concatenation; fc and relu only
  bool tracker_aware = false;      // second input: the tracker's observation and action
  int lstm = 0;                    // LSTM hidden size; 0 means no LSTM
  bool trp = false;                // tracker-reward predictor head

  // Every error (bad YAML, unknown or duplicate key, wrong type, out-of-range value) throws
  // advat::Error starting with "SOURCE:LINE:COL: " and naming the key, as the core's config
  // readers do (check_keys, resolve_params).
  static NetSpec from_doc(const ConfigDoc& doc);
  static NetSpec parse(const std::string& text, const std::string& source);
  static NetSpec load_file(const std::string& path);
};

}  // namespace advat::a3c::nn
