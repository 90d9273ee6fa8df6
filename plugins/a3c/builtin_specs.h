// Network specs compiled into advat (from nn/specs/*.yaml), by name.
#pragma once

#include <map>
#include <string>

namespace advat::a3c {
const std::map<std::string, std::string>& builtin_specs();
}  // namespace advat::a3c
