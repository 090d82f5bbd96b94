#pragma once
// The second per-packet pass of the lidar: branch-free compaction of the kept lanes
// into the output cloud, as portable scalar code and as AVX-512 (compress in
// registers). The caster picks one per CPU at run time (common/cpu_isa.hpp).
#include <immintrin.h>

#include <cstddef>
#include <cstdint>

#include "noise.hpp"

namespace coopsim::raycast {

constexpr int kPacket = 16;  // rays per rtcIntersect16 packet

// One packet's per-lane results between the two passes.
struct PacketLanes {
  alignas(64) float range_m[kPacket];
  alignas(64) std::uint32_t keep[kPacket];
  alignas(64) std::int32_t label[kPacket];
  alignas(64) std::int32_t instance[kPacket];
};

struct OutPtrs {
  float *x, *y, *z, *intensity;
  std::uint8_t* label;
  std::int32_t* instance;
  std::uint16_t* ring;
};

// Pass 2, branch-free compaction: every lane is written at n and n advances only for
// kept lanes. n never passes the packet's first slot, so the writes (up to 16 from n)
// stay inside the packet's own slots.
struct ScalarCompaction {
  std::size_t operator()(const PacketLanes& L, float ce, float se, float decay, const float* caz,
                         const float* saz, std::uint16_t ring, const OutPtrs& o,
                         std::size_t n) const {
    for (int k = 0; k < kPacket; ++k) {
      const float r = L.range_m[k], horiz = r * ce;
      o.x[n] = horiz * caz[k];
      o.y[n] = horiz * saz[k];
      o.z[n] = r * se;
      o.intensity[n] = fast_exp_neg(-decay * r);
      o.label[n] = static_cast<std::uint8_t>(L.label[k]);
      o.instance[n] = L.instance[k];
      o.ring[n] = ring;
      n += L.keep[k];
    }
    return n;
  }
};

// GCC 12 warns inside its own AVX-512 headers (_mm512_undefined_*, GCC bug 105593).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"

// The same with AVX-512: compute all 16 lanes at once, compress the kept ones in a
// register, store 16 lanes (only the kept prefix counts).
struct Avx512Compaction {
  __attribute__((target("avx512f,avx512bw,avx512dq,avx512vl"))) static __m512 exp_neg(__m512 x) {
    // Lane-wise fast_exp_neg (same steps, same constants).
    x = _mm512_max_ps(x, _mm512_set1_ps(-87.0f));
    const __m512 t = _mm512_mul_ps(x, _mm512_set1_ps(1.44269504088896341f));
    const __m512 fi = _mm512_roundscale_ps(_mm512_add_ps(t, _mm512_set1_ps(0.5f)),
                                           _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
    const __m512 l = _mm512_mul_ps(_mm512_set1_ps(0.693147180559945309f), _mm512_sub_ps(t, fi));
    const float c[6] = {1.0f / 720, 1.0f / 120, 1.0f / 24, 1.0f / 6, 0.5f, 1.0f};
    __m512 p = _mm512_set1_ps(c[0]);
    for (int k = 1; k < 6; ++k) p = _mm512_add_ps(_mm512_set1_ps(c[k]), _mm512_mul_ps(l, p));
    p = _mm512_add_ps(_mm512_set1_ps(1.0f), _mm512_mul_ps(l, p));
    const __m512i bits =
        _mm512_slli_epi32(_mm512_add_epi32(_mm512_cvttps_epi32(fi), _mm512_set1_epi32(127)), 23);
    return _mm512_mul_ps(p, _mm512_castsi512_ps(bits));
  }

  __attribute__((target("avx512f,avx512bw,avx512dq,avx512vl"))) std::size_t operator()(
      const PacketLanes& L, float ce, float se, float decay, const float* caz, const float* saz,
      std::uint16_t ring, const OutPtrs& o, std::size_t n) const {
    const __m512i keep = _mm512_load_si512(L.keep);
    const __mmask16 m = _mm512_test_epi32_mask(keep, keep);
    const __m512 r = _mm512_load_ps(L.range_m);
    const __m512 horiz = _mm512_mul_ps(r, _mm512_set1_ps(ce));
    _mm512_storeu_ps(o.x + n,
                     _mm512_maskz_compress_ps(m, _mm512_mul_ps(horiz, _mm512_loadu_ps(caz))));
    _mm512_storeu_ps(o.y + n,
                     _mm512_maskz_compress_ps(m, _mm512_mul_ps(horiz, _mm512_loadu_ps(saz))));
    _mm512_storeu_ps(o.z + n, _mm512_maskz_compress_ps(m, _mm512_mul_ps(r, _mm512_set1_ps(se))));
    _mm512_storeu_ps(o.intensity + n, _mm512_maskz_compress_ps(
                                          m, exp_neg(_mm512_mul_ps(_mm512_set1_ps(-decay), r))));
    _mm512_storeu_si512(o.instance + n,
                        _mm512_maskz_compress_epi32(m, _mm512_load_si512(L.instance)));
    _mm_storeu_si128(
        reinterpret_cast<__m128i*>(o.label + n),
        _mm512_cvtepi32_epi8(_mm512_maskz_compress_epi32(m, _mm512_load_si512(L.label))));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(o.ring + n),
                        _mm256_set1_epi16(static_cast<short>(ring)));
    return n + static_cast<std::size_t>(__builtin_popcount(m));
  }
};

#pragma GCC diagnostic pop

}  // namespace coopsim::raycast
