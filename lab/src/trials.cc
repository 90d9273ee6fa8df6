#include "advat/lab/trials.h"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>

#include "advat/csv.h"
#include "advat/error.h"
#include "advat/evaluate.h"
#include "advat/learner.h"

namespace advat::lab {
namespace fs = std::filesystem;
namespace {

std::string scalar_text(const ConfigDoc& doc, const YAML::Node& n, const std::string& path) {
  if (!n.IsScalar()) throw Error(doc.where(n, path) + path + " must be a scalar value");
  return n.Scalar();
}

std::vector<uint64_t> parse_seeds(const ConfigDoc& doc, const YAML::Node& n) {
  auto as_seed = [&](const YAML::Node& x, const std::string& path, int64_t min) {
    int64_t v = 0;
    const std::string text = scalar_text(doc, x, path);
    size_t used = 0;
    try {
      v = std::stoll(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != text.size() || used == 0 || v < min)
      throw Error(fmt::format("{}{} must be an integer >= {}, got '{}'", doc.where(x, path), path,
                              min, text));
    return v;
  };
  std::vector<uint64_t> seeds;
  if (n.IsScalar()) {
    const int64_t count = as_seed(n, "seeds", 1);
    if (count > 100000) throw Error(doc.where(n, "seeds") + "seeds: at most 100000");
    for (int64_t s = 1; s <= count; ++s) seeds.push_back(uint64_t(s));
    return seeds;
  }
  if (!n.IsSequence() || n.size() == 0)
    throw Error(doc.where(n, "seeds") + "seeds must be a count (seeds: 5) or a list of seeds");
  std::set<uint64_t> seen;
  for (size_t i = 0; i < n.size(); ++i) {
    const std::string path = fmt::format("seeds[{}]", i);
    const uint64_t s = uint64_t(as_seed(n[i], path, 0));
    if (!seen.insert(s).second)
      throw Error(fmt::format("{}seed {} is listed twice", doc.where(n[i], path), s));
    seeds.push_back(s);
  }
  return seeds;
}

// Keeps a name usable as one directory level.
std::string dir_name(std::string s) {
  for (char& c : s)
    if (c == '/' || c == '\\' || c == ' ' || c == '\0') c = '_';
  return s;
}

}  // namespace

SweepSpec parse_sweep(const ConfigDoc& doc, const YAML::Node& root) {
  SweepSpec s;
  // A scalar root would make root["seeds"] throw YAML::BadSubscript (config_fuzz).
  if (!root.IsMap()) throw Error(doc.where(root, "") + "an experiment config must be a map");
  if (root["seeds"].IsDefined()) s.seeds = parse_seeds(doc, root["seeds"]);
  const YAML::Node g = root["grid"];
  if (!g.IsDefined()) return s;
  if (!g.IsMap() || g.size() == 0)
    throw Error(doc.where(g, "grid") + "grid must map override keys to lists of values");
  check_unique_keys(doc, g, "grid", "grid");
  for (const auto& kv : g) {
    SweepSpec::Axis a;
    a.key = kv.first.Scalar();
    const std::string path = "grid." + a.key;
    if (a.key.find('.') == std::string::npos || a.key.find('=') != std::string::npos)
      throw Error(fmt::format("{}grid key '{}' must be an override path like reward.mu",
                              doc.where(kv.first, path), a.key));
    if (a.key == "learner.seed" && !s.seeds.empty())
      throw Error(doc.where(kv.first, path) + "learner.seed is set by seeds:, not by grid:");
    if (!kv.second.IsSequence() || kv.second.size() == 0)
      throw Error(doc.where(kv.second, path) + path + " must be a non-empty list of values");
    for (size_t i = 0; i < kv.second.size(); ++i)
      a.values.push_back(scalar_text(doc, kv.second[i], fmt::format("{}[{}]", path, i)));
    s.grid.push_back(a);
  }
  return s;
}

std::vector<Trial> expand_trials(const std::vector<RunSpec>& runs, const SweepSpec& sweep,
                                 const std::string& out_dir) {
  // Grid points: an odometer over the axes, the last axis fastest.
  std::vector<std::vector<std::string>> points = {{}};
  for (const auto& axis : sweep.grid) {
    std::vector<std::vector<std::string>> next;
    for (const auto& p : points)
      for (const auto& v : axis.values) {
        next.push_back(p);
        next.back().push_back(axis.key + "=" + v);
      }
    points = std::move(next);
  }
  std::vector<Trial> trials;
  for (size_t ri = 0; ri < runs.size(); ++ri)
    for (const auto& point : points) {
      Trial base;
      base.run_index = ri;
      base.run = runs[ri].name;
      base.config = runs[ri].config;
      base.arm = runs[ri].name;
      if (!point.empty()) base.arm += fmt::format("@{}", fmt::join(point, ","));
      base.overrides = runs[ri].overrides;
      base.overrides.insert(base.overrides.end(), point.begin(), point.end());
      if (sweep.seeds.empty()) {
        base.name = dir_name(base.arm);
        trials.push_back(base);
        continue;
      }
      for (uint64_t s : sweep.seeds) {
        Trial t = base;
        t.seed = s;
        t.name = fmt::format("{}/seed{}", dir_name(t.arm), s);
        t.overrides.push_back(fmt::format("learner.seed={}", s));
        trials.push_back(t);
      }
    }
  for (auto& t : trials) t.dir = (fs::path(out_dir) / t.name).string();
  return trials;
}

std::vector<std::string> arm_names(const std::vector<Trial>& trials) {
  std::vector<std::string> arms;
  for (const auto& t : trials)
    if (std::find(arms.begin(), arms.end(), t.arm) == arms.end()) arms.push_back(t.arm);
  return arms;
}

const Trial& sibling_trial(const std::vector<Trial>& trials, const Trial& t, size_t run_index) {
  // The grid point is the part of the arm name after the run's name.
  const std::string point =
      t.arm.substr(t.arm.find('@') == std::string::npos ? t.arm.size() : t.arm.find('@'));
  for (const auto& o : trials) {
    const std::string op =
        o.arm.substr(o.arm.find('@') == std::string::npos ? o.arm.size() : o.arm.find('@'));
    if (o.run_index == run_index && op == point && o.seed == t.seed) return o;
  }
  throw Error(fmt::format("no trial of run #{} matches trial {}", run_index, t.name));
}

CommandOverrides split_command_overrides(const std::vector<std::string>& overrides,
                                         const std::vector<std::string>& config_keys) {
  CommandOverrides out;
  for (const auto& o : overrides) {
    const std::string key = o.substr(0, std::min(o.find('.'), o.find('=')));
    const bool own = std::find(config_keys.begin(), config_keys.end(), key) != config_keys.end();
    (own ? out.config : out.training).push_back(o);
  }
  return out;
}

void add_training_overrides(std::vector<RunSpec>& runs, const std::vector<std::string>& training,
                            std::ostream& log) {
  for (const auto& o : training) {
    std::vector<std::string> takers, refusals;
    std::vector<bool> accepts(runs.size());
    for (size_t i = 0; i < runs.size(); ++i) {
      std::vector<std::string> ov = runs[i].overrides;
      ov.push_back(o);
      try {
        load_train_config(runs[i].config, ov);
        accepts[i] = true;
        takers.push_back(runs[i].name);
      } catch (const Error& e) {
        refusals.push_back(fmt::format("{}: {}", runs[i].name, e.what()));
      }
    }
    if (takers.empty()) {
      const std::string why = refusals.empty() ? "there are no runs" : refusals.front();
      throw Error(fmt::format("command line '{}': no run accepts it ({})", o, why));
    }
    for (size_t i = 0; i < runs.size(); ++i)
      if (accepts[i]) runs[i].overrides.push_back(o);
    if (!refusals.empty())
      fmt::print(log, "note: '{}' applies to {} only; not to {}\n", o, fmt::join(takers, ", "),
                 fmt::join(refusals, "; "));
  }
}

void check_trials(const std::vector<Trial>& trials) {
  for (const auto& t : trials) {
    try {
      load_train_config(t.config, t.overrides);
    } catch (const Error& e) {
      throw Error(fmt::format("trial {}: {}", t.name, e.what()));
    }
  }
}

bool trial_done(const Trial& t) {
  return fs::exists(fs::path(t.dir) / "done") && fs::exists(fs::path(t.dir) / "best.ckpt");
}

Share parse_shard(const std::string& text) {
  const size_t slash = text.find('/');
  int k = 0, n = 0;
  bool ok = slash != std::string::npos;
  if (ok) {
    try {
      size_t a = 0, b = 0;
      k = std::stoi(text.substr(0, slash), &a);
      n = std::stoi(text.substr(slash + 1), &b);
      ok = a == slash && b == text.size() - slash - 1;
    } catch (const std::exception&) {
      ok = false;
    }
  }
  if (!ok || n < 1 || k < 1 || k > n)
    throw Error(fmt::format("--shard '{}': expected K/N with 1 <= K <= N, e.g. --shard 2/4", text));
  return {k - 1, n, "--shard"};
}

Share share_from_environment(const std::string& shard_flag) {
  if (!shard_flag.empty()) return parse_shard(shard_flag);
  return slurm_share(std::getenv("SLURM_ARRAY_TASK_ID"), std::getenv("SLURM_ARRAY_TASK_COUNT"),
                     std::getenv("SLURM_ARRAY_TASK_MIN"));
}

Share slurm_share(const char* id, const char* count, const char* min) {
  if (!id || !count) return {};
  const int k = std::atoi(id) - (min ? std::atoi(min) : 0), n = std::atoi(count);
  if (n < 1 || k < 0 || k >= n)
    throw Error(fmt::format(
        "Slurm array task {} of {} (SLURM_ARRAY_TASK_MIN {}): expected a contiguous array "
        "such as --array=0-{}",
        id, count, min ? min : "unset", n - 1));
  return {k, n, "Slurm array"};
}

Share mpi_share(int rank, int size) { return {rank, size, "MPI"}; }

std::vector<const Trial*> owned_trials(const std::vector<Trial>& trials, const Share& share) {
  std::vector<const Trial*> mine;
  for (size_t i = 0; i < trials.size(); ++i)
    if (int(i % size_t(share.count)) == share.index) mine.push_back(&trials[i]);
  return mine;
}

}  // namespace advat::lab
