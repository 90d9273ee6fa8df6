#include "advat/csv.h"

#include <fcntl.h>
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

namespace {

// Writes all of text to fd; false (errno set) when the disk is full or the write fails.
bool write_all(int fd, const std::string& text) {
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = EIO;
      return false;
    }
    done += size_t(n);
  }
  return true;
}

}  // namespace

CsvWriter::CsvWriter(const std::string& path, std::vector<std::string> header, bool append)
    : path_(path), header_(std::move(header)) {
  bool continuing = false;
  if (append && std::filesystem::exists(path) && std::filesystem::file_size(path) > 0) {
    drop_partial_line();
    auto rows = read_csv(path);
    if (!rows.empty() && rows[0] != header_) upgrade_columns(rows);
    continuing = !rows.empty();
  }
  // O_APPEND: every row lands at the end, also after a truncation cut a failed one off.
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC | (continuing ? 0 : O_TRUNC),
               0666);
  if (fd_ < 0) throw Error(fmt::format("{}: cannot write: {}", path, std::strerror(errno)));
  if (continuing) {
    size_ = std::max<off_t>(0, ::lseek(fd_, 0, SEEK_END));
    return;
  }
  try {
    write(header_);
  } catch (...) {
    ::close(fd_);  // no destructor after a throwing constructor
    throw;
  }
}

// A last line without its newline is a row a failed write or a crash cut short (rows are
// appended whole or truncated back, so only a power loss or an older advat leaves one): it
// is not a finished row, and appending after it would glue two rows together.
void CsvWriter::drop_partial_line() const {
  const std::string text = read_file(path_);
  if (text.empty() || text.back() == '\n') return;
  const size_t keep = text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1;
  if (::truncate(path_.c_str(), off_t(keep)) != 0)
    throw Error(
        fmt::format("{}: cannot drop its unfinished last line: {}", path_, std::strerror(errno)));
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

// Rows go out with write(2) as they come, nothing is buffered: close cannot lose data here.
CsvWriter::~CsvWriter() {
  if (fd_ >= 0) ::close(fd_);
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
  if (!write_all(fd_, line)) {
    // A full disk may take part of the row: cut it off, so that the file keeps whole rows
    // only and a resume appends after the last finished one.
    const int err = errno;
    [[maybe_unused]] const int t = ::ftruncate(fd_, size_);
    throw Error(fmt::format("{}: write failed: {}", path_, std::strerror(err)));
  }
  size_ += off_t(line.size());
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
  // On any failure the temporary file goes (a full disk keeps no half copy) and the old file
  // at path stays as it was.
  const auto fail = [&](const char* what, int err) {
    ::unlink(tmp.c_str());
    throw Error(fmt::format("{}: {}: {}", path, what, std::strerror(err)));
  };
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) throw Error(fmt::format("{}: cannot write: {}", path, std::strerror(errno)));
  if (!write_all(fd, content)) {
    const int err = errno;
    ::close(fd);
    fail("write failed", err);
  }
  if (::close(fd) != 0) fail("write failed", errno);  // NFS reports a full disk only here
  if (::rename(tmp.c_str(), path.c_str()) != 0) fail("cannot move into place", errno);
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
