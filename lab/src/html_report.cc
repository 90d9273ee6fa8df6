#include "advat/lab/html_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <system_error>
#include <vector>

#include "advat/csv.h"
#include "advat/error.h"

namespace advat::lab {
namespace fs = std::filesystem;
namespace {

constexpr size_t kMaxTableRows = 60;   // a longer table is cut, with a link to all of it
constexpr size_t kOpenTableRows = 24;  // a longer one is folded (<details>)
constexpr size_t kMaxFigures = 48;     // a frames directory is not a report
constexpr size_t kMaxConfigBytes = 200000;
constexpr const char* kPageName = "report.html";

// Per-episode and per-step files: too long for a page, linked only.
const std::set<std::string> kLinkedOnly = {"eval.csv", "crossplay.csv", "steps.csv",
                                           "episodes.csv"};

// A long table shown as a grid: one row per value of `rows`, one column per value of
// `columns` (several key columns joined by " / "), each cell the `value` column with its
// interval or spread; one grid per value of `split`.
struct Pivot {
  std::vector<std::string> rows, columns;
  std::string value, split;
  std::string mark;  // a 0/1 column: cells with 1 in bold (a resolved difference)
};

// The tables a page shows, in this order, with what each one says (docs/csv.md). A CSV of
// the top folder that is not listed here is shown after them under its file name.
struct TableSpec {
  std::string file, title, what;
  std::optional<Pivot> pivot;
  bool tail = false;  // a cut table shows its last rows (a training curve's latest)
};
const std::vector<TableSpec> kTables = {
    {"table.csv", "Table 1",
     "AR and EL of every arm's best trackers per setting, mean ± std over all its test episodes",
     Pivot{{"arm"}, {"map", "target"}, "mean", "metric", ""}},
    {"evaluation.csv", "Table 1 with intervals",
     "the mean over seeds (or over the episodes of an arm's one trial) with its bootstrap interval",
     Pivot{{"arm"}, {"map", "target"}, "mean", "metric", ""}},
    {"arms.csv", "Arms", "every arm's mean over its trials, with the bootstrap interval over seeds",
     Pivot{{"metric"}, {"arm"}, "mean", "", ""}},
    {"paired.csv", "Paired differences between arms",
     "a - b on the same seeds, with the bootstrap interval; bold: resolved (the interval excludes "
     "0)",
     Pivot{{"metric"}, {"arm_a", "arm_b"}, "mean_diff", "", "resolved"}},
    {"evaluation_paired.csv", "Arms compared on the same test episodes",
     "a - b over the episodes, with the bootstrap interval; bold: resolved",
     Pivot{{"arm_a", "arm_b"}, {"map", "target"}, "mean_diff", "metric", "resolved"}},
    {"trials.csv", "Trials", "one row per trial", std::nullopt},
    {"curves.csv", "Learning curves",
     "each arm's mean validation AR, with the interval over trials", std::nullopt},
    {"summary.csv", "Evaluation summary", "one row per setting", std::nullopt},
    {"exploit.csv", "Exploitability", "how far best responses exploit each frozen agent",
     std::nullopt},
    {"best_responses.csv", "Best responses", "each best response against its frozen agent",
     std::nullopt},
    {"psro.csv", "PSRO iterations", "the meta-game value and NashConv of every iteration",
     std::nullopt},
    {"meta_strategies.csv", "Meta-strategies", "the mixture of every iteration", std::nullopt},
    {"nash.csv", "Nash equilibrium", "the equilibrium mixtures", std::nullopt},
    {"value.csv", "Value", "the game's value and its certificate", std::nullopt},
    {"nash_over_time.csv", "Nash over time", "the meta-Nash of the first k snapshots",
     std::nullopt},
    {"cycling.csv", "Cycling test", "the paired cycling test", std::nullopt},
    {"payoff.csv", "Payoff matrix",
     "the tracker's AR per cell (payoff.csv ar_mean ± ar_sd over its episodes), trackers down, "
     "targets across",
     Pivot{{"tracker"}, {"target"}, "ar_mean", "scenario", ""}},
    {"videos.csv", "Videos", "the episodes shown under Videos", std::nullopt},
    {"metrics.csv", "Training curve", "the latest rows", std::nullopt, true},
};

std::string rel(const fs::path& p, const fs::path& root) {
  return p.lexically_relative(root).generic_string();
}

// A relative path as a URL: every byte but unreserved ones and '/' percent-encoded, so that
// '#', '?', '%' and spaces in run names still point at the file.
std::string url(const std::string& relative) {
  std::string out;
  for (unsigned char c : relative) {
    if (std::isalnum(c) || c == '-' || c == '.' || c == '_' || c == '~' || c == '/')
      out += char(c);
    else
      out += fmt::format("%{:02X}", c);
  }
  return out;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// The files below root, sorted, as paths relative to it.
struct Inventory {
  std::vector<std::string> csv, png, gif, mp4, yaml;
};
Inventory take_inventory(const fs::path& root) {
  Inventory inv;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(
           root, fs::directory_options::skip_permission_denied, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (!it->is_regular_file(ec)) continue;
    const std::string r = rel(it->path(), root);
    const std::string ext = it->path().extension().string();
    if (ext == ".csv") inv.csv.push_back(r);
    if (ext == ".png") inv.png.push_back(r);
    if (ext == ".gif") inv.gif.push_back(r);
    if (ext == ".mp4") inv.mp4.push_back(r);
    if (ext == ".yaml") inv.yaml.push_back(r);
  }
  for (auto* v : {&inv.csv, &inv.png, &inv.gif, &inv.mp4, &inv.yaml})
    std::sort(v->begin(), v->end());
  return inv;
}

bool top_level(const std::string& r) { return r.find('/') == std::string::npos; }
bool has(const fs::path& dir, const std::string& file) { return fs::is_regular_file(dir / file); }

// ---------------------------------------------------------------------------------------
// Cells

std::optional<double> number_of(const std::string& s) {
  if (s.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size()) return std::nullopt;
  return v;
}

// A number as a reader wants it: integers whole, others to 4 significant digits (the CSV
// keeps every digit).
std::string shown(const std::string& field) {
  const auto v = number_of(field);
  if (!v) return field;
  // Integers as written: a 64-bit seed has more digits than a double keeps.
  if (field.find_first_not_of("-0123456789") == std::string::npos) return field;
  if (!std::isfinite(*v)) return std::isnan(*v) ? "nan" : field;
  if (*v == std::floor(*v) && std::fabs(*v) < 1e15) return fmt::format("{:.0f}", *v);
  if (std::fabs(*v) >= 1000) return fmt::format("{:.1f}", *v);
  return fmt::format("{:.4g}", *v);
}

bool is_nan_field(const std::string& s) {
  const auto v = number_of(s);
  return v && std::isnan(*v);
}

// One column of the shown table: a CSV column, or a value with its interval (mean [lo, hi])
// or its spread (mean ± std) folded into it.
struct ShownColumn {
  std::string name;
  size_t value;
  std::optional<size_t> lo, hi, spread;
};

std::optional<size_t> index_of(const std::vector<std::string>& header, const std::string& name) {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) return std::nullopt;
  return size_t(it - header.begin());
}

// The value column an interval [lo, hi] belongs to: X for X_lo / X_low (or X_mean), and for
// ci_lo the nearest column before it whose name says mean.
std::optional<size_t> interval_owner(const std::vector<std::string>& h, size_t lo,
                                     const std::string& prefix) {
  if (prefix == "ci") {
    for (size_t i = lo; i-- > 0;)
      if (h[i].find("mean") != std::string::npos) return i;
    return std::nullopt;
  }
  if (auto i = index_of(h, prefix)) return i;
  return index_of(h, prefix + "_mean");
}

std::vector<ShownColumn> shown_columns(const std::vector<std::string>& h) {
  std::vector<std::optional<size_t>> lo(h.size()), hi(h.size()), spread(h.size());
  std::vector<bool> folded(h.size(), false);
  for (size_t c = 0; c < h.size(); ++c) {
    for (const auto& [lo_suffix, hi_suffix] :
         {std::pair<std::string, std::string>{"_lo", "_hi"}, {"_low", "_high"}}) {
      if (!ends_with(h[c], lo_suffix)) continue;
      const std::string prefix = h[c].substr(0, h[c].size() - lo_suffix.size());
      const auto high = index_of(h, prefix + hi_suffix);
      const auto owner = interval_owner(h, c, prefix);
      if (!high || !owner || lo[*owner]) continue;
      lo[*owner] = c, hi[*owner] = *high;
      folded[c] = folded[*high] = true;
    }
    // X_mean_A with X_std_A (table.csv) or X_sd (payoff.csv): mean ± spread.
    const size_t m = h[c].find("mean");
    if (m == std::string::npos || folded[c]) continue;
    for (const char* word : {"std", "sd"}) {
      const auto s = index_of(h, h[c].substr(0, m) + word + h[c].substr(m + 4));
      if (s && !folded[*s] && !spread[c]) spread[c] = *s, folded[*s] = true;
    }
  }
  std::vector<ShownColumn> out;
  for (size_t c = 0; c < h.size(); ++c) {
    if (folded[c]) continue;
    out.push_back({h[c], c, lo[c], hi[c], spread[c]});
  }
  return out;
}

std::string header_text(const ShownColumn& col, const std::vector<std::string>& h) {
  std::string name = col.name;
  if (col.spread) name += " ± " + h[*col.spread];
  if (col.lo) name += " [" + h[*col.lo] + ", " + h[*col.hi] + "]";
  return name;
}

std::string cell_text(const ShownColumn& col, const std::vector<std::string>& row) {
  auto field = [&](size_t c) { return c < row.size() ? row[c] : std::string(); };
  std::string text = shown(field(col.value));
  if (col.spread && !is_nan_field(field(*col.spread))) text += " ± " + shown(field(*col.spread));
  if (col.lo && !(is_nan_field(field(*col.lo)) && is_nan_field(field(*col.hi))))
    text += " [" + shown(field(*col.lo)) + ", " + shown(field(*col.hi)) + "]";
  return text;
}

// ---------------------------------------------------------------------------------------
// Sections

struct Page {
  std::string body;
  size_t tables = 0, figures = 0;
  std::vector<std::pair<std::string, std::string>> sections;  // id, title: the contents line
  void section(const std::string& id, const std::string& title) {
    sections.emplace_back(id, title);
    body += fmt::format("<h2 id=\"{}\">{}</h2>\n", id, html_escape(title));
  }
};

size_t line_count(const fs::path& p) {
  std::string text;
  try {
    text = read_file(p.string());
  } catch (const Error&) {
    return 0;
  }
  size_t n = size_t(std::count(text.begin(), text.end(), '\n'));
  if (!text.empty() && text.back() != '\n') ++n;
  return n;
}

std::string link(const std::string& relative) {
  return fmt::format("<a href=\"{}\">{}</a>", html_escape(url(relative)), html_escape(relative));
}

using Rows = std::vector<std::vector<std::string>>;

std::string field_of(const std::vector<std::string>& row, size_t c) {
  return c < row.size() ? row[c] : std::string();
}

// table.csv's wide rows (ar_mean_<arm>, ar_std_<arm>, ...) as long ones (map, target, arm,
// metric, mean, std), so that Table 1 is drawn as a grid like the other tables.
void table1_long(std::vector<std::string>& header, Rows& rows) {
  Rows out;
  for (const auto& row : rows)
    for (size_t c = 2; c < header.size(); ++c) {
      const size_t m = header[c].find("_mean_");
      if (m == std::string::npos) continue;
      const std::string metric = header[c].substr(0, m), arm = header[c].substr(m + 6);
      const auto sd = index_of(header, metric + "_std_" + arm);
      out.push_back({field_of(row, 0), field_of(row, 1), arm, metric, field_of(row, c),
                     sd ? field_of(row, *sd) : "nan"});
    }
  header = {"map", "target", "arm", "metric", "mean", "std"};
  rows = std::move(out);
}

// "name = value" for every column (but `used`) that has one value in every row: the caption
// says it once instead of a column repeating it.
std::string constants(const std::vector<std::string>& header, const Rows& rows,
                      std::vector<bool>& used) {
  std::vector<std::string> parts;
  if (rows.size() < 2) return "";
  for (size_t c = 0; c < header.size(); ++c) {
    if (used[c]) continue;
    bool same = true;
    for (const auto& row : rows) same = same && field_of(row, c) == field_of(rows[0], c);
    if (same) parts.push_back(header[c] + " = " + shown(field_of(rows[0], c))), used[c] = true;
  }
  if (parts.empty()) return "";
  std::string text = "In every row: ";
  for (size_t i = 0; i < parts.size(); ++i) text += (i ? ", " : "") + parts[i];
  return "<p class=\"what\">" + html_escape(text) + ".</p>\n";
}

std::string key_of(const std::vector<std::string>& row, const std::vector<size_t>& cols,
                   const char* join) {
  std::string k;
  for (size_t i = 0; i < cols.size(); ++i) k += (i ? join : "") + field_of(row, cols[i]);
  return k;
}

std::string grid_html(const std::string& corner, const std::vector<std::string>& down,
                      const std::vector<std::string>& across,
                      const std::map<std::pair<std::string, std::string>, std::string>& cells) {
  std::string t = "<div class=\"scroll\"><table>\n<thead><tr><th>" + html_escape(corner) + "</th>";
  for (const auto& a : across) t += "<th>" + html_escape(a) + "</th>";
  t += "</tr></thead>\n<tbody>\n";
  for (const auto& d : down) {
    t += "<tr><th>" + html_escape(d) + "</th>";
    for (const auto& a : across) {
      const auto it = cells.find({d, a});
      t += "<td class=\"num\">" + (it == cells.end() ? std::string() : it->second) + "</td>";
    }
    t += "</tr>\n";
  }
  return t + "</tbody></table></div>\n";
}

// Keys of a pair of arms read as a difference, others as a path.
const char* join(const std::vector<std::string>& keys) {
  return !keys.empty() && keys[0] == "arm_a" ? " − " : " / ";
}

std::string split_title(const std::string& column, const std::string& value) {
  if (column == "metric" && value == "ar") return "AR (accumulated reward)";
  if (column == "metric" && value == "el") return "EL (episode length)";
  return column + ": " + value;
}

// The pivot's grids; false when the table lacks one of its columns (then drawn as it is).
bool add_pivot(Page& page, const std::vector<std::string>& header, const Rows& rows,
               const Pivot& p) {
  std::vector<size_t> down, across;
  std::vector<bool> used(header.size(), false);
  auto need = [&](const std::string& name) -> std::optional<size_t> {
    const auto c = index_of(header, name);
    if (c) used[*c] = true;
    return c;
  };
  for (const auto& r : p.rows) down.push_back(need(r).value_or(header.size()));
  for (const auto& c : p.columns) across.push_back(need(c).value_or(header.size()));
  const auto value = need(p.value);
  const auto split = p.split.empty() ? std::optional<size_t>() : need(p.split);
  const auto mark = p.mark.empty() ? std::optional<size_t>() : need(p.mark);
  const auto bad = [&](size_t c) { return c >= header.size(); };
  if (!value || std::any_of(down.begin(), down.end(), bad) ||
      std::any_of(across.begin(), across.end(), bad) || (!p.split.empty() && !split))
    return false;
  ShownColumn col{header[*value], *value, std::nullopt, std::nullopt, std::nullopt};
  for (const auto& sc : shown_columns(header))
    if (sc.value == *value) col = sc;
  for (auto c : {col.lo, col.hi, col.spread})
    if (c) used[*c] = true;
  std::vector<std::string> splits;
  for (const auto& row : rows) {
    const std::string s = split ? field_of(row, *split) : "";
    if (std::find(splits.begin(), splits.end(), s) == splits.end()) splits.push_back(s);
  }
  for (const auto& s : splits) {
    std::vector<std::string> ds, as;
    std::map<std::pair<std::string, std::string>, std::string> cells;
    for (const auto& row : rows) {
      if (split && field_of(row, *split) != s) continue;
      const std::string d = key_of(row, down, join(p.rows)),
                        a = key_of(row, across, join(p.columns));
      if (std::find(ds.begin(), ds.end(), d) == ds.end()) ds.push_back(d);
      if (std::find(as.begin(), as.end(), a) == as.end()) as.push_back(a);
      const bool bold = mark && field_of(row, *mark) == "1";
      const std::string text = html_escape(cell_text(col, row));
      cells[{d, a}] = bold ? "<b>" + text + "</b>" : text;
    }
    if (split) page.body += "<h4>" + html_escape(split_title(p.split, s)) + "</h4>\n";
    std::string corner =
        key_of(header, down, join(p.rows)) + " \\ " + key_of(header, across, join(p.columns));
    page.body += grid_html(corner, ds, as, cells);
  }
  page.body += constants(header, rows, used);
  return true;
}

void add_plain_table(Page& page, const std::vector<std::string>& header, Rows rows, bool tail) {
  std::string note;
  if (rows.size() > kMaxTableRows) {
    note = fmt::format("<p class=\"note\">Shown: the {} {} of {} rows.</p>\n",
                       tail ? "last" : "first", kMaxTableRows, rows.size());
    if (tail)
      rows.erase(rows.begin(), rows.end() - kMaxTableRows);
    else
      rows.resize(kMaxTableRows);
  }
  std::vector<bool> used(header.size(), false);
  const auto columns = shown_columns(header);
  for (const auto& col : columns)
    for (auto c : {col.lo, col.hi, col.spread})
      if (c) used[*c] = true;
  const std::string fixed = constants(header, rows, used);
  std::string t = "<div class=\"scroll\"><table>\n<thead><tr>";
  for (const auto& col : columns)
    if (!used[col.value]) t += "<th>" + html_escape(header_text(col, header)) + "</th>";
  t += "</tr></thead>\n<tbody>\n";
  for (const auto& row : rows) {
    t += "<tr>";
    for (const auto& col : columns) {
      if (used[col.value]) continue;
      const bool numeric = number_of(field_of(row, col.value)).has_value();
      t += fmt::format("<td{}>{}</td>", numeric ? " class=\"num\"" : "",
                       html_escape(cell_text(col, row)));
    }
    t += "</tr>\n";
  }
  t += "</tbody></table></div>\n";
  // A long table folded away, so that the tables after it stay in sight.
  if (rows.size() > kOpenTableRows)
    t = fmt::format("<details><summary>the table ({} rows)</summary>\n{}</details>\n", rows.size(),
                    t);
  page.body += t + fixed + note;
}

void add_table(Page& page, const fs::path& root, const TableSpec& spec) {
  Rows rows;
  try {
    rows = read_csv((root / spec.file).string());
  } catch (const std::exception& e) {
    page.body += fmt::format("<h3>{}</h3>\n<p class=\"note\">{} could not be read: {}</p>\n",
                             html_escape(spec.title), link(spec.file), html_escape(e.what()));
    return;
  }
  if (rows.empty()) return;
  std::vector<std::string> header = rows[0];
  rows.erase(rows.begin());
  ++page.tables;
  page.body +=
      fmt::format("<h3>{}</h3>\n<p class=\"what\">{}{}{} ({} row{})</p>\n", html_escape(spec.title),
                  html_escape(spec.what), spec.what.empty() ? "" : ": ", link(spec.file),
                  rows.size(), rows.size() == 1 ? "" : "s");
  if (rows.empty()) return;
  if (spec.file == "table.csv") table1_long(header, rows);
  if (spec.pivot && add_pivot(page, header, rows, *spec.pivot)) return;
  add_plain_table(page, header, std::move(rows), spec.tail);
}

void add_tables(Page& page, const fs::path& root, const Inventory& inv) {
  std::vector<std::string> top;
  for (const auto& c : inv.csv)
    if (top_level(c) && !kLinkedOnly.count(c)) top.push_back(c);
  if (top.empty()) return;
  page.section("tables", "Tables");
  page.body +=
      "<p class=\"what\">Intervals are shown as mean [lo, hi] (none with fewer than 2 "
      "samples); every number is rounded for reading, the CSV keeps all its digits.</p>\n";
  std::set<std::string> done;
  for (const auto& spec : kTables) {
    if (done.count(spec.file) || !has(root, spec.file)) continue;
    done.insert(spec.file);
    add_table(page, root, spec);
  }
  for (const auto& c : top)
    if (!done.count(c)) add_table(page, root, {c, c, "", std::nullopt});
}

std::string figure(const std::string& media, const std::string& caption) {
  return "<figure>" + media + "<figcaption>" + caption + "</figcaption></figure>\n";
}
std::string image(const std::string& relative) {
  return fmt::format("<img src=\"{}\" alt=\"{}\" loading=\"eager\">", html_escape(url(relative)),
                     html_escape(relative));
}
std::string video(const std::string& relative) {
  if (ends_with(relative, ".gif")) return image(relative);
  return fmt::format("<video controls preload=\"metadata\" src=\"{}\"></video>",
                     html_escape(url(relative)));
}

// The plots of the top folder; GIFs that are episode videos go under Videos.
void add_figures(Page& page, const Inventory& inv, const std::set<std::string>& videos) {
  std::vector<std::string> pictures;
  for (const auto* v : {&inv.png, &inv.gif})
    for (const auto& p : *v)
      if (top_level(p) && !videos.count(p)) pictures.push_back(p);
  if (pictures.empty()) return;
  page.section("figures", "Figures");
  std::string grid = "<div class=\"figures\">\n";
  for (size_t i = 0; i < std::min(pictures.size(), kMaxFigures); ++i)
    grid += figure(image(pictures[i]), link(pictures[i])), ++page.figures;
  page.body += grid + "</div>\n";
  if (pictures.size() > kMaxFigures)
    page.body +=
        fmt::format("<p class=\"note\">{} more pictures in this folder are not shown.</p>\n",
                    pictures.size() - kMaxFigures);
}

// Episode videos: videos.csv's rows with what each one shows, then every other MP4 and GIF
// under videos/ and every MP4 of the top folder.
std::set<std::string> add_videos(Page& page, const fs::path& root, const Inventory& inv) {
  std::vector<std::pair<std::string, std::string>> shown_videos;  // file, caption
  if (has(root, "videos.csv")) {
    try {
      CsvTable t((root / "videos.csv").string());
      const size_t file = t.column("file", "the report's videos");
      auto text = [&](size_t r, const char* col) {
        const auto c = std::find(t.header().begin(), t.header().end(), col);
        return c == t.header().end() ? std::string() : t.field(r, size_t(c - t.header().begin()));
      };
      for (size_t r = 1; r < t.size(); ++r)
        shown_videos.emplace_back(
            t.field(r, file),
            fmt::format("{} ({}), {} vs {}: {}, episode {}, AR {}, EL {}", text(r, "scenario"),
                        text(r, "map_kind"), text(r, "tracker"), text(r, "target"), text(r, "rank"),
                        text(r, "episode"), shown(text(r, "ar")), text(r, "el")));
    } catch (const Error& e) {
      page.body += "<p class=\"note\">" + html_escape(e.what()) + "</p>\n";
    }
  }
  for (const auto* v : {&inv.mp4, &inv.gif})
    for (const auto& p : *v) {
      const bool listed = std::any_of(shown_videos.begin(), shown_videos.end(),
                                      [&](const auto& sv) { return sv.first == p; });
      if (!listed && (p.rfind("videos/", 0) == 0 || (top_level(p) && ends_with(p, ".mp4"))))
        shown_videos.emplace_back(p, "");
    }
  std::set<std::string> files;
  if (shown_videos.empty()) return files;
  page.section("videos", "Videos");
  std::string grid = "<div class=\"figures\">\n";
  for (const auto& [file, caption] : shown_videos) {
    files.insert(file);
    grid +=
        figure(video(file), link(file) + (caption.empty() ? "" : "<br>" + html_escape(caption)));
  }
  page.body += grid + "</div>\n";
  return files;
}

// The configurations: the folder's own first (the first one open), then every trial's, then
// the other YAML files, grouped when there are many.
void add_configs(Page& page, const fs::path& root, const Inventory& inv) {
  std::vector<std::string> own, trials, scenarios, other;
  for (const auto& y : inv.yaml) {
    const std::string name = fs::path(y).filename().string();
    const bool under_cells = y.rfind("cells/", 0) == 0 || y.rfind("settings/", 0) == 0;
    if (top_level(y) && (name == "command.yaml" || name == "resolved.yaml"))
      own.push_back(y);
    else if (top_level(y) && name.rfind("resolved-", 0) == 0)
      scenarios.push_back(y);
    else if (!under_cells && name == "resolved.yaml")
      trials.push_back(y);
    else if (!under_cells && (top_level(y) || name != "command.yaml"))
      other.push_back(y);
  }
  if (own.size() + trials.size() + scenarios.size() + other.size() == 0) return;
  page.section("config", "Configuration");
  bool first = true;
  auto one = [&](const std::string& y) {
    std::string text = read_file((root / y).string());
    std::string cut;
    if (text.size() > kMaxConfigBytes)
      text.resize(kMaxConfigBytes), cut = "\n... (cut here: the whole file is " + y + ")";
    std::string out = fmt::format("<details{}><summary>{}</summary>\n<pre>{}</pre></details>\n",
                                  first ? " open" : "", link(y), html_escape(text + cut));
    first = false;
    return out;
  };
  auto group = [&](const std::vector<std::string>& files, const std::string& what) {
    if (files.empty()) return;
    if (files.size() <= 3) {
      for (const auto& y : files) page.body += one(y);
      return;
    }
    const bool open_first = first;
    std::string inner;
    for (const auto& y : files) inner += one(y);
    page.body +=
        fmt::format("<details class=\"group\"{}><summary>{} ({})</summary>\n{}</details>\n",
                    open_first ? " open" : "", html_escape(what), files.size(), inner);
  };
  for (const auto& y : own) page.body += one(y);
  group(trials, "every trial's resolved configuration");
  group(scenarios, "every evaluated scenario, resolved");
  group(other, "other configuration files");
}

void add_csv_links(Page& page, const fs::path& root, const Inventory& inv) {
  if (inv.csv.empty()) return;
  page.section("files", "Every CSV file");
  std::string top, below;
  size_t n_below = 0;
  for (const auto& c : inv.csv) {
    const size_t lines = line_count(root / c), rows = lines > 0 ? lines - 1 : 0;
    const std::string item = fmt::format("<li>{} <span class=\"note\">({} row{})</span></li>\n",
                                         link(c), rows, rows == 1 ? "" : "s");
    if (top_level(c))
      top += item;
    else
      below += item, ++n_below;
  }
  page.body += "<ul class=\"files\">\n" + top + "</ul>\n";
  if (n_below > 0)
    page.body += fmt::format(
        "<details><summary>{} more in subfolders</summary>\n<ul "
        "class=\"files\">\n{}</ul></details>\n",
        n_below, below);
}

constexpr const char* kStyle = R"(
body { font: 15px/1.45 system-ui, -apple-system, "Segoe UI", Roboto, "DejaVu Sans", sans-serif;
       color: #1d232b; background: #fff; margin: 0; }
main { max-width: 1500px; margin: 0 auto; padding: 18px 28px 48px; }
h1 { font-size: 26px; margin: 8px 0 2px; }
h2 { font-size: 20px; margin: 34px 0 8px; padding-bottom: 4px; border-bottom: 2px solid #d8dee6; }
h3 { font-size: 16px; margin: 26px 0 2px; }
h4 { font-size: 14px; margin: 12px 0 2px; color: #3a4350; }
p.lead { color: #4a5563; margin: 2px 0 10px; }
p.what, .note { color: #5b6572; margin: 2px 0 6px; font-size: 13.5px; }
nav { font-size: 14px; margin: 6px 0 4px; }
nav a { margin-right: 16px; }
a { color: #1f5fbf; text-decoration: none; }
a:hover { text-decoration: underline; }
.scroll { overflow-x: auto; max-width: 100%; }
table { border-collapse: collapse; font-size: 13.5px; margin: 4px 0 8px; }
th, td { border: 1px solid #d8dee6; padding: 3px 9px; text-align: left; white-space: nowrap; }
thead th { background: #eef2f7; position: sticky; top: 0; }
tbody th { background: #f6f8fa; font-weight: 600; }
tbody tr:nth-child(even) td { background: #f8fafc; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
.figures { display: grid; grid-template-columns: repeat(auto-fill, minmax(520px, 1fr)); gap: 18px; }
figure { margin: 0; }
figure img, figure video { width: 100%; height: auto; border: 1px solid #d8dee6; background: #fafafa; }
figcaption { font-size: 13px; color: #4a5563; margin-top: 3px; }
details { margin: 4px 0; }
details.group > details { margin-left: 18px; }
summary { cursor: pointer; }
pre { background: #f6f8fa; border: 1px solid #d8dee6; padding: 8px 10px; font-size: 12.5px;
      max-height: 480px; overflow: auto; }
ul.files { columns: 2; font-size: 13.5px; margin: 4px 0; }
code { font-size: 13px; }
)";

}  // namespace

std::string html_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

ResultKind detect_result_kind(const std::string& dir) {
  const fs::path d(dir);
  if (has(d, "table.csv") || has(d, "arms.csv") || has(d, "evaluation.csv"))
    return ResultKind::kExperiment;
  if (has(d, "psro.csv")) return ResultKind::kPsro;
  if (has(d, "exploit.csv") || has(d, "best_responses.csv")) return ResultKind::kExploit;
  if (has(d, "nash_over_time.csv") || has(d, "cycling.csv")) return ResultKind::kPopulation;
  if (has(d, "payoff.csv") || has(d, "crossplay.csv")) return ResultKind::kCrossplay;
  if (has(d, "nash.csv") || has(d, "value.csv")) return ResultKind::kNash;
  if (has(d, "metrics.csv")) return ResultKind::kTraining;
  if (has(d, "eval.csv") || has(d, "summary.csv")) return ResultKind::kEval;
  if (has(d, "steps.csv")) return ResultKind::kTrace;
  return ResultKind::kOther;
}

std::string result_kind_name(ResultKind kind) {
  switch (kind) {
    case ResultKind::kExperiment:
      return "experiment";
    case ResultKind::kPsro:
      return "PSRO run";
    case ResultKind::kExploit:
      return "exploitability run";
    case ResultKind::kPopulation:
      return "population analysis";
    case ResultKind::kCrossplay:
      return "cross-play";
    case ResultKind::kNash:
      return "Nash equilibrium";
    case ResultKind::kTraining:
      return "training run";
    case ResultKind::kEval:
      return "evaluation";
    case ResultKind::kTrace:
      return "trace";
    case ResultKind::kOther:
      break;
  }
  return "result directory";
}

std::string html_report(const std::string& dir) {
  const fs::path root = fs::path(dir).lexically_normal();
  std::error_code ec;
  if (!fs::is_directory(root, ec))
    throw Error(fmt::format("{}: not a directory (a report is of a result directory)", dir));
  const Inventory inv = take_inventory(root);
  const std::string kind = result_kind_name(detect_result_kind(root.string()));
  std::string name = fs::absolute(root, ec).lexically_normal().filename().string();
  if (name.empty()) name = root.string();

  // Plots first: with Table 1 they are the page's first screen.
  Page page, tables, media;
  const std::set<std::string> videos = add_videos(media, root, inv);
  add_figures(page, inv, videos);
  add_tables(tables, root, inv);
  for (Page* part : {&tables, &media}) {
    page.body += part->body;
    page.sections.insert(page.sections.end(), part->sections.begin(), part->sections.end());
  }
  page.tables = tables.tables;
  add_configs(page, root, inv);
  add_csv_links(page, root, inv);

  std::string nav;
  for (const auto& [id, title] : page.sections)
    nav += fmt::format("<a href=\"#{}\">{}</a>", id, html_escape(title));
  return fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
      "<title>advat {0}: {1}</title>\n<style>{2}</style>\n</head>\n<body>\n<main>\n"
      "<h1>advat {0}: {1}</h1>\n<p class=\"lead\">{3} table{4}, {5} figure{6}, {7} video{8}, {9} "
      "CSV file{10}. Every link is relative to this folder, so it can be moved whole.</p>\n"
      "<nav>{11}</nav>\n{12}</main>\n</body>\n</html>\n",
      html_escape(kind), html_escape(name), kStyle, page.tables, page.tables == 1 ? "" : "s",
      page.figures, page.figures == 1 ? "" : "s", videos.size(), videos.size() == 1 ? "" : "s",
      inv.csv.size(), inv.csv.size() == 1 ? "" : "s", nav, page.body);
}

std::string write_html_report(const std::string& dir) {
  const std::string path = (fs::path(dir) / kPageName).string();
  write_file_atomic(path, html_report(dir));
  return path;
}

}  // namespace advat::lab
