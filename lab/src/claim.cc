#include "advat/lab/claim.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

#include "advat/error.h"
#include "advat/evaluate.h"

namespace advat::lab {
namespace fs = std::filesystem;

namespace {

// The claims this process holds, by lock file: a second claim of the same directory dups the
// first descriptor (one open file description, hence one lock, held until the last closes).
std::mutex g_mutex;
std::map<std::string, std::vector<int>>& held() {
  static std::map<std::string, std::vector<int>> m;
  return m;
}

std::string lock_file(const std::string& dir) {
  return (fs::absolute(dir).lexically_normal() / "owner.lock").string();
}

int open_lock(const std::string& path) {
  int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0 && errno == EMFILE) {
    // A sweep claims all its pending trials at once: allow as many files as the hard limit.
    rlimit r{};
    if (::getrlimit(RLIMIT_NOFILE, &r) == 0 && r.rlim_cur < r.rlim_max) {
      r.rlim_cur = r.rlim_max;
      ::setrlimit(RLIMIT_NOFILE, &r);
      fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    }
  }
  if (fd < 0) throw Error(fmt::format("{}: cannot open: {}", path, std::strerror(errno)));
  return fd;
}

// The owner's pid as its lock file says; "" while the owner has not written it yet.
std::string owner_pid(const std::string& path) {
  for (int attempt = 0; attempt < 20; ++attempt) {
    std::string text;
    if (std::FILE* f = std::fopen(path.c_str(), "r")) {
      char buf[64];
      const size_t n = std::fread(buf, 1, sizeof buf - 1, f);
      std::fclose(f);
      text.assign(buf, n);
    }
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    if (!text.empty()) return text;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return "";
}

bool same_file(int fd, const std::string& path) {
  struct stat a {
  }, b{};
  return ::fstat(fd, &a) == 0 && ::stat(path.c_str(), &b) == 0 && a.st_dev == b.st_dev &&
         a.st_ino == b.st_ino;
}

// The claim of `path` a parent handed down (kInheritedClaimVariable), if it is that file.
int inherited(const std::string& path) {
  const char* v = std::getenv(kInheritedClaimVariable);
  if (!v || !*v) return -1;
  char* end = nullptr;
  const long fd = std::strtol(v, &end, 10);
  if (*end != '\0' || fd < 0 || fd > 1 << 20 || !same_file(int(fd), path)) return -1;
  ::fcntl(int(fd), F_SETFD, FD_CLOEXEC);  // not passed on further
  return int(fd);
}

}  // namespace

DirectoryClaim& DirectoryClaim::operator=(DirectoryClaim&& o) noexcept {
  if (this != &o) {
    release();
    fd_ = o.fd_, lock_path_ = std::move(o.lock_path_);
    o.fd_ = -1;
  }
  return *this;
}

void DirectoryClaim::release() {
  if (fd_ < 0) return;
  {
    std::lock_guard lock(g_mutex);
    auto it = held().find(lock_path_);
    if (it != held().end()) {
      std::erase(it->second, fd_);
      if (it->second.empty()) held().erase(it);
    }
  }
  ::close(fd_);  // the last descriptor of the lock closed drops it
  fd_ = -1;
}

DirectoryClaim claim_directory(const std::string& dir) {
  make_dirs(dir);
  const std::string path = lock_file(dir);
  std::lock_guard lock(g_mutex);
  auto& fds = held()[path];
  if (!fds.empty()) {
    const int fd = ::fcntl(fds.front(), F_DUPFD_CLOEXEC, 0);
    if (fd < 0)
      throw Error(fmt::format("{}: cannot share the lock: {}", path, std::strerror(errno)));
    fds.push_back(fd);
    return DirectoryClaim(fd, path);
  }
  int fd = inherited(path);
  if (fd < 0) {
    fd = open_lock(path);
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      ::close(fd);
      held().erase(path);
      if (err != EWOULDBLOCK)
        throw Error(fmt::format("{}: cannot lock: {}", path, std::strerror(err)));
      const std::string pid = owner_pid(path);
      throw Error(fmt::format("{} is in use by {} (lock file {})", dir,
                              pid.empty() ? "another process" : "process " + pid, path));
    }
    // The pid for the refusal message of whoever comes next.
    const std::string text = fmt::format("{}\n", ::getpid());
    if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, text.data(), text.size(), 0) < 0) {
      const int err = errno;
      ::close(fd);
      held().erase(path);
      throw Error(fmt::format("{}: cannot write: {}", path, std::strerror(err)));
    }
  }
  fds.push_back(fd);
  return DirectoryClaim(fd, path);
}

int held_claim_fd(const std::string& dir) {
  std::lock_guard lock(g_mutex);
  auto it = held().find(lock_file(dir));
  return it == held().end() || it->second.empty() ? -1 : it->second.front();
}

}  // namespace advat::lab
