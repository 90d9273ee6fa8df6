// for_each_index (advat/parallel.h), the thread pool under evaluation --jobs and cross-play:
// every index runs once whatever the thread count, and a failure stops new indices and is
// rethrown after the others finish.
#include "advat/parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <string>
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
  // Every index from 5 on throws, so a thread stops at the first such index it takes: its own
  // throw is seen by its own next loop check, whatever the scheduler does. With indices taken
  // in order, indices 0-4 run and each thread starts at most one index >= 5.
  for (int jobs : {1, 3}) {
    std::atomic<size_t> started{0};
    try {
      for_each_index(1000, jobs, [&](size_t i) {
        started++;
        if (i >= 5) throw std::runtime_error("cell " + std::to_string(i));
      });
      ADD_FAILURE() << "no exception with jobs " << jobs;
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()).rfind("cell ", 0), 0u) << e.what();
    }
    EXPECT_GE(started.load(), 6u) << "jobs " << jobs;
    EXPECT_LE(started.load(), 5u + size_t(jobs)) << "jobs " << jobs;
  }
}

}  // namespace
}  // namespace advat
