#include "grainlog/reanalysis/reductions/susceptibility.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "grainlog/vocabulary/contacts.h"

namespace grainlog::reanalysis {

namespace {

using contact_flag::kSliding;
using contact_flag::kTouching;

bool inNetwork(const StuckContacts& c, size_t k, Network n) {
  return n == Network::kAll || (n == Network::kMajor) == (c.major[k] != 0);
}

}  // namespace

const char* networkName(Network n) {
  switch (n) {
    case Network::kAll: return "all";
    case Network::kMajor: return "major";
    case Network::kMinor: return "minor";
  }
  return "?";
}

size_t StuckContacts::count(Network n) const {
  size_t c = 0;
  for (size_t k = 0; k < key.size(); ++k) c += inNetwork(*this, k, n);
  return c;
}

StuckContacts stuckContacts(const log::StateRecord& s, NetworkSplit split) {
  if (s.contact_fn.size() != s.contact_key.size())
    throw std::invalid_argument("the snapshot at step " + std::to_string(s.step) +
                                " holds no normal forces: the major and minor networks cannot be told apart");
  if (split == NetworkSplit::kForceSize && s.contact_ft.size() != s.contact_key.size())
    throw std::invalid_argument("the snapshot at step " + std::to_string(s.step) +
                                " holds no tangential forces: the networks cannot be split by |f|");
  const auto force = [&](size_t k) {
    return split == NetworkSplit::kNormalForce ? s.contact_fn[k] : std::hypot(s.contact_fn[k], s.contact_ft[k]);
  };
  double sum = 0.0;
  size_t touching = 0;
  for (size_t k = 0; k < s.contact_key.size(); ++k)
    if (s.contact_flags[k] & kTouching) {
      sum += force(k);
      ++touching;
    }
  const double mean = touching ? sum / static_cast<double>(touching) : 0.0;
  StuckContacts c;
  c.step = s.step;
  for (size_t k = 0; k < s.contact_key.size(); ++k)
    if ((s.contact_flags[k] & kTouching) && !(s.contact_flags[k] & kSliding)) {
      c.key.push_back(s.contact_key[k]);
      c.major.push_back(force(k) > mean);
    }
  return c;
}

std::vector<int64_t> firstOnsets(const StuckContacts& contacts, const std::vector<Onset>& onsets) {
  std::vector<int64_t> first(contacts.key.size(), kNeverSlid);
  auto e = std::upper_bound(onsets.begin(), onsets.end(), contacts.step,
                            [](int64_t step, const Onset& o) { return step < o.step; });
  for (; e != onsets.end(); ++e) {
    const auto it = std::lower_bound(contacts.key.begin(), contacts.key.end(), e->key);
    if (it == contacts.key.end() || *it != e->key) continue;
    int64_t& f = first[static_cast<size_t>(it - contacts.key.begin())];
    f = std::min(f, e->step);
  }
  return first;
}

void markOpenedAsSlid(const StuckContacts& contacts, const log::StateRecord& later, std::vector<int64_t>& first) {
  for (size_t k = 0; k < contacts.key.size(); ++k) {
    const auto it = std::lower_bound(later.contact_key.begin(), later.contact_key.end(), contacts.key[k]);
    const bool touching = it != later.contact_key.end() && *it == contacts.key[k] &&
                          (later.contact_flags[static_cast<size_t>(it - later.contact_key.begin())] & kTouching);
    if (!touching) first[k] = std::min(first[k], later.step);
  }
}

size_t slidCount(const StuckContacts& contacts, const std::vector<int64_t>& first, int64_t step_end, Network n) {
  size_t slid = 0;
  for (size_t k = 0; k < first.size(); ++k) slid += inNetwork(contacts, k, n) && first[k] <= step_end;
  return slid;
}

double overlapFromCounts(size_t contacts, size_t slid) {
  return contacts ? static_cast<double>(contacts - slid) / static_cast<double>(contacts) : 1.0;
}

double selfOverlap(const StuckContacts& contacts, const std::vector<int64_t>& first, int64_t step_end, Network n) {
  return overlapFromCounts(contacts.count(n), slidCount(contacts, first, step_end, n));
}

OverlapMoments overlapMoments(const std::vector<double>& q, const std::vector<double>& nc) {
  OverlapMoments m;
  m.samples = q.size();
  if (q.empty()) return m;
  const double n = static_cast<double>(q.size());
  for (size_t k = 0; k < q.size(); ++k) {
    m.q_mean += q[k];
    m.nc_mean += nc[k];
  }
  m.q_mean /= n;
  m.nc_mean /= n;
  for (double x : q) m.q_var += (x - m.q_mean) * (x - m.q_mean);
  m.q_var /= n;
  m.chi4 = m.nc_mean * m.q_var;
  return m;
}

}  // namespace grainlog::reanalysis
