// The self-overlap Q and the four-point susceptibility chi4 of the contact
// network (paper, Figure 6), from slip onsets.
//
// From an initial snapshot at eps1_init, the Nc contacts touching and not
// sliding there; w_i = 1 if contact i has no slip onset in
// (step_init, step_end], where step_end is where eps1 = eps1_init + d eps1;
// Q = mean w. Over samples (runs x initial snapshots): <Q>, and
// chi4 = <Nc> (<Q^2> - <Q>^2). The major network: contacts whose normal
// force exceeds the mean over the snapshot's touching contacts; the minor,
// the others.
//
// A contact that opens inside the window without sliding has not slid:
// by default it keeps w = 1 (the definition counts slip onsets only). With
// OpenedContacts::kCountAsSlid, a contact no longer touching in the last
// snapshot at or before step_end gets w = 0 instead.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "grainlog/log_format/state_record.h"

namespace grainlog::reanalysis {

enum class Network { kAll, kMajor, kMinor };
inline constexpr Network kNetworks[] = {Network::kAll, Network::kMajor, Network::kMinor};
const char* networkName(Network n);

enum class OpenedContacts { kKeepAsNotSlid, kCountAsSlid };

// A slip onset as the reanalysis needs it.
struct Onset {
  int64_t step = 0;
  uint64_t key = 0;  // contactKey of the pair
};

// The Nc contacts of an initial snapshot: touching, not sliding; ascending keys.
struct StuckContacts {
  int64_t step = 0;
  std::vector<uint64_t> key;
  std::vector<uint8_t> major;  // the split's force above its mean over the touching contacts
  size_t count(Network n) const;
};
// How the major network is told from the minor: by the normal force fn
// (the paper's) or by the force's size |f| = sqrt(fn^2 + ft^2), each
// against its mean over the snapshot's touching contacts.
enum class NetworkSplit { kNormalForce, kForceSize };
StuckContacts stuckContacts(const log::StateRecord& snapshot, NetworkSplit split = NetworkSplit::kNormalForce);

inline constexpr int64_t kNeverSlid = std::numeric_limits<int64_t>::max();

// Per stuck contact, the step of its first onset after contacts.step
// (kNeverSlid if none). `onsets` sorted by step.
std::vector<int64_t> firstOnsets(const StuckContacts& contacts, const std::vector<Onset>& onsets);

// Marks as slid at `step` (if not earlier) the stuck contacts that `later`
// (a snapshot at `step`) no longer holds as touching: the kCountAsSlid rule.
void markOpenedAsSlid(const StuckContacts& contacts, const log::StateRecord& later, std::vector<int64_t>& first);

// How many of a network's stuck contacts have their first onset at or
// before step_end.
size_t slidCount(const StuckContacts& contacts, const std::vector<int64_t>& first, int64_t step_end, Network n);
// Q from the counts: (contacts - slid) / contacts, 1 for no contacts.
double overlapFromCounts(size_t contacts, size_t slid);

// Q of one sample for one network: the fraction of its stuck contacts whose
// first onset is after step_end.
double selfOverlap(const StuckContacts& contacts, const std::vector<int64_t>& first, int64_t step_end, Network n);

struct OverlapMoments {
  double q_mean = 0.0;
  double q_var = 0.0;  // over samples, 1/n
  double chi4 = 0.0;   // nc_mean * q_var
  double nc_mean = 0.0;
  size_t samples = 0;
};
OverlapMoments overlapMoments(const std::vector<double>& q, const std::vector<double>& nc);

}  // namespace grainlog::reanalysis
