// What `advat exploit` and `advat psro` share about best responses: a training that must
// train one role against a frozen opponent, and its result as an agent of the population.
#pragma once

#include <string>

#include "advat/lab/crossplay.h"
#include "advat/lab/trials.h"
#include "advat/types.h"

namespace advat::lab {

// The trial's training config must train exactly `learning`, and its frozen opponent must be
// playable (a checkpoint holding that role, a policy that can play it). Throws advat::Error
// naming the trial and the config.
void check_best_response_trial(const Trial& t, Role learning);

// The trial's best.ckpt as an agent of `role` labelled `label`, played by the policy that
// reads it.
CrossplayAgent best_response_agent(const std::string& label, Role role, const Trial& t);

}  // namespace advat::lab
