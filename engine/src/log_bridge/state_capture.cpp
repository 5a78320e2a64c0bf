#include "grainlog/engine/log_bridge/state_capture.h"

namespace grainlog {
namespace {

log::CellRecord cellRecord(const PeriodicCell& cell) {
  log::CellRecord c;
  c.h = cell.h;
  c.hdot = cell.hdot;
  c.hddot = cell.hddot;
  for (int a = 0; a < 2; ++a) {
    c.control[a] = static_cast<int32_t>(cell.axis[a].control);
    c.stress_start[a] = cell.axis[a].stress_start;
    c.stress_increment[a] = cell.axis[a].stress_increment;
    c.ramp_step[a] = cell.axis[a].ramp_step;
    c.strain_rate[a] = cell.axis[a].strain_rate;
  }
  c.mass = cell.mass;
  c.damping = cell.damping;
  c.max_strain_rate = cell.max_strain_rate;
  return c;
}

PeriodicCell cellFromRecord(const log::CellRecord& c) {
  PeriodicCell cell;
  cell.h = c.h;
  cell.hdot = c.hdot;
  cell.hddot = c.hddot;
  for (int a = 0; a < 2; ++a) {
    cell.axis[a].control = c.control[a] == 1 ? AxisControl::kStrainRate : AxisControl::kStress;
    cell.axis[a].stress_start = c.stress_start[a];
    cell.axis[a].stress_increment = c.stress_increment[a];
    cell.axis[a].ramp_step = c.ramp_step[a];
    cell.axis[a].strain_rate = c.strain_rate[a];
  }
  cell.mass = c.mass;
  cell.damping = c.damping;
  cell.max_strain_rate = c.max_strain_rate;
  return cell;
}

void copyGrains(const Grains& g, log::StateRecord& s) {
  s.id = g.props.id;
  s.radius = g.props.radius;
  s.mass = g.props.mass;
  s.sx = g.state.sx;
  s.sy = g.state.sy;
  s.image_x = g.state.image_x;
  s.image_y = g.state.image_y;
  s.ux = g.state.ux;
  s.uy = g.state.uy;
  s.spin = g.state.spin;
  s.fx = g.state.fx;
  s.fy = g.state.fy;
  s.torque = g.state.torque;
}

// In the order of ContactStore::history(): the touching pairs by key.
std::vector<double> touchingNormalForces(const ContactStore& c) {
  std::vector<double> fn;
  for (size_t p = 0; p < c.size(); ++p)
    if (c.flags[p] & contact_flag::kTouching) fn.push_back(c.fn[p]);
  return fn;
}

}  // namespace

log::StateRecord captureState(const Simulation& sim, const PhaseReference& reference, double next_snapshot_eps1) {
  log::StateRecord s;
  s.step = sim.stepCount();
  s.dt = sim.dt();
  s.phase = reference.phase;
  s.phase_start_step = reference.start_step;
  s.reference_h_y0 = reference.h_y0;
  s.reference_area0 = reference.area0;
  s.next_snapshot_eps1 = next_snapshot_eps1;
  s.cell = cellRecord(sim.cell());
  copyGrains(sim.grains(), s);
  const ContactHistory h = sim.contacts().history();
  s.contact_key = h.key;
  s.contact_ft = h.ft;
  s.contact_flags = h.flags;
  s.contact_fn = touchingNormalForces(sim.contacts());
  s.neighbor_sx = sim.neighbors().referenceX();
  s.neighbor_sy = sim.neighbors().referenceY();
  s.neighbor_h = sim.neighbors().referenceH();
  return s;
}

Simulation restoreSimulation(const log::StateRecord& state, const ContactLaw& law, const SimulationSettings& settings,
                             StepStatus& status) {
  Packing p = packingFromState(state);
  Simulation sim(std::move(p.grains), p.cell, law, settings);
  sim.setStepCount(state.step);
  status = sim.restore(state.neighbor_sx, state.neighbor_sy, state.neighbor_h, p.history);
  sim.contacts().carryNormalForces(state.contact_key, state.contact_fn);
  return sim;
}

log::StateRecord stateFromPacking(const Packing& packing) {
  log::StateRecord s;
  s.phase = "packing";
  s.reference_h_y0 = packing.cell.h[1];
  s.reference_area0 = packing.cell.area();
  s.cell = cellRecord(packing.cell);
  copyGrains(packing.grains, s);
  s.contact_key = packing.history.key;
  s.contact_ft = packing.history.ft;
  s.contact_flags = packing.history.flags;
  return s;
}

Packing packingFromState(const log::StateRecord& s) {
  Packing p;
  p.grains = Grains(s.radius, s.mass);
  GrainState& g = p.grains.state;
  g.sx = s.sx;
  g.sy = s.sy;
  g.image_x = s.image_x;
  g.image_y = s.image_y;
  g.ux = s.ux;
  g.uy = s.uy;
  g.spin = s.spin;
  g.fx = s.fx;
  g.fy = s.fy;
  g.torque = s.torque;
  p.cell = cellFromRecord(s.cell);
  p.history = {s.contact_key, s.contact_ft, s.contact_flags};
  return p;
}

Packing packingFromSimulation(const Simulation& sim) {
  Packing p;
  p.grains = sim.grains();
  p.cell = sim.cell();
  p.history = sim.contacts().history();
  return p;
}

}  // namespace grainlog
