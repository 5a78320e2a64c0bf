// Packings in and out: the engine's own state file (HDF5, log_format), a
// LAMMPS data file (atom_style sphere) and a CSV grain table. The format of
// an input is chosen by content (HDF5 signature, LAMMPS header) or
// extension (.csv); of an output by extension (.h5, .data/.lmp, .csv).
//
// Masses. Our disks have 2D density 1: m = pi R^2. LAMMPS atom_style sphere
// stores a 3D density and computes m = (4/3) pi R^3 density even in 2D runs.
// Export writes density = m / ((4/3) pi R^3) = 3 / (4 R) for our disks, so
// LAMMPS gets the same masses; import keeps the masses LAMMPS would compute.
// LAMMPS gives spheres I = (2/5) m R^2; ours are disks, I = m R^2 / 2.
#pragma once

#include <array>
#include <string>

#include "grainlog/engine/physics/contact_store.h"
#include "grainlog/engine/physics/grains.h"
#include "grainlog/engine/physics/periodic_cell.h"

namespace grainlog {

struct Packing {
  Grains grains;           // radii, masses, positions, images, velocities, spins
  PeriodicCell cell;       // h and hdot; loading comes from the protocol
  ContactHistory history;  // tangential history (own state files only)
};

// Grain k's total velocity: the cell's affine velocity hdot s plus the
// fluctuating u. What every exported file calls vx, vy.
inline std::array<double, 2> totalVelocity(const Packing& p, size_t k) {
  return {p.cell.hdot[0] * p.grains.state.sx[k] + p.grains.state.ux[k],
          p.cell.hdot[1] * p.grains.state.sy[k] + p.grains.state.uy[k]};
}

enum class PackingFormat { kState, kLammpsData, kCsv };

// Throws InputError naming the file, the line and the field at fault.
Packing loadPacking(const std::string& path);
PackingFormat detectPackingFormat(const std::string& path);
PackingFormat formatForOutput(const std::string& path);

void writeLammpsData(const std::string& path, const Packing& packing);
Packing readLammpsData(const std::string& path);
void writeCsvTable(const std::string& path, const Packing& packing);
Packing readCsvTable(const std::string& path);
Packing readStatePacking(const std::string& path);

// Writes in the format the extension names (own state files via log_format).
void writePacking(const std::string& path, const Packing& packing, const std::string& program_version);

}  // namespace grainlog
