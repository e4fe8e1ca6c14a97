#pragma once
/// \file
/// Hand-derived gradients and Hessians of two library energies, written here only as the yardstick of the AD
/// core (bench/element_derivatives.cpp) and checked equal to it (tests/energies/core/hand_derived.cpp). Not
/// library code: the library derives every derivative from the energy's single templated source.
///
///  - GH+03 hinge, E = k_B w (θ − θ̄)² (energies/bending/discrete_shells.hpp): the chain rule through θ written
///    by hand on the closed-form derivatives of θ that the core itself uses (core/primitives.hpp, HingeAngle;
///    checked against AD of θ in tests/energies/core/primitives.cpp). Since the core takes θ's derivatives in
///    closed form too, this yardstick measures what the AD of ψ(θ) and the generic machinery add.
///  - StVK triangle, W = hĀ[λ/2 (tr G)² + μ tr G²] (energies/membrane/stvk_triangle.hpp), with the first
///    Piola–Kirchhoff stress P = F S, S = λ tr G I + 2μ G, and its derivative ∂P/∂F written per column pair of F
///    (Bonet & Wood, Nonlinear Continuum Mechanics for FEA, §6.4), pulled back by F = Ds Dm⁻¹.
/// Both pull their derivatives back to the DOFs with the core's structured pull-back (variables.hpp), so that the
/// benchmark compares the cost of ∇²ψ.
/// Stencils and units as in the models: q in m, energy in J, gradient in J/m, Hessian in J/m².

#include <cmath>
#include <numbers>

#include <Eigen/Core>

#include <bendlab/energies/bending/discrete_shells.hpp>
#include <bendlab/energies/membrane/stvk_triangle.hpp>

#include "strategies.hpp"

namespace bendlab::bench {

/// Energy, gradient g (12) and Hessian h (12×12) of one GH+03 hinge at q = (x0, x1, x2, x3).
inline double discrete_shells_hand(const Eigen::Matrix<double, 12, 1>& q, const DiscreteShells::Rest& rest,
                                   const DiscreteShells::Params& params, Eigen::Matrix<double, 12, 1>& g,
                                   Eigen::Matrix<double, 12, 12>& h) {
  // θ and its closed-form derivatives in the edge vectors z = (x1 − x0, x2 − x0, x3 − x0): the core's primitive.
  const Eigen::Matrix<double, 9, 1> z = EdgeVectorsFromFirst<4>::reduce(rest, q);
  const HingeAngle::Linearization lin = HingeAngle::linearize(z, rest, true);
  double theta = lin.y[0] - rest.rest_angle;
  if (theta > std::numbers::pi) theta -= 2.0 * std::numbers::pi;  // wrap_angle of geometry.hpp
  if (theta <= -std::numbers::pi) theta += 2.0 * std::numbers::pi;
  // E = c (θ − θ̄)², c = k_B w: ∇E = 2cθ∇θ, ∇²E = 2c(∇θ∇θᵀ + θ∇²θ).
  const double c = params.k_bend * rest.weight;
  const Eigen::Matrix<double, 9, 1> gz = (2.0 * c * theta) * lin.gradient;
  const Eigen::Matrix<double, 9, 9> hz = (2.0 * c) * (lin.gradient * lin.gradient.transpose() + theta * lin.hessian);
  // Pull back through z with the core's structured pull-back (variables.hpp: the same linear algebra for hand
  // and AD, so the comparison is about the derivatives of ψ; nested_jet_full checks the pull-back).
  g = EdgeVectorsFromFirst<4>::pull_back_gradient(rest, gz);
  EdgeVectorsFromFirst<4>::pull_back_hessian(rest, hz, h);
  return c * theta * theta;
}

/// Energy, gradient g (9) and Hessian h (9×9) of one StVK triangle at q = (x0, x1, x2).
inline double stvk_hand(const Eigen::Matrix<double, 9, 1>& q, const StVKTriangle::Rest& rest,
                        const StVKTriangle::Params& params, Eigen::Matrix<double, 9, 1>& g,
                        Eigen::Matrix<double, 9, 9>& h) {
  using Eigen::Matrix3d;
  using Eigen::Vector3d;
  const Eigen::Matrix2d& bm = rest.dm_inverse;
  const Vector3d u = q.segment<3>(3) - q.segment<3>(0), v = q.segment<3>(6) - q.segment<3>(0);
  const Vector3d f1 = bm(0, 0) * u + bm(1, 0) * v, f2 = bm(0, 1) * u + bm(1, 1) * v;
  const double g11 = 0.5 * (f1.squaredNorm() - 1.0), g22 = 0.5 * (f2.squaredNorm() - 1.0), g12 = 0.5 * f1.dot(f2);
  const double lam = params.lambda, mu = params.mu, scale = params.thickness * rest.area;
  const double tr = g11 + g22;
  const double s11 = lam * tr + 2.0 * mu * g11, s22 = lam * tr + 2.0 * mu * g22, s12 = 2.0 * mu * g12;
  // P = F S (columns), ∂²W/∂f_k∂f_l = S_kl I + λ f_k f_lᵀ + μ (f_l f_kᵀ + δ_kl Σ_m f_m f_mᵀ) after expanding.
  const Vector3d p1 = scale * (s11 * f1 + s12 * f2), p2 = scale * (s12 * f1 + s22 * f2);
  const Matrix3d f11 = f1 * f1.transpose(), f22 = f2 * f2.transpose(), f12 = f1 * f2.transpose();
  const Matrix3d h11 = scale * (s11 * Matrix3d::Identity() + (lam + 2.0 * mu) * f11 + mu * f22);
  const Matrix3d h22 = scale * (s22 * Matrix3d::Identity() + (lam + 2.0 * mu) * f22 + mu * f11);
  const Matrix3d h12 = scale * (s12 * Matrix3d::Identity() + lam * f12 + mu * f12.transpose());
  Eigen::Matrix<double, 6, 1> gf;
  gf << p1, p2;
  Eigen::Matrix<double, 6, 6> hf;
  hf << h11, h12, h12.transpose(), h22;
  g = DeformationGradient::pull_back_gradient(rest, gf);  // as above: the core's F-to-DOF chain rule
  DeformationGradient::pull_back_hessian(rest, hf, h);
  return scale * (0.5 * lam * tr * tr + mu * (g11 * g11 + g22 * g22 + 2.0 * g12 * g12));
}

}  // namespace bendlab::bench
