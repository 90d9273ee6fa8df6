// for_each_index (advat/parallel.h), the thread pool under evaluation --jobs and cross-play:
// every index runs once whatever the thread count, and a failure stops new indices and is
// rethrown after the others finish.
#include "advat/parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

namespace advat {
namespace {

TEST(ForEachIndex, EveryIndexRunsOnceOnAnyNumberOfThreads) {
  for (int jobs : {0, 1, 2, 3, 8}) {
    std::vector<std::atomic<int>> hits(37);
    for_each_index(hits.size(), jobs, [&](size_t i) { hits[i]++; });
    for (size_t i = 0; i < hits.size(); ++i) EXPECT_EQ(hits[i].load(), 1) << i << " jobs " << jobs;
  }
  for_each_index(0, 4, [](size_t) { ADD_FAILURE() << "work for an empty range"; });
}

TEST(ForEachIndex, AFailureStopsNewIndicesAndIsRethrown) {
  std::atomic<size_t> started{0};
  EXPECT_THROW(for_each_index(1000, 3,
                              [&](size_t i) {
                                started++;
                                if (i == 5) throw std::runtime_error("cell 5");
                              }),
               std::runtime_error);
  // Indices are taken in order; after index 5 throws, at most the other threads' current
  // ones (and the ones they had already taken) start.
  EXPECT_LT(started.load(), 100u);
}

}  // namespace
}  // namespace advat
