#pragma once
/// \file
/// The isotropic plane-stress quadratic form of a symmetric surface tensor measured in a rest metric: the one
/// material law of the St. Venant–Kirchhoff shell, used for the membrane strain and for the bending strain alike.

#include <Eigen/Core>

namespace bendlab {

/// Q(S) = ν (tr M)² + (1 − ν) tr(M²), M = Ā⁻¹ S, for the symmetric covariant tensor S = (s11, s12, s22) and the
/// rest inverse metric Ā⁻¹ (`rest_metric_inverse`, symmetric). This is H^{αβγδ} S_αβ S_γδ with
/// H = ν ā^{αβ} ā^{γδ} + ½(1−ν)(ā^{αγ} ā^{βδ} + ā^{αδ} ā^{βγ}) (Cirak, Ortiz & Schröder, IJNME 47 (2000), eq. 13),
/// and, with tr(M²) = (tr M)² − 2 det M, equals (tr M)² − 2(1−ν) det M: for S the change of curvature,
/// (κ1+κ2)² − 2(1−ν)κ1κ2. Units: those of (Ā⁻¹S)².
/// The energy densities are ½·(Eh/(1−ν²))·Q(α) (membrane, α = ½(A − Ā)) and ½·D·Q(β) (bending, β = B − B̄),
/// identical to h·Ψ and (h³/12)·Ψ of the StVK density Ψ(M) = ½λ(tr M)² + μ tr M², λ = Eν/(1−ν²), μ = E/(2(1+ν)).
template <class T>
T plane_stress_invariant(const Eigen::Matrix2d& rest_metric_inverse, const T& s11, const T& s12, const T& s22,
                         double poisson_ratio) {
  const Eigen::Matrix2d& g = rest_metric_inverse;
  const T m11 = g(0, 0) * s11 + g(0, 1) * s12;
  const T m12 = g(0, 0) * s12 + g(0, 1) * s22;
  const T m21 = g(1, 0) * s11 + g(1, 1) * s12;
  const T m22 = g(1, 0) * s12 + g(1, 1) * s22;
  const T trace = m11 + m22;
  const T trace_of_square = m11 * m11 + 2.0 * (m12 * m21) + m22 * m22;
  return poisson_ratio * (trace * trace) + (1.0 - poisson_ratio) * trace_of_square;
}

}  // namespace bendlab
