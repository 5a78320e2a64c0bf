// Rattlers and the backbone coordination number (docs/model.md, "Rattlers and coordination").
// A rattler has fewer than `min_contacts` force-carrying contacts with
// non-rattlers (2 with friction, 3 without); removal is iterated until no
// grain qualifies, since removing one can make its neighbours rattlers.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace grainlog {

// A grain is a rattler when it has fewer force-carrying contacts with
// non-rattlers than this: 2 with friction (a frictional disk is held by
// two), 3 without.
inline int rattlerMinContacts(bool frictional) {
  return frictional ? 2 : 3;
}

struct Backbone {
  std::vector<uint8_t> rattler;  // per grain index
  long rattler_count = 0;
  long backbone_contacts = 0;     // force-carrying contacts between non-rattlers
  double rattler_fraction = 0.0;  // x0
  double z_star = 0.0;            // 2 Nc / (N (1 - x0)); 0 when every grain rattles
};

// `pair_i`, `pair_j` list the force-carrying contacts (one entry per contact).
Backbone findBackbone(size_t grain_count, const std::vector<uint32_t>& pair_i, const std::vector<uint32_t>& pair_j,
                      int min_contacts);

}  // namespace grainlog
