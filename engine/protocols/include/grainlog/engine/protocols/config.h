// Engine configuration: plain structs with in-class defaults (the paper's
// values). Units throughout: sigma3 = 1, Dmax = 1, 2D mass density rho = 1.
// The front end (engine/app) fills these from INI files and the command line;
// the engine never sees strings. validate() names the key and the value it
// rejects.
#pragma once

#include <cstdint>
#include <limits>
#include <string>

#include "grainlog/engine/physics/contact_law.h"
#include "grainlog/engine/physics/pair_pass_context.h"
#include "grainlog/engine/physics/periodic_cell.h"
#include "grainlog/vocabulary/words.h"

namespace grainlog {

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct GrainsConfig {
  int64_t count = 10000;    // number of disks N
  double size_ratio = 3.0;  // Dmax / Dmin; areas uniform in [Amin, ratio^2 Amin]
  int64_t seed = 1;         // seed of the size draw and of the random gas (>= 0)
  std::string from_file;    // start from a packing (ours .h5, LAMMPS data, CSV); empty: generate
  // A run folder whose preparation this run's biaxial test continues, from
  // its prepared.h5, exactly where that run's own biaxial test starts
  // (docs/model.md, "Protocols"); empty: none.
  std::string from_run;
};

struct ContactConfig {
  double kappa = 1000.0;         // kn / sigma3 (dimensionless stiffness level)
  double stiffness_ratio = 1.0;  // kt / kn
  double mu = 1.0;               // Coulomb friction coefficient of the biaxial test
  double damping_ratio = 0.98;   // zeta: normal viscous damping as a fraction of critical
  LeverArm lever_arm = LeverArm::kContactPoint;
  TangentialSpring tangential_spring = TangentialSpring::kRotate;
  // gamma_n = 2 zeta sqrt(kn m_ij) (ratio, with damping_ratio) or m_ij
  // damping_per_mass (per_mass: LAMMPS's gran/hooke/history gamma_n, 1/time).
  DampingForm damping_form = DampingForm::kRatio;
  double damping_per_mass = 0.0;
  // clamped: f_n >= 0; signed: the dashpot may pull (LAMMPS without limit_damping).
  NormalForceSign normal_force = NormalForceSign::kClamped;
  // The biaxial test's contacts: included, the relative velocity holds the
  // cell's motion hdot h^-1 l; excluded, the grains' own velocities only
  // (LAMMPS's fix nph). The preparation's contacts include it either way.
  CellMotionInContacts cell_motion = CellMotionInContacts::kIncluded;
};

struct TimeConfig {
  double step_factor = 1.0 / 25.0;  // dt = step_factor * sqrt(m_min / kn)
};

struct CellConfig {
  // Cell mass per stress-controlled axis, as a ratio to the total grain mass.
  // With the default the cell's own period is a small fraction of the elastic
  // wave crossing time (docs/validation.md measures its effect).
  double mass_ratio = 1e-3;
  // Viscous cell damping c_h as a damping ratio: c_h = 2 damping sqrt(M kn).
  double damping = 0.0;
  // The biaxial test's stress-controlled sides: the cell's equation of
  // motion (inertial, with mass_ratio and damping) or Berendsen's rescaling
  // (berendsen, LAMMPS's fix press/berendsen, with berendsen_time = its
  // Pdamp and bulk_modulus = its modulus). The preparation's cell is
  // inertial either way.
  CellDynamics control = CellDynamics::kInertial;
  double berendsen_time = 1.0;
  double bulk_modulus = 200.0;
};

struct NeighborConfig {
  double skin = 0.3;  // Verlet skin, in units of Dmin
};

struct PrepareConfig {
  double phi_initial = 0.4;       // packing fraction of the random dilute gas
  double inertial_number = 1e-2;  // cap on |hdot/h| sqrt(mbar/sigma3) while compressing
  // FIRE's steering alpha once the packing is near force balance
  // (physics/fire_relaxation.h, docs/model.md "Protocols"); 0: off, the
  // contacts' damping alone settles the packing (the paper's preparation).
  double fire_alpha = 0.0;
  double stress_tolerance = 1e-4;    // |sigma_aa - sigma3| / sigma3, each axis
  double velocity_tolerance = 1e-5;  // rms fluctuating velocity / sqrt(sigma3/rho)
  double force_tolerance = 1e-3;     // mean |net force| / mean normal force (non-rattlers)
  int64_t check_every = 200;         // steps between equilibrium checks
  int64_t max_steps = 20000000;      // give up (error) after this many prepare steps
};

// How the biaxial test drives a side of the cell is the cell's own
// AxisControl (physics/periodic_cell.h): at a stress (the cell's dynamics
// keep the packing's stress at the target), or at a prescribed strain rate
// (h follows exp(rate t) exactly; rate 0 holds it); the words are stress
// and strain.

struct BiaxialConfig {
  // The axial side (y): sigma1 ramped by dsigma1 per step (stress, the
  // paper's loading), or compressed at strain_rate (strain).
  AxisControl control = AxisControl::kStress;
  double strain_rate = 0.0;  // d eps1 / dt under strain control, compression positive (0: held fixed)
  // The lateral side (x): sigma3 held (stress), or moved at lateral_strain_rate (strain).
  AxisControl lateral_control = AxisControl::kStress;
  double lateral_strain_rate = 0.0;  // hdot_x / h_x under strain control, extension positive (0: held fixed)
  double dsigma1 = 1e-6;             // increment of sigma1 per time step, units of sigma3
  // A faster start (docs/model.md, "Protocols"): sigma1 raised by
  // early_dsigma1 per step until the imposed tau reaches early_until_tau,
  // by dsigma1 after; early_dsigma1 = 0: dsigma1 throughout (the paper's).
  double early_dsigma1 = 0.0;
  double early_until_tau = 0.0;
  double stop_tau = 4.0;               // stop when tau / sigma3 reaches this
  double stop_eps1 = 0.2;              // stop when the axial strain reaches this
  double stop_inertial_number = 2e-2;  // stop when I (over one macro interval) reaches this
};

enum class Protocol { kPrepare, kBiaxial, kPrepareThenBiaxial };

struct RunConfig {
  Protocol protocol = Protocol::kPrepareThenBiaxial;
  int64_t max_steps = 100000000;  // hard cap on the run's global step count (resuming counts from the start)
  int threads = 1;                // threads of the step; results do not depend on it
};

// What the run log keeps. full: snapshots every T and every d eps_p (what
// the multi-scale analysis needs); minimal: the stream (every slip onset,
// the macro series) and a snapshot every 100 T to resume from and to start
// chi4 windows at; no strain snapshots.
enum class LogProfile { kFull, kMinimal };

// How the strain-cadence snapshots (the bulk of a full log) keep their
// positions, velocities and forces: exactly, or rounded to float32 (about
// half the bytes; docs/tradeoffs.md measures what it costs the strain
// fields). Step-cadence snapshots, the points a run resumes from, stay
// float64 either way.
enum class SnapshotPrecision { kFloat64, kFloat32 };

struct OutputConfig {
  std::string dir = "out";    // everything a run writes goes there
  int64_t macro_every = 200;  // steps between macro samples (rows of macro.csv and of the log)
  // Snapshot cadences of the run log. Steps: 0 means 100 sqrt(N), the
  // paper's stress-rate window T in steps, so that every window T..16T has
  // snapshots at both ends. Strain: every this much axial strain in the
  // biaxial test (the paper's d eps_p = 1e-5); 0 turns it off.
  int64_t snapshot_every_steps = 0;
  double snapshot_every_eps1 = 1e-5;
  // The strain cadence pauses in dense flow: while the last macro sample's
  // I is at or above this.
  double snapshot_max_inertial_number = 1e-3;
  // Mantissa bits kept of the slip events' forces (23: float32 exactly;
  // 10: float16's relative precision, 2^-11).
  int event_force_bits = 10;
  LogProfile profile = LogProfile::kFull;
  SnapshotPrecision strain_snapshot_precision = SnapshotPrecision::kFloat64;
};

// The pair kernel's arithmetic and walk are the physics' own enums
// (Precision, PairKernel: physics/pair_pass_context.h).
struct NumericsConfig {
  double max_overlap = 0.2;  // stop with an error if an overlap exceeds this fraction of the smaller radius
  Precision precision = Precision::kDouble;
  PairKernel pair_kernel = PairKernel::kVector;
};

struct EngineConfig {
  GrainsConfig grains;
  ContactConfig contact;
  TimeConfig time;
  CellConfig cell;
  NeighborConfig neighbor;
  PrepareConfig prepare;
  BiaxialConfig biaxial;
  RunConfig run;
  OutputConfig output;
  NumericsConfig numerics;
};

// Throws ConfigError naming the first invalid key and its value.
void validate(const EngineConfig& config);

// cell.mass_ratio against the cell's oscillation period for a packing whose
// mean grain mass is `mean_over_min_mass` times its lightest (validate()
// applies it to generated packings; a packing from a file is checked with
// its own masses once read).
void checkCellInertia(const EngineConfig& config, double mean_over_min_mass);

// cell.berendsen_time and cell.bulk_modulus against the step and the
// test's ramp, for a packing whose lightest grain weighs `lightest_mass`
// (applied like checkCellInertia).
void checkBerendsenRelaxation(const EngineConfig& config, double lightest_mass);

// Each enum's words (config files, the command line, run.ini).
inline constexpr Words<Protocol, 3> kProtocolWords{{{Protocol::kPrepare, "prepare"},
                                                    {Protocol::kBiaxial, "biaxial"},
                                                    {Protocol::kPrepareThenBiaxial, "prepare+biaxial"}}};
inline constexpr Words<LeverArm, 2> kLeverArmWords{
    {{LeverArm::kContactPoint, "contact_point"}, {LeverArm::kRadius, "radius"}}};
inline constexpr Words<TangentialSpring, 2> kTangentialSpringWords{
    {{TangentialSpring::kRotate, "rotate"}, {TangentialSpring::kProject, "project"}}};
inline constexpr Words<DampingForm, 2> kDampingFormWords{
    {{DampingForm::kRatio, "ratio"}, {DampingForm::kPerMass, "per_mass"}}};
inline constexpr Words<NormalForceSign, 2> kNormalForceWords{
    {{NormalForceSign::kClamped, "clamped"}, {NormalForceSign::kSigned, "signed"}}};
inline constexpr Words<CellMotionInContacts, 2> kCellMotionWords{
    {{CellMotionInContacts::kIncluded, "included"}, {CellMotionInContacts::kExcluded, "excluded"}}};
inline constexpr Words<CellDynamics, 2> kCellControlWords{
    {{CellDynamics::kInertial, "inertial"}, {CellDynamics::kBerendsen, "berendsen"}}};
inline constexpr Words<AxisControl, 2> kAxisControlWords{
    {{AxisControl::kStress, "stress"}, {AxisControl::kStrainRate, "strain"}}};
inline constexpr Words<Precision, 2> kPrecisionWords{{{Precision::kDouble, "double"}, {Precision::kMixed, "mixed"}}};
inline constexpr Words<PairKernel, 2> kPairKernelWords{
    {{PairKernel::kVector, "vector"}, {PairKernel::kScalar, "scalar"}}};
inline constexpr Words<LogProfile, 2> kLogProfileWords{
    {{LogProfile::kFull, "full"}, {LogProfile::kMinimal, "minimal"}}};
inline constexpr Words<SnapshotPrecision, 2> kSnapshotPrecisionWords{
    {{SnapshotPrecision::kFloat64, "float64"}, {SnapshotPrecision::kFloat32, "float32"}}};

// output.snapshot_every_steps with 0 resolved to 100 sqrt(N) (full) or
// 100 times that (minimal).
int64_t snapshotEverySteps(const EngineConfig& config, size_t grain_count);
// output.snapshot_every_eps1, or 0 (off) in the minimal profile.
double snapshotEveryEps1(const EngineConfig& config);

}  // namespace grainlog
