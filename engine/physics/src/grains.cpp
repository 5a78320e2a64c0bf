#include "grainlog/engine/physics/grains.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace grainlog {

Grains::Grains(const std::vector<double>& radii, double density) {
  std::vector<double> masses(radii.size());
  for (size_t i = 0; i < radii.size(); ++i) masses[i] = density * M_PI * radii[i] * radii[i];
  *this = Grains(radii, masses);
}

Grains::Grains(const std::vector<double>& radii, const std::vector<double>& masses) {
  if (radii.size() != masses.size()) throw std::invalid_argument("Grains: radii and masses differ in length");
  const size_t n = radii.size();
  props.id.resize(n);
  std::iota(props.id.begin(), props.id.end(), 0u);
  props.radius = radii;
  props.mass = masses;
  props.inv_mass.resize(n);
  props.inv_inertia.resize(n);
  for (size_t i = 0; i < n; ++i) {
    props.inv_mass[i] = 1.0 / masses[i];
    props.inv_inertia[i] = 2.0 / (masses[i] * radii[i] * radii[i]);
  }
  for (auto* v : {&state.sx, &state.sy, &state.ux, &state.uy, &state.spin, &state.fx, &state.fy, &state.torque})
    v->assign(n, 0.0);
  state.image_x.assign(n, 0);
  state.image_y.assign(n, 0);
}

double Grains::totalMass() const {
  return std::accumulate(props.mass.begin(), props.mass.end(), 0.0);
}

double Grains::minMass() const {
  return *std::min_element(props.mass.begin(), props.mass.end());
}

double Grains::maxRadius() const {
  return *std::max_element(props.radius.begin(), props.radius.end());
}

void clearForces(GrainState& s, size_t begin, size_t end) {
  std::fill(s.fx.begin() + begin, s.fx.begin() + end, 0.0);
  std::fill(s.fy.begin() + begin, s.fy.begin() + end, 0.0);
  std::fill(s.torque.begin() + begin, s.torque.begin() + end, 0.0);
}

double Grains::minRadius() const {
  return *std::min_element(props.radius.begin(), props.radius.end());
}

double Grains::solidArea() const {
  double area = 0.0;
  for (double r : props.radius) area += M_PI * r * r;
  return area;
}

}  // namespace grainlog
