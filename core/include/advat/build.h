// The advat build that is running: what a training run's resolved.yaml records under build:,
// since the same config and seed give the same bits only for the same commit and
// instruction-set level.
#pragma once

namespace advat {

struct BuildInfo {
  const char* version;  // the project version, "0.1.0"
  const char* commit;   // `git describe --always --dirty` at build time, or "unknown"
  const char* isa;      // the x86-64 level compiled for (ADVAT_ISA)
};

BuildInfo build_info();

}  // namespace advat
