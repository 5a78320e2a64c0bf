// The threads' shares of a pass: they cover every chunk once, move toward
// the faster thread, and ignore what the host's noise does to one pass.
#include "grainlog/engine/runtime/work_split.h"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace grainlog;

namespace {

// One window of passes in which part t works through its chunks (of 1000)
// at speed[t] chunks per second.
bool runWindow(WorkSplit& split, const std::vector<double>& speed) {
  constexpr size_t kChunks = 1000;
  bool moved = false;
  for (int pass = 0; pass < WorkSplit::kWindow; ++pass) {
    for (int t = 0; t < split.parts(); ++t) {
      const size_t chunks = split.begin(kChunks, t + 1) - split.begin(kChunks, t);
      split.record(t, chunks, static_cast<double>(chunks) / speed[t]);
    }
    moved = split.endPass();
    if (pass + 1 < WorkSplit::kWindow) {
      EXPECT_FALSE(moved) << "moved before the window was full";
    }
  }
  return moved;
}

}  // namespace

TEST(WorkSplit, EvenSharesCoverEveryChunkOnce) {
  for (int parts = 1; parts <= 4; ++parts) {
    const WorkSplit split(parts);
    for (size_t chunks = 0; chunks <= 50; ++chunks) {
      EXPECT_EQ(split.begin(chunks, 0), 0u);
      EXPECT_EQ(split.begin(chunks, parts), chunks);
      for (int t = 0; t < parts; ++t) {
        const size_t size = split.begin(chunks, t + 1) - split.begin(chunks, t);
        EXPECT_LE(split.begin(chunks, t), split.begin(chunks, t + 1));
        EXPECT_LE(size, chunks / parts + 1) << parts << " parts, " << chunks << " chunks";
        EXPECT_GE(size + 1, chunks / parts) << parts << " parts, " << chunks << " chunks";
      }
    }
  }
}

TEST(WorkSplit, SharesMoveUntilTheThreadsFinishTogether) {
  WorkSplit split(2);
  EXPECT_TRUE(runWindow(split, {1.0, 2.0}));  // part 1 twice as fast
  EXPECT_LT(split.share(0), 0.5);
  EXPECT_GT(split.share(0), 1.0 / 3.0) << "half way, not past the target";
  for (int window = 0; window < 10; ++window) runWindow(split, {1.0, 2.0});
  EXPECT_NEAR(split.share(0), 1.0 / 3.0, 0.01);
  EXPECT_NEAR(split.share(0) + split.share(1), 1.0, 1e-12);
  EXPECT_FALSE(runWindow(split, {1.0, 2.0})) << "balanced to the dead band: no more moves";
  EXPECT_GE(split.moves(), 2);
  EXPECT_LE(split.moves(), 11);
}

TEST(WorkSplit, EqualSpeedsKeepEvenShares) {
  WorkSplit split(3);
  for (int window = 0; window < 3; ++window) EXPECT_FALSE(runWindow(split, {5.0, 5.0, 5.0}));
  for (int t = 0; t < 3; ++t) EXPECT_DOUBLE_EQ(split.share(t), 1.0 / 3.0);
}

TEST(WorkSplit, OnePassTheHostInterruptedMovesNothing) {
  WorkSplit split(2);
  bool moved = false;
  for (int pass = 0; pass < WorkSplit::kWindow; ++pass) {
    const double part0_seconds = pass == 7 ? 1000.0 : 1.0;  // one pass of the window descheduled
    split.record(0, 500, part0_seconds);
    split.record(1, 500, 1.0);
    moved = split.endPass();
  }
  EXPECT_FALSE(moved);
  EXPECT_DOUBLE_EQ(split.share(0), 0.5);
}

TEST(WorkSplit, ASlowPartKeepsSomeWork) {
  WorkSplit split(2);
  for (int window = 0; window < 20; ++window) runWindow(split, {1e-3, 1.0});
  EXPECT_GT(split.begin(1000, 1), 100u) << "a starved part could not be timed again";
}

TEST(WorkSplit, AnUntimedPartMovesNothing) {
  WorkSplit split(2);
  for (int pass = 0; pass < WorkSplit::kWindow; ++pass) {
    split.record(0, 500, 1.0);  // part 1 never recorded (a serial pass, say)
    EXPECT_FALSE(split.endPass());
  }
  EXPECT_DOUBLE_EQ(split.share(0), 0.5);
}

TEST(WorkSplit, FixedSharesStayWhereTheyWerePut) {
  WorkSplit split(2);
  split.fix({0.2, 0.8});
  EXPECT_EQ(split.begin(100, 1), 20u);
  for (int window = 0; window < 3; ++window) EXPECT_FALSE(runWindow(split, {1.0, 1.0}));
  EXPECT_EQ(split.begin(100, 1), 20u);
  EXPECT_THROW(split.fix({0.5, 0.6}), std::invalid_argument);
  EXPECT_THROW(split.fix({1.0}), std::invalid_argument);
  EXPECT_THROW(split.fix({1.5, -0.5}), std::invalid_argument);
}

TEST(WorkSplit, RemembersEachPartsLastTime) {
  WorkSplit split(2);
  EXPECT_EQ(split.lastSeconds(0), 0.0);
  split.record(0, 10, 2.0);
  split.record(1, 10, 3.0);
  split.endPass();
  split.record(0, 10, 5.0);
  split.record(1, 0, 7.0);  // a part without chunks is not timed
  EXPECT_EQ(split.lastSeconds(0), 5.0);
  EXPECT_EQ(split.lastSeconds(1), 3.0);
}
