// The vector pair kernel (numerics.pair_kernel = vector) against the scalar
// one, which evaluates one pair at a time: the same bits for every pair's
// results, every grain's force and torque and the pass's sums, under every
// contact law the vector kernel covers, on chunks whose last block is
// partial, on blocks where no pair touches, on one thread and on several.
#include <gtest/gtest.h>

#include <cstring>

#include "builders.h"
#include "grainlog/engine/physics/contact_forces.h"
#include "grainlog/vocabulary/contacts.h"
#include "same_bits.h"

using namespace grainlog;
using grainlog::testing::sameBits;

namespace {

struct LawCase {
  const char* name;
  LeverArm lever_arm;
  TangentialSpring spring;
};

const LawCase kLaws[] = {{"contact point, rotate", LeverArm::kContactPoint, TangentialSpring::kRotate},
                         {"contact point, project", LeverArm::kContactPoint, TangentialSpring::kProject},
                         {"radius, project", LeverArm::kRadius, TangentialSpring::kProject},
                         {"radius, rotate", LeverArm::kRadius, TangentialSpring::kRotate}};

ContactLaw lawOf(const LawCase& c) {
  return ContactLaw(1000.0, 800.0, 0.4, 0.5, c.lever_arm, c.spring);
}

// A gas squeezed into a stressed packing, so that contacts touch, slide,
// start to slide and open, with spins, and pairs reach across the boundary.
Simulation squeezedGas(const ContactLaw& law, int threads, PairKernel kernel, size_t grains = 1500) {
  PeriodicCell cell = scene::strainControlledCell(1, 1, -1.0, -0.8);
  Grains g = scene::randomGas(grains, 0.5, 0.2, 11, cell);
  SimulationSettings settings = scene::settingsWith(3e-4, threads);
  settings.pair_kernel = kernel;
  return Simulation(std::move(g), cell, law, settings);
}

void expectSamePairs(const ContactStore& a, const ContactStore& b) {
  EXPECT_TRUE(sameBits(a.fn, b.fn));
  EXPECT_TRUE(sameBits(a.ft, b.ft));
  EXPECT_TRUE(sameBits(a.overlap, b.overlap));
  EXPECT_TRUE(sameBits(a.force_x, b.force_x));
  EXPECT_TRUE(sameBits(a.force_y, b.force_y));
  EXPECT_EQ(a.flags, b.flags);
}

void expectSameGrainForces(const GrainState& a, const GrainState& b) {
  EXPECT_TRUE(sameBits(a.fx, b.fx));
  EXPECT_TRUE(sameBits(a.fy, b.fy));
  EXPECT_TRUE(sameBits(a.torque, b.torque));
}

void expectSameSums(const PairSums& a, const PairSums& b) {
  EXPECT_EQ(std::memcmp(&a.force_branch, &b.force_branch, sizeof(StressTensor)), 0);
  EXPECT_EQ(std::memcmp(&a.max_overlap_ratio, &b.max_overlap_ratio, sizeof(double)), 0);
  EXPECT_EQ(a.touching, b.touching);
  EXPECT_EQ(a.sliding, b.sliding);
  EXPECT_EQ(a.slip_onsets, b.slip_onsets);
}

// One pass of each kernel from the same state and history.
void expectOnePassAlike(const Simulation& sim, const std::array<double, 2>& rate, double tangential_dt) {
  ThreadTeam alone(1);
  ParallelPass serial(alone);
  Grains by_vector = sim.grains(), by_scalar = sim.grains();
  ContactStore vector_pairs = sim.contacts(), scalar_pairs = sim.contacts();
  ScatterPlan vector_plan = planScatter(vector_pairs, by_vector.size(), serial);
  ScatterPlan scalar_plan = vector_plan;
  GrainRecordSet vector_records, scalar_records;
  const PairPassContext on_vectors{sim.law(),     sim.cell().h,       rate,
                                   tangential_dt, Precision::kDouble, PairKernel::kVector};
  PairPassContext on_scalars = on_vectors;
  on_scalars.kernel = PairKernel::kScalar;
  const PairSums v =
      computePairForcesAndScatter(on_vectors, by_vector, vector_pairs, vector_plan, vector_records, serial);
  const PairSums s =
      computePairForcesAndScatter(on_scalars, by_scalar, scalar_pairs, scalar_plan, scalar_records, serial);
  EXPECT_FALSE(vector_records.records.empty()) << "the vector kernel did not run";
  EXPECT_TRUE(scalar_records.records.empty()) << "the scalar pass packed records";
  expectSamePairs(vector_pairs, scalar_pairs);
  expectSameGrainForces(by_vector.state, by_scalar.state);
  expectSameSums(v, s);
}

}  // namespace

