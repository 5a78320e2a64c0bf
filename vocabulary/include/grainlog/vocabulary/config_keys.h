// What a run's config keys are to the programs that read its config as
// text (log_format's run id, the ensembles' checks), without the engine:
// which keys a run reads, given its other keys. A run's identity is the
// keys it reads and the state it starts from (log_format/run_id.h).
#pragma once

#include <map>
#include <string>

namespace grainlog {

// "section.key" -> value, as a config's INI text gives them.
using ConfigValues = std::map<std::string, std::string>;

// Whether the run of `config` reads `key` for its numbers. Not: the
// output's keys but output.macro_every (its interval is the inertial-number
// stop rule's), run.threads, run.max_steps and numerics.pair_kernel (the
// same bits on any); the grains' keys (grains.*: the state the run starts
// from stands for what they make or name); the preparation's keys in a
// biaxial test alone (its packing stands for them), the test's in a
// preparation alone; a key that only another key's setting reads, without
// that setting (the engine refuses such a key set away from its default:
// engine/protocols/src/config.cpp, refuseKeysNotRead).
bool runReadsKey(const std::string& key, const ConfigValues& config);

// Whether the run of `config` has no use for `key` at all, as a key given
// to it is then ignored (and said so): the grains' generation keys
// (grains.count, grains.size_ratio, grains.seed) in a test from a packing
// file, the preparation's keys there too, the test's keys in a preparation
// alone. (A test continuing a run's preparation, grains.from_run, checks
// the preparation's keys against that run's instead.)
bool runIgnoresKey(const std::string& key, const ConfigValues& config);

}  // namespace grainlog
