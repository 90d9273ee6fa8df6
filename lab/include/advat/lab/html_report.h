// report.html: one static page of a result directory to open in a browser, with no server,
// no network and no script: its tables (intervals as mean [lo, hi]), PNGs, videos, resolved
// configuration and a link to every CSV, all by paths relative to the directory, so that the
// directory can be moved or shared whole.
#pragma once

#include <string>

namespace advat::lab {

// What a result directory is, told from the files it holds (the first match wins, since an
// exploit directory also holds what crossplay writes, and a population one too).
enum class ResultKind {
  kExperiment,
  kPsro,
  kExploit,
  kPopulation,
  kCrossplay,
  kNash,
  kTraining,
  kEval,
  kTrace,
  kOther
};
ResultKind detect_result_kind(const std::string& dir);
// "experiment", "psro", ..., "training run", "evaluation", "trace", "result directory".
std::string result_kind_name(ResultKind kind);

// The page of `dir` as HTML text. Throws advat::Error if dir is not a directory.
std::string html_report(const std::string& dir);
// Writes dir/report.html (atomically) and returns its path.
std::string write_html_report(const std::string& dir);

// Text as HTML element content or attribute value: & < > " ' escaped.
std::string html_escape(const std::string& text);

}  // namespace advat::lab
