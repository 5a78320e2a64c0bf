#include "vector_pairs.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <experimental/simd>
#if defined(__AVX2__)
#include <immintrin.h>
#endif

#include "grainlog/vocabulary/assertions.h"
#include "grainlog/vocabulary/contacts.h"
#include "pair_geometry.h"

namespace grainlog {
namespace {

namespace stdx = std::experimental;
// Eight lanes with AVX-512, four with AVX2: the record transposes below
// are written for each.
#if defined(__AVX512F__) && defined(__AVX512DQ__)
#define GRAINLOG_EIGHT_LANES 1
using Lanes = stdx::simd<double, stdx::simd_abi::deduce_t<double, 8>>;
#elif defined(__AVX2__)
#define GRAINLOG_FOUR_LANES 1
using Lanes = stdx::simd<double, stdx::simd_abi::deduce_t<double, 4>>;
#else
using Lanes = stdx::native_simd<double>;
#endif
using LaneMask = Lanes::mask_type;
constexpr size_t kWidth = Lanes::size();

}  // namespace

// The lane type for the law's body (number_ops.h): each operation lane by
// lane, the scalar one's IEEE operation.
template <>
struct NumberOps<Lanes> {
  using Mask = LaneMask;
  GRAINLOG_PAIR_INLINE static Lanes select(const LaneMask& mask, const Lanes& a, const Lanes& b) {
    Lanes chosen = b;
    where(mask, chosen) = a;
    return chosen;
  }
  GRAINLOG_PAIR_INLINE static Lanes sqrt(const Lanes& x) { return stdx::sqrt(x); }
  GRAINLOG_PAIR_INLINE static Lanes rint(const Lanes& x) { return stdx::rint(x); }
  GRAINLOG_PAIR_INLINE static Lanes abs(const Lanes& x) { return stdx::abs(x); }
  GRAINLOG_PAIR_INLINE static Lanes copysign(const Lanes& magnitude, const Lanes& sign) {
    return stdx::copysign(magnitude, sign);
  }
};

namespace {

// The inputs of one block of kWidth pairs, where the kernel reads them.
struct BlockInput {
  const uint32_t* i;
  const uint32_t* j;
  const double* damping;
  const double* ft;
  const uint8_t* flags;

  BlockInput at(size_t p) const { return {i + p, j + p, damping + p, ft + p, flags + p}; }
};

// Where one block's results go.
struct BlockOutput {
  double* fn;
  double* ft;
  double* overlap;
  double* force_x;
  double* force_y;
  uint8_t* flags;

