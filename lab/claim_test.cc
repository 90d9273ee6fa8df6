// Owner locks (claim.h): a second process is refused with the owner's pid, the lock dies with
// its owner however it ends, claims within one process share the lock, and a claim handed to
// a child through kInheritedClaimVariable is the child's.
#include "advat/lab/claim.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "advat/error.h"

namespace advat::lab {
namespace {
namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("advat_claim_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

// A child that claims `dir`, says so through a pipe and then waits to be killed.
pid_t owner_process(const fs::path& dir) {
  int p[2];
  EXPECT_EQ(::pipe(p), 0);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(p[0]);
    try {
      DirectoryClaim c = claim_directory(dir.string());
      [[maybe_unused]] ssize_t n = ::write(p[1], "y", 1);
      for (;;) ::pause();
    } catch (...) {
      ::_exit(1);
    }
  }
  ::close(p[1]);
  char c = 0;
  EXPECT_EQ(::read(p[0], &c, 1), 1) << "the owner did not claim " << dir;
  ::close(p[0]);
  return pid;
}

// Whether another program can take the lock (flock(1), the same flock(2) lock): not a fork,
// which would share this process's descriptors and so its locks.
bool other_process_may_claim(const fs::path& dir) {
  const std::string cmd = "flock -n -E 3 " + (dir / "owner.lock").string() + " true";
  const int status = std::system(cmd.c_str());
  EXPECT_TRUE(WIFEXITED(status));
  EXPECT_TRUE(WEXITSTATUS(status) == 0 || WEXITSTATUS(status) == 3) << cmd;
  return WEXITSTATUS(status) == 0;
}

TEST(Claim, SecondProcessIsRefusedNamingTheOwnerUntilTheOwnerIsKilled) {
  const fs::path dir = temp_dir("refused");
  const pid_t owner = owner_process(dir);
  try {
    claim_directory(dir.string());
    ADD_FAILURE() << "a claimed directory was claimed again";
  } catch (const Error& e) {
    const std::string lock = (fs::absolute(dir) / "owner.lock").string();
    EXPECT_EQ(std::string(e.what()), dir.string() + " is in use by process " +
                                         std::to_string(owner) + " (lock file " + lock + ")");
  }
  // kill -9: no destructor runs, the kernel drops the lock.
  ::kill(owner, SIGKILL);
  ::waitpid(owner, nullptr, 0);
  DirectoryClaim c = claim_directory(dir.string());
  EXPECT_GE(c.fd(), 0);
  fs::remove_all(dir);
}

TEST(Claim, ClaimsOfOneProcessShareTheLockUntilTheLastIsReleased) {
  const fs::path dir = temp_dir("shared");
  {
    DirectoryClaim a = claim_directory(dir.string());
    EXPECT_EQ(held_claim_fd(dir.string()), a.fd());
    {
      DirectoryClaim b = claim_directory(dir.string());  // the same process: shared, no refusal
      EXPECT_NE(b.fd(), a.fd());
      a.release();
      EXPECT_FALSE(other_process_may_claim(dir)) << "released while b still holds it";
      EXPECT_EQ(held_claim_fd(dir.string()), b.fd());
    }
    EXPECT_EQ(held_claim_fd(dir.string()), -1);
    EXPECT_TRUE(other_process_may_claim(dir));
    DirectoryClaim moved = claim_directory(dir.string());
    DirectoryClaim to = std::move(moved);
    EXPECT_EQ(moved.fd(), -1);
    EXPECT_FALSE(other_process_may_claim(dir));
  }
  EXPECT_TRUE(other_process_may_claim(dir));
  fs::remove_all(dir);
}

TEST(Claim, AnInheritedClaimIsAdoptedOnlyForItsOwnDirectory) {
  const fs::path dir = temp_dir("inherited"), other = temp_dir("inherited_other");
  // The parent's lock taken by hand: a forked child would otherwise find it in its copy of
  // this process's claims, where an exec'd `advat train` starts with none.
  fs::create_directories(dir);
  const int fd = ::open((dir / "owner.lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  const pid_t pid = ::fork();
  if (pid == 0) {
    // As the sweep's child `advat train` sees it: the descriptor survives exec (here: fork).
    ::setenv(kInheritedClaimVariable, std::to_string(fd).c_str(), 1);
    int code = 0;
    try {
      DirectoryClaim c = claim_directory(dir.string());  // adopted, not refused
      if (c.fd() != fd) code = 4;
      // Handing down one directory's lock does not let another be taken over.
      DirectoryClaim o = claim_directory(other.string());
      if (o.fd() == fd) code = 6;
    } catch (const Error&) {
      code = 5;
    }
    ::_exit(code);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_FALSE(other_process_may_claim(dir)) << "the parent still owns it";
  ::close(fd);
  EXPECT_TRUE(other_process_may_claim(dir));
  fs::remove_all(dir);
  fs::remove_all(other);
}

}  // namespace
}  // namespace advat::lab
