#include <bendlab/energies/shell/loop_basis.hpp>

#include <bendlab/common/scalar.hpp>

namespace bendlab {

namespace {

// The 12 polynomials 12·N_I in barycentric coordinates (u, v, w), u = 1 − v − w; Cirak et al. 2000, App. A.1
// (the same polynomials as libMesh's fe_subdivision_2D.C). tests/energies/shell/loop_basis.cpp checks them by
// their defining properties rather than against this listing: partition of unity, linear precision, exact second
// derivatives of quadratics, C² continuity across every patch edge, and the valence-6 limit mask at a corner.
template <class T>
std::array<T, 12> twelve_n(const T& v, const T& w) {
  const T u = 1.0 - v - w;
  const T u2 = u * u, v2 = v * v, w2 = w * w;
  const T u3 = u2 * u, v3 = v2 * v, w3 = w2 * w;
  const T u4 = u3 * u, v4 = v3 * v, w4 = w3 * w;
  return {
      u4 + 2.0 * u3 * v,
      u4 + 2.0 * u3 * w,
      u4 + 2.0 * u3 * w + 6.0 * u3 * v + 6.0 * u2 * v * w + 12.0 * u2 * v2 + 6.0 * u * v2 * w + 6.0 * u * v3 +
          2.0 * v3 * w + v4,
      6.0 * u4 + 24.0 * u3 * w + 24.0 * u2 * w2 + 8.0 * u * w3 + w4 + 24.0 * u3 * v + 60.0 * u2 * v * w +
          36.0 * u * v * w2 + 6.0 * v * w3 + 24.0 * u2 * v2 + 36.0 * u * v2 * w + 12.0 * v2 * w2 + 8.0 * u * v3 +
          6.0 * v3 * w + v4,
      u4 + 6.0 * u3 * w + 12.0 * u2 * w2 + 6.0 * u * w3 + w4 + 2.0 * u3 * v + 6.0 * u2 * v * w + 6.0 * u * v * w2 +
          2.0 * v * w3,
      2.0 * u * v3 + v4,
      u4 + 6.0 * u3 * w + 12.0 * u2 * w2 + 6.0 * u * w3 + w4 + 8.0 * u3 * v + 36.0 * u2 * v * w +
          36.0 * u * v * w2 + 8.0 * v * w3 + 24.0 * u2 * v2 + 60.0 * u * v2 * w + 24.0 * v2 * w2 + 24.0 * u * v3 +
          24.0 * v3 * w + 6.0 * v4,
      u4 + 8.0 * u3 * w + 24.0 * u2 * w2 + 24.0 * u * w3 + 6.0 * w4 + 6.0 * u3 * v + 36.0 * u2 * v * w +
          60.0 * u * v * w2 + 24.0 * v * w3 + 12.0 * u2 * v2 + 36.0 * u * v2 * w + 24.0 * v2 * w2 + 6.0 * u * v3 +
          8.0 * v3 * w + v4,
      2.0 * u * w3 + w4,
      2.0 * v3 * w + v4,
      2.0 * u * w3 + w4 + 6.0 * u * v * w2 + 6.0 * v * w3 + 6.0 * u * v2 * w + 12.0 * v2 * w2 + 2.0 * u * v3 +
          6.0 * v3 * w + v4,
      w4 + 2.0 * v * w3,
  };
}

}  // namespace

LoopBasis loop_box_spline_basis(double v, double w) {
  // Nested forward-mode Jets give the exact first and second derivatives of the one polynomial listing.
  using Inner = ceres::Jet<double, 2>;
  using Outer = ceres::Jet<Inner, 2>;
  Outer jv(Inner(v, 0)), jw(Inner(w, 1));
  jv.v[0] = Inner(1.0);
  jw.v[1] = Inner(1.0);
  const std::array<Outer, 12> n = twelve_n(jv, jw);
  LoopBasis basis;
  for (int i = 0; i < 12; ++i) {
    basis.value[i] = n[i].a.a / 12.0;
    basis.first(i, 0) = n[i].a.v[0] / 12.0;
    basis.first(i, 1) = n[i].a.v[1] / 12.0;
    basis.second(i, 0) = n[i].v[0].v[0] / 12.0;
    basis.second(i, 1) = 0.5 * (n[i].v[0].v[1] + n[i].v[1].v[0]) / 12.0;
    basis.second(i, 2) = n[i].v[1].v[1] / 12.0;
  }
  return basis;
}

}  // namespace bendlab