  BlockOutput at(size_t p) const { return {fn + p, ft + p, overlap + p, force_x + p, force_y + p, flags + p}; }
};

// The six values of the grains index[0..kWidth) as lanes.
using GrainLanes = GrainValues<Lanes>;

#if defined(GRAINLOG_EIGHT_LANES)
// Eight records, one load each (one cache line a grain, not six),
// transposed in three rounds of shuffles.
[[gnu::always_inline]] inline GrainLanes loadGrains(const GrainRecord* records, const uint32_t* index) {
  __m512d lo[4], hi[4];  // records 2m, 2m+1: sx sx | ux ux | spin spin | - -, and sy sy | uy uy | radius radius | - -
  for (int m = 0; m < 4; ++m) {
    const __m512d a = _mm512_load_pd(&records[index[2 * m]].sx), b = _mm512_load_pd(&records[index[2 * m + 1]].sx);
    lo[m] = _mm512_unpacklo_pd(a, b);
    hi[m] = _mm512_unpackhi_pd(a, b);
  }
  // Records 4q..4q+3: position-velocity pairs 01 | 01 | 23 | 23 of the
  // 128-bit lanes, and the spin-radius pairs 01 | 01 | 23 | 23.
  auto quads = [](const __m512d* pairs, __m512d& first, __m512d& second) {
    first = _mm512_shuffle_f64x2(pairs[0], pairs[1], 0x44);   // lanes 0 1 of each
    second = _mm512_shuffle_f64x2(pairs[0], pairs[1], 0xAA);  // lane 2 of each, twice
  };
  __m512d lo_xu[2], lo_w[2], hi_xu[2], hi_w[2];
  for (int q = 0; q < 2; ++q) {
    quads(lo + 2 * q, lo_xu[q], lo_w[q]);
    quads(hi + 2 * q, hi_xu[q], hi_w[q]);
  }
  constexpr int kEven = 0x88, kOdd = 0xDD;  // lanes 0 2 of each, lanes 1 3 of each
  const __m512d sx = _mm512_shuffle_f64x2(lo_xu[0], lo_xu[1], kEven),
                sy = _mm512_shuffle_f64x2(hi_xu[0], hi_xu[1], kEven);
  const __m512d ux = _mm512_shuffle_f64x2(lo_xu[0], lo_xu[1], kOdd),
                uy = _mm512_shuffle_f64x2(hi_xu[0], hi_xu[1], kOdd);
  const __m512d spin = _mm512_shuffle_f64x2(lo_w[0], lo_w[1], kEven),
                radius = _mm512_shuffle_f64x2(hi_w[0], hi_w[1], kEven);
  return {Lanes(sx), Lanes(sy), Lanes(ux), Lanes(uy), Lanes(spin), Lanes(radius)};
}

// Bit k set where lane k of `mask` is.
[[gnu::always_inline]] inline unsigned laneBits(const LaneMask& mask) {
  Lanes sign = 0.0;
  where(mask, sign) = -1.0;
  return static_cast<unsigned>(_mm512_movepi64_mask(_mm512_castpd_si512(static_cast<__m512d>(sign))));
}
#elif defined(GRAINLOG_FOUR_LANES)
// Four records, each two loads (one cache line a grain, not six),
// transposed in registers.
GrainLanes loadGrains(const GrainRecord* records, const uint32_t* index) {
  const double* r0 = &records[index[0]].sx;
  const double* r1 = &records[index[1]].sx;
  const double* r2 = &records[index[2]].sx;
  const double* r3 = &records[index[3]].sx;
  const __m256d a0 = _mm256_load_pd(r0), a1 = _mm256_load_pd(r1);  // sx sy ux uy
  const __m256d a2 = _mm256_load_pd(r2), a3 = _mm256_load_pd(r3);
  const __m256d lo01 = _mm256_unpacklo_pd(a0, a1), hi01 = _mm256_unpackhi_pd(a0, a1);  // sx0 sx1 ux0 ux1 | sy.. uy..
  const __m256d lo23 = _mm256_unpacklo_pd(a2, a3), hi23 = _mm256_unpackhi_pd(a2, a3);
  // spin, radius of records 0 and 2, of 1 and 3.
  const __m256d b02 = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_load_pd(r0 + 4)), _mm_load_pd(r2 + 4), 1);
  const __m256d b13 = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_load_pd(r1 + 4)), _mm_load_pd(r3 + 4), 1);
  return {Lanes(_mm256_permute2f128_pd(lo01, lo23, 0x20)),
          Lanes(_mm256_permute2f128_pd(hi01, hi23, 0x20)),
          Lanes(_mm256_permute2f128_pd(lo01, lo23, 0x31)),
          Lanes(_mm256_permute2f128_pd(hi01, hi23, 0x31)),
          Lanes(_mm256_unpacklo_pd(b02, b13)),
          Lanes(_mm256_unpackhi_pd(b02, b13))};
}

// Bit k set where lane k of `mask` is.
unsigned laneBits(const LaneMask& mask) {
  Lanes sign = 0.0;
  where(mask, sign) = -1.0;
  return static_cast<unsigned>(_mm256_movemask_pd(static_cast<__m256d>(sign)));
}
#else
GrainLanes loadGrains(const GrainRecord* records, const uint32_t* index) {
  auto field = [&](double GrainRecord::*f) { return Lanes([&](auto k) { return records[index[k]].*f; }); };
  return {field(&GrainRecord::sx), field(&GrainRecord::sy),   field(&GrainRecord::ux),
          field(&GrainRecord::uy), field(&GrainRecord::spin), field(&GrainRecord::radius)};
}

unsigned laneBits(const LaneMask& mask) {
  unsigned bits = 0;
  for (size_t k = 0; k < kWidth; ++k) bits |= (mask[k] ? 1u : 0u) << k;
  return bits;
}
#endif

static_assert(kWidth <= 8, "one byte of flags per lane in a 64-bit word");

// The lane bits as bytes: bit k of b becomes byte k (0 or 1).
constexpr std::array<uint64_t, (1u << kWidth)> kBitsToBytes = [] {
  std::array<uint64_t, (1u << kWidth)> table{};
  for (unsigned b = 0; b < table.size(); ++b)
    for (unsigned k = 0; k < kWidth; ++k)
      if (b >> k & 1u) table[b] |= uint64_t{1} << (8 * k);
  return table;
}();

// Bit k set where byte k of the block's flags has kSliding.
unsigned slidingBits(const uint8_t* flags) {
  uint64_t bytes = 0;
  std::memcpy(&bytes, flags, kWidth);
  const uint64_t ones = (bytes >> 1) & 0x0101010101010101u;          // kSliding is bit 1
  return static_cast<unsigned>((ones * 0x0102040810204080u) >> 56);  // byte k -> bit k, in the top byte
}

