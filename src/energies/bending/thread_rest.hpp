#pragma once
/// \file
/// What the grid (thread) models — BHW94, EWS96, EB00, CK02 — share: their stencils from the context's quad
/// grid, the rest geometry of a thread's three consecutive nodes, the strip width each thread stands for, and the
/// deviation of an unsigned bending measure from its rest value. Like hinge_rest.hpp for the hinge models.

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <bendlab/common/scalar.hpp>
#include <bendlab/energies/core/model.hpp>

namespace bendlab {

/// Rest geometry of three consecutive nodes (x−, x0, x+) of a grid line: a = x0 − x−, b = x+ − x0.
struct ThreadRestGeometry {
  double length0, length1;  ///< |ā|, |b̄|, m
  double mean_length;       ///< ℓ̄ = ½(|ā| + |b̄|), m: the length of thread a node stands for
  Eigen::Vector3d a, b;     ///< ā, b̄, m
};

/// The rest geometry of the triple given as 9 coordinates. Throws bendlab::Error for a segment shorter than
/// 1e-10 × the other (coincident nodes: no direction).
ThreadRestGeometry thread_rest_geometry(const Eigen::Matrix<double, 9, 1>& x);

/// A rest bending measure below `tolerance` counts as straight (exactly 0), so that the model keeps its smooth
/// squared form there (unsigned_deviation_squared). Measures are angles or curvature × ℓ̄: dimensionless.
inline double straight_if_below(double measure, double tolerance = 1e-8) { return measure < tolerance ? 0.0 : measure; }

/// (m − m̄)² for an unsigned bending measure m ≥ 0 given as m² (smooth) and its rest value m̄ ≥ 0.
/// For a straight rest thread (m̄ = 0) this is m² itself, smooth. For a rest-curved thread the three-node stencil
/// has no reference direction to sign m, so (√(m²) − m̄)² has a kink where the thread passes through straight
/// (m = 0, a cone in the positions); there the value is m̄² and the derivative returned is 0 (a subgradient)
/// instead of the NaN of √ at 0.
template <class T>
T unsigned_deviation_squared(const T& measure_squared, double rest_measure) {
  if (rest_measure == 0.0) return measure_squared;
  if (!(value_of(measure_squared) > 0.0)) return lift<T>(rest_measure * rest_measure);
  return square(sqrt(measure_squared) - rest_measure);
}

/// The context's quad grid; throws ParameterError "model <id> needs a structured quad grid ..." when it has none.
const QuadGrid& require_grid(const ModelContext& context, const std::string& id);

/// The width (m) of the strip of sheet each thread triple stands for: the mean rest distance from its middle
/// node to the neighbouring grid nodes across the thread, a missing neighbour (boundary) counting 0 — so interior
/// threads of a uniform grid carry one cell spacing, boundary threads half, and the strips tile the sheet.
/// Throws ParameterError when the grid does not fit the mesh.
std::vector<double> thread_strip_widths(const QuadGrid& grid, const Positions& rest,
                                        const std::vector<std::array<int, 3>>& triples);

/// A Term<E> over `stencils` whose rests are E::make_rest's with `strip_width` replaced by `widths[e]`
/// (E::make_rest alone, without the grid, assumes square cells: width = length).
template <class E, std::size_t N>
std::unique_ptr<TermBase> make_strip_term(const std::string& id, std::vector<std::array<int, N>> stencils,
                                          const std::vector<double>& widths, const ModelContext& context) {
  const Eigen::VectorXd rest = as_dof_vector(context.rest.V);
  const typename E::Params params = E::Params::from(context.material);
  const Term<E> plain(id, stencils, rest, params);  // make_rest per element, with element-naming errors
  std::vector<typename E::Rest> rests = plain.rests();
  for (std::size_t e = 0; e < rests.size(); ++e) rests[e].strip_width = widths[e];
  return std::make_unique<Term<E>>(id, std::move(stencils), std::move(rests), context.rest.num_vertices(), params);
}

}  // namespace bendlab
