// The process-wide "stop training" request: set by signal handlers (hence lock-free atomics
// only) or by a deadline, polled by learners at update boundaries.
#include <atomic>
#include <chrono>

#include "advat/learner.h"

namespace advat {
namespace {

using Clock = std::chrono::steady_clock;
static_assert(std::atomic<bool>::is_always_lock_free);
static_assert(std::atomic<Clock::rep>::is_always_lock_free);

std::atomic<bool> g_requested{false};
std::atomic<bool> g_by_time{false};
constexpr Clock::rep kNoDeadline = Clock::duration::max().count();
std::atomic<Clock::rep> g_deadline{kNoDeadline};

}  // namespace

void request_training_stop() noexcept { g_requested.store(true); }

void set_training_time_limit(double seconds) {
  if (seconds <= 0) {
    g_deadline.store(kNoDeadline);
    return;
  }
  const auto d =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  g_deadline.store((Clock::now() + d).time_since_epoch().count());
}

bool training_stop_requested() noexcept {
  if (g_requested.load()) return true;
  if (Clock::now().time_since_epoch().count() < g_deadline.load()) return false;
  g_by_time.store(true);
  g_requested.store(true);
  return true;
}

bool training_stopped_by_time_limit() noexcept { return g_by_time.load(); }

void clear_training_stop() noexcept {
  g_requested.store(false);
  g_by_time.store(false);
  g_deadline.store(kNoDeadline);
}

}  // namespace advat
