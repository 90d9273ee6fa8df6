// Typed parameters of a plugin: each plugin declares a list of ParamSpec (name, type,
// default, range, help) and receives a fully resolved Params. The config layer checks user
// values against the specs, so a plugin never sees an unknown key or an out-of-range value.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <variant>
#include <vector>

namespace advat {

// kNumbers holds a list of numbers (a mixture's weights), each within [min, max].
using ParamValue = std::variant<int64_t, double, bool, std::string, std::vector<double>>;

enum class ParamType { kInt, kDouble, kBool, kString, kChoice, kNumbers };

const char* param_type_name(ParamType t);
std::string format_param_value(const ParamValue& v);

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::kDouble;
  ParamValue default_value;
  double min = -1e300, max = 1e300;  // inclusive, for kInt and kDouble
  std::vector<std::string> choices;  // for kChoice
  std::string help;
  // Defaults under a named profile (e.g. "code": the authors' reference code where it differs
  // from the paper's text). A scenario's `profile:` picks them; explicit values still win.
  std::map<std::string, ParamValue> profile_defaults;

  static ParamSpec Int(std::string name, int64_t def, int64_t min, int64_t max, std::string help);
  static ParamSpec Double(std::string name, double def, double min, double max, std::string help);
  static ParamSpec Bool(std::string name, bool def, std::string help);
  static ParamSpec String(std::string name, std::string def, std::string help);
  static ParamSpec Choice(std::string name, std::string def, std::vector<std::string> choices,
                          std::string help);
  // A list of numbers, each in [min, max]; the default is the empty list.
  static ParamSpec Numbers(std::string name, double min, double max, std::string help);

  // Declares the default under `profile_name`; returns *this so declarations chain.
  ParamSpec& profile(const std::string& profile_name, ParamValue value);
  // The default under `profile_name`: its profile default if declared, else default_value.
  const ParamValue& default_for(const std::string& profile_name) const;

  // "" when v is acceptable, else what was expected ("an integer in [1, 1000]").
  std::string check(const ParamValue& v) const;
  std::string expected() const;
};

using ParamSpecs = std::vector<ParamSpec>;

// The profile a scenario gets when it names none: the paper's text.
inline constexpr const char* kDefaultProfile = "paper";

// Sets the default of an existing spec (used for per-world-family defaults, e.g. the 3D
// column of the paper's Table 2). Throws if the name is not declared.
void set_default(ParamSpecs& specs, const std::string& name, ParamValue value);
// Drops every profile default of an existing spec (e.g. a profile that describes only the 2D
// reference code, in a 3D world). Throws if the name is not declared.
void clear_profile_defaults(ParamSpecs& specs, const std::string& name);

// Resolved values, every declared parameter present. Getters throw advat::Error on a name
// that was not declared or a type mismatch, naming the owner.
class Params {
 public:
  Params() = default;
  explicit Params(std::string owner) : owner_(std::move(owner)) {}
  // Every spec's default under `profile` (see ParamSpec::default_for).
  static Params defaults(const ParamSpecs& specs, std::string owner,
                         const std::string& profile = kDefaultProfile);

  void set(const std::string& name, ParamValue v) { values_[name] = std::move(v); }
  bool has(const std::string& name) const { return values_.count(name) != 0; }

  int64_t get_int(const std::string& name) const;
  double get_double(const std::string& name) const;  // also accepts an int value
  bool get_bool(const std::string& name) const;
  const std::string& get_string(const std::string& name) const;  // kString and kChoice
  const std::vector<double>& get_numbers(const std::string& name) const;

  const std::map<std::string, ParamValue>& values() const { return values_; }
  const std::string& owner() const { return owner_; }

 private:
  const ParamValue& find(const std::string& name) const;
  std::string owner_;
  std::map<std::string, ParamValue> values_;
};

}  // namespace advat
