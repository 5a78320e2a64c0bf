// Engine configuration: plain structs whose members are the config keys,
// with their defaults (the paper's values), made from the key table
// (vocabulary/config_keys.def). Units throughout: sigma3 = 1, Dmax = 1, 2D
// mass density rho = 1. The front end (engine/app) fills these from INI
// files and the command line; the engine never sees strings. validate()
// names the key and the value it rejects.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <type_traits>

#include "grainlog/engine/physics/contact_law.h"
#include "grainlog/engine/physics/pair_pass_context.h"
#include "grainlog/engine/physics/periodic_cell.h"
#include "grainlog/vocabulary/config_keys.h"
#include "grainlog/vocabulary/words.h"

namespace grainlog {

enum class Protocol { kPrepare, kBiaxial, kPrepareThenBiaxial };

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

// The word table of each word key's enum, found by the enum's type.
constexpr const auto& wordsOf(Protocol) { return kProtocolWords; }
constexpr const auto& wordsOf(LeverArm) { return kLeverArmWords; }
constexpr const auto& wordsOf(TangentialSpring) { return kTangentialSpringWords; }
constexpr const auto& wordsOf(DampingForm) { return kDampingFormWords; }
constexpr const auto& wordsOf(NormalForceSign) { return kNormalForceWords; }
constexpr const auto& wordsOf(CellMotionInContacts) { return kCellMotionWords; }
constexpr const auto& wordsOf(CellDynamics) { return kCellControlWords; }
constexpr const auto& wordsOf(AxisControl) { return kAxisControlWords; }
constexpr const auto& wordsOf(Precision) { return kPrecisionWords; }
constexpr const auto& wordsOf(PairKernel) { return kPairKernelWords; }
constexpr const auto& wordsOf(LogProfile) { return kLogProfileWords; }
constexpr const auto& wordsOf(SnapshotPrecision) { return kSnapshotPrecisionWords; }

// A key's default as its member's value: a word key's enum value from its
// word (a word its table lacks fails the test of the key table).
template <typename T, typename Default>
T configDefault(const Default& value) {
  if constexpr (std::is_enum_v<T>) {
    const std::optional<T> word = valueOf(wordsOf(T{}), value);
    return word ? *word : T{};
  } else {
    return T(value);
  }
}

// The config: one struct per INI section, one member per key, each
// declared with its default, unit, check and meaning in the key table
// (vocabulary/config_keys.def) and named as its key: [contact] kappa is
// config.contact.kappa. How the biaxial test drives a side of the cell is
// the cell's own AxisControl (physics/periodic_cell.h); the pair kernel's
// arithmetic and walk are the physics' Precision and PairKernel
// (physics/pair_pass_context.h).
#define GRAINLOG_WORDS(Enum) Enum
#define GRAINLOG_CONFIG_SECTION(section, Struct) struct Struct {
#define GRAINLOG_CONFIG_KEY(section, name, Type, default_value, ...) \
  Type name = configDefault<Type>(default_value);
#define GRAINLOG_CONFIG_SECTION_END(section) \
  }                                          \
  ;
#include "grainlog/vocabulary/config_keys.def"
#undef GRAINLOG_CONFIG_SECTION
#undef GRAINLOG_CONFIG_KEY
#undef GRAINLOG_CONFIG_SECTION_END

struct EngineConfig {
#define GRAINLOG_CONFIG_SECTION(section, Struct) Struct section;
#define GRAINLOG_CONFIG_KEY(...)
#define GRAINLOG_CONFIG_SECTION_END(section)
#include "grainlog/vocabulary/config_keys.def"
#undef GRAINLOG_CONFIG_SECTION
#undef GRAINLOG_CONFIG_KEY
#undef GRAINLOG_CONFIG_SECTION_END
};
#undef GRAINLOG_WORDS

// Each key's value as a config writes it ("section.key" -> text).
ConfigValues configValues(const EngineConfig& config);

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

// output.snapshot_every_steps with 0 resolved to 100 sqrt(N) (full) or
// 100 times that (minimal).
int64_t snapshotEverySteps(const EngineConfig& config, size_t grain_count);
// output.snapshot_every_eps1, or 0 (off) in the minimal profile.
double snapshotEveryEps1(const EngineConfig& config);

}  // namespace grainlog
