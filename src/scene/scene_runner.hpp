#pragma once
/// \file
/// Runs a scene: builds it, solves (static) or integrates (dynamic) with a progress line per iteration or frame,
/// and writes the outputs into one directory — rest.obj, final.obj, final.vtk (per-vertex energy density of each
/// term, curvature, displacement, residual force), frames/ for dynamics, and result.json (status, iterations,
/// times, energies per term, what each term cost, scene metrics such as the Cusick drape coefficient). A failed
/// or interrupted run still writes its last good state.

#include <atomic>
#include <iosfwd>
#include <string>

#include <nlohmann/json.hpp>

#include <bendlab/scene/scene.hpp>
#include <bendlab/solvers/solver_summary.hpp>

namespace bendlab {

/// Set (e.g. from a SIGINT handler: it is lock-free) to make a running scene stop at its next iteration or frame
/// and write what it has.
std::atomic<bool>& scene_stop_requested();

/// A solver summary as result.json writes it (energies in J, gradient norms in J/m, times in s).
nlohmann::json to_json(const SolverSummary& summary);

/// Runs `scene`, writing into `out_directory` (created) and the progress to `log`. Returns result.json's
/// content; its "usable" is false when the solve failed (the files then hold the last good state) and
/// "status" says why ("interrupted" after scene_stop_requested()).
nlohmann::json run_scene(const Scene& scene, const std::string& out_directory, std::ostream& log);

}  // namespace bendlab
