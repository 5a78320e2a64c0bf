#include "grainlog/reanalysis/fields/snapshot_view.h"

#include <cmath>
#include <unordered_map>

#include "grainlog/log_format/format_error.h"
#include "grainlog/vocabulary/contacts.h"

namespace grainlog::reanalysis {

SnapshotView::SnapshotView(const log::StateRecord& state) : state_(state) {
  std::unordered_map<uint32_t, uint32_t> index_of_id;
  for (size_t k = 0; k < state.grainCount(); ++k) index_of_id[state.id[k]] = static_cast<uint32_t>(k);
  contacts_.reserve(state.contact_key.size());
  for (size_t p = 0; p < state.contact_key.size(); ++p) {
    ContactView c;
    c.id_a = static_cast<uint32_t>(state.contact_key[p] >> 32);
    c.id_b = static_cast<uint32_t>(state.contact_key[p] & 0xffffffffu);
    const auto ia = index_of_id.find(c.id_a), ib = index_of_id.find(c.id_b);
    if (ia == index_of_id.end() || ib == index_of_id.end())
      throw log::FormatError("snapshot at step " + std::to_string(state.step) + ": contact with an unknown grain id");
    c.a = ia->second;
    c.b = ib->second;
    for (int d = 0; d < 2; ++d) {
      const double* s = d == 0 ? state.sx.data() : state.sy.data();
      double ds = s[c.b] - s[c.a];
      ds -= std::nearbyint(ds);  // nearest image
      c.branch[d] = ds * state.cell.h[d];
    }
    c.fn = p < state.contact_fn.size() ? state.contact_fn[p] : 0.0;
    c.ft = state.contact_ft[p];
    c.sliding = (state.contact_flags[p] & contact_flag::kSliding) != 0;
    contacts_.push_back(c);
  }
}

Vec2 SnapshotView::position(size_t k) const {
  return {state_.sx[k] * state_.cell.h[0], state_.sy[k] * state_.cell.h[1]};
}

Vec2 SnapshotView::unwrapped(size_t k) const {
  return {(state_.sx[k] + state_.image_x[k]) * state_.cell.h[0], (state_.sy[k] + state_.image_y[k]) * state_.cell.h[1]};
}

Vec2 SnapshotView::velocity(size_t k) const {
  return {state_.cell.hdot[0] * state_.sx[k] + state_.ux[k], state_.cell.hdot[1] * state_.sy[k] + state_.uy[k]};
}

}  // namespace grainlog::reanalysis
