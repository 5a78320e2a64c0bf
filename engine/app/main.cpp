// grainlog-sim: the engine's command-line program.
#include <cstdio>
#include <exception>

#include "cli.h"
#include "grainlog/log_format/state_file.h"
#include "grainlog/vocabulary/input_error.h"
#include "grainlog/vocabulary/installation.h"
#include "program_version.h"
#include "run_engine.h"

int main(int argc, char** argv) {
  using namespace grainlog;
  if (argc < 2) {
    // A bare command would start the default 10000-grain run of several
    // hours in ./out: say how to run instead.
    std::fputs(
        "grainlog-sim: no config given; for example grainlog-sim examples/quick.ini, or grainlog-sim "
        "--grains.count=N [--section.key=value ...]; grainlog-sim --help lists every key\n",
        stderr);
    return app::kExitBadInput;
  }
  try {
    const app::CommandLine cl = app::parseCommandLine(argc, argv);
    if (cl.help) {
      std::fputs(app::helpText().c_str(), stdout);
      return app::kExitOk;
    }
    if (cl.version) {
      std::puts(versionLine("grainlog-sim", GRAINLOG_VERSION_NUMBER, GRAINLOG_REVISION).c_str());
      return app::kExitOk;
    }
    if (!cl.convert_from.empty()) return app::convertPacking(cl);
    if (cl.check) return app::checkRun(cl);
    return app::runEngine(cl);
  } catch (const InputError& e) {
    std::fprintf(stderr, "grainlog-sim: invalid input: %s\n", e.what());
    return app::kExitBadInput;
  } catch (const log::FormatError& e) {
    std::fprintf(stderr, "grainlog-sim: %s\n", e.what());
    return app::kExitFailure;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "grainlog-sim: error: %s\n", e.what());
    return app::kExitFailure;
  }
}
