// `advat paired DIR`: the test episodes of an experiment's arms compared pairwise, from the
// directory's CSV files alone (trials.csv, table.csv, evaluation.csv, eval.csv), so it works
// on a directory that `advat combine` put together from parts trained on different machines.
#pragma once

#include <ostream>
#include <string>

namespace advat::lab {

// Writes DIR/evaluation_paired.csv (report.h: write_evaluation_paired) and returns its path;
// prints the AR differences on `log`. Throws advat::Error naming the file and line.
std::string write_paired(const std::string& dir, std::ostream& log);

}  // namespace advat::lab
