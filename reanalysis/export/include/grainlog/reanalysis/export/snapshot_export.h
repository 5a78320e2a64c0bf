// Snapshots out to the tools researchers already use: ParaView (VTK .vtu
// and a .pvd series), MDAnalysis and VMD (H5MD), OVITO (LAMMPS dump) and
// spreadsheets (CSV). An exporter receives snapshots in step order and
// writes into one directory.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "grainlog/reanalysis/fields/snapshot_view.h"

namespace grainlog::reanalysis {

enum class ExportFormat { kVtk, kH5md, kLammpsDump, kCsv };

// Throws std::invalid_argument naming the value and the choices.
ExportFormat parseExportFormat(const std::string& name);

class SnapshotExporter {
 public:
  virtual ~SnapshotExporter() = default;
  // `time` = step * dt of the run.
  virtual void add(const SnapshotView& snapshot, double time) = 0;
  // Closes the series; the files written, in order.
  virtual std::vector<std::string> finish() = 0;
};

// Who and what made an export (H5MD records both).
struct ExportProvenance {
  std::string author = "unknown";
  std::string creator_version = "unknown";
};

std::unique_ptr<SnapshotExporter> makeExporter(ExportFormat format, const std::string& out_dir,
                                               const ExportProvenance& provenance = {});

std::unique_ptr<SnapshotExporter> makeVtkExporter(const std::string& out_dir);
std::unique_ptr<SnapshotExporter> makeH5mdExporter(const std::string& out_dir, const ExportProvenance& provenance);
std::unique_ptr<SnapshotExporter> makeLammpsDumpExporter(const std::string& out_dir);
std::unique_ptr<SnapshotExporter> makeCsvExporter(const std::string& out_dir);

}  // namespace grainlog::reanalysis
