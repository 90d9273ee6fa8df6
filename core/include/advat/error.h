// The one exception type for errors a user can cause (bad scenario, missing file, wrong
// plugin). Its message is complete and user-facing: the CLI prints it as is and exits 2.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace advat {

// `text` with every control character written as \xNN (bytes 0x00-0x1f and 0x7f, and the
// UTF-8 form of the C1 controls U+0080-U+009F), everything else as is. Messages quote keys
// and values from files: a hostile file must not break the one-line rule or send escape
// sequences to the terminal.
std::string escape_control(std::string_view text);

// Its message goes through escape_control, so whatever user text it quotes, it is one line
// of printable text.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(escape_control(message)) {}
  explicit Error(const char* message) : Error(std::string(message)) {}
};

// Closest candidate by edit distance, or "" when nothing is reasonably close; used for
// "did you mean 'zeta'?" hints.
std::string closest_name(const std::string& name, const std::vector<std::string>& candidates);

// " (did you mean 'x'?)" or "" — ready to append to a message.
std::string did_you_mean(const std::string& name, const std::vector<std::string>& candidates);

}  // namespace advat
