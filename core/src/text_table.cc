#include "advat/text_table.h"

#include <algorithm>

namespace advat {

size_t display_width(const std::string& utf8) {
  size_t n = 0;
  for (unsigned char c : utf8) n += (c & 0xC0) != 0x80;  // continuation bytes add nothing
  return n;
}

std::string TextTable::str() const {
  std::vector<size_t> width(header.size());
  for (size_t c = 0; c < header.size(); ++c) width[c] = display_width(header[c]);
  for (const auto& row : rows)
    for (size_t c = 0; c < std::min(row.size(), width.size()); ++c)
      width[c] = std::max(width[c], display_width(row[c]));
  std::string out;
  auto line = [&](const std::vector<std::string>& cells) {
    std::string l;
    for (size_t c = 0; c < width.size(); ++c) {
      const std::string cell = c < cells.size() ? cells[c] : "";
      const std::string pad(width[c] - display_width(cell), ' ');
      if (c) l += "  ";
      l += c < right.size() && right[c] ? pad + cell : cell + pad;
    }
    l.erase(l.find_last_not_of(' ') + 1);
    out += l + '\n';
  };
  line(header);
  for (const auto& row : rows) line(row);
  return out;
}

}  // namespace advat
