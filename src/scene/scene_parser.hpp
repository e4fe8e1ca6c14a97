#pragma once
/// \file
/// JSON → Scene. Errors are ParameterError naming the field path (`energies[2].model`), the bad value and the
/// valid choices; unknown keys are errors; numbers are range-checked. The format is documented in docs/scenes.md.

#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

#include <bendlab/scene/scene.hpp>

namespace bendlab {

/// Parses a scene document. `base_directory` resolves relative file paths in it (the OBJ mesh).
Scene parse_scene(const nlohmann::json& document, const std::string& base_directory = ".");

/// Parses a scene document given as text (JSON syntax errors become ParameterError with the position).
Scene parse_scene_text(const std::string& text, const std::string& base_directory = ".");

/// Reads and parses a scene file; FileError when it cannot be read.
Scene read_scene(const std::string& path);

/// The most vertices a scene's mesh generator may make (ParameterError beyond). A guard against a typo or an
/// input (a fuzzer's, say) asking for a mesh far beyond what a solve here can handle — 2·10⁶ vertices are 6·10⁶
/// DOFs, ~540× the largest example scene (3721 vertices) — not a limit of the data structures. OBJ meshes are
/// bounded by their file instead.
inline constexpr double kMaxSceneVertices = 2e6;

/// An upper bound of the number of vertices the generator of `spec` makes (exact for the disk and the
/// rectangle; 0 for an OBJ mesh, which its file bounds): make_disk 1 + s·n(n+1)/2, make_rectangle (nx+1)(ny+1)
/// (+ nx·ny for criss-cross), make_equilateral_sheet at most (w/a + 1.5)(h/(a·√3/2) + 1.5), since its cell
/// counts are round(w/a) and round(h/(a·√3/2)); the unstructured generators' own bounds
/// (unstructured_rectangle_vertex_bound, unstructured_disk_vertex_bound: 1.5 × the equilateral density, so about
/// 1.5 × their count). parse_scene refuses more than kMaxSceneVertices.
double generated_vertex_bound(const MeshSpec& spec);

/// The largest scene file (and text) read, bytes: a scene is a few kB (the largest example 1.3 kB); meshes
/// belong in OBJ files. A guard against a wrong path (a log, a device) read into memory.
inline constexpr std::size_t kMaxSceneBytes = 16u << 20;

/// 1 gf·cm²/cm in N·m: 9.80665e-3 N · 1e-4 m² / 1e-2 m (KES-FB2 bending rigidity unit; 1000 mg·cm, Peirce).
inline constexpr double kKesBendingRigidityUnit = 9.80665e-5;

}  // namespace bendlab
