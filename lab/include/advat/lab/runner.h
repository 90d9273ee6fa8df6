// Training the trials of a sweep: a TrialRunner trains one trial (today a child `advat train`
// process; an in-process runner can take its place), a pool keeps J of them running with
// progress and an ETA, and train_share trains this process's share and says whether it then
// writes the tables.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "advat/lab/trials.h"

namespace advat::lab {

// Installs `handler` for SIGINT and SIGTERM, once: after the first of them the default
// action is back, so a second Ctrl-C kills the process.
void on_first_stop_signal(void (*handler)(int));

// Trains one trial at a time per start(); several may run at once.
class TrialRunner {
 public:
  virtual ~TrialRunner() = default;
  // Starts training `t` (continuing it from DIR/last.ckpt when there is one); `minutes_left`
  // is the time limit it must stop at. Returns an id for poll() and stop().
  virtual int start(const Trial& t, std::optional<double> minutes_left) = 0;
  // The exit code once the training has ended (0 trained, 4 or 130 stopped cleanly and
  // resumable, -1 killed by a signal), nullopt while it runs.
  virtual std::optional<int> poll(int id) = 0;
  // Passes a stop request on: `signal` is SIGINT or SIGTERM.
  virtual void stop(int id, int signal) = 0;
  // Where a trial's output goes, for the failure message.
  virtual std::string log_path(const Trial& t) const = 0;
  // The error line an ended training reported besides its log ("" if none): a full disk
  // cannot take it into the log.
  virtual std::string error_line(int /*id*/) { return ""; }
};

// The environment variable naming the file descriptor to which an advat child writes its
// final error line as well (the pool's pipe, read whatever the disk holds).
inline constexpr const char* kErrorFdVariable = "ADVAT_ERROR_FD";

struct PoolOptions {
  int jobs = 1;                            // trials trained at once
  int workers = 0;                         // > 0: --workers of every trial
  int64_t budget = 0;                      // > 0: --budget of every trial
  std::vector<std::string> plugins;        // --plugin libraries, passed on
  double time_limit_minutes = 0;           // > 0: no trial starts after it, running ones stop at it
  bool tty = false;                        // progress redraws one line (a terminal) or adds lines
  std::string program = "/proc/self/exe";  // the advat program the child runner starts
};

// Each trial as `advat train` in a child process of this executable (output in
// DIR/train.log; DIR/last.ckpt -> --resume), with the pool's workers, budget and plugins.
std::unique_ptr<TrialRunner> child_process_runner(const PoolOptions& o);

struct PoolResult {
  std::vector<std::string> failed;  // trial names whose training failed (see their train.log)
  std::string first_failure;        // the first failed trial's error line
  bool stopped = false;             // Ctrl-C, SIGTERM or --time-limit: trials left resumable
};
// Trains every trial that is not done, `jobs` at a time, and marks it done when it exits 0.
// Shows trials done / running / left and an ETA on `log`.
PoolResult run_trials(const std::vector<const Trial*>& trials, const PoolOptions& o,
                      TrialRunner& runner, std::ostream& log);

// The processes that split a sweep among themselves (MPI ranks). The lab does not link MPI:
// the program that does hands one in.
class RankGroup {
 public:
  virtual ~RankGroup() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  virtual void wait_for_all() = 0;  // returns once every rank has called it
};

struct ShareOptions {
  std::string shard;    // --shard K/N, or "" (then a Slurm array task, an MPI rank, or all)
  bool merge = false;   // train nothing
  std::string command;  // "advat experiment CONFIG --out DIR", for the messages
  // Called when neither --shard nor Slurm gives a share: the MPI ranks this process is one
  // of, or nullptr when it was not started by mpirun.
  std::function<std::unique_ptr<RankGroup>()> join_ranks;
};
// Trains this process's share of the trials (under MPI: waits for every rank) and returns
// whether this process now writes the tables: every trial is done and it is the unsharded
// process, MPI rank 0 or --merge. A shard returns false and says how to merge. Throws
// TrainingStopped after a clean stop, advat::Error after failed trials or when --merge
// finds unfinished ones.
bool train_share(const std::vector<Trial>& trials, const PoolOptions& pool, const ShareOptions& o,
                 TrialRunner& runner, std::ostream& log);

}  // namespace advat::lab
