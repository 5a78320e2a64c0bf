#include "grainlog/engine/packings/packing_state.h"

namespace grainlog {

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
  static_cast<GrainState&>(s) = g.state;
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
  p.grains.state = static_cast<const GrainState&>(s);
  p.cell = cellFromRecord(s.cell);
  p.history = {s.contact_key, s.contact_ft, s.contact_flags};
  return p;
}

}  // namespace grainlog
