#include "advat/csv.h"

#include "file_size_limit.h"
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>

#include "advat/error.h"

namespace advat {
namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          (name + "_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed())))
      .string();
}

TEST(Csv, RowsAreReadableAsWrittenWithQuoting) {
  const std::string path = temp_path("advat_csv_test.csv");
  {
    CsvWriter w(path, {"name", "value", "flag"});
    w.row() << "plain" << 1.5 << true;
    w.row() << "has,comma \"and quote\"" << -2 << false;
  }
  auto rows = read_csv(path);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"name", "value", "flag"}));
  EXPECT_EQ(rows[1], (std::vector<std::string>{"plain", "1.5", "1"}));
  EXPECT_EQ(rows[2], (std::vector<std::string>{"has,comma \"and quote\"", "-2", "0"}));
  std::filesystem::remove(path);
}

TEST(Csv, RowsAreOnDiskBeforeTheWriterCloses) {
  const std::string path = temp_path("advat_csv_flush.csv");
  CsvWriter w(path, {"a"});
  w.row() << 7;
  auto rows = read_csv(path);  // a crash now would keep this row
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1][0], "7");
  std::filesystem::remove(path);
}

TEST(Csv, WrongColumnCountThrows) {
  const std::string path = temp_path("advat_csv_cols.csv");
  CsvWriter w(path, {"a", "b"});
  EXPECT_THROW(w.write({"only one"}), Error);
  std::filesystem::remove(path);
}

TEST(Csv, AppendChecksHeader) {
  const std::string path = temp_path("advat_csv_append.csv");
  {
    CsvWriter w(path, {"a", "b"});
    w.row() << 1 << 2;
  }
  {
    CsvWriter w(path, {"a", "b"}, /*append=*/true);
    w.row() << 3 << 4;
  }
  EXPECT_EQ(read_csv(path).size(), 3u);
  EXPECT_THROW(CsvWriter(path, {"a", "c"}, true), Error) << "column b would be lost";
  EXPECT_THROW(CsvWriter(path, {"b"}, true), Error);
  std::filesystem::remove(path);
}

TEST(Csv, AppendWithNewColumnsKeepsTheOldRows) {
  // A run resumed by a newer advat that records more columns: one table, old rows "nan"
  // in the new columns, whatever the new order.
  const std::string path = temp_path("advat_csv_upgrade.csv");
  {
    CsvWriter w(path, {"a", "b"});
    w.row() << 1 << "x,y";
  }
  {
    CsvWriter w(path, {"b", "new", "a"}, /*append=*/true);
    w.row() << "z" << 5 << 2;
  }
  const auto rows = read_csv(path);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"b", "new", "a"}));
  EXPECT_EQ(rows[1], (std::vector<std::string>{"x,y", "nan", "1"}));
  EXPECT_EQ(rows[2], (std::vector<std::string>{"z", "5", "2"}));
  std::filesystem::remove(path);
}

TEST(Csv, NumbersRoundTrip) {
  for (double v : {0.1, 1.0 / 3.0, -1e-12, 123456789.0, 2.5e300})
    EXPECT_EQ(std::stod(format_number(v)), v);
  EXPECT_EQ(format_number(500.0), "500");
}

// The message of the advat::Error `f` throws ("" if none).
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// Found by tests/fuzz/csv_fuzz (corpus/csv/crash_integer_out_of_range): an integer column
// holding 1.8e65 was cast to long long, which is undefined behaviour (UBSan).
TEST(CsvTable, AnIntegerOutOfRangeIsRefused) {
  const std::string path = temp_path("advat_csv_huge_int.csv");
  std::ofstream(path) << "n\n17777777777777777777777777777777777777777777777777777777777777772\n"
                         "9223372036854775807\n-9223372036854775808\n";
  const CsvTable t(path);
  EXPECT_EQ(
      error_of([&] { t.integer(1, 0); }),
      path +
          ":2: column 'n' is '17777777777777777777777777777777777777777777777777777777777777772', "
          "expected an integer");
  // 2^63 - 1 reads as the double 2^63, one past the range; -2^63 is in it.
  EXPECT_NE(error_of([&] { t.integer(2, 0); }), "");
  EXPECT_EQ(t.integer(3, 0), std::numeric_limits<long long>::min());
  std::filesystem::remove(path);
}

