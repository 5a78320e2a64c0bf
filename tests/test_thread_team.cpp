// The step's thread team: every member runs its part once per job, on its
// own thread, with the parts' writes seen afterwards; a barrier separates a
// job's phases; a team that went to sleep wakes; more members than cores
// still finish.
#include "grainlog/engine/runtime/thread_team.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <set>
#include <thread>
#include <vector>

using namespace grainlog;

namespace {

// Waits (yielding the core, bounded at a minute) until every worker of the
// team has gone to sleep for want of a job; false if they never did.
bool untilAllWorkersSleep(const ThreadTeam& team) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::minutes(1);
  while (team.sleepingWorkers() < team.size() - 1) {
    if (std::chrono::steady_clock::now() > give_up) return false;
    std::this_thread::yield();
  }
  return true;
}

}  // namespace

TEST(ThreadTeam, EveryMemberRunsItsPartOnceAndPartZeroOnTheCaller) {
  for (int size : {1, 2, 3, 4}) {
    ThreadTeam team(size);
    ASSERT_EQ(team.size(), size);
    std::vector<int> runs(static_cast<size_t>(size), 0);
    std::vector<std::thread::id> where(static_cast<size_t>(size));
    auto part = [&](int member) {
      ++runs[static_cast<size_t>(member)];  // each member its own slot: no race
      where[static_cast<size_t>(member)] = std::this_thread::get_id();
    };
    for (int job = 0; job < 1000; ++job) team.run(part);
    for (int m = 0; m < size; ++m) EXPECT_EQ(runs[static_cast<size_t>(m)], 1000) << "member " << m;
    EXPECT_EQ(where[0], std::this_thread::get_id());
    EXPECT_EQ(std::set<std::thread::id>(where.begin(), where.end()).size(), static_cast<size_t>(size))
        << "two members shared a thread";
  }
}

// Each job writes new values that the caller reads straight after run():
// a job that returned early, or writes not yet visible, show as stale values.
TEST(ThreadTeam, APartsWritesAreSeenWhenRunReturns) {
  ThreadTeam team(2);
  std::vector<long> slot(2 * 4096, 0);
  for (long job = 1; job <= 2000; ++job) {
    auto part = [&](int member) {
      for (size_t k = static_cast<size_t>(member) * 4096; k < static_cast<size_t>(member + 1) * 4096; ++k)
        slot[k] = job;
    };
    team.run(part);
    long stale = 0;
    for (long v : slot) stale += v != job;
    ASSERT_EQ(stale, 0) << "job " << job;
  }
}

// After the barrier every member reads what all the others wrote before it.
TEST(ThreadTeam, TheBarrierSeparatesAJobsPhases) {
  for (int size : {2, 3}) {
    ThreadTeam team(size);
    std::vector<long> before(static_cast<size_t>(size), 0);
    std::vector<long> missed(static_cast<size_t>(size), 0);
    for (long job = 1; job <= 2000; ++job) {
      auto part = [&](int member) {
        before[static_cast<size_t>(member)] = job;
        team.barrier();
        for (long v : before) missed[static_cast<size_t>(member)] += v != job;
        team.barrier();  // nobody writes the next job's values before all have read
      };
      team.run(part);
    }
    for (int m = 0; m < size; ++m) EXPECT_EQ(missed[static_cast<size_t>(m)], 0) << size << " members, member " << m;
  }
}

TEST(ThreadTeam, ASleepingTeamWakesForTheNextJob) {
  ThreadTeam team(2);
  int done = 0;
  auto part = [&](int member) {
    if (member == 1) ++done;
  };
  for (int round = 0; round < 3; ++round) {
    team.run(part);
    ASSERT_TRUE(untilAllWorkersSleep(team)) << "round " << round;
  }
  EXPECT_EQ(done, 3);
}

TEST(ThreadTeam, MoreMembersThanCoresStillFinish) {
  const int size = 2 * static_cast<int>(std::max(1u, std::thread::hardware_concurrency())) + 1;
  ThreadTeam team(size);
  std::vector<long> count(static_cast<size_t>(size), 0);
  auto part = [&](int member) {
    team.barrier();
    ++count[static_cast<size_t>(member)];
    team.barrier();
  };
  for (int job = 0; job < 200; ++job) team.run(part);
  for (long c : count) EXPECT_EQ(c, 200);
}

TEST(ThreadTeam, TeamsComeAndGoWhileTheirWorkersSleepOrSpin) {
  for (int k = 0; k < 20; ++k) {
    ThreadTeam team(3);
    int ran = 0;
    auto part = [&](int member) {
      if (member == 2) ran = 1;
    };
    team.run(part);
    if (k % 2 == 0) {
      ASSERT_TRUE(untilAllWorkersSleep(team)) << "team " << k;
    }
    EXPECT_EQ(ran, 1);
  }  // each destructor must end its workers, awake or asleep
}
