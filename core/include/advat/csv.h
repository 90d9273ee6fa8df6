// CSV output that survives a crash: the header and every row are flushed as written, so a
// run that dies keeps every finished row. Fields are quoted when they need it (RFC 4180).
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace advat {

class CsvWriter {
 public:
  // Creates (or, with append, continues) the file. Throws advat::Error naming the path.
  // A row that cannot be written whole (full disk) throws and leaves the file as it was.
  // When appending to a non-empty file its header must equal `header`, or be a subset of
  // it (a file from an older advat): then the file is rewritten with `header`, the added
  // columns "nan" in its rows.
  CsvWriter(const std::string& path, std::vector<std::string> header, bool append = false);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  class Row {
   public:
    Row& operator<<(const std::string& s);
    Row& operator<<(const char* s) { return *this << std::string(s); }
    Row& operator<<(double v);
    Row& operator<<(int v) { return *this << static_cast<long long>(v); }
    Row& operator<<(long v) { return *this << static_cast<long long>(v); }
    Row& operator<<(long long v);
    Row& operator<<(unsigned long v) { return *this << static_cast<long long>(v); }
    Row& operator<<(unsigned long long v) { return *this << static_cast<long long>(v); }
    Row& operator<<(bool v) { return *this << static_cast<long long>(v ? 1 : 0); }
    ~Row() noexcept(false);  // writes the row; throws if the column count is wrong

   private:
    friend class CsvWriter;
    explicit Row(CsvWriter& w) : w_(w) {}
    CsvWriter& w_;
    std::vector<std::string> fields_;
  };
  Row row() { return Row(*this); }
  void write(const std::vector<std::string>& fields);
  const std::string& path() const { return path_; }

 private:
  void upgrade_columns(const std::vector<std::vector<std::string>>& rows) const;
  void drop_partial_line() const;
  std::string path_;
  std::vector<std::string> header_;
  int fd_ = -1;
  off_t size_ = 0;  // bytes of whole rows: a failed write is cut back to it
};

// Shortest decimal text that reads back to the same double ("%.17g" trimmed).
std::string format_number(double v);
std::string csv_escape(const std::string& field);

// Parses a whole CSV file into rows of fields (for tests and for reading results back).
std::vector<std::vector<std::string>> read_csv(const std::string& path);

// A CSV file read whole, for reading results back: columns found by name, fields checked as
// numbers, and every error naming the file and line. Row 0 is the header; a row index r is
// line r + 1 of the file.
class CsvTable {
 public:
  explicit CsvTable(std::string path);  // throws if the file cannot be read or is empty
  const std::string& path() const { return path_; }
  const std::vector<std::string>& header() const { return rows_[0]; }
  size_t size() const { return rows_.size(); }  // the header included
  // Index of a column; `why` says what it is needed for.
  size_t column(const std::string& name, const std::string& why) const;
  // The first of `names` that is a column.
  size_t any_column(const std::vector<std::string>& names, const std::string& why) const;
  const std::string& field(size_t r, size_t c) const;
  double number(size_t r, size_t c) const;  // a finite number
  long long integer(size_t r, size_t c) const;
  std::string where(size_t r) const;  // "path:line"

 private:
  std::string path_;
  std::vector<std::vector<std::string>> rows_;
};

// Writes text to path atomically: a temporary file in the same folder, then rename.
void write_file_atomic(const std::string& path, const std::string& content);
// The whole file as text. Throws advat::Error naming the path if it cannot be read.
std::string read_file(const std::string& path);

}  // namespace advat
