// Registers HalfAngleHinge under the model id "HALF-ANGLE", checks its derivatives with bendlab's verifier, and
// runs it in a scene (scene.json names it like any built-in model).
//   custom_energy SCENE.json OUT_DIR
#include <iostream>

#include <bendlab/energies/core/term.hpp>
#include <bendlab/energies/model_check.hpp>
#include <bendlab/energies/registry.hpp>
#include <bendlab/mesh/generators.hpp>
#include <bendlab/scene/scene_parser.hpp>
#include <bendlab/scene/scene_runner.hpp>

#include "half_angle_hinge.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: custom_energy SCENE.json OUT_DIR\n";
    return 2;
  }
  bendlab::register_model({"HALF-ANGLE", "discrete shells with 4 sin^2(dtheta/2)", bendlab::ModelKind::Bending,
                           "hinge (4 vertices)", "examples/custom_energy (after Grinspun et al. 2003)",
                           "D [N m]; k_B = D/6", [](const bendlab::ModelContext& c) {
                             return std::make_unique<bendlab::Term<HalfAngleHinge>>(
                                 "HALF-ANGLE", bendlab::hinge_stencils(c.topology), bendlab::as_dof_vector(c.rest.V),
                                 HalfAngleHinge::Params::from(c.material));
                           }});
  try {
    // Taylor tests of gradient and Hessian on bendlab's standard jittered check sheet.
    const bendlab::DerivativeCheckReport report = bendlab::check_model_derivatives(
        bendlab::find_model("HALF-ANGLE"), bendlab::derivative_check_sheet(), bendlab::Material{}, 1);
    std::cout << report.log();
    if (!report.passed) return 1;
    const nlohmann::json result = bendlab::run_scene(bendlab::read_scene(argv[1]), argv[2], std::cout);
    std::cout << "status " << result["status"].get<std::string>() << ", bending energy "
              << result["energies_J"]["HALF-ANGLE"].get<double>() << " J\n";
    return result["usable"].get<bool>() ? 0 : 1;
  } catch (const bendlab::Error& e) {
    std::cerr << "custom_energy: " << e.what() << "\n";
    return 2;
  }
}
