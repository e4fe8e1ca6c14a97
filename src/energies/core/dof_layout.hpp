#pragma once
/// \file
/// The layout of the unknown vector x: vertex positions first, then one scalar per mesh edge (the director
/// unknowns of the mid-edge shells, bending/kl_director.hpp), in blocks —
///   x = (x0, y0, z0, x1, …, z_{V−1} | s0, s1, …, s_{S−1}),   3V + S entries.
/// Positions are metres; a scalar's unit is its model's (a director is an angle, rad).
///
/// The core addresses both kinds through *nodes*: node v < V is vertex v (3 DOFs at 3v), node V + k is scalar k
/// (1 DOF at 3V + k). Element stencils, the Hessian pattern and the element colouring all work on nodes, so a
/// model that uses no scalars pays nothing and further per-element fields can be added as another node kind.
/// Everything that must tell positions from other unknowns (obstacles, line-search step bounds, masses, meshes
/// written to disk) asks the layout and reads `positions(x)`, never assumes 3·#V.

#include <Eigen/Core>

namespace bendlab {

struct DofLayout {
  int num_vertices = 0;  ///< V: 3 position DOFs each
  int num_scalars = 0;   ///< S: one DOF each (one per mesh edge for the director shells)

  int num_nodes() const { return num_vertices + num_scalars; }
  int num_dofs() const { return 3 * num_vertices + num_scalars; }
  int num_position_dofs() const { return 3 * num_vertices; }
  /// Node of scalar k.
  int scalar_node(int k) const { return num_vertices + k; }
  bool is_vertex_node(int node) const { return node < num_vertices; }
  /// Number of DOFs of a node (3 or 1) and the index of its first DOF in x.
  int node_size(int node) const { return is_vertex_node(node) ? 3 : 1; }
  int node_dof(int node) const { return is_vertex_node(node) ? 3 * node : 2 * num_vertices + node; }

  /// The position block of x (3V entries) and the scalar block (S entries).
  template <class Vector>
  auto positions(Vector&& x) const { return x.head(num_position_dofs()); }
  template <class Vector>
  auto scalars(Vector&& x) const { return x.segment(num_position_dofs(), num_scalars); }

  /// x for the positions `p` (3V) with every scalar zero (a director's rest value).
  Eigen::VectorXd with_zero_scalars(const Eigen::VectorXd& p) const {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(num_dofs());
    x.head(num_position_dofs()) = p;
    return x;
  }

  friend bool operator==(const DofLayout&, const DofLayout&) = default;
};

}  // namespace bendlab
