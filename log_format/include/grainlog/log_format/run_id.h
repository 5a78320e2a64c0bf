// A run's identity, so that a log's parts (header.h5, the stream's blocks,
// the snapshots) and its summaries can be told to be one run's, and an
// ensemble never counts one run twice.
//
// The run id is a function of the run, not of the moment it was made: the
// same config and grains give the same id (and so the same log, bit for
// bit), on any thread count; two runs that would write different logs get
// different ids. As CRC-64/XZ, written as 16 hex digits, of (definition 2)
// the keys the run reads (vocabulary/config_keys.h: not an unused seed, not
// a packing file's path), the digest of the state it starts from (the gas
// it generates or the packing it reads, the contacts' springs included),
// and the grains' radii and masses. Definition 1, of logs before run log
// 1.2, hashed the config less output.*, run.threads, run.max_steps (and
// later numerics.pair_kernel) with the radii and masses.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "grainlog/log_format/records.h"
#include "grainlog/log_format/state_record.h"

namespace grainlog::log {

// The definition new logs' ids follow.
inline constexpr int kRunIdDefinition = 2;

// Every "section.key" of an INI text (a config as header.h5 holds it, or a
// summary's settings) with its value; comments dropped.
std::map<std::string, std::string> settingKeys(const std::string& ini);

// Definition 1's keys outside the identity, as its logs were written:
// output.*, run.threads, run.max_steps (a resumed run may reach further)
// and numerics.pair_kernel (both kernels write the same bits). Runs that
// differ only in these are one run. (Definition 2 follows the key table's
// kNumbers role instead.)
bool notInRunIdentity(const std::string& key);

// Keys the engine writes into a log's config only away from their default
// (kQuietAtDefault in the key table, vocabulary/config_keys.h), with the
// default's text: a config without one of them is at that default, and a
// config at every default keeps the bytes and run id it had before the key
// existed.
const std::map<std::string, std::string>& keysWrittenOnlyAwayFromDefault();

// settingKeys of a log's config, with each key of
// keysWrittenOnlyAwayFromDefault that it leaves out at that default.
std::map<std::string, std::string> settingKeysInEffect(const std::string& config_ini);

// The config text (INI, as header.h5 holds it) less comments and the keys
// notInRunIdentity names, one "key = value" line per key, sorted.
std::string runIdentity(const std::string& config_ini);
// The same of keys already read (settingKeys, or a reading of them).
std::string runIdentityOfKeys(const std::map<std::string, std::string>& keys);

// Definition 1's id (16 lower-case hex digits): runIdentity and the grains.
std::string runIdOf(const std::string& config_ini, const std::vector<double>& radius, const std::vector<double>& mass);

// What a run id is computed from: the definition, the config as header.h5
// holds it, the digest of the initial state (definition 2) and the grains.
struct RunIdInputs {
  int definition = kRunIdDefinition;
  std::string config_ini;
  std::string initial_state;  // stateDigest of the state the run starts from
  std::vector<double> radius, mass;
};

// The id of `inputs` under their definition.
std::string runIdOf(const RunIdInputs& inputs);

// Whether `run_id` is the id of `inputs`, as the writer computed it (under
// definition 1, for a log written before numerics.pair_kernel left the
// identity, also the id with that key in it).
bool runIdNames(const std::string& run_id, const RunIdInputs& inputs);

// Definition 2's identity text: the keys the run of `config_ini` reads
// (runReadsKey), one "key = value" line each, sorted.
std::string readKeysIdentity(const std::string& config_ini);

// 16 hex digits of a state's content that makes the run: the cell, each
// grain's position, image, velocity and spin, the contacts' keys, springs
// and flags (not its step, forces or neighbour reference).
std::string stateDigest(const StateRecord& state);

// 16 lower-case hex digits of a macro series' content (CRC-64/XZ of its
// stream encoding): two logs or summaries of one series, bit for bit, hold
// one run, whatever ids they claim ("" for no rows).
std::string macroSeriesDigest(const std::vector<MacroRow>& rows);

// The tag of a run id that each block of a stream of format `stream_major`
// carries: the whole id in format 2, its low 32 bits in format 1; never 0
// (0 is a block of a log written before run ids). An empty id gives 0.
uint64_t streamTagOf(const std::string& run_id, int stream_major);

}  // namespace grainlog::log
