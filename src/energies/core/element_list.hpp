#pragma once
/// \file
/// A read-only view of a term's elements: `num_elements` stencils of `stencil_size` node indices each, stored
/// contiguously (nodes: dof_layout.hpp — vertex v is node v, scalar k is node V + k). What the sparsity pattern
/// and the element colouring need to know about a term.

namespace bendlab {

struct ElementList {
  const int* nodes = nullptr;  ///< num_elements × stencil_size node indices, element-major
  int num_elements = 0;
  int stencil_size = 0;

  const int* element(int e) const { return nodes + static_cast<long>(e) * stencil_size; }
};

}  // namespace bendlab
