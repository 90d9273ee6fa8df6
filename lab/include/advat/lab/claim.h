// One owner per working directory: a training run, an experiment trial, a crossplay cell (a
// PSRO step) is worked on by one process at a time. The owner holds an flock on DIR/owner.lock,
// which names its pid; the kernel drops the lock when the process ends, however it ends
// (kill -9 included), so a rerun after a crash proceeds without any cleaning up.
#pragma once

#include <string>

namespace advat::lab {

// Held while the object lives (move-only). Claims of one directory within one process share
// the lock (a trial claimed by the sweep, then by the training it runs in the same process).
class DirectoryClaim {
 public:
  DirectoryClaim() = default;
  DirectoryClaim(int fd, std::string lock_path) : fd_(fd), lock_path_(std::move(lock_path)) {}
  DirectoryClaim(DirectoryClaim&& o) noexcept { *this = std::move(o); }
  DirectoryClaim& operator=(DirectoryClaim&& o) noexcept;
  DirectoryClaim(const DirectoryClaim&) = delete;
  DirectoryClaim& operator=(const DirectoryClaim&) = delete;
  ~DirectoryClaim() { release(); }

  void release();
  // The lock's file descriptor (close-on-exec), -1 when nothing is held.
  int fd() const { return fd_; }
  const std::string& lock_path() const { return lock_path_; }

 private:
  int fd_ = -1;
  std::string lock_path_;
};

// The variable through which a parent hands a claim it holds to the child process that works
// in the directory (the sweep's `advat train` children): its value is the inherited file
// descriptor, and claim_directory() in the child adopts it when it is a lock of that directory.
inline constexpr const char* kInheritedClaimVariable = "ADVAT_CLAIM_FD";

// Creates DIR if needed and claims it. When another process owns it: Error "DIR is in use by
// process PID (lock file DIR/owner.lock)".
DirectoryClaim claim_directory(const std::string& dir);

// The lock of DIR that this process holds, -1 if none (for handing it to a child).
int held_claim_fd(const std::string& dir);

}  // namespace advat::lab
