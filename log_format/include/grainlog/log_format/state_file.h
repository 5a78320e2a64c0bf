// A state record in one HDF5 file (h5ls, h5dump and h5py read it). Layout
// and versioning are documented in log_format/FORMAT.md. Files are written
// under a temporary name, flushed to disk and renamed into place, so a
// reader never sees a half-written file.
#pragma once

#include <string>
#include <vector>

#include "grainlog/log_format/format_error.h"
#include "grainlog/log_format/state_record.h"

namespace grainlog::log {

inline constexpr int kStateFormatMajor = 2;  // 2.0: /grains/fluctuating_velocity (1.x: velocity)
inline constexpr int kStateFormatMinor = 1;  // 2.1: run_id in a run log's snapshots

// program_version: the writer's version, recorded in the file.
void writeStateFile(const std::string& path, const StateRecord& state, const std::string& program_version);
StateRecord readStateFile(const std::string& path);
// Whether a state file is exact (precision float64, or a 1.0 file, which has
// no precision attribute), from its root attributes alone: no array is read.
bool isExactStateFile(const std::string& path);

// The run id a state file carries (a run log's snapshot; "" where it has
// none), from its root attributes alone.
std::string stateFileRunId(const std::string& path);

// The datasets of the grains' changing state (vocabulary/grain_state.h),
// in file order, as FORMAT.md's table gives them: its path, type ("float64
// or float32" where it follows the record's precision) and shape.
struct StateDataset {
  std::string path, type, shape;
};
std::vector<StateDataset> grainStateDatasets();

// True when the file begins with the HDF5 signature.
bool looksLikeHdf5(const std::string& path);

}  // namespace grainlog::log
