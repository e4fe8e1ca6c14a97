#pragma once
/// \file
/// Greedy colouring of elements so that no two elements of one colour share a node (a vertex or a
/// scalar unknown, dof_layout.hpp).
///
/// Why: assembly loops over colours in a fixed order and over the elements of one colour in parallel. Inside a
/// colour no two elements write the same gradient entry or Hessian block, so there are no races, and every
/// global entry receives its contributions in colour order whatever the number of threads — results are
/// bitwise identical for 1 and 2 threads.

#include <vector>

#include <bendlab/energies/core/element_list.hpp>

namespace bendlab {

/// Colours the elements greedily in index order (each gets the smallest colour not used by an element sharing a
/// node). Returns, per colour, its element indices in increasing order. `num_nodes` bounds the node indices
/// (dof_layout.hpp).
std::vector<std::vector<int>> color_elements(const ElementList& elements, int num_nodes);

}  // namespace bendlab
