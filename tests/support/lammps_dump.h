// LAMMPS's side of the engine-against-LAMMPS tests: its dump frames and
// thermo rows (tests/lammps_reference, made by its make_reference.sh), and
// the distance between two states in units of the reference's own scales.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace lammps_dump {

// One dump frame, by LAMMPS id: x y ix iy vx vy omegaz fx fy tqz, with x
// and y measured from the box's lower corner (a Berendsen box moves it).
struct Frame {
  int64_t step = 0;
  std::array<double, 2> box{0.0, 0.0};  // lx, ly
  std::map<int, std::array<double, 10>> atoms;
};

inline std::vector<Frame> readDump(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::vector<Frame> frames;
  std::array<double, 2> lo{0.0, 0.0};
  std::string line;
  while (std::getline(in, line)) {
    if (line == "ITEM: TIMESTEP") {
      frames.emplace_back();
      std::getline(in, line);
      frames.back().step = std::stoll(line);
    } else if (line.rfind("ITEM: BOX BOUNDS", 0) == 0) {
      for (int k = 0; k < 3; ++k) {
        double a = 0, b = 0;
        std::getline(in, line);
        std::istringstream(line) >> a >> b;
        if (k < 2) {
          lo[k] = a;
          frames.back().box[k] = b - a;
        }
      }
    } else if (line.rfind("ITEM: ATOMS id x y ix iy vx vy omegaz fx fy tqz", 0) == 0) {
      while (in.peek() != 'I' && std::getline(in, line)) {
        std::istringstream row(line);
        int id;
        std::array<double, 10> v;
        row >> id;
        for (double& x : v) row >> x;
        v[0] -= lo[0];
        v[1] -= lo[1];
        frames.back().atoms[id] = v;
      }
    }
  }
  return frames;
}

// A copy, so that frameAt(readDump(path), step) outlives the frames read.
inline Frame frameAt(const std::vector<Frame>& frames, int64_t step) {
  for (const Frame& f : frames)
    if (f.step == step) return f;
  ADD_FAILURE() << "no frame at step " << step;
  return {};
}

// Largest difference of each quantity, over the rms of the reference's
// (positions: over the largest diameter).
struct Distance {
  double position = 0, velocity = 0, spin = 0, force = 0, torque = 0;
};

inline double rms(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x * x;
  return std::sqrt(s / static_cast<double>(v.size()));
}

// `value(id)` gives the other state's row for LAMMPS id `id`; unwrapped
// positions use `cell` (the sides) for the image counts of both.
template <typename Value>
Distance distance(const Frame& reference, std::array<double, 2> cell, double dmax, Value value) {
  Distance d;
  std::vector<double> v, w, f, t;
  for (const auto& [id, a] : reference.atoms) {
    v.insert(v.end(), {a[4], a[5]});
    w.push_back(a[6]);
    f.insert(f.end(), {a[7], a[8]});
    t.push_back(a[9]);
  }
  const double rv = rms(v), rw = rms(w), rf = rms(f), rt = rms(t);
  for (const auto& [id, a] : reference.atoms) {
    const std::array<double, 10> b = value(id);
    for (int k = 0; k < 2; ++k) {
      const double xa = a[k] + a[2 + k] * cell[k], xb = b[k] + b[2 + k] * cell[k];
      d.position = std::max(d.position, std::fabs(xa - xb) / dmax);
      d.velocity = std::max(d.velocity, std::fabs(a[4 + k] - b[4 + k]) / rv);
      d.force = std::max(d.force, std::fabs(a[7 + k] - b[7 + k]) / rf);
    }
    d.spin = std::max(d.spin, std::fabs(a[6] - b[6]) / rw);
    d.torque = std::max(d.torque, std::fabs(a[9] - b[9]) / rt);
  }
  return d;
}

// The bound on the engine's distance from LAMMPS where round-off alone
// separates them: `seeds` (30) times the larger of two drifts that
// round-off seeds (LAMMPS newton on against off; the engine against itself
// with dt one unit in the last place apart), never below 1e-9 (the
// measurement is in tests/test_lammps_trajectory.cpp's header).
inline double roundOffBound(double lammps_drift, double engine_drift, double seeds = 30.0) {
  return std::max(1e-9, seeds * std::max(lammps_drift, engine_drift));
}

// A Berendsen run's thermo rows (berendsen.in): step -> the barostat's
// pxx, pyy (before the step's rescaling), lx, ly, ke per disk.
using ThermoRow = std::array<double, 5>;
inline std::map<int64_t, ThermoRow> readThermoRows(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::map<int64_t, ThermoRow> rows;
  int64_t step;
  ThermoRow r;
  while (in >> step >> r[0] >> r[1] >> r[2] >> r[3] >> r[4]) rows[step] = r;
  return rows;
}

inline double readNumber(const std::string& path) {
  std::ifstream in(path);
  double x = 0;
  EXPECT_TRUE(in >> x) << path;
  return x;
}

}  // namespace lammps_dump
