#include "grainlog/vocabulary/rattlers.h"

namespace grainlog {

Backbone findBackbone(size_t grain_count, const std::vector<uint32_t>& pair_i, const std::vector<uint32_t>& pair_j,
                      int min_contacts) {
  Backbone b;
  b.rattler.assign(grain_count, 0);
  // Adjacency in compressed rows, to update neighbours when a grain goes.
  std::vector<uint32_t> offset(grain_count + 1, 0), degree(grain_count, 0);
  for (size_t c = 0; c < pair_i.size(); ++c) {
    ++degree[pair_i[c]];
    ++degree[pair_j[c]];
  }
  for (size_t g = 0; g < grain_count; ++g) offset[g + 1] = offset[g] + degree[g];
  std::vector<uint32_t> neighbor(offset.back());
  std::vector<uint32_t> cursor(offset.begin(), offset.end() - 1);
  for (size_t c = 0; c < pair_i.size(); ++c) {
    neighbor[cursor[pair_i[c]]++] = pair_j[c];
    neighbor[cursor[pair_j[c]]++] = pair_i[c];
  }
  std::vector<uint32_t> pending;
  for (uint32_t g = 0; g < grain_count; ++g)
    if (degree[g] < static_cast<uint32_t>(min_contacts)) {
      b.rattler[g] = 1;
      pending.push_back(g);
    }
  while (!pending.empty()) {
    const uint32_t g = pending.back();
    pending.pop_back();
    for (uint32_t e = offset[g]; e < offset[g + 1]; ++e) {
      const uint32_t other = neighbor[e];
      if (b.rattler[other]) continue;
      if (--degree[other] < static_cast<uint32_t>(min_contacts)) {
        b.rattler[other] = 1;
        pending.push_back(other);
      }
    }
  }
  for (uint8_t r : b.rattler) b.rattler_count += r;
  for (size_t c = 0; c < pair_i.size(); ++c)
    if (!b.rattler[pair_i[c]] && !b.rattler[pair_j[c]]) ++b.backbone_contacts;
  const double n = static_cast<double>(grain_count);
  b.rattler_fraction = grain_count ? static_cast<double>(b.rattler_count) / n : 0.0;
  const double backbone_grains = n - static_cast<double>(b.rattler_count);
  b.z_star = backbone_grains > 0 ? 2.0 * static_cast<double>(b.backbone_contacts) / backbone_grains : 0.0;
  return b;
}

}  // namespace grainlog
