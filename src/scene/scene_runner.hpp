#pragma once
/// \file
/// Runs a scene: builds it, solves (static) or integrates (dynamic) with a progress line per iteration or frame,
/// and writes the outputs into one directory — rest.obj, final.obj, final.vtk (per-vertex energy density of each
/// term, curvature, displacement, residual force), frames/ for dynamics, and result.json (status, iterations,
/// times, energies per term, what each term cost, scene metrics such as the Cusick drape coefficient). The files
/// are written into a fresh temporary directory beside the output directory and moved into place at the end
/// (output_directory.hpp): a converged run replaces DIR, any other run leaves DIR untouched and keeps its own last
/// good state in DIR.failed/ or DIR.interrupted/ with result.json saying why.

#include <atomic>
#include <iosfwd>
#include <string>

#include <nlohmann/json.hpp>

#include <bendlab/scene/scene.hpp>
#include <bendlab/solvers/solver_summary.hpp>

namespace bendlab {

/// Set (e.g. from a SIGINT or SIGTERM handler: it is lock-free) to make a running scene stop at its next
/// iteration, time step or phase and write what it has. run_scene never clears it (a stop requested while the
/// scene was being read must stop the run too): a caller that runs several scenes clears it between them.
std::atomic<bool>& scene_stop_requested();

/// A solver summary as result.json writes it (energies in J, gradient norms in J/m, times in s).
nlohmann::json to_json(const SolverSummary& summary);

/// Runs `scene`, writing into `out_directory` and the progress to `log`. Returns result.json's content plus
/// "output_directory", where the files went: `out_directory` when "status" is "converged", else
/// `out_directory`.interrupted (after scene_stop_requested()) or `out_directory`.failed (the solve did not
/// converge or failed; "usable" says whether the state there is the solver's last good one). Throws FileError
/// naming the path and cause when `out_directory` cannot be written (empty, a file, under a file, no
/// permission), ParameterError when the scene cannot run (loads overflowing, a Cusick support outside the
/// specimen, an obstacle crossing the start state), and whatever the build throws; after the output directory
/// exists, the files so far and a result.json with "status": "error" are kept in `out_directory`.failed.
nlohmann::json run_scene(const Scene& scene, const std::string& out_directory, std::ostream& log);

}  // namespace bendlab
