#pragma once
/// \file
/// Wavefront OBJ input and output of triangle meshes (positions and faces only).

#include <cstdint>
#include <string>

#include <bendlab/mesh/triangle_mesh.hpp>

namespace bendlab {

/// Reads a triangle mesh from an OBJ file. Coordinates are taken as metres.
///
/// Only `v` and `f` lines matter; `vt`, `vn`, groups, objects, materials and other statements are ignored, and
/// all objects and groups are merged into one mesh, faces in file order. Face corners may be written `v`, `v/t`,
/// `v/t/n` or `v//n`; negative indices count back from the last vertex defined above the line. Numbers after
/// the third on a `v` line (a w weight, vertex colours) are checked but ignored. A UTF-8 byte-order mark at the
/// start of the file is skipped.
///
/// Faces with more than three vertices are **refused, not triangulated**: a triangulation picks diagonals, and
/// the diagonals become hinges, so a silent choice would change the bending stencils of the model. Triangulate in
/// your modeller, where the choice is visible.
///
/// tinyobjloader parses the file (statements, corner forms, relative indices, texture and normal indices, objects
/// and groups); the face indices are its. Because it tolerates malformed input silently (a non-numeric coordinate
/// becomes 0, a two-vertex face is dropped, "2.5" is read as index 2) and its number parser is not correctly
/// rounded (about two in three 17-digit values come back one ulp off), one walk over the lines before it checks
/// every `v` and `f` line, supplies the exact coordinates (std::from_chars) and the line numbers for the messages
/// (obj_io.cpp says what each side does and why).
///
/// Errors:
///  - FileError (message starts with the path, and gives the line where there is one): the file cannot be
///    opened or read, is not a regular file (a directory, device or FIFO), or is larger than kMaxObjBytes; a `v`
///    line with fewer than 3 numbers or a token that is not a number; a face with fewer than 3 or more than 3
///    vertices; a vertex index that is 0, not an integer, or out of range (the message gives the valid range); a
///    `#` comment after a `v` or `f` statement on the same line; a file with no faces (an empty file); any error
///    tinyobjloader reports (passed on, with its "line N": a texture or normal index 0, for one).
///  - MeshError (message starts with the path): the mesh read fails `validate_mesh` (degenerate, duplicate or
///    non-manifold faces, inconsistent orientation, NaN/Inf coordinates, ...); the message names the faces and
///    vertices (numbered from 0 in file order) and the lines they are on.
///
/// \param path  the OBJ file
/// \return V (#V by 3, metres, every `v` line in order), F (#F by 3, 0-based, every `f` line in order)
TriangleMesh read_obj(const std::string& path);

/// The largest OBJ file read_obj reads, bytes: 1 GiB holds ≈ 8·10⁶ vertices with their faces at 17 digits, 4×
/// the 2·10⁶ a scene may generate. A guard against a wrong path read into memory, not a format limit.
inline constexpr std::uintmax_t kMaxObjBytes = std::uintmax_t{1} << 30;

/// `read_obj` on OBJ text held in memory; `name_for_errors` stands in for the path in messages.
TriangleMesh read_obj_from_string(const std::string& text, const std::string& name_for_errors);

/// Writes `mesh` as OBJ: a comment line, #V `v x y z` lines with 17 significant digits (so that `read_obj`
/// gives back bit-identical coordinates), #F `f a b c` lines with 1-based indices. Non-finite coordinates are
/// written as `nan` / `inf`, which `read_obj` then refuses.
///
/// \param path  the file to create or overwrite
/// \param mesh  V (#V by 3, metres), F (#F by 3)
/// Throws MeshError if a face index is outside [0, #V) (the file would be unreadable), FileError (with the path
/// and the system's reason) if the file cannot be written.
void write_obj(const std::string& path, const TriangleMesh& mesh);

}  // namespace bendlab
