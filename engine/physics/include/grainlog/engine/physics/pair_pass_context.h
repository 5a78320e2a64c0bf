// What a pair pass evaluates with (PairPassContext) and the choices it
// carries: the kernel's arithmetic, how it walks the pairs and whether a
// contact sees the cell's motion. Apart from the pass itself
// (contact_forces.h), so that the config (these are its words) and the
// vector kernel take these alone.
#pragma once

#include <array>
#include <cstdint>

#include "grainlog/engine/physics/contact_law.h"

namespace grainlog {

// The arithmetic of the pair kernel (numerics.precision): double, or mixed
// (each contact's geometry and force in float; positions, the tangential
// spring, torques and every sum in double). Both are the same bits on any
// thread count; docs/tradeoffs.md has what mixed costs in accuracy.
enum class Precision { kDouble, kMixed };

// How the pair pass walks the pairs (numerics.pair_kernel): a vector
// register's width at a time (engine/physics/src/vector_pairs.h), or one
// at a time. Each lane does the scalar kernel's operations in its order, so
// the bits are the same; the scalar kernel is the reference the tests hold
// the vector one to, and the only one for mixed precision and for
// frictionless laws.
enum class PairKernel { kVector, kScalar };

// Whether a pass evaluates its pairs on the vector kernel, reading the
// grains' records: asked for, and one there is (double precision, a
// frictional law).
bool usesVectorKernel(PairKernel kernel, Precision precision, const ContactLaw& law);

// Whether a contact's relative velocity holds the cell's homogeneous
// motion, hdot h^-1 l: included, the contact points' true relative
// velocity; excluded, the grains' own velocities alone, as LAMMPS's fix nph
// sees them (its barostat moves the positions, not the velocities the pair
// style reads), so that no contact damps the cell's motion.
enum class CellMotionInContacts { kIncluded, kExcluded };

// What a pair pass evaluates with, built once per pass by its caller: the
// law, the cell's sides h and affine rate hdot / h, the time over which the
// tangential springs are incremented (dt in a step, 0 when forces are only
// being primed), the kernel and its arithmetic, and the step the pass
// belongs to (the records its drift wrote are current for it).
struct PairPassContext {
  ContactLaw law;
  std::array<double, 2> h{};
  std::array<double, 2> rate{};
  double tangential_dt = 0.0;
  Precision precision = Precision::kDouble;
  PairKernel kernel = PairKernel::kVector;
  int64_t step = 0;
  bool forces_cleared = false;  // the grains' forces and torques are zero already (the step's drift cleared them)

  bool onVectors() const;
};

}  // namespace grainlog
