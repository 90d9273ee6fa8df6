#include "sweep.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <thread>

#include "advat/csv.h"
#include "advat/error.h"
#include "advat/evaluate.h"
#include "advat/learner.h"
#include "commands.h"
#include "mpi_session.h"

extern char** environ;

namespace advat::cli {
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
  if (root["seeds"].IsDefined()) s.seeds = parse_seeds(doc, root["seeds"]);
  const YAML::Node g = root["grid"];
  if (!g.IsDefined()) return s;
  if (!g.IsMap() || g.size() == 0)
    throw Error(doc.where(g, "grid") + "grid must map override keys to lists of values");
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
  const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
  const char* count = std::getenv("SLURM_ARRAY_TASK_COUNT");
  if (!id || !count) return {};
  const char* min = std::getenv("SLURM_ARRAY_TASK_MIN");
  const int k = std::atoi(id) - (min ? std::atoi(min) : 0), n = std::atoi(count);
  if (n < 1 || k < 0 || k >= n)
    throw Error(fmt::format(
        "Slurm array task {} of {} (SLURM_ARRAY_TASK_MIN {}): expected a contiguous array "
        "such as --array=0-{}",
        id, count, min ? min : "unset", n - 1));
  return {k, n, "Slurm array"};
}

std::vector<const Trial*> owned_trials(const std::vector<Trial>& trials, const Share& share) {
  std::vector<const Trial*> mine;
  for (size_t i = 0; i < trials.size(); ++i)
    if (int(i % size_t(share.count)) == share.index) mine.push_back(&trials[i]);
  return mine;
}

namespace {

using Clock = std::chrono::steady_clock;
std::atomic<int> g_signal{0};

extern "C" void on_pool_signal(int sig) {
  g_signal.store(sig);
  request_training_stop();
}

// The pool's own handlers remember which signal came, so that it can pass the other one on:
// a child that already got a Ctrl-C from the terminal (same process group) must not get a
// second SIGINT, which would kill it before its checkpoint.
void install_pool_signals() { on_first_stop_signal(on_pool_signal); }

struct Child {
  const Trial* trial;
  pid_t pid;
  Clock::time_point start;
  bool signalled = false;
};

std::string minutes(double seconds) {
  if (!(seconds >= 0)) return "?";
  const long s = long(seconds + 0.5);
  return s >= 3600 ? fmt::format("{}h{:02}m", s / 3600, s / 60 % 60)
                   : fmt::format("{}m{:02}s", s / 60, s % 60);
}

std::vector<std::string> child_args(const Trial& t, const PoolOptions& o,
                                    std::optional<double> minutes_left) {
  std::vector<std::string> a = {"advat"};
  for (const auto& p : o.plugins) a.insert(a.end(), {"--plugin", p});
  a.push_back("train");
  if (fs::exists(fs::path(t.dir) / "last.ckpt")) {
    a.insert(a.end(), {"--resume", t.dir});  // an interrupted trial continues
  } else {
    a.push_back(fs::absolute(t.config).lexically_normal().string());
    a.insert(a.end(), t.overrides.begin(), t.overrides.end());
    a.insert(a.end(), {"--out", t.dir});
  }
  if (o.workers > 0) a.insert(a.end(), {"--workers", std::to_string(o.workers)});
  if (o.budget > 0) a.insert(a.end(), {"--budget", std::to_string(o.budget)});
  if (minutes_left) a.insert(a.end(), {"--time-limit", fmt::format("{:.4f}", *minutes_left)});
  return a;
}

pid_t spawn_trial(const Trial& t, const PoolOptions& o, std::optional<double> minutes_left) {
  make_dirs(t.dir);
  const std::string log = (fs::path(t.dir) / "train.log").string();
  const auto args = child_args(t, o, minutes_left);
  {
    std::FILE* f = std::fopen(log.c_str(), "a");
    if (!f) throw Error(log + ": cannot write");
    std::fprintf(f, "$ %s\n", fmt::format("{}", fmt::join(args, " ")).c_str());
    std::fclose(f);
  }
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  std::vector<char*> argv;
  for (const auto& s : args) argv.push_back(const_cast<char*>(s.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, "/proc/self/exe", &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw Error(fmt::format("cannot start a training process: {}", std::strerror(rc)));
  return pid;
}

// The last non-empty line of a log, for a failure message.
std::string last_line(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "r");
  if (!f) return "";
  std::string line, last;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, f)) {
    line = buf;
    while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
    const size_t cr = line.rfind('\r');  // progress lines redraw with \r
    if (cr != std::string::npos) line = line.substr(cr + 1);
    if (!line.empty()) last = line;
  }
  std::fclose(f);
  return last;
}

class Progress {
 public:
  Progress(size_t total, size_t already, int jobs)
      : total_(total), done_(already), jobs_(jobs), tty_(::isatty(1)), start_(Clock::now()) {}
  void finished(double seconds) {
    ++done_, ++finished_here_;
    seconds_here_ += seconds;
  }
  void failed() { ++failed_; }
  void show(size_t running) {
    const size_t left = total_ - done_ - failed_ - running;
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    // Mean trial time of this sitting x trials still to finish / trials at once.
    const double eta = finished_here_ ? seconds_here_ / double(finished_here_) *
                                            double(left + running) / double(jobs_)
                                      : -1;
    std::string line =
        fmt::format("trials: {} done, {} running, {} left{} | elapsed {} | ETA {}", done_, running,
                    left, failed_ ? fmt::format(", {} failed", failed_) : "", minutes(elapsed),
                    eta >= 0 ? minutes(eta) : "after the first trial");
    // Without a terminal, a line only when a count changes (logs stay short).
    const std::string counts = fmt::format("{} {} {} {}", done_, running, left, failed_);
    if (counts == last_ && !tty_) return;
    last_ = counts;
    if (tty_)
      fmt::print("\r{:<100}", line);
    else
      fmt::print("{}\n", line);
    std::fflush(stdout);
  }
  void note(const std::string& s) {
    if (tty_)
      fmt::print("\r{:<100}\n", s);
    else
      fmt::print("{}\n", s);
    std::fflush(stdout);
  }
  void end() {
    if (tty_) fmt::print("\n");
  }

