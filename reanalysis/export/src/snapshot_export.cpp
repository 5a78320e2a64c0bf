#include "grainlog/reanalysis/export/snapshot_export.h"

#include <stdexcept>

namespace grainlog::reanalysis {

ExportFormat parseExportFormat(const std::string& name) {
  if (name == "vtk") return ExportFormat::kVtk;
  if (name == "h5md") return ExportFormat::kH5md;
  if (name == "lammps-dump") return ExportFormat::kLammpsDump;
  if (name == "csv") return ExportFormat::kCsv;
  throw std::invalid_argument("--format " + name + ": must be vtk, h5md, lammps-dump or csv");
}

std::unique_ptr<SnapshotExporter> makeExporter(ExportFormat format, const std::string& out_dir,
                                               const ExportProvenance& provenance) {
  switch (format) {
    case ExportFormat::kVtk: return makeVtkExporter(out_dir);
    case ExportFormat::kH5md: return makeH5mdExporter(out_dir, provenance);
    case ExportFormat::kLammpsDump: return makeLammpsDumpExporter(out_dir);
    case ExportFormat::kCsv: return makeCsvExporter(out_dir);
  }
  throw std::invalid_argument("unknown export format");
}

}  // namespace grainlog::reanalysis