TEST(CsvTable, FindsColumnsAndSaysWhereAFieldIsWrong) {
  const std::string path = temp_path("advat_csv_table.csv");
  std::ofstream(path) << "name,value,count\nx,1.5,3\ny,abc,2.5\nz,2\n";
  const CsvTable t(path);
  ASSERT_EQ(t.size(), 4u);  // the header and 3 rows
  EXPECT_EQ(t.header(), (std::vector<std::string>{"name", "value", "count"}));
  const size_t value = t.column("value", "the test's value"), count = t.column("count", "");
  EXPECT_EQ(value, 1u);
  EXPECT_EQ(t.any_column({"val", "value"}, ""), 1u);
  EXPECT_EQ(t.number(1, value), 1.5);
  EXPECT_EQ(t.integer(1, count), 3);
  EXPECT_EQ(t.where(2), path + ":3");
  const std::string missing = error_of([&] { t.column("vaule", "the test's value"); });
  EXPECT_NE(missing.find("no column 'vaule' (the test's value)"), std::string::npos) << missing;
  EXPECT_NE(missing.find("did you mean 'value'"), std::string::npos) << missing;
  EXPECT_EQ(error_of([&] { t.number(2, value); }),
            path + ":3: column 'value' is 'abc', expected a finite number");
  EXPECT_EQ(error_of([&] { t.integer(2, count); }),
            path + ":3: column 'count' is '2.5', expected an integer");
  EXPECT_EQ(error_of([&] { t.field(3, count); }), path + ":4: row has 2 fields, the header 3");
  std::filesystem::remove(path);

  std::ofstream(path).close();
  EXPECT_EQ(error_of([&] { CsvTable{path}; }), path + ": empty file, expected a CSV header");
  std::filesystem::remove(path);
  EXPECT_EQ(error_of([&] { CsvTable{path}; }), path + ": cannot read");
}

TEST(WriteFileAtomic, ReplacesWholeFile) {
  const std::string path = temp_path("advat_atomic.txt");
  write_file_atomic(path, "first version, long");
  write_file_atomic(path, "second");
  std::ifstream in(path);
  std::string s((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(s, "second");
  std::filesystem::remove(path);
  EXPECT_THROW(write_file_atomic("/nonexistent_dir/x.txt", "x"), Error);
}

std::string contents(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

using testing::FileSizeLimit;

TEST(Csv, ARowThatDoesNotFitIsCutOffAndTheNextOneAppendsWhole) {
  const std::string path = temp_path("advat_csv_full.csv");
  CsvWriter w(path, {"a", "b"});
  w.row() << 1 << 2;
  ASSERT_EQ(contents(path), "a,b\n1,2\n");
  {
    FileSizeLimit limit(std::filesystem::file_size(path) + 4);  // "1234" of "12345,678\n"
    EXPECT_EQ(error_of([&] { w.row() << 12345 << 678; }), path + ": write failed: File too large");
  }
  EXPECT_EQ(contents(path), "a,b\n1,2\n") << "no half row left for a resume to keep";
  w.row() << 3 << 4;
  EXPECT_EQ(contents(path), "a,b\n1,2\n3,4\n");
  std::filesystem::remove(path);
}

TEST(Csv, AppendingDropsAnUnfinishedLastLine) {
  const std::string path = temp_path("advat_csv_torn.csv");
  std::ofstream(path, std::ios::binary) << "a,b\n1,2\n3,";
  {
    CsvWriter w(path, {"a", "b"}, true);
    w.row() << 5 << 6;
  }
  EXPECT_EQ(contents(path), "a,b\n1,2\n5,6\n");
  std::ofstream(path, std::ios::binary) << "a,";  // not even the header: a fresh file
  {
    CsvWriter w(path, {"a", "b"}, true);
    w.row() << 7 << 8;
  }
  EXPECT_EQ(contents(path), "a,b\n7,8\n");
  std::filesystem::remove(path);
}

TEST(WriteFileAtomic, AFailedWriteKeepsTheOldFileAndNoTemporary) {
  const std::filesystem::path dir = temp_path("advat_atomic_full");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "last.ckpt").string();
  write_file_atomic(path, "old");
  {
    FileSizeLimit limit(8);
    EXPECT_EQ(error_of([&] { write_file_atomic(path, "a new text longer than the limit"); }),
              path + ": write failed: File too large");
  }
  EXPECT_EQ(contents(path), "old");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1)
      << "the temporary file is left";
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace advat