 private:
  size_t total_, done_, finished_here_ = 0, failed_ = 0;
  int jobs_;
  bool tty_;
  Clock::time_point start_;
  double seconds_here_ = 0;
  std::string last_;
};

}  // namespace

PoolResult run_trials(const std::vector<const Trial*>& trials, const PoolOptions& o) {
  const double time_limit_minutes = o.time_limit_minutes;
  PoolResult result;
  std::vector<const Trial*> todo;
  for (const Trial* t : trials)
    if (!trial_done(*t)) todo.push_back(t);
  const int jobs = std::max(1, o.jobs);
  Progress progress(trials.size(), trials.size() - todo.size(), jobs);
  if (todo.empty()) return result;
  if (jobs > 1 && o.workers == 0)
    fmt::print(
        "note: --jobs {} without --workers: every trial runs its config's learner.workers "
        "threads\n",
        jobs);
  install_pool_signals();
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(60 * time_limit_minutes));
  std::vector<Child> running;
  size_t next = 0;
  bool forwarded = false;
  while (next < todo.size() || !running.empty()) {
    const bool stop = training_stop_requested();
    if (stop && running.empty()) break;
    while (!stop && next < todo.size() && int(running.size()) < jobs) {
      std::optional<double> left;
      if (time_limit_minutes > 0)
        left = std::chrono::duration<double>(deadline - Clock::now()).count() / 60;
      const Trial* t = todo[next++];
      running.push_back({t, spawn_trial(*t, o, left), Clock::now()});
    }
    if (stop && !forwarded) {
      // Passed on as the other signal, so that a child never sees the same one twice.
      const int sig = g_signal.load() == SIGTERM ? SIGINT : SIGTERM;
      for (auto& c : running) ::kill(c.pid, sig);
      forwarded = true;
    }
    progress.show(running.size());
    for (size_t i = 0; i < running.size();) {
      int status = 0;
      const pid_t r = ::waitpid(running[i].pid, &status, WNOHANG);
      if (r == 0) {
        ++i;
        continue;
      }
      const Child c = running[i];
      running.erase(running.begin() + long(i));
      const double secs = std::chrono::duration<double>(Clock::now() - c.start).count();
      const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      const std::string log = (fs::path(c.trial->dir) / "train.log").string();
      if (code == 0) {
        write_file_atomic((fs::path(c.trial->dir) / "done").string(), "trained\n");
        progress.finished(secs);
        progress.note(fmt::format("trial {} done in {}", c.trial->name, minutes(secs)));
      } else if (code == 4 || code == 130 || (code == -1 && stop)) {
        result.stopped = true;
        progress.note(fmt::format("trial {} stopped, resumable ({})", c.trial->name, log));
      } else {
        result.failed.push_back(c.trial->name);
        progress.failed();
        progress.note(fmt::format("trial {} FAILED (exit {}): {} [{}]", c.trial->name, code,
                                  last_line(log), log));
      }
    }
    if (!running.empty() || next < todo.size())
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  progress.show(0);
  progress.end();
  if (training_stop_requested()) result.stopped = true;
  return result;
}

bool train_share(const std::vector<Trial>& trials, const PoolOptions& pool, const ShareOptions& o) {
  std::optional<MpiSession> mpi;
  Share share = share_from_environment(o.shard);
  if (share.source.empty() && MpiSession::launched_by_mpirun()) {
    mpi.emplace();
    share = {mpi->rank(), mpi->size(), "MPI"};
  }
  PoolResult trained;
  if (!o.merge) {
    const auto mine = owned_trials(trials, share);
    if (!share.source.empty())
      fmt::print("{}: share {} of {}, {} of {} trials\n", share.source, share.index + 1,
                 share.count, mine.size(), trials.size());
    std::fflush(stdout);
    trained = run_trials(mine, pool);
  }
  if (mpi) mpi->wait_for_all();  // every rank's trials end before rank 0 reads them
  if (trained.stopped)
    throw TrainingStopped(
        "sweep stopped; every finished trial is kept, rerun the same command to continue", 0);
  if (!trained.failed.empty())
    throw Error(fmt::format("{} trial(s) failed: {} (see their train.log)", trained.failed.size(),
                            fmt::join(trained.failed, ", ")));
  if (mpi && mpi->rank() != 0) return false;
  const bool sharded = share.source == "--shard" || share.source == "Slurm array";
  std::vector<std::string> missing;
  for (const auto& t : trials)
    if (!trial_done(t)) missing.push_back(t.name);
  if (sharded && !o.merge) {
    fmt::print(
        "this share is trained; {} trial(s) of the sweep are not done yet. When all are, "
        "write the tables with: {} --merge\n",
        missing.size(), o.command);
    return false;
  }
  if (!missing.empty()) {
    const size_t n = missing.size();
    if (n > 8) missing.resize(8), missing.push_back("...");
    throw Error(fmt::format("{} trial(s) not trained yet: {}; run without --merge to train them", n,
                            fmt::join(missing, ", ")));
  }
  return true;
}

}  // namespace advat::cli
