// report.html as text: what it shows of each file, escaped, by relative links; the browser
// half (every picture and video loads) is tests/report/browser_test.py.
#include "advat/lab/html_report.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "advat/error.h"

namespace advat::lab {
namespace {
namespace fs = std::filesystem;

class HtmlReport : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("advat_html_report_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const std::string& name, const std::string& text) {
    fs::create_directories((dir_ / name).parent_path());
    std::ofstream(dir_ / name) << text;
  }
  fs::path dir_;
};

TEST_F(HtmlReport, TellsTheKindFromTheFiles) {
  EXPECT_EQ(detect_result_kind(dir_.string()), ResultKind::kOther);
  write("metrics.csv", "global_updates\n1\n");
  EXPECT_EQ(detect_result_kind(dir_.string()), ResultKind::kTraining);
  write("payoff.csv", "tracker,target,scenario,ar_mean\n");
  EXPECT_EQ(detect_result_kind(dir_.string()), ResultKind::kCrossplay);
  write("exploit.csv", "role\n");  // an exploit directory holds crossplay's files too
  EXPECT_EQ(detect_result_kind(dir_.string()), ResultKind::kExploit);
  write("psro.csv", "iteration\n");
  EXPECT_EQ(detect_result_kind(dir_.string()), ResultKind::kPsro);
}

TEST_F(HtmlReport, EscapesEverythingReadFromFiles) {
  write("summary.csv", "scenario,ar_mean\n\"<script>alert(1)</script>\",1.5\n");
  write("resolved.yaml", "label: \"a<b & c>\"\n");
  const std::string page = html_report(dir_.string());
  EXPECT_EQ(page.find("<script>"), std::string::npos);
  EXPECT_NE(page.find("&lt;script&gt;alert(1)&lt;/script&gt;"), std::string::npos);
  EXPECT_NE(page.find("label: &quot;a&lt;b &amp; c&gt;&quot;"), std::string::npos);
  EXPECT_EQ(html_escape("'\"<>&"), "&#39;&quot;&lt;&gt;&amp;");
}

TEST_F(HtmlReport, ShowsIntervalsAsMeanLoHiAndSaysConstantColumnsOnce) {
  write("arms.csv",
        "arm,metric,n,mean,ci_lo,ci_hi,level\n"
        "a,ar,5,1.23456,1.1,1.4,0.95\n"
        "b,ar,5,2.5,nan,nan,0.95\n");
  const std::string page = html_report(dir_.string());
  EXPECT_NE(page.find("1.235 [1.1, 1.4]"), std::string::npos) << page;
  // No interval with fewer than 2 samples: the mean alone, not "[nan, nan]".
  EXPECT_NE(page.find(">2.5</td>"), std::string::npos);
  EXPECT_EQ(page.find("[nan, nan]"), std::string::npos);
  EXPECT_NE(page.find("In every row: n = 5, level = 0.95."), std::string::npos);
}

TEST_F(HtmlReport, DrawsTable1WithArmsDownAndSettingsAcross) {
  write("table.csv",
        "map,target,ar_mean_Nav,ar_std_Nav,ar_mean_AD-VAT,ar_std_AD-VAT,el_mean_Nav,el_std_Nav,"
        "el_mean_AD-VAT,el_std_AD-VAT\n"
        "Maze,Ram,10,1,20,2,100,5,200,6\n");
  const std::string page = html_report(dir_.string());
  EXPECT_NE(page.find("<th>arm \\ map / target</th><th>Maze / Ram</th>"), std::string::npos)
      << page;
  EXPECT_NE(page.find("<tr><th>AD-VAT</th><td class=\"num\">20 ± 2</td></tr>"), std::string::npos);
  EXPECT_NE(page.find("EL (episode length)"), std::string::npos);
}

TEST_F(HtmlReport, LinksEveryCsvAndMediaByEncodedRelativePaths) {
  write("PZR+TAM/seed1/metrics.csv", "global_updates\n1\n2\n");
  write("videos/a b#1.mp4", "");
  write("curve.png", "");
  const std::string page = html_report(dir_.string());
  EXPECT_NE(page.find("href=\"PZR%2BTAM/seed1/metrics.csv\""), std::string::npos) << page;
  EXPECT_NE(page.find("<video controls preload=\"metadata\" src=\"videos/a%20b%231.mp4\">"),
            std::string::npos);
  EXPECT_NE(page.find("<img src=\"curve.png\""), std::string::npos);
  EXPECT_EQ(page.find(dir_.string()), std::string::npos) << "an absolute path in the page";
  EXPECT_EQ(page.find("http"), std::string::npos) << "a network address in the page";
}

TEST_F(HtmlReport, WritesReportHtmlAndRefusesAMissingDirectory) {
  write("eval.csv", "episode\n0\n");
  EXPECT_EQ(write_html_report(dir_.string()), (dir_ / "report.html").string());
  EXPECT_TRUE(fs::is_regular_file(dir_ / "report.html"));
  try {
    html_report((dir_ / "nope").string());
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("nope: not a directory"), std::string::npos);
  }
}

}  // namespace
}  // namespace advat::lab
