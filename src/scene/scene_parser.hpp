#pragma once
/// \file
/// JSON → Scene. Errors are ParameterError naming the field path (`energies[2].model`), the bad value and the
/// valid choices; unknown keys are errors; numbers are range-checked. The format is documented in docs/scenes.md.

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

/// 1 gf·cm²/cm in N·m: 9.80665e-3 N · 1e-4 m² / 1e-2 m (KES-FB2 bending rigidity unit; 1000 mg·cm, Peirce).
inline constexpr double kKesBendingRigidityUnit = 9.80665e-5;

}  // namespace bendlab
