// A run's identity, so that a log's parts (header.h5, the stream's blocks,
// the snapshots) and its summaries can be told to be one run's, and an
// ensemble never counts one run twice.
//
// The run id is a function of the run, not of the moment it was made: the
// same config and grains give the same id (and so the same log, bit for
// bit), on any thread count; two runs that would write different logs get
// different ids. It hashes the config less the keys that leave what the
// run computes unchanged (runIdentity) and the grains' radii and masses (which a packing
// read from a file brings), as CRC-64/XZ, written as 16 hex digits.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "grainlog/log_format/records.h"

namespace grainlog::log {

// Every "section.key" of an INI text (a config as header.h5 holds it, or a
// summary's settings) with its value; comments dropped.
std::map<std::string, std::string> settingKeys(const std::string& ini);

// Keys that change what a run writes or how fast it runs, never the numbers
// it computes: output.*, run.threads, run.max_steps (a resumed run may
// reach further) and numerics.pair_kernel (both kernels write the same
// bits). Runs that differ only in these are one run.
bool notInRunIdentity(const std::string& key);

// Keys the engine writes into a log's config only away from their default,
// with the default's text: a config without one of them is at that
// default, and a config at every default keeps the bytes and run id it had
// before the key existed.
const std::map<std::string, std::string>& keysWrittenOnlyAwayFromDefault();

// settingKeys of a log's config, with each key of
// keysWrittenOnlyAwayFromDefault that it leaves out at that default.
std::map<std::string, std::string> settingKeysInEffect(const std::string& config_ini);

// The config text (INI, as header.h5 holds it) less comments and the keys
// notInRunIdentity names, one "key = value" line per key, sorted.
std::string runIdentity(const std::string& config_ini);
// The same of keys already read (settingKeys, or a reading of them).
std::string runIdentityOfKeys(const std::map<std::string, std::string>& keys);

// 16 lower-case hex digits.
std::string runIdOf(const std::string& config_ini, const std::vector<double>& radius, const std::vector<double>& mass);

// Whether `run_id` is the id of this config and these grains, as the
// writer computed it: runIdOf, or for a log written before
// numerics.pair_kernel left the identity, the id with that key in it.
bool runIdNames(const std::string& run_id, const std::string& config_ini, const std::vector<double>& radius,
                const std::vector<double>& mass);

// 16 lower-case hex digits of a macro series' content (CRC-64/XZ of its
// stream encoding): two logs or summaries of one series, bit for bit, hold
// one run, whatever ids they claim ("" for no rows).
std::string macroSeriesDigest(const std::vector<MacroRecord>& rows);

// The 32 bits of a run id that each stream block carries (never 0; 0 is a
// block of a log written before run ids). An empty id gives 0.
uint32_t streamTagOf(const std::string& run_id);

}  // namespace grainlog::log
