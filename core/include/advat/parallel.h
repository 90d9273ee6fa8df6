// Independent pieces of work spread over a few threads: the evaluation settings of an
// experiment, the cells of a cross-play.
#pragma once

#include <cstddef>
#include <functional>

namespace advat {

// Calls work(i) once for every i in [0, count), on min(jobs, count) threads (the calling
// thread is one of them), indices taken in increasing order. After a call throws, no new
// index starts; the others finish their current one, then the first exception is rethrown.
void for_each_index(size_t count, int jobs, const std::function<void(size_t)>& work);

}  // namespace advat
