#include "advat/build.h"

#include "advat_build_info.h"  // generated at every build: ADVAT_GIT_COMMIT

namespace advat {

BuildInfo build_info() { return {ADVAT_VERSION, ADVAT_GIT_COMMIT, ADVAT_ISA_LEVEL}; }

}  // namespace advat
