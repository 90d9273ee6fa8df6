// A full disk for one test: while a FileSizeLimit lives, files of this process may grow to
// `bytes` at most (RLIMIT_FSIZE), so a write past it is cut short and the next fails with
// EFBIG, as on a disk that fills up mid-write (SIGXFSZ ignored, so the write returns the
// error instead of killing the process). ctest runs each test in its own process; the limit
// goes back at the end of the scope.
#pragma once

#include <sys/resource.h>

#include <csignal>

namespace advat::testing {

class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    ::getrlimit(RLIMIT_FSIZE, &old_);
    old_handler_ = std::signal(SIGXFSZ, SIG_IGN);
    rlimit r = old_;
    r.rlim_cur = bytes;
    ::setrlimit(RLIMIT_FSIZE, &r);
  }
  ~FileSizeLimit() {
    ::setrlimit(RLIMIT_FSIZE, &old_);
    std::signal(SIGXFSZ, old_handler_);
  }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;

 private:
  rlimit old_{};
  void (*old_handler_)(int) = nullptr;
};

}  // namespace advat::testing
