#pragma once
// Lanes: several contacts evaluated per instruction. The contact laws are written once, as templates
// over a number type `Real`: `double` for one contact (the medium, the walls, collide) or `Lanes`, a
// SIMD pack of doubles of the build's native width, for the DEM pair loop. A lane computes exactly
// the scalar law's operations in the same order (IEEE +, −, ×, ÷ and √ are correctly rounded in
// every lane; the build contracts no multiply–add), so each lane gives the scalar call's doubles.
// Branches become masks: a side is computed only if some lane takes it (`any`), then `select`ed.
#include <cstddef>
// GCC 12 warns of a (maybe) uninitialised value inside its own AVX-512 intrinsics when simd code is
// inlined (GCC bug 105593, fixed in GCC 13; _mm512_undefined_pd in _mm512_sqrt_pd): a false positive in
// a system header, silenced there only.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ < 13
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif
#include <experimental/simd>
#pragma GCC diagnostic pop
#else
#include <experimental/simd>
#endif
#include <type_traits>
#include <utility>
#include <vector>

#include <boost/align/aligned_allocator.hpp>

namespace granpress {

namespace stdx = std::experimental;
using Lanes = stdx::native_simd<double>;
using LaneMask = Lanes::mask_type;
inline constexpr std::size_t lane_count = Lanes::size();

// The truth type of comparisons of `Real`: bool for double, a mask for Lanes.
template <class Real>
using MaskOf = decltype(std::declval<const Real&>() < std::declval<const Real&>());

template <class T>
    requires(std::is_arithmetic_v<T> || std::is_enum_v<T>)
[[gnu::always_inline]] constexpr T select(bool take_first, const T& first, const T& second) {
    return take_first ? first : second;
}
[[gnu::always_inline]] inline Lanes select(const LaneMask& take_first, const Lanes& first, Lanes second) {
    where(take_first, second) = first;
    return second;
}

constexpr bool any(bool m) { return m; }
[[gnu::always_inline]] inline bool any(const LaneMask& m) { return stdx::any_of(m); }
constexpr bool all(bool m) { return m; }
[[gnu::always_inline]] inline bool all(const LaneMask& m) { return stdx::all_of(m); }
constexpr int count(bool m) { return m ? 1 : 0; }
[[gnu::always_inline]] inline int count(const LaneMask& m) { return stdx::popcount(m); }

// std::min and std::max, lane by lane: (b < a) ? b : a and (a < b) ? b : a.
template <class Real>
[[gnu::always_inline]] inline Real min_of(const Real& a, const Real& b) {
    return select(b < a, b, a);
}
template <class Real>
[[gnu::always_inline]] inline Real max_of(const Real& a, const Real& b) {
    return select(a < b, b, a);
}

// How many contacts a `Real` holds, lane l of a value (the value itself for one contact), and a
// value made lane by lane from value_of(l): the loads and stores between a loop's arrays and lanes.
template <class Real>
inline constexpr std::size_t width_of = 1;
template <>
inline constexpr std::size_t width_of<Lanes> = lane_count;

constexpr double lane(double v, std::size_t) { return v; }
[[gnu::always_inline]] inline double lane(const Lanes& v, std::size_t l) { return v[l]; }
constexpr bool lane(bool m, std::size_t) { return m; }
[[gnu::always_inline]] inline bool lane(const LaneMask& m, std::size_t l) { return m[l]; }

template <class Real, class ValueOf>
[[gnu::always_inline]] inline Real gather(ValueOf&& value_of) {
    if constexpr (std::is_same_v<Real, double>) return value_of(std::size_t{0});
    else return Real([&](auto l) { return value_of(static_cast<std::size_t>(l)); });
}

// a += v where m holds (in each lane where it holds).
[[gnu::always_inline]] inline void add_where(bool m, double& a, double v) {
    if (m) a += v;
}
[[gnu::always_inline]] inline void add_where(const LaneMask& m, Lanes& a, const Lanes& v) { where(m, a) += v; }

// Doubles laid out for lanes (structure of arrays): aligned to a pack, loaded and stored one pack
// at a time from element `first` (a multiple of lane_count).
using LaneArray = std::vector<double, boost::alignment::aligned_allocator<double, alignof(Lanes)>>;
[[gnu::always_inline]] inline Lanes load_lanes(const LaneArray& a, std::size_t first) {
    return Lanes(a.data() + first, stdx::vector_aligned);
}
[[gnu::always_inline]] inline void store_lanes(LaneArray& a, std::size_t first, const Lanes& v) {
    v.copy_to(a.data() + first, stdx::vector_aligned);
}

}  // namespace granpress