// The lanes set in b, packed to the front as 16-bit fields of one or two
// words: adding the block's offset to every field gives the touching
// pairs' offsets in the chunk, stored with one write a word.
constexpr size_t kTouchingWords = (kWidth + 3) / 4;
using TouchingWords = std::array<uint64_t, kTouchingWords>;
constexpr std::array<TouchingWords, (1u << kWidth)> kTouchingLanes = [] {
  std::array<TouchingWords, (1u << kWidth)> table{};
  for (unsigned b = 0; b < table.size(); ++b) {
    unsigned n = 0;
    for (unsigned k = 0; k < kWidth; ++k)
      if (b >> k & 1u) {
        table[b][n / 4] |= uint64_t{k} << (16 * (n % 4));
        ++n;
      }
  }
  return table;
}();
constexpr uint64_t kEveryField = 0x0001000100010001u;

Lanes load(const double* from) {
  return Lanes(from, stdx::element_aligned);
}
void store(const Lanes& v, double* to) {
  v.copy_to(to, stdx::element_aligned);
}

// The chunk's counts so far, in locals of the chunk's loop: kept in memory
// (ChunkScatter), every byte store of the flags would make the compiler
// reload them.
struct Tally {
  size_t touching = 0;
  long sliding = 0;
  long slip_onsets = 0;
};

// One block: the pair body of pair_geometry.h on lanes, the pairs not
// touching masked. Returns each lane's overlap over its smaller radius.
template <bool kProject>
[[gnu::always_inline]] inline Lanes evaluateBlock(const ContactLaw& law, const GrainRecord* records,
                                                  const std::array<double, 2>& h, const std::array<double, 2>& rate,
                                                  double tangential_dt, const BlockInput& in, const BlockOutput& out,
                                                  size_t offset, unsigned valid, ChunkScatter& scatter, Tally& tally) {
  const GrainLanes gi = loadGrains(records, in.i), gj = loadGrains(records, in.j);
  const PairBranch<Lanes> b = pairBranch(gi, gj, h);
  const unsigned touching = laneBits(b.dist2 < b.contact_distance * b.contact_distance) & valid;

  Lanes fn = 0.0, ft = 0.0, overlap = 0.0, fx = 0.0, fy = 0.0;
  unsigned sliding = 0;
  if (touching) {
    const PairEvaluation<Lanes, Lanes> e = evaluateTouchingPair<Lanes, Lanes, true, kProject>(
        law, gi, gj, b, rate, load(in.ft), load(in.damping), tangential_dt);
    const LaneMask touching_lanes = b.dist2 < b.contact_distance * b.contact_distance;
    where(touching_lanes, fn) = e.force.fn;
    where(touching_lanes, ft) = e.force.ft;
    where(touching_lanes, overlap) = e.overlap;
    where(touching_lanes, fx) = e.fx;
    where(touching_lanes, fy) = e.fy;
    sliding = laneBits(e.force.sliding) & touching;
  }
  store(fn, out.fn);
  store(ft, out.ft);
  store(overlap, out.overlap);
  store(fx, out.force_x);
  store(fy, out.force_y);
  store(law.leverArm(gj.radius, overlap) * ft, scatter.torque_j.data() + offset);
  store(law.leverArm(gi.radius, overlap) * ft, scatter.torque_i.data() + offset);
  store(fx * b.lx, scatter.branch_xx.data() + offset);
  store(fy * b.ly, scatter.branch_yy.data() + offset);
  store(0.5 * (fx * b.ly + fy * b.lx), scatter.branch_xy.data() + offset);

  const unsigned onsets = sliding & ~slidingBits(in.flags);
  const uint64_t flags = kBitsToBytes[touching] * contact_flag::kTouching |
                         kBitsToBytes[sliding] * contact_flag::kSliding |
                         kBitsToBytes[onsets] * contact_flag::kSlipOnset;
  std::memcpy(out.flags, &flags, kWidth);
  tally.sliding += __builtin_popcount(sliding);
  tally.slip_onsets += __builtin_popcount(onsets);
  for (size_t w = 0; w < kTouchingWords; ++w) {
    const uint64_t offsets = kTouchingLanes[touching][w] + offset * kEveryField;
    std::memcpy(&scatter.touching[tally.touching + 4 * w], &offsets, sizeof(offsets));
  }
  tally.touching += static_cast<size_t>(__builtin_popcount(touching));

  Lanes smaller = gi.radius;
  where(gj.radius < gi.radius, smaller) = gj.radius;
  return overlap / smaller;
}

