// Versioned, self-describing checkpoints of A3C agents: for each learning agent its network
// spec, observation shape, action count, weights and Adam moments, plus the run's counters
// and resolved config. Written atomically (temporary file, then rename); a truncated,
// corrupt or mismatched file is reported as such, never half-read.
//
// Layout: "ADVATCKP" | u32 format version | u64 header length | header (YAML text) |
// float blobs (per agent: params, m, v, vmax) | u64 FNV-1a hash of all preceding bytes.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <vector>

#include "a3c/shared_adam.h"
#include "advat/types.h"

namespace advat::a3c {

inline constexpr uint32_t kCheckpointVersion = 1;

struct AgentCheckpoint {
  std::string role;          // "tracker" or "target"
  std::string network_yaml;  // the network spec, as YAML text
  Shape observation;
  int num_actions = 0;
  bool tracker_aware = false, trp = false;
  FloatVec params, m, v, vmax;
  int64_t adam_step = 0;
};

struct Checkpoint {
  int64_t global_updates = 0, env_steps = 0;
  double wall_seconds = 0;
  double best_validation_ar = -1e300;
  int64_t validations = 0;
  YAML::Node config;  // the run's resolved config
  std::vector<AgentCheckpoint> agents;

  const AgentCheckpoint* find(const std::string& role) const;
};

void save_checkpoint(const std::string& path, const Checkpoint& c);
// True if the file starts with this format's magic bytes (whatever its version).
bool is_checkpoint_file(const std::string& path);
// Throws advat::Error: "PATH: no such checkpoint", "PATH: not an advat checkpoint",
// "PATH: checkpoint format vN, this advat reads vM", "PATH: truncated checkpoint",
// "PATH: corrupt checkpoint (checksum mismatch)".
Checkpoint load_checkpoint(const std::string& path);

}  // namespace advat::a3c
