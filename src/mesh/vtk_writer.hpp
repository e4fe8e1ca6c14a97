#pragma once
/// \file
/// Legacy ASCII VTK output (POLYDATA) of a triangle mesh with per-vertex and per-face fields, for ParaView.

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include <bendlab/mesh/triangle_mesh.hpp>

namespace bendlab {

/// Named fields to write with a mesh. Names are sanitised for the legacy format, which ends a name at the first
/// blank: every character other than a letter, a digit, '_', '-' or '.' becomes '_', an empty name becomes
/// "field", and a name already used among the vertex (or among the face) fields gets a suffix "_2", "_3", ....
struct VtkFields {
  std::vector<std::pair<std::string, Eigen::VectorXd>> vertex_scalars;  ///< each #V values
  std::vector<std::pair<std::string, Eigen::VectorXd>> face_scalars;    ///< each #F values
  std::vector<std::pair<std::string, Positions>> vertex_vectors;        ///< each #V by 3
  std::vector<std::pair<std::string, Positions>> face_vectors;          ///< each #F by 3
};

/// Writes `mesh` and `fields` as a legacy ASCII VTK file (version 3.0, DATASET POLYDATA, POLYGONS), which
/// ParaView and VisIt open directly. Values are written with 17 significant digits. Scalars are written as
/// `SCALARS name double 1` with `LOOKUP_TABLE default`, vectors as `VECTORS name double`, vertex fields under
/// POINT_DATA, face fields under CELL_DATA.
///
/// Non-finite numbers are refused, because the legacy ASCII reader cannot parse `nan` or `inf` and ParaView
/// would fail to open the whole file: a non-finite coordinate throws MeshError naming the vertex, a non-finite
/// field value throws ParameterError naming the field and the element.
///
/// \param path    the file to create or overwrite (conventionally *.vtk)
/// \param mesh    V (#V by 3, metres), F (#F by 3)
/// \param fields  optional vertex and face fields, see VtkFields
/// Throws ParameterError if a field has the wrong size (naming the field, its size and the expected size),
/// MeshError if a face index is outside [0, #V), FileError (with the path) if the file cannot be written.
void write_vtk(const std::string& path, const TriangleMesh& mesh, const VtkFields& fields = {});

}  // namespace bendlab
