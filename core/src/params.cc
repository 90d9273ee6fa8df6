#include "advat/params.h"

#include <fmt/format.h>

#include <cmath>

#include "advat/csv.h"
#include "advat/error.h"

namespace advat {

const char* param_type_name(ParamType t) {
  switch (t) {
    case ParamType::kInt:
      return "int";
    case ParamType::kDouble:
      return "number";
    case ParamType::kBool:
      return "bool";
    case ParamType::kString:
      return "string";
    case ParamType::kChoice:
      return "choice";
    case ParamType::kNumbers:
      return "numbers";
  }
  return "?";
}

std::string format_param_value(const ParamValue& v) {
  if (auto* i = std::get_if<int64_t>(&v)) return std::to_string(*i);
  if (auto* d = std::get_if<double>(&v)) return format_number(*d);
  if (auto* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  if (auto* list = std::get_if<std::vector<double>>(&v)) {
    std::vector<std::string> parts;
    for (double x : *list) parts.push_back(format_number(x));
    return fmt::format("[{}]", fmt::join(parts, ", "));
  }
  return std::get<std::string>(v);
}

ParamSpec ParamSpec::Int(std::string name, int64_t def, int64_t min, int64_t max,
                         std::string help) {
  ParamSpec s{
      std::move(name), ParamType::kInt, def, double(min), double(max), {}, std::move(help), {}};
  return s;
}
ParamSpec ParamSpec::Double(std::string name, double def, double min, double max,
                            std::string help) {
  return {std::move(name), ParamType::kDouble, def, min, max, {}, std::move(help), {}};
}
ParamSpec ParamSpec::Bool(std::string name, bool def, std::string help) {
  return {std::move(name), ParamType::kBool, def, 0, 1, {}, std::move(help), {}};
}
ParamSpec ParamSpec::String(std::string name, std::string def, std::string help) {
  return {std::move(name), ParamType::kString, std::move(def), 0, 0, {}, std::move(help), {}};
}
ParamSpec ParamSpec::Choice(std::string name, std::string def, std::vector<std::string> choices,
                            std::string help) {
  return {std::move(name),
          ParamType::kChoice,
          std::move(def),
          0,
          0,
          std::move(choices),
          std::move(help),
          {}};
}

ParamSpec ParamSpec::Numbers(std::string name, double min, double max, std::string help) {
  return {std::move(name),
          ParamType::kNumbers,
          std::vector<double>{},
          min,
          max,
          {},
          std::move(help),
          {}};
}

ParamSpec& ParamSpec::profile(const std::string& profile_name, ParamValue value) {
  profile_defaults[profile_name] = std::move(value);
  return *this;
}

const ParamValue& ParamSpec::default_for(const std::string& profile_name) const {
  auto it = profile_defaults.find(profile_name);
  return it == profile_defaults.end() ? default_value : it->second;
}

std::string ParamSpec::expected() const {
  switch (type) {
    case ParamType::kInt:
      return fmt::format("an integer in [{}, {}]", format_number(min), format_number(max));
    case ParamType::kDouble:
      return fmt::format("a number in [{}, {}]", format_number(min), format_number(max));
    case ParamType::kBool:
      return "true or false";
    case ParamType::kString:
      return "a string";
    case ParamType::kChoice:
      return "one of " + fmt::format("{}", fmt::join(choices, ", "));
    case ParamType::kNumbers:
      return fmt::format("a list of numbers in [{}, {}]", format_number(min), format_number(max));
  }
  return "?";
}

std::string ParamSpec::check(const ParamValue& v) const {
  switch (type) {
    case ParamType::kInt: {
      auto* i = std::get_if<int64_t>(&v);
      if (!i || double(*i) < min || double(*i) > max) return expected();
      return "";
    }
    case ParamType::kDouble: {
      double d;
      if (auto* i = std::get_if<int64_t>(&v))
        d = double(*i);
      else if (auto* p = std::get_if<double>(&v))
        d = *p;
      else
        return expected();
      if (!std::isfinite(d) || d < min || d > max) return expected();
      return "";
    }
    case ParamType::kBool:
      return std::holds_alternative<bool>(v) ? "" : expected();
    case ParamType::kString:
      return std::holds_alternative<std::string>(v) ? "" : expected();
    case ParamType::kChoice: {
      auto* s = std::get_if<std::string>(&v);
      if (!s) return expected();
      for (const auto& c : choices)
        if (c == *s) return "";
      return expected() + did_you_mean(*s, choices);
    }
    case ParamType::kNumbers: {
      auto* list = std::get_if<std::vector<double>>(&v);
      if (!list) return expected();
      for (double d : *list)
        if (!std::isfinite(d) || d < min || d > max) return expected();
      return "";
    }
  }
  return "?";
}

namespace {

ParamSpec& spec_named(ParamSpecs& specs, const std::string& name, const char* caller) {
  for (auto& s : specs)
    if (s.name == name) return s;
  throw Error(std::string(caller) + ": no parameter '" + name + "'");
}

}  // namespace

void set_default(ParamSpecs& specs, const std::string& name, ParamValue value) {
  spec_named(specs, name, "set_default").default_value = std::move(value);
}

void clear_profile_defaults(ParamSpecs& specs, const std::string& name) {
  spec_named(specs, name, "clear_profile_defaults").profile_defaults.clear();
}

Params Params::defaults(const ParamSpecs& specs, std::string owner, const std::string& profile) {
  Params p(std::move(owner));
  for (const auto& s : specs) {
    ParamValue v = s.default_for(profile);
    if (s.type == ParamType::kDouble)
      if (auto* i = std::get_if<int64_t>(&v)) v = double(*i);
    p.set(s.name, v);
  }
  return p;
}

const ParamValue& Params::find(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end())
    throw Error(fmt::format("{}: no parameter '{}' was declared", owner_, name));
  return it->second;
}

int64_t Params::get_int(const std::string& name) const {
  if (auto* i = std::get_if<int64_t>(&find(name))) return *i;
  throw Error(fmt::format("{}: parameter '{}' is not an integer", owner_, name));
}

double Params::get_double(const std::string& name) const {
  const ParamValue& v = find(name);
  if (auto* d = std::get_if<double>(&v)) return *d;
  if (auto* i = std::get_if<int64_t>(&v)) return double(*i);
  throw Error(fmt::format("{}: parameter '{}' is not a number", owner_, name));
}

bool Params::get_bool(const std::string& name) const {
  if (auto* b = std::get_if<bool>(&find(name))) return *b;
  throw Error(fmt::format("{}: parameter '{}' is not a bool", owner_, name));
}

const std::string& Params::get_string(const std::string& name) const {
  if (auto* s = std::get_if<std::string>(&find(name))) return *s;
  throw Error(fmt::format("{}: parameter '{}' is not a string", owner_, name));
}

const std::vector<double>& Params::get_numbers(const std::string& name) const {
  if (auto* list = std::get_if<std::vector<double>>(&find(name))) return *list;
  throw Error(fmt::format("{}: parameter '{}' is not a list of numbers", owner_, name));
}

}  // namespace advat
