// The one exception type for errors a user can cause (bad scenario, missing file, wrong
// plugin). Its message is complete and user-facing: the CLI prints it as is and exits 2.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace advat {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Closest candidate by edit distance, or "" when nothing is reasonably close; used for
// "did you mean 'zeta'?" hints.
std::string closest_name(const std::string& name, const std::vector<std::string>& candidates);

// " (did you mean 'x'?)" or "" — ready to append to a message.
std::string did_you_mean(const std::string& name, const std::vector<std::string>& candidates);

}  // namespace advat
