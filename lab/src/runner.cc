#include "advat/lab/runner.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <fmt/ostream.h>
#include <fmt/ranges.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <map>
#include <thread>

#include "advat/csv.h"
#include "advat/error.h"
#include "advat/evaluate.h"
#include "advat/lab/claim.h"
#include "advat/learner.h"

extern char** environ;

namespace advat::lab {
namespace fs = std::filesystem;

void on_first_stop_signal(void (*handler)(int)) {
  struct sigaction sa = {};
  sa.sa_handler = handler;
  sa.sa_flags = SA_RESETHAND;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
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
  int id;
  Clock::time_point start;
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

class ChildProcessRunner : public TrialRunner {
 public:
  explicit ChildProcessRunner(PoolOptions o) : o_(std::move(o)) {}
  ~ChildProcessRunner() override {
    for (const auto& [id, fd] : error_fds_) ::close(fd);
  }
  std::string log_path(const Trial& t) const override {
    return (fs::path(t.dir) / "train.log").string();
  }
  int start(const Trial& t, std::optional<double> minutes_left) override;
  std::optional<int> poll(int id) override {
    int status = 0;
    if (::waitpid(pid_t(id), &status, WNOHANG) == 0) return std::nullopt;
    collect_error(id);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  void stop(int id, int signal) override { ::kill(pid_t(id), signal); }
  std::string error_line(int id) override {
    const auto it = errors_.find(id);
    if (it == errors_.end()) return "";
    std::string line = std::move(it->second);
    errors_.erase(it);
    return line;
  }

 private:
  // What the ended child wrote to its error pipe (non-blocking: a process it started may
  // still hold the other end).
  void collect_error(int id) {
    const auto it = error_fds_.find(id);
    if (it == error_fds_.end()) return;
    std::string text;
    char buf[4096];
    ssize_t n;
    while ((n = ::read(it->second, buf, sizeof buf)) > 0) text.append(buf, size_t(n));
    ::close(it->second);
    error_fds_.erase(it);
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    const size_t nl = text.rfind('\n');
    if (nl != std::string::npos) text = text.substr(nl + 1);
    if (text.rfind("error: ", 0) == 0) text = text.substr(7);  // the parent says it once
    if (!text.empty()) errors_[id] = text;
  }

  PoolOptions o_;
  std::map<int, int> error_fds_;  // pid -> read end of its error pipe
  std::map<int, std::string> errors_;
};

int ChildProcessRunner::start(const Trial& t, std::optional<double> minutes_left) {
  const PoolOptions& o = o_;
  make_dirs(t.dir);
  const std::string log = log_path(t);
  const auto args = child_args(t, o, minutes_left);
  {
    std::FILE* f = std::fopen(log.c_str(), "a");
    if (!f) throw Error(fmt::format("{}: cannot write: {}", log, std::strerror(errno)));
    const bool written =
        std::fprintf(f, "$ %s\n", fmt::format("{}", fmt::join(args, " ")).c_str()) > 0;
    const int err = errno;
    if (std::fclose(f) != 0 || !written)
      throw Error(fmt::format("{}: write failed: {}", log, std::strerror(written ? errno : err)));
  }
  std::vector<char*> argv;
  for (const auto& s : args) argv.push_back(const_cast<char*>(s.c_str()));
  argv.push_back(nullptr);
  // The trial's lock (run_trials claimed it) goes to the child, which works in the trial as
  // its owner: the lock stays held until both are gone.
  const int claim_fd = held_claim_fd(t.dir);
  std::vector<std::string> env_text;
  for (char** e = environ; *e; ++e)
    if (std::strncmp(*e, kInheritedClaimVariable, std::strlen(kInheritedClaimVariable)) != 0 ||
        (*e)[std::strlen(kInheritedClaimVariable)] != '=')
      env_text.push_back(*e);
  if (claim_fd >= 0) env_text.push_back(fmt::format("{}={}", kInheritedClaimVariable, claim_fd));
  int error_pipe[2];
  if (::pipe2(error_pipe, O_CLOEXEC) != 0)
    throw Error(fmt::format("cannot start a training process: {}", std::strerror(errno)));
  ::fcntl(error_pipe[0], F_SETFL, O_NONBLOCK);
  env_text.erase(std::remove_if(env_text.begin(), env_text.end(),
                                [](const std::string& e) {
                                  return e.rfind(std::string(kErrorFdVariable) + "=", 0) == 0;
                                }),
                 env_text.end());
  env_text.push_back(fmt::format("{}={}", kErrorFdVariable, error_pipe[1]));
  std::vector<char*> envp;
  for (auto& s : env_text) envp.push_back(s.data());
  envp.push_back(nullptr);
  const std::string exec_failed = fmt::format("advat: cannot start {}\n", o.program);
  const pid_t parent = ::getpid();
  // fork + exec rather than posix_spawn, for the death signal: between the two only
  // async-signal-safe calls (this process may have threads), everything else is ready above.
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int err = errno;
    ::close(error_pipe[0]), ::close(error_pipe[1]);
    throw Error(fmt::format("cannot start a training process: {}", std::strerror(err)));
  }
  if (pid == 0) {
    // Killed with its parent, however the parent ends (kill -9 too), rather than an orphan
    // that keeps writing the trial. The signal comes when the forking *thread* ends:
    // run_trials waits for its children on this thread. getppid() closes the race of a
    // parent that died before prctl.
    if (::prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || ::getppid() != parent) ::_exit(127);
    const int in = ::open("/dev/null", O_RDONLY);
    const int out = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (in < 0 || out < 0 || ::dup2(in, 0) < 0 || ::dup2(out, 1) < 0 || ::dup2(out, 2) < 0)
      ::_exit(127);
    if (in > 2) ::close(in);
    if (out > 2) ::close(out);
    if (claim_fd >= 0) ::fcntl(claim_fd, F_SETFD, 0);  // inherited across exec
    ::fcntl(error_pipe[1], F_SETFD, 0);
    ::execve(o.program.c_str(), argv.data(), envp.data());
    [[maybe_unused]] const ssize_t n = ::write(2, exec_failed.data(), exec_failed.size());
    ::_exit(127);
  }
  ::close(error_pipe[1]);
  error_fds_[int(pid)] = error_pipe[0];
  return int(pid);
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
  Progress(size_t total, size_t already, int jobs, bool tty, std::ostream& log)
      : total_(total), done_(already), jobs_(jobs), tty_(tty), log_(log), start_(Clock::now()) {}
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
      fmt::print(log_, "\r{:<100}", line);
    else
      fmt::print(log_, "{}\n", line);
    log_.flush();
  }
  void note(const std::string& s) {
    if (tty_)
      fmt::print(log_, "\r{:<100}\n", s);
    else
      fmt::print(log_, "{}\n", s);
    log_.flush();
  }
  void end() {
    if (tty_) fmt::print(log_, "\n");
  }

 private:
  size_t total_, done_, finished_here_ = 0, failed_ = 0;
  int jobs_;
  bool tty_;
  std::ostream& log_;
  Clock::time_point start_;
  double seconds_here_ = 0;
  std::string last_;
};

}  // namespace

