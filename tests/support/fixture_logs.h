// The run logs that ctest's fixture tests make once per run
// (tests/fixtures/make_logs.sh, tests/CMakeLists.txt) for the tests that
// only read them: a test names the set, and fails unless the set is whole.
// A test that damages a log damages its own copy.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace grainlog::testing {

// The folder of the fixture set `set` (made by the ctest test Fixtures.SET,
// which ctest runs before every test that requires it).
inline std::filesystem::path fixtureSet(const std::string& set) {
  return std::filesystem::path(GRAINLOG_FIXTURES_DIR) / set;
}

inline ::testing::AssertionResult fixtureSetIsWhole(const std::string& set) {
  if (std::filesystem::exists(fixtureSet(set) / "complete")) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "the fixture logs " << fixtureSet(set)
                                       << " are not made: run the test through ctest, which runs Fixtures." << set
                                       << " first (or run `ctest -R Fixtures." << set << "` before it)";
}

}  // namespace grainlog::testing
