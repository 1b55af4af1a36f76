#pragma once
// The velocity sets of METHODS §4 in lattice units (dx = dt = 1, c_s² = 1/3). Directions come
// as the rest direction followed by opposite pairs (q, q + 1) for odd q, so the opposite of q
// is known without a table and TRT can walk the pairs. The sets are types so that the kernels
// see every velocity and weight as a compile-time constant.
#include <array>
#include <string_view>
#include <type_traits>
#include <utility>

namespace fieldkit::lbm {

enum class LatticeType { D3Q19, D3Q27 };

inline constexpr double cs2 = 1.0 / 3.0;

// Calls f(std::integral_constant<int, q>) for q = 0 .. N-1, unrolled in the source: the
// kernels' loops over directions must disappear before the vectoriser looks at the loop over
// nodes, and GCC's unroll pragma comes too late for that.
namespace detail {
template <class F, int... q>
[[gnu::always_inline]] inline void forEachDirection(F& f, std::integer_sequence<int, q...>) {
    (f(std::integral_constant<int, q>{}), ...);
}
} // namespace detail

template <int N, class F>
[[gnu::always_inline]] inline void forEachDirection(F&& f) {
    detail::forEachDirection(f, std::make_integer_sequence<int, N>{});
}

constexpr int opposite(int q) { return q == 0 ? 0 : (q % 2 == 1 ? q + 1 : q - 1); }

namespace detail {
// The weight of a direction from its squared length (rest, face, edge, corner).
constexpr double weightD3Q19(int c2) {
    return c2 == 0 ? 1.0 / 3.0 : c2 == 1 ? 1.0 / 18.0 : 1.0 / 36.0;
}
constexpr double weightD3Q27(int c2) {
    return c2 == 0 ? 8.0 / 27.0 : c2 == 1 ? 2.0 / 27.0 : c2 == 2 ? 1.0 / 54.0 : 1.0 / 216.0;
}
template <std::size_t Q, class W>
constexpr std::array<double, Q> weights(const std::array<std::array<int, 3>, Q>& c, W weight) {
    std::array<double, Q> w{};
    for (std::size_t q = 0; q < Q; ++q)
        w[q] = weight(c[q][0] * c[q][0] + c[q][1] * c[q][1] + c[q][2] * c[q][2]);
    return w;
}
} // namespace detail

struct D3Q19 {
    static constexpr int Q = 19;
    static constexpr std::string_view name = "D3Q19";
    static constexpr std::array<std::array<int, 3>, Q> c{{
        {0, 0, 0},                                                                 // rest
        {1, 0, 0},  {-1, 0, 0},  {0, 1, 0},  {0, -1, 0},  {0, 0, 1},  {0, 0, -1},  // faces
        {1, 1, 0},  {-1, -1, 0}, {1, -1, 0}, {-1, 1, 0},  {1, 0, 1},  {-1, 0, -1}, // edges
        {1, 0, -1}, {-1, 0, 1},  {0, 1, 1},  {0, -1, -1}, {0, 1, -1}, {0, -1, 1},
    }};
    static constexpr std::array<double, Q> w = detail::weights<Q>(c, detail::weightD3Q19);
};

struct D3Q27 {
    static constexpr int Q = 27;
    static constexpr std::string_view name = "D3Q27";
    static constexpr std::array<std::array<int, 3>, Q> c{{
        {0, 0, 0},                                                                  // rest
        {1, 0, 0},  {-1, 0, 0},   {0, 1, 0},  {0, -1, 0},  {0, 0, 1},  {0, 0, -1},  // faces
        {1, 1, 0},  {-1, -1, 0},  {1, -1, 0}, {-1, 1, 0},  {1, 0, 1},  {-1, 0, -1}, // edges
        {1, 0, -1}, {-1, 0, 1},   {0, 1, 1},  {0, -1, -1}, {0, 1, -1}, {0, -1, 1},
        {1, 1, 1},  {-1, -1, -1}, {1, 1, -1}, {-1, -1, 1}, // corners
        {1, -1, 1}, {-1, 1, -1},  {-1, 1, 1}, {1, -1, -1},
    }};
    static constexpr std::array<double, Q> w = detail::weights<Q>(c, detail::weightD3Q27);
};

// The same sets for code that picks one at run time (boundary links, moments, tests).
struct LatticeInfo {
    int Q = 0;
    const std::array<int, 3>* c = nullptr;
    const double* w = nullptr;
    std::string_view name;
};

template <class L>
LatticeInfo latticeInfo() {
    return {L::Q, L::c.data(), L::w.data(), L::name};
}
inline LatticeInfo latticeInfo(LatticeType t) {
    return t == LatticeType::D3Q19 ? latticeInfo<D3Q19>() : latticeInfo<D3Q27>();
}

} // namespace fieldkit::lbm
