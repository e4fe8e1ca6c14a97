#pragma once
/// \file
/// A read-only view of a term's elements: `num_elements` stencils of `stencil_size` vertex indices each,
/// stored contiguously. What the sparsity pattern and the element colouring need to know about a term.

namespace bendlab {

struct ElementList {
  const int* vertices = nullptr;  ///< num_elements × stencil_size vertex indices, element-major
  int num_elements = 0;
  int stencil_size = 0;

  const int* element(int e) const { return vertices + static_cast<long>(e) * stencil_size; }
};

}  // namespace bendlab
