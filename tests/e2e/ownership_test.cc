// Who owns a working directory, through the program: `advat train`, `advat experiment` and
// `advat crossplay` refuse a directory another process works in (one line naming its pid,
// exit 2), a kill -9 of the owner frees it, and a killed sweep takes its trainings with it
// rather than leaving orphans that keep writing their trials.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "e2e_support.h"

namespace {
namespace fs = std::filesystem;
using namespace advat::e2e;
using Clock = std::chrono::steady_clock;

// `advat ARGS` in the background, output in `log`; returns its pid (advat itself: exec).
pid_t start(const std::string& args, const fs::path& log) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const std::string cmd =
        "exec " + std::string(ADVAT_BIN) + " " + args + " >" + log.string() + " 2>&1 </dev/null";
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), nullptr);
    ::_exit(127);
  }
  return pid;
}

bool wait_for(const std::function<bool()>& ready, std::chrono::seconds limit) {
  const auto deadline = Clock::now() + limit;
  while (!ready()) {
    if (Clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

// /proc/PID/stat's state and parent, {'\0', 0} when there is no such process.
std::pair<char, pid_t> proc_stat(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t close = text.rfind(')');  // the command name may hold spaces
  if (close == std::string::npos) return {'\0', 0};
  char state = '\0';
  long ppid = 0;
  std::sscanf(text.c_str() + close + 1, " %c %ld", &state, &ppid);
  return {state, pid_t(ppid)};
}

bool alive(pid_t pid) {
  const char s = proc_stat(pid).first;
  return s != '\0' && s != 'Z' && s != 'X';  // a zombie runs nothing any more
}

std::vector<pid_t> children_of(pid_t parent) {
  std::vector<pid_t> kids;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    const pid_t pid = pid_t(std::stol(name));
    const auto [state, ppid] = proc_stat(pid);
    if (ppid == parent && state != 'Z') kids.push_back(pid);
  }
  return kids;
}

std::string lock_owner(const fs::path& dir) {
  std::string s = slurp(dir / "owner.lock");
  while (!s.empty() && s.back() == '\n') s.pop_back();
  return s;
}

void kill_and_reap(pid_t pid) {
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
}

// The one-line refusal of a directory that process `owner` works in.
void expect_refused(const Result& r, pid_t owner, const fs::path& dir) {
  EXPECT_EQ(r.code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("is in use by process " + std::to_string(owner) + " (lock file "),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find(dir.string()), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

const std::string kLong = " --budget 1000000 --workers 1";  // runs until killed

TEST(Ownership, KilledSweepTakesItsTrainingsWithIt) {
  const fs::path out = scratch() / "orphans", log = scratch() / "orphans.log";
  const pid_t pid = start(
      "experiment tests/e2e/tiny_sweep.yaml" + kLong + " --jobs 2 --out " + out.string(), log);
  std::vector<pid_t> kids;
  ASSERT_TRUE(wait_for(
      [&] {
        kids = children_of(pid);
        return kids.size() == 2 && fs::exists(out / "zero_sum/seed2" / "command.yaml");
      },
      std::chrono::seconds(120)))
      << slurp(log);
  kill_and_reap(pid);  // SIGKILL: the sweep can pass nothing on
  EXPECT_TRUE(wait_for([&] { return !alive(kids[0]) && !alive(kids[1]); }, std::chrono::seconds(5)))
      << "the sweep's trainings outlived it";
  for (pid_t k : kids)
    if (alive(k)) ::kill(k, SIGKILL);  // no stray process whatever the verdict
}

TEST(Ownership, RunDirectoryInUseIsRefusedUntilItsOwnerIsKilled) {
  const fs::path run = scratch() / "run", log = scratch() / "run.log";
  const std::string train = "train configs/quick_2d.yaml --out " + run.string();
  const pid_t owner = start(train + kLong, log);
  ASSERT_TRUE(wait_for([&] { return fs::exists(run / "command.yaml") && !lock_owner(run).empty(); },
                       std::chrono::seconds(60)))
      << slurp(log);
  EXPECT_EQ(lock_owner(run), std::to_string(owner));
  expect_refused(run_advat(train + " --budget 10 --workers 1", scratch()), owner, run);
  expect_refused(run_advat("train --resume " + run.string() + " --budget 10", scratch()), owner,
                 run);
  kill_and_reap(owner);
  // The kernel dropped the lock with its owner: a rerun proceeds (here, to completion).
  const Result again =
      run_advat(train + " --overwrite --budget 20 --workers 1 test.episodes=2", scratch());
  EXPECT_EQ(again.code, 0) << again.err;
  EXPECT_TRUE(fs::exists(run / "last.ckpt"));
}

TEST(Ownership, SweepTrialInUseIsRefusedNamingTheSweep) {
  const fs::path out = scratch() / "sweep", log = scratch() / "sweep.log";
  const std::string experiment =
      "experiment tests/e2e/tiny_sweep.yaml --jobs 1 --out " + out.string();
  const pid_t owner = start(experiment + kLong, log);
  const fs::path trial = out / "zero_sum/seed1";
  ASSERT_TRUE(
      wait_for([&] { return fs::exists(trial / "command.yaml"); }, std::chrono::seconds(60)))
      << slurp(log);
  // A second sweep, and a training of the running trial itself: the sweep owns the trial its
  // child trains (the child inherited the sweep's lock), and the trials still to come.
  expect_refused(run_advat(experiment + kLong, scratch()), owner, trial);
  expect_refused(run_advat("train --resume " + trial.string() + " --budget 10", scratch()), owner,
                 trial);
  kill_and_reap(owner);
  // Freed with the sweep and its child: a training of the trial gets past the claim.
  ASSERT_TRUE(wait_for([&] { return children_of(owner).empty(); }, std::chrono::seconds(5)));
  const fs::path log2 = scratch() / "sweep2.log";
  const pid_t next = start("train --resume " + trial.string() + kLong, log2);
  EXPECT_TRUE(
      wait_for([&] { return lock_owner(trial) == std::to_string(next); }, std::chrono::seconds(60)))
      << slurp(log2);
  kill_and_reap(next);
}

TEST(Ownership, CrossplayCellsInUseAreRefused) {
  const fs::path cfg = scratch() / "cp.yaml", out = scratch() / "cp", log = scratch() / "cp.log";
  {
    std::ofstream f(cfg);
    const std::string root = fs::current_path().string();
    f << "episodes: 1000000\nseed: 3\nscenarios:\n"
      << "  - {label: Block, scenario: " << root << "/scenarios/grid_block_nav.yaml}\n"
      << "trackers:\n  - {label: Oracle, policy: oracle}\n  - {label: Random, policy: random}\n"
      << "targets:\n  - {label: Nav, policy: navigator}\n";
  }
  const std::string crossplay = "crossplay " + cfg.string() + " --out " + out.string();
  const pid_t owner = start(crossplay, log);
  const fs::path cell = out / "cells" / "0_1_0";  // not played yet, but claimed
  ASSERT_TRUE(
      wait_for([&] { return lock_owner(cell) == std::to_string(owner); }, std::chrono::seconds(60)))
      << slurp(log);
  const Result r = run_advat(crossplay, scratch());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("is in use by process " + std::to_string(owner)), std::string::npos)
      << r.err;
  kill_and_reap(owner);
  const pid_t next = start(crossplay, scratch() / "cp2.log");
  EXPECT_TRUE(
      wait_for([&] { return lock_owner(cell) == std::to_string(next); }, std::chrono::seconds(60)))
      << slurp(scratch() / "cp2.log");
  kill_and_reap(next);
}

// Holds DIR/owner.lock as an owner does (flock, its pid inside) until destroyed.
class HeldLock {
 public:
  explicit HeldLock(const fs::path& dir) : fd_(::open((dir / "owner.lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644)) {
    EXPECT_GE(fd_, 0);
    EXPECT_EQ(::flock(fd_, LOCK_EX | LOCK_NB), 0);
    const std::string pid = std::to_string(::getpid()) + "\n";
    EXPECT_EQ(::ftruncate(fd_, 0), 0);
    EXPECT_EQ(::pwrite(fd_, pid.data(), pid.size(), 0), ssize_t(pid.size()));
  }
  ~HeldLock() { ::close(fd_); }

 private:
  int fd_;
};

// Finished trials or cells: a second process that would write the tables while another one
// does (its lock on --out held here) refuses before writing anything; with the lock free it
// writes them.
TEST(Ownership, TablesBeingWrittenAreRefused) {
  const fs::path sweep = scratch() / "tables_sweep";
  const std::string experiment = "experiment tests/e2e/tiny_sweep.yaml --budget 20 --workers 1 "
                                 "--out " + sweep.string();
  Result first = run_advat(experiment, scratch());
  ASSERT_EQ(first.code, 0) << first.err;
  fs::remove(sweep / "table.csv");
  {
    HeldLock held(sweep);
    expect_refused(run_advat(experiment + " --merge", scratch()), ::getpid(), sweep);
    EXPECT_FALSE(fs::exists(sweep / "table.csv"));
  }
  Result again = run_advat(experiment + " --merge", scratch());
  EXPECT_EQ(again.code, 0) << again.err;
  EXPECT_TRUE(fs::exists(sweep / "table.csv"));

  const fs::path cfg = scratch() / "tables_cp.yaml", cp = scratch() / "tables_cp";
  {
    std::ofstream f(cfg);
    f << "episodes: 2\nseed: 3\nscenarios:\n"
      << "  - {label: Block, scenario: " << fs::current_path().string()
      << "/scenarios/grid_block_nav.yaml}\n"
      << "trackers:\n  - {label: Oracle, policy: oracle}\n"
      << "targets:\n  - {label: Nav, policy: navigator}\n";
  }
  const std::string crossplay = "crossplay " + cfg.string() + " --out " + cp.string();
  first = run_advat(crossplay, scratch());
  ASSERT_EQ(first.code, 0) << first.err;
  fs::remove(cp / "payoff.csv");
  {
    HeldLock held(cp);
    expect_refused(run_advat(crossplay, scratch()), ::getpid(), cp);
    EXPECT_FALSE(fs::exists(cp / "payoff.csv"));
  }
  again = run_advat(crossplay, scratch());
  EXPECT_EQ(again.code, 0) << again.err;
  EXPECT_TRUE(fs::exists(cp / "payoff.csv"));
}

}  // namespace
