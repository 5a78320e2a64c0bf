// A snapshot (log_format's StateRecord) seen as geometry: where each grain
// is in the periodic cell, how far it has moved (unwrapped), how fast, and
// each contact as a branch vector with its forces.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "grainlog/log_format/state_record.h"

namespace grainlog::reanalysis {

using Vec2 = std::array<double, 2>;

struct ContactView {
  uint32_t a = 0, b = 0;  // storage indices of the grains (ids: key)
  uint32_t id_a = 0, id_b = 0;
  Vec2 branch{0, 0};  // from a's centre to b's nearest image
  double fn = 0, ft = 0;
  bool sliding = false;
};

class SnapshotView {
 public:
  explicit SnapshotView(const log::StateRecord& state);

  const log::StateRecord& state() const { return state_; }
  size_t grainCount() const { return state_.grainCount(); }
  Vec2 cellSize() const { return state_.cell.h; }

  Vec2 position(size_t k) const;   // in [0, hx) x [0, hy)
  Vec2 unwrapped(size_t k) const;  // h (s + image): continuous in time
  Vec2 velocity(size_t k) const;   // hdot s + u: affine plus fluctuating
  Vec2 fluctuatingVelocity(size_t k) const { return {state_.ux[k], state_.uy[k]}; }

  // Touching contacts, in key order; fn is 0 where the snapshot lacks it.
  const std::vector<ContactView>& contacts() const { return contacts_; }

 private:
  const log::StateRecord& state_;
  std::vector<ContactView> contacts_;
};

}  // namespace grainlog::reanalysis
