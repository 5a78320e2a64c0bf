#include "grainlog/engine/physics/grain_records.h"

#if defined(__AVX2__)
#include <immintrin.h>
#endif

namespace grainlog {

void packGrainRecords(const Grains& grains, size_t begin, size_t end, std::vector<GrainRecord>& records) {
  const GrainState& s = grains.state;
  const double* radius = grains.props.radius.data();
  size_t g = begin;
#if defined(__AVX2__)
  // Four grains at a time: their six arrays' values transposed into records.
  for (; g + 4 <= end; g += 4) {
    const __m256d sx = _mm256_loadu_pd(&s.sx[g]), sy = _mm256_loadu_pd(&s.sy[g]);
    const __m256d ux = _mm256_loadu_pd(&s.ux[g]), uy = _mm256_loadu_pd(&s.uy[g]);
    const __m256d spin = _mm256_loadu_pd(&s.spin[g]), r = _mm256_loadu_pd(radius + g);
    const __m256d xy02 = _mm256_unpacklo_pd(sx, sy), xy13 = _mm256_unpackhi_pd(sx, sy);  // sx0 sy0 sx2 sy2
    const __m256d u02 = _mm256_unpacklo_pd(ux, uy), u13 = _mm256_unpackhi_pd(ux, uy);
    const __m256d wr02 = _mm256_unpacklo_pd(spin, r), wr13 = _mm256_unpackhi_pd(spin, r);  // spin0 r0 spin2 r2
    GrainRecord* to = &records[g];
    _mm256_store_pd(&to[0].sx, _mm256_permute2f128_pd(xy02, u02, 0x20));
    _mm256_store_pd(&to[1].sx, _mm256_permute2f128_pd(xy13, u13, 0x20));
    _mm256_store_pd(&to[2].sx, _mm256_permute2f128_pd(xy02, u02, 0x31));
    _mm256_store_pd(&to[3].sx, _mm256_permute2f128_pd(xy13, u13, 0x31));
    _mm_store_pd(&to[0].spin, _mm256_castpd256_pd128(wr02));
    _mm_store_pd(&to[1].spin, _mm256_castpd256_pd128(wr13));
    _mm_store_pd(&to[2].spin, _mm256_extractf128_pd(wr02, 1));
    _mm_store_pd(&to[3].spin, _mm256_extractf128_pd(wr13, 1));
  }
#endif
  for (; g < end; ++g) {
    GrainRecord& to = records[g];
    to.sx = s.sx[g];
    to.sy = s.sy[g];
    to.ux = s.ux[g];
    to.uy = s.uy[g];
    to.spin = s.spin[g];
    to.radius = radius[g];
  }
}

}  // namespace grainlog