constexpr unsigned kAllLanes = (1u << kWidth) - 1;

// The chunk's last block when it is partial: its missing lanes repeat the
// first pair and are masked, its results pass through buffers of full width.
struct PartialBlock {
  uint32_t i[kWidth], j[kWidth];
  double damping[kWidth], ft_in[kWidth];
  uint8_t flags_in[kWidth];
  double fn[kWidth], ft[kWidth], overlap[kWidth], fx[kWidth], fy[kWidth];
  uint8_t flags[kWidth];

  PartialBlock(const ContactStore& c, size_t p, size_t valid) {
    for (size_t k = 0; k < kWidth; ++k) {
      const size_t q = p + (k < valid ? k : 0);
      i[k] = c.i[q];
      j[k] = c.j[q];
      damping[k] = c.damping[q];
      ft_in[k] = c.ft[q];
      flags_in[k] = c.flags[q];
    }
  }
  BlockInput input() const { return {i, j, damping, ft_in, flags_in}; }
  BlockOutput output() { return {fn, ft, overlap, fx, fy, flags}; }
  void copyTo(ContactStore& c, size_t p, size_t valid) const {
    std::copy_n(fn, valid, c.fn.data() + p);
    std::copy_n(ft, valid, c.ft.data() + p);
    std::copy_n(overlap, valid, c.overlap.data() + p);
    std::copy_n(fx, valid, c.force_x.data() + p);
    std::copy_n(fy, valid, c.force_y.data() + p);
    std::copy_n(flags, valid, c.flags.data() + p);
  }
};

template <bool kProject>
void evaluateChunkIn(const ContactLaw& shared_law, const GrainRecord* records, const std::array<double, 2>& shared_h,
                     const std::array<double, 2>& shared_rate, double tangential_dt, ContactStore& c, size_t begin,
                     size_t end, ChunkScatter& scatter) {
  // Locals, like the arrays' addresses and the counts: the flags' byte
  // stores could alias anything in memory, which the compiler would
  // otherwise load again for every block.
  const ContactLaw law = shared_law;
  const std::array<double, 2> h = shared_h, rate = shared_rate;
  const BlockInput in{c.i.data(), c.j.data(), c.damping.data(), c.ft.data(), c.flags.data()};
  const BlockOutput out{c.fn.data(), c.ft.data(), c.overlap.data(), c.force_x.data(), c.force_y.data(), c.flags.data()};
  Tally tally;
  Lanes max_ratio = 0.0;
  auto keep_larger = [&max_ratio](const Lanes& ratio) {
    where(max_ratio < ratio, max_ratio) = ratio;  // std::max, lane by lane: exact, in any order
  };
  size_t p = begin;
  for (; p + kWidth <= end; p += kWidth)  // the flags are input and output: read before written
    keep_larger(evaluateBlock<kProject>(law, records, h, rate, tangential_dt, in.at(p), out.at(p), p - begin, kAllLanes,
                                        scatter, tally));
  if (p < end) {
    PartialBlock partial(c, p, end - p);
    keep_larger(evaluateBlock<kProject>(law, records, h, rate, tangential_dt, partial.input(), partial.output(),
                                        p - begin, (1u << (end - p)) - 1, scatter, tally));
    partial.copyTo(c, p, end - p);
  }
  scatter.touching_count = tally.touching;
  scatter.sliding = tally.sliding;
  scatter.slip_onsets = tally.slip_onsets;
  scatter.max_overlap_ratio = 0.0;
  for (size_t k = 0; k < kWidth; ++k)
    scatter.max_overlap_ratio = std::max(scatter.max_overlap_ratio, static_cast<double>(max_ratio[k]));
}

}  // namespace

bool vectorKernelCovers(const ContactLaw& law) {
  return law.frictional();
}

void evaluateChunkVector(const PairPassContext& pass, const std::vector<GrainRecord>& records, ContactStore& contacts,
                         size_t begin, size_t end, ChunkScatter& out) {
  GRAINLOG_ASSERT(end - begin <= kReductionChunk, "a chunk fits the scatter's arrays");
  if (pass.law.projectsSpring())
    evaluateChunkIn<true>(pass.law, records.data(), pass.h, pass.rate, pass.tangential_dt, contacts, begin, end, out);
  else
    evaluateChunkIn<false>(pass.law, records.data(), pass.h, pass.rate, pass.tangential_dt, contacts, begin, end, out);
}

}  // namespace grainlog
