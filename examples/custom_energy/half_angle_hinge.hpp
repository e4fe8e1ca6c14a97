#pragma once
// A new bending energy in one short file: the discrete-shells hinge with (θ − θ̄)² replaced by
// (2 sin((θ − θ̄)/2))² — the same for small angles (so the same calibration k_B = D/6), bounded for large ones,
// and 2π-periodic, so a hinge folded through ±π has no kink (GH+03's wrapped angle has one there).
//
//   E = k_B Σ_e 3|ē|²/(Ā0 + Ā1) · 4 sin²((θ_e − θ̄_e)/2)        [J]
//
// What a model needs: which variables it reads (here the hinge's dihedral angle θ, a primitive of the core whose
// derivatives the core knows in closed form, so the energy is differentiated in one variable), Params (from the
// Material), Rest (per-element constants from the rest state), and one templated energy.
#include <bendlab/common/geometry.hpp>
#include <bendlab/energies/bending/hinge_rest.hpp>
#include <bendlab/energies/core/model.hpp>
#include <bendlab/energies/core/primitives.hpp>

struct HalfAngleHinge {
  using Variables = bendlab::HingeAngle;

  struct Params {
    double k_bend;  // J
    static Params from(const bendlab::Material& m) { return {m.bending_stiffness() / 6.0}; }
  };

  struct Rest {
    double rest_angle;  // rad
    double weight;      // 3|ē|²/(Ā0 + Ā1)
  };

  static Rest make_rest(const Eigen::Matrix<double, 12, 1>& x, const Params&) {
    const bendlab::HingeRestGeometry g = bendlab::hinge_rest_geometry(x);
    return {g.angle, 3.0 * g.edge_length * g.edge_length / (g.area0 + g.area1)};
  }

  template <class T>
  static T energy(const Eigen::Matrix<T, 1, 1>& theta, const Rest& rest, const Params& p) {
    using std::sin;
    return (4.0 * p.k_bend * rest.weight) * bendlab::square(sin(0.5 * (theta[0] - rest.rest_angle)));
  }
};
