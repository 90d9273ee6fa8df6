// The columns docs/csv.md documents for one CSV file, so that tests can hold every writer's
// header to the document (the document cannot drift from the code). Tests run from the
// source root.
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <string>
#include <vector>

namespace advat::testing {

// The backticked names in the first cell of each row of the first table under the heading
// "## <file>...", in order. A name with "<...>" in it (`ar_mean_<run>`) is a pattern.
inline std::vector<std::string> documented_columns(const std::string& file) {
  std::ifstream in("docs/csv.md");
  std::string line;
  bool in_section = false, in_table = false;
  std::vector<std::string> columns;
  const std::regex name("`([^`]+)`");
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) == 0) {
      if (in_section) break;
      in_section = line.rfind("## " + file, 0) == 0;
      continue;
    }
    if (!in_section) continue;
    if (line.rfind("|", 0) != 0) {
      if (in_table) break;
      continue;
    }
    if (!in_table) {  // the table's header row; the next row is the separator
      in_table = true;
      std::getline(in, line);
      continue;
    }
    const std::string first = line.substr(1, line.find('|', 1) - 1);
    for (std::sregex_iterator it(first.begin(), first.end(), name), end; it != end; ++it)
      columns.push_back((*it)[1]);
  }
  return columns;
}

inline bool matches_documented(const std::string& column, const std::string& documented) {
  const size_t open = documented.find('<');
  if (open == std::string::npos) return column == documented;
  const size_t close = documented.find('>', open);
  const std::string prefix = documented.substr(0, open), suffix = documented.substr(close + 1);
  return column.size() > prefix.size() + suffix.size() && column.rfind(prefix, 0) == 0 &&
         column.compare(column.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Every column of `header` is documented for `file`, and, where the document names exact
// columns, in the document's order and all of them.
inline void expect_documented_header(const std::string& file,
                                     const std::vector<std::string>& header) {
  const std::vector<std::string> doc = documented_columns(file);
  ASSERT_FALSE(doc.empty()) << "docs/csv.md has no column table under '## " << file << "'";
  bool patterns = false;
  for (const auto& d : doc) patterns |= d.find('<') != std::string::npos;
  if (!patterns) {
    EXPECT_EQ(header, doc) << file << ": the written header and docs/csv.md differ";
    return;
  }
  for (const auto& c : header) {
    bool found = false;
    for (const auto& d : doc) found |= matches_documented(c, d);
    EXPECT_TRUE(found) << file << ": column '" << c << "' is not in docs/csv.md";
  }
}

}  // namespace advat::testing