TEST(VectorPairs, OnePassIsTheScalarKernelsBitsUnderEveryLaw) {
  for (const LawCase& c : kLaws) {
    SCOPED_TRACE(c.name);
    Simulation sim = squeezedGas(lawOf(c), 1, PairKernel::kScalar);
    bool partial_block = false;  // an odd pair count leaves a partial last block at any width
    for (int k = 1; k <= 1100; ++k) {
      ASSERT_TRUE(sim.step().ok());
      if (k < 700 || k % 50 != 0) continue;
      ASSERT_GT(sim.pairSums().touching, 1000);
      ASSERT_GT(sim.pairSums().sliding, 10) << "no contact on the cone: the sliding lanes go untested";
      partial_block = partial_block || sim.contacts().size() % 2 == 1;
      expectOnePassAlike(sim, {0.02, -0.01}, sim.dt());
      expectOnePassAlike(sim, {0.0, 0.0}, 0.0);  // priming: the spring is not advanced
    }
    EXPECT_TRUE(partial_block) << "choose a scene whose pair count is odd at some check";
  }
}

TEST(VectorPairs, ARunIsTheScalarRunBitForBit) {
  for (const LawCase& c : kLaws) {
    SCOPED_TRACE(c.name);
    Simulation vector = squeezedGas(lawOf(c), 1, PairKernel::kVector);
    Simulation scalar = squeezedGas(lawOf(c), 1, PairKernel::kScalar);
    long onsets = 0;
    for (int k = 0; k < 800; ++k) {
      ASSERT_TRUE(vector.step().ok());
      ASSERT_TRUE(scalar.step().ok());
      ASSERT_EQ(std::memcmp(&vector.internalStress(), &scalar.internalStress(), sizeof(StressTensor)), 0)
          << "step " << k;
      onsets += scalar.pairSums().slip_onsets;
    }
    EXPECT_GT(onsets, 100);
    // The records come from the drift; after a rebuild of the pairs, from the pass.
    EXPECT_GT(vector.neighbors().buildCount(), 2) << "no rebuild in the run: the records after one go untested";
    EXPECT_TRUE(sameBits(vector.grains().state.sx, scalar.grains().state.sx));
    EXPECT_TRUE(sameBits(vector.grains().state.uy, scalar.grains().state.uy));
    EXPECT_TRUE(sameBits(vector.grains().state.spin, scalar.grains().state.spin));
    expectSamePairs(vector.contacts(), scalar.contacts());
  }
}

TEST(VectorPairs, OnThreadsWithSharedGrainsAsOnOneThreadByScalar) {
  const ContactLaw law = lawOf(kLaws[0]);
  Simulation three = squeezedGas(law, 3, PairKernel::kVector);
  three.runtime().fixShares({0.25, 0.45, 0.3});
  Simulation scalar = squeezedGas(law, 1, PairKernel::kScalar);
  for (int k = 0; k < 600; ++k) {
    ASSERT_TRUE(three.step().ok());
    ASSERT_TRUE(scalar.step().ok());
  }
  EXPECT_TRUE(sameBits(three.grains().state.sx, scalar.grains().state.sx));
  EXPECT_TRUE(sameBits(three.grains().state.spin, scalar.grains().state.spin));
  expectSamePairs(three.contacts(), scalar.contacts());
  expectSameGrainForces(three.grains().state, scalar.grains().state);
}

// Hand-placed pairs: a first block in which nothing touches, a block with
// one touching lane, a partial last block; one pair across the boundary.
TEST(VectorPairs, BlocksWithoutContactsAndAPartialLastBlock) {
  PeriodicCell cell = scene::strainControlledCell(10.0, 10.0);
  std::vector<double> radii(13, 0.5);
  std::vector<std::array<double, 2>> at;
  for (int k = 0; k < 10; ++k) at.push_back({0.3 + 0.95 * k, 5.0 + (k % 2 ? 0.2 : 0.0)});  // a touching chain
  at.push_back({9.95, 2.0});
  at.push_back({0.9, 2.0});  // touches the one before across the boundary
  at.push_back({8.0, 0.5});  // within the list's reach of one grain: an odd pair count
  Grains g = scene::grainsAt(radii, at, cell);
  for (size_t k = 0; k < g.size(); ++k) scene::setVelocity(g, k, 0.01 * (k % 3), -0.02 * (k % 2), 0.1 * k);
  SimulationSettings settings = scene::settingsWith(1e-3, 1, 2.0);  // a wide skin lists far pairs
  Simulation sim(std::move(g), cell, lawOf(kLaws[1]), settings);
  const StepStatus status = sim.initialize();
  ASSERT_TRUE(status.ok()) << status.message;
  const ContactStore& c = sim.contacts();
  ASSERT_EQ(c.size() % 2, 1u) << c.size() << " pairs: the last block is full";
  size_t touching = 0;
  for (uint8_t f : c.flags) touching += (f & contact_flag::kTouching) ? 1 : 0;
  ASSERT_GT(touching, 0u);
  ASSERT_LT(touching, c.size() / 2) << "too many touching pairs for blocks without a contact";
  expectOnePassAlike(sim, {0.1, -0.05}, sim.dt());
}
