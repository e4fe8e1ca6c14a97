#pragma once
// Shared fixtures of the membrane tests (stvk, neohookean).
#include <Eigen/Core>

#include <bendlab/energies/core/material.hpp>

namespace bendlab::test {

/// A cotton-like cloth: E = 2 MPa, ν = 0.3, h = 0.5 mm.
inline Material membrane_cloth() {
  Material m;
  m.youngs_modulus = 2.0e6;
  m.poisson_ratio = 0.3;
  m.thickness = 5e-4;
  return m;
}

/// A generic rest triangle (not in a coordinate plane, no special angles), edge lengths ~1 cm.
inline Eigen::VectorXd generic_rest_triangle() {
  Eigen::VectorXd x(9);
  x << 0.001, 0.002, -0.001, 0.011, 0.003, 0.002, 0.004, 0.012, 0.001;
  return x;
}

}  // namespace bendlab::test
