#pragma once
// A plain 3-vector for the contact kernels and the DEM engine: trivially copyable, no allocation,
// every operation inline so that the inner loops vectorise. `BasicVec3<Lanes>` holds one vector
// per lane (core/lanes.hpp); `Vec3` is the vector of one contact.
#include <cmath>
#include <type_traits>

#include "granpress/core/lanes.hpp"

namespace granpress {

template <class Real>
struct BasicVec3 {
    Real x = 0.0, y = 0.0, z = 0.0;

    constexpr BasicVec3& operator+=(const BasicVec3& o) { x += o.x; y += o.y; z += o.z; return *this; }
    constexpr BasicVec3& operator-=(const BasicVec3& o) { x -= o.x; y -= o.y; z -= o.z; return *this; }
    constexpr BasicVec3& operator*=(const std::type_identity_t<Real>& s) { x *= s; y *= s; z *= s; return *this; }
};
using Vec3 = BasicVec3<double>;

template <class Real>
[[gnu::always_inline]] constexpr BasicVec3<Real> operator+(BasicVec3<Real> a, const BasicVec3<Real>& b) {
    return a += b;
}
template <class Real>
[[gnu::always_inline]] constexpr BasicVec3<Real> operator-(BasicVec3<Real> a, const BasicVec3<Real>& b) {
    return a -= b;
}
template <class Real>
[[gnu::always_inline]] constexpr BasicVec3<Real> operator-(const BasicVec3<Real>& a) {
    return {-a.x, -a.y, -a.z};
}
template <class Real>
[[gnu::always_inline]] constexpr BasicVec3<Real> operator*(BasicVec3<Real> a, const std::type_identity_t<Real>& s) {
    return a *= s;
}
template <class Real>
[[gnu::always_inline]] constexpr BasicVec3<Real> operator*(const std::type_identity_t<Real>& s, BasicVec3<Real> a) {
    return a *= s;
}
template <class Real>
[[gnu::always_inline]] constexpr Real dot(const BasicVec3<Real>& a, const BasicVec3<Real>& b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class Real>
[[gnu::always_inline]] constexpr BasicVec3<Real> cross(const BasicVec3<Real>& a, const BasicVec3<Real>& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class Real>
[[gnu::always_inline]] inline Real norm(const BasicVec3<Real>& a) {
    using std::sqrt;
    return sqrt(dot(a, a));
}
template <class Real>
[[gnu::always_inline]] constexpr Real norm2(const BasicVec3<Real>& a) {
    return dot(a, a);
}

template <class Mask, class Real>
[[gnu::always_inline]] inline BasicVec3<Real> select(const Mask& take_first, const BasicVec3<Real>& first,
                                                     const BasicVec3<Real>& second) {
    return {select(take_first, first.x, second.x), select(take_first, first.y, second.y),
            select(take_first, first.z, second.z)};
}

template <class Real>
[[gnu::always_inline]] inline Vec3 lane(const BasicVec3<Real>& v, std::size_t l) {
    return {lane(v.x, l), lane(v.y, l), lane(v.z, l)};
}
template <class Real, class VectorOf>
[[gnu::always_inline]] inline BasicVec3<Real> gather_vec3(VectorOf&& vector_of) {
    return {gather<Real>([&](std::size_t l) { return vector_of(l).x; }),
            gather<Real>([&](std::size_t l) { return vector_of(l).y; }),
            gather<Real>([&](std::size_t l) { return vector_of(l).z; })};
}

}  // namespace granpress
