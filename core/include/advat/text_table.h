// Plain-text tables for the terminal (eval and experiment summaries): every column as wide as
// its widest cell, header included, so that a long name never shifts the columns after it.
#pragma once

#include <string>
#include <vector>

namespace advat {

struct TextTable {
  std::vector<std::string> header;
  std::vector<bool> right;  // per column: right-aligned (numbers); missing entries: left
  std::vector<std::vector<std::string>> rows;

  // The table as lines ending in '\n', columns two spaces apart, widths counted in
  // characters (UTF-8 "±" is one), no trailing spaces. Rows shorter than the header are
  // padded with empty cells.
  std::string str() const;
};

// Characters of UTF-8 text (code points), as a terminal lays them out for these tables.
size_t display_width(const std::string& utf8);

}  // namespace advat
