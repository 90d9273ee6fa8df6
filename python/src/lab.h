// The experiment layer's functions of _advat (lab.cc).
#pragma once

#include <pybind11/pybind11.h>

namespace advat::python {

// _experiment, _exploit, _crossplay, _nash, _tune, _psro, _population, _combine and the exception
// TrainingStopped (a subclass of Error).
void bind_lab(pybind11::module_& m);

}  // namespace advat::python
