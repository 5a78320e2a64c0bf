#include "grainlog/engine/protocols/observables.h"

#include <algorithm>
#include <cmath>

namespace grainlog {
namespace {

void forceCarryingPairs(const ContactStore& c, std::vector<uint32_t>& pi, std::vector<uint32_t>& pj) {
  for (size_t p = 0; p < c.size(); ++p)
    if ((c.flags[p] & contact_flag::kTouching) && c.fn[p] > 0.0) {
      pi.push_back(c.i[p]);
      pj.push_back(c.j[p]);
    }
}

}  // namespace

Backbone currentBackbone(const Simulation& sim, int min_contacts) {
  std::vector<uint32_t> pi, pj;
  forceCarryingPairs(sim.contacts(), pi, pj);
  return findBackbone(sim.grains().size(), pi, pj, min_contacts);
}

double deviator(const Simulation& sim) {
  const PeriodicCell& cell = sim.cell();
  const auto axial = [&](int a) {
    return cell.axis[a].control == AxisControl::kStress ? cell.axis[a].targetStress()
                                                        : sim.internalStress().component(a);
  };
  return axial(1) - axial(0);
}

double elasticEnergy(const Simulation& sim) {
  double e = 0.0;
  for (double d : sim.contacts().overlap) e += 0.5 * sim.law().kn() * d * d;
  return e;
}

MacroRow measureMacro(const Simulation& sim, const PhaseReference& ref, const MacroRow* previous) {
  const PeriodicCell& cell = sim.cell();
  const ContactStore& c = sim.contacts();
  MacroRow m;
  m.step = sim.stepCount();
  m.time = sim.time();
  const StressTensor stress = sim.internalStress().scaled(1.0 / ref.sigma3);
  m.sigma_xx = stress.xx;
  m.sigma_yy = stress.yy;
  m.sigma_xy = stress.xy;
  m.tau = deviator(sim) / ref.sigma3;
  m.eps1 = (ref.h_y0 - cell.h[1]) / ref.h_y0;
  m.dS_S0 = (cell.area() - ref.area0) / ref.area0;
  if (previous && m.time > previous->time) {
    const double rate = (m.eps1 - previous->eps1) / (m.time - previous->time);
    m.inertial_number = std::fabs(rate) * std::sqrt(sim.grains().meanMass() / ref.sigma3);
  }
  m.phi = sim.grains().solidArea() / cell.area();
  const Backbone backbone = currentBackbone(sim, rattlerMinContacts(sim.law().frictional()));
  m.z_star = backbone.z_star;
  m.rattler_fraction = backbone.rattler_fraction;
  long carrying = 0, sliding = 0;
  for (size_t p = 0; p < c.size(); ++p) {
    if (!(c.flags[p] & contact_flag::kTouching) || !(c.fn[p] > 0.0)) continue;
    ++carrying;
    if (c.flags[p] & contact_flag::kSliding) ++sliding;
  }
  m.contacts = carrying;
  m.sliding_fraction = carrying ? static_cast<double>(sliding) / static_cast<double>(carrying) : 0.0;
  m.kinetic_energy = sim.kinetic().energy;
  m.phase = ref.phase;
  return m;
}

EquilibriumMeasures measureEquilibrium(const Simulation& sim, int min_contacts, double sigma3) {
  const PeriodicCell& cell = sim.cell();
  const Grains& g = sim.grains();
  const ContactStore& c = sim.contacts();
  EquilibriumMeasures e;
  for (int a = 0; a < 2; ++a) {
    e.stress_error =
        std::max(e.stress_error, std::fabs(sim.internalStress().component(a) - cell.axis[a].targetStress()) / sigma3);
    e.cell_rate = std::max(e.cell_rate, std::fabs(cell.hdot[a] / cell.h[a]));
  }
  const double mbar = g.meanMass();
  e.cell_rate *= std::sqrt(mbar / sigma3);
  // Rattlers carry no load and move freely between rare collisions: they are
  // left out of both the velocity and the force measures.
  const Backbone backbone = currentBackbone(sim, min_contacts);
  double momentum2 = 0.0, backbone_mass = 0.0, force_sum = 0.0, fn_sum = 0.0;
  long grains = 0, contacts = 0;
  for (size_t k = 0; k < g.size(); ++k) {
    if (backbone.rattler[k]) continue;
    momentum2 += g.props.mass[k] * (g.state.ux[k] * g.state.ux[k] + g.state.uy[k] * g.state.uy[k]);
    backbone_mass += g.props.mass[k];
    force_sum += std::hypot(g.state.fx[k], g.state.fy[k]);
    ++grains;
  }
  // rho = 1: sqrt(sigma3 / rho) is the velocity scale.
  e.velocity_rms = backbone_mass > 0 ? std::sqrt(momentum2 / backbone_mass / sigma3) : 1.0;
  for (size_t p = 0; p < c.size(); ++p)
    if ((c.flags[p] & contact_flag::kTouching) && c.fn[p] > 0.0) {
      fn_sum += c.fn[p];
      ++contacts;
    }
  e.unbalanced_force = (grains > 0 && fn_sum > 0.0) ? (force_sum / grains) / (fn_sum / contacts) : 1.0;
  return e;
}

}  // namespace grainlog
