// The columns docs/csv.md documents for one CSV file, so that tests can hold every writer's
// header to the document (the document cannot drift from the code). Tests run from the
// source root.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

namespace advat::testing {

// The backticked names in the first cell of each row of the first table under the heading
// "## <file>..." (or "### <file>..."), in order. A name with "<...>" in it
// (`ar_mean_<run>`) is a pattern. With `optional_only`, only the names of rows whose first
// cell also says "(optional)": columns a writer adds only in some runs.
inline std::vector<std::string> documented_columns(const std::string& file,
                                                   const std::string& doc = "docs/csv.md",
                                                   bool optional_only = false) {
  std::ifstream in(doc);
  std::string line;
  bool in_section = false, in_table = false;
  std::vector<std::string> columns;
  const std::regex name("`([^`]+)`");
  while (std::getline(in, line)) {
    if (line.rfind("##", 0) == 0) {
      if (in_section) break;
      const size_t title = line.find_first_not_of('#');
      in_section =
          title != std::string::npos && line.compare(title, file.size() + 1, " " + file) == 0;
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
    if (optional_only && first.find("(optional)") == std::string::npos) continue;
    for (std::sregex_iterator it(first.begin(), first.end(), name), end; it != end; ++it)
      columns.push_back((*it)[1]);
  }
  return columns;
}

inline bool matches_documented(const std::string& column, const std::string& documented) {
  if (documented.find('<') == std::string::npos) return column == documented;
  // Each "<...>" stands for one or more characters; everything else is literal.
  std::string re;
  for (size_t i = 0; i < documented.size(); ++i) {
    if (documented[i] == '<') {
      i = documented.find('>', i);
      re += ".+";
    } else {
      if (std::string("\\^$.|?*+()[]{}").find(documented[i]) != std::string::npos) re += '\\';
      re += documented[i];
    }
  }
  return std::regex_match(column, std::regex(re));
}

// Every column of `header` is documented for `file`, and, where the document names exact
// columns, in the document's order and all of them but the optional ones it lacks.
inline void expect_documented_header(const std::string& file,
                                     const std::vector<std::string>& header,
                                     const std::string& doc_file = "docs/csv.md") {
  const std::vector<std::string> optional = documented_columns(file, doc_file, true);
  std::vector<std::string> doc;
  for (const auto& d : documented_columns(file, doc_file))
    if (std::find(optional.begin(), optional.end(), d) == optional.end() ||
        std::find(header.begin(), header.end(), d) != header.end())
      doc.push_back(d);
  ASSERT_FALSE(doc.empty()) << doc_file << " has no column table under '## " << file << "'";
  bool patterns = false;
  for (const auto& d : doc) patterns |= d.find('<') != std::string::npos;
  if (!patterns) {
    EXPECT_EQ(header, doc) << file << ": the written header and " << doc_file << " differ";
    return;
  }
  for (const auto& c : header) {
    bool found = false;
    for (const auto& d : doc) found |= matches_documented(c, d);
    EXPECT_TRUE(found) << file << ": column '" << c << "' is not in " << doc_file;
  }
}

}  // namespace advat::testing
