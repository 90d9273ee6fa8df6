#include "advat/csv.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "advat/error.h"

namespace advat {

std::string format_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (v == std::floor(v) && std::fabs(v) < 1e15)
    return fmt::format("{}", static_cast<long long>(v));
  return fmt::format("{}", v);  // fmt prints the shortest text that reads back exactly
}

std::string csv_escape(const std::string& field) {
  if (field.find_first_of(",\"\n\r") == std::string::npos) return field;
  std::string out = "\"";
  for (char c : field) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

CsvWriter::CsvWriter(const std::string& path, std::vector<std::string> header, bool append)
    : path_(path), header_(std::move(header)) {
  bool continuing = false;
  if (append && std::filesystem::exists(path) && std::filesystem::file_size(path) > 0) {
    auto rows = read_csv(path);
    if (!rows.empty() && rows[0] != header_) upgrade_columns(rows);
    continuing = true;
  }
  f_ = std::fopen(path.c_str(), continuing ? "a" : "w");
  if (!f_) throw Error(fmt::format("{}: cannot write: {}", path, std::strerror(errno)));
  if (!continuing) write(header_);
}

// A file written by an older advat, whose columns are all still in header_: rewrite it with
// header_, the new columns "nan" in the old rows, so that a resumed run keeps one table.
// Anything else (a column dropped or renamed) is a different table: refuse.
void CsvWriter::upgrade_columns(const std::vector<std::vector<std::string>>& rows) const {
  std::vector<size_t> from(header_.size(), SIZE_MAX);  // new column -> old index
  for (size_t o = 0; o < rows[0].size(); ++o) {
    const auto it = std::find(header_.begin(), header_.end(), rows[0][o]);
    if (it == header_.end() || from[size_t(it - header_.begin())] != SIZE_MAX)
      throw Error(
          fmt::format("{}: cannot append, its header ({}) is not a subset of this run's ({})",
                      path_, fmt::join(rows[0], ","), fmt::join(header_, ",")));
    from[size_t(it - header_.begin())] = o;
  }
  std::string text;
  auto add_line = [&](const std::vector<std::string>& fields) {
    for (size_t i = 0; i < fields.size(); ++i) text += (i ? "," : "") + csv_escape(fields[i]);
    text += "\n";
  };
  add_line(header_);
  for (size_t r = 1; r < rows.size(); ++r) {
    std::vector<std::string> fields;
    for (size_t f : from)
      fields.push_back(f != SIZE_MAX && f < rows[r].size() ? rows[r][f] : "nan");
    add_line(fields);
  }
  write_file_atomic(path_, text);
}

CsvWriter::~CsvWriter() {
  if (f_) std::fclose(f_);
}

void CsvWriter::write(const std::vector<std::string>& fields) {
  if (fields.size() != header_.size())
    throw Error(
        fmt::format("{}: row has {} fields, header has {}", path_, fields.size(), header_.size()));
  std::string line;
  for (size_t i = 0; i < fields.size(); ++i) {
    if (i) line += ',';
    line += csv_escape(fields[i]);
  }
  line += '\n';
  if (std::fwrite(line.data(), 1, line.size(), f_) != line.size() || std::fflush(f_) != 0)
    throw Error(fmt::format("{}: write failed: {}", path_, std::strerror(errno)));
}

CsvWriter::Row& CsvWriter::Row::operator<<(const std::string& s) {
  fields_.push_back(s);
  return *this;
}
CsvWriter::Row& CsvWriter::Row::operator<<(double v) {
  fields_.push_back(format_number(v));
  return *this;
}
CsvWriter::Row& CsvWriter::Row::operator<<(long long v) {
  fields_.push_back(std::to_string(v));
  return *this;
}
CsvWriter::Row::~Row() noexcept(false) {
  if (std::uncaught_exceptions() == 0) w_.write(fields_);
}

std::vector<std::vector<std::string>> read_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot read");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string field;
  bool quoted = false, any = false;
  for (size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"')
        field += '"', ++i;
      else if (c == '"')
        quoted = false;
      else
        field += c;
      continue;
    }
    if (c == '"')
      quoted = true, any = true;
    else if (c == ',')
      row.push_back(field), field.clear(), any = true;
    else if (c == '\n') {
      row.push_back(field);
      rows.push_back(row);
      row.clear(), field.clear(), any = false;
    } else if (c != '\r')
      field += c, any = true;
  }
  if (any || !row.empty()) row.push_back(field), rows.push_back(row);
  return rows;
}

void write_file_atomic(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(fmt::format("{}: cannot write: {}", path, std::strerror(errno)));
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) throw Error(fmt::format("{}: write failed", path));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp);
    throw Error(fmt::format("{}: cannot move into place: {}", path, ec.message()));
  }
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(fmt::format("{}: cannot read: {}", path, std::strerror(errno)));
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

CsvTable::CsvTable(std::string path) : path_(std::move(path)), rows_(read_csv(path_)) {
  if (rows_.empty()) throw Error(path_ + ": empty file, expected a CSV header");
}

size_t CsvTable::column(const std::string& name, const std::string& why) const {
  const auto& h = rows_[0];
  const auto it = std::find(h.begin(), h.end(), name);
  if (it == h.end())
    throw Error(fmt::format("{}: no column '{}' ({}); the header is {}{}", path_, name, why,
                            fmt::join(h, ","), did_you_mean(name, h)));
  return size_t(it - h.begin());
}

size_t CsvTable::any_column(const std::vector<std::string>& names, const std::string& why) const {
  for (const auto& n : names)
    if (std::find(rows_[0].begin(), rows_[0].end(), n) != rows_[0].end()) return column(n, why);
  return column(names.front(), why);
}

const std::string& CsvTable::field(size_t r, size_t c) const {
  if (c >= rows_[r].size())
    throw Error(fmt::format("{}:{}: row has {} fields, the header {}", path_, r + 1,
                            rows_[r].size(), rows_[0].size()));
  return rows_[r][c];
}

double CsvTable::number(size_t r, size_t c) const {
  const std::string& s = field(r, c);
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    throw Error(fmt::format("{}:{}: column '{}' is '{}', expected a finite number", path_, r + 1,
                            rows_[0][c], s));
  return v;
}

long long CsvTable::integer(size_t r, size_t c) const {
  const double v = number(r, c);
  // Out of long long's range the cast is undefined (csv_fuzz: 1.8e65).
  if (v != std::floor(v) || v < -9223372036854775808.0 || v >= 9223372036854775808.0)
    throw Error(fmt::format("{}:{}: column '{}' is '{}', expected an integer", path_, r + 1,
                            rows_[0][c], field(r, c)));
  return static_cast<long long>(v);
}

std::string CsvTable::where(size_t r) const { return fmt::format("{}:{}", path_, r + 1); }

}  // namespace advat