std::unique_ptr<TrialRunner> child_process_runner(const PoolOptions& o) {
  return std::make_unique<ChildProcessRunner>(o);
}

PoolResult run_trials(const std::vector<const Trial*>& trials, const PoolOptions& o,
                      TrialRunner& runner, std::ostream& log) {
  const double time_limit_minutes = o.time_limit_minutes;
  PoolResult result;
  std::vector<const Trial*> todo;
  for (const Trial* t : trials)
    if (!trial_done(*t)) todo.push_back(t);
  const int jobs = std::max(1, o.jobs);
  Progress progress(trials.size(), trials.size() - todo.size(), jobs, o.tty, log);
  if (todo.empty()) return result;
  // This process owns every trial it will train from now on: another sweep (or `advat train`)
  // on one of them refuses before anything starts (shares of a sweep own disjoint trials).
  std::vector<DirectoryClaim> claims;
  claims.reserve(todo.size());
  for (const Trial* t : todo) claims.push_back(claim_directory(t->dir));
  if (jobs > 1 && o.workers == 0)
    fmt::print(log,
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
      running.push_back({t, runner.start(*t, left), Clock::now()});
    }
    if (stop && !forwarded) {
      // Passed on as the other signal, so that a child never sees the same one twice.
      const int sig = g_signal.load() == SIGTERM ? SIGINT : SIGTERM;
      for (auto& c : running) runner.stop(c.id, sig);
      forwarded = true;
    }
    progress.show(running.size());
    for (size_t i = 0; i < running.size();) {
      const std::optional<int> exit_code = runner.poll(running[i].id);
      if (!exit_code) {
        ++i;
        continue;
      }
      const Child c = running[i];
      running.erase(running.begin() + long(i));
      const double secs = std::chrono::duration<double>(Clock::now() - c.start).count();
      const int code = *exit_code;
      const std::string trial_log = runner.log_path(*c.trial);
      if (code == 0) {
        write_file_atomic((fs::path(c.trial->dir) / "done").string(), "trained\n");
        progress.finished(secs);
        progress.note(fmt::format("trial {} done in {}", c.trial->name, minutes(secs)));
      } else if (code == 4 || code == 130 || (code == -1 && stop)) {
        result.stopped = true;
        progress.note(fmt::format("trial {} stopped, resumable ({})", c.trial->name, trial_log));
      } else {
        std::string why = runner.error_line(c.id);
        if (why.empty()) why = last_line(trial_log);
        if (result.failed.empty()) result.first_failure = why;
        result.failed.push_back(c.trial->name);
        progress.failed();
        progress.note(
            fmt::format("trial {} FAILED (exit {}): {} [{}]", c.trial->name, code, why, trial_log));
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

bool train_share(const std::vector<Trial>& trials, const PoolOptions& pool, const ShareOptions& o,
                 TrialRunner& runner, std::ostream& log) {
  std::unique_ptr<RankGroup> ranks;
  Share share = share_from_environment(o.shard);
  if (share.source.empty() && o.join_ranks) {
    ranks = o.join_ranks();
    if (ranks) share = mpi_share(ranks->rank(), ranks->size());
  }
  PoolResult trained;
  if (!o.merge) {
    const auto mine = owned_trials(trials, share);
    if (!share.source.empty())
      fmt::print(log, "{}: share {} of {}, {} of {} trials\n", share.source, share.index + 1,
                 share.count, mine.size(), trials.size());
    log.flush();
    trained = run_trials(mine, pool, runner, log);
  }
  if (ranks) ranks->wait_for_all();  // every rank's trials end before rank 0 reads them
  if (trained.stopped)
    throw TrainingStopped(
        "sweep stopped; every finished trial is kept, rerun the same command to continue", 0);
  if (!trained.failed.empty())
    // Ends with the first failure's own line: after a full disk it names the file.
    throw Error(
        fmt::format("{} trial(s) failed: {} (see their train.log); {}: {}", trained.failed.size(),
                    fmt::join(trained.failed, ", "), trained.failed.front(),
                    trained.first_failure.empty() ? "no error line" : trained.first_failure));
  if (ranks && ranks->rank() != 0) return false;
  const bool sharded = share.source == "--shard" || share.source == "Slurm array";
  std::vector<std::string> missing;
  for (const auto& t : trials)
    if (!trial_done(t)) missing.push_back(t.name);
  if (sharded && !o.merge) {
    fmt::print(log,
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

}  // namespace advat::lab
