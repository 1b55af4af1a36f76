#pragma once
// A pack of doubles, one lane per node of a row, for the fused kernel: GCC's vector extension,
// so that the collision is vectorised by construction rather than left to the auto-vectoriser
// (which gave up on the node loop). Loads and stores are unaligned and convert from and to the
// storage type; the arithmetic is double in both storage precisions. Float arithmetic for FP32
// storage (twice the lanes) was measured: 2.4 times the in-cache rate but only ~10 % at 100³
// here, and a 2D Taylor-Green run drifted 700 times more in mass (3.5e-5 against 5e-8 in 2000
// steps), see docs/performance/lbm3d.md.
#include <cstring>

namespace fieldkit::lbm::simd {

#if defined(__AVX512F__)
inline constexpr int lanes = 8;
#else
inline constexpr int lanes = 4;
#endif

typedef double Pack __attribute__((vector_size(lanes * sizeof(double))));
typedef float FloatPack __attribute__((vector_size(lanes * sizeof(float))));

template <class T>
[[gnu::always_inline]] inline Pack load(const T* p) {
    if constexpr (sizeof(T) == sizeof(double)) {
        Pack v;
        std::memcpy(&v, p, sizeof v);
        return v;
    } else {
        FloatPack v;
        std::memcpy(&v, p, sizeof v);
        return __builtin_convertvector(v, Pack);
    }
}

template <class T>
[[gnu::always_inline]] inline void store(T* p, Pack v) {
    if constexpr (sizeof(T) == sizeof(double)) {
        std::memcpy(p, &v, sizeof v);
    } else {
        const FloatPack w = __builtin_convertvector(v, FloatPack);
        std::memcpy(p, &w, sizeof w);
    }
}

} // namespace fieldkit::lbm::simd
