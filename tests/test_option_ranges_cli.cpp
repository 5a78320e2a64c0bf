// Every numeric option of grainlog-reanalyze has its range in one place
// (reanalysis/app/option_ranges.h): fed nan, inf, 0, a negative and a huge
// value through a command that takes it, the program refuses (exit 2,
// before reading anything) exactly the values its row refuses, naming the
// option and the value.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "../reanalysis/app/option_ranges.h"
#include "grainlog/reanalysis/common/text_values.h"
#include "program_runner.h"

namespace {

class OptionRanges : public grainlog::testing::ScratchDirectory {};

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

}  // namespace

TEST_F(OptionRanges, EveryOptionRefusesWhatItsRangeRefuses) {
  namespace app = grainlog::reanalysis::app;
  const std::string nowhere = out("no_such_log"), outputs = out("outputs");
  for (const app::OptionRange& row : app::kOptionRanges) {
    const bool integer = row.kind == grainlog::KeyKind::kInteger;
    const std::vector<double> values = integer ? std::vector<double>{0.0, -1.0, 1e18}
                                               : std::vector<double>{std::nan(""), INFINITY, -INFINITY, 0.0, -1.0, 1e300};
    for (const double value : values) {
      const std::string text = integer ? std::to_string(static_cast<long long>(value)) : grainlog::reanalysis::showNumber(value);
      const std::string command =
          replaced(replaced(replaced(row.command, "VALUE", text), "LOG", nowhere), "OUT", outputs);
      const grainlog::testing::Result r = runProgram(GRAINLOG_REANALYZE, command);
      const std::string named = "--" + std::string(row.name) + " " + grainlog::reanalysis::showNumber(value) + ": ";
      if (grainlog::numberProblem(row.kind, row.check, value)) {
        EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.output;
        EXPECT_NE(r.output.find(named), std::string::npos) << command << "\n" << r.output;
      } else {
        EXPECT_EQ(r.output.find(named), std::string::npos) << command << " refused a value its range takes\n"
                                                           << r.output;
      }
    }
  }
}
