#include <cmath>
#include <filesystem>

#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>

#include <bendlab/common/error.hpp>
#include <bendlab/solvers/frame_writer.hpp>
#include <bendlab/solvers/newton.hpp>
#include <bendlab/solvers/static_solver.hpp>
#include <bendlab/solvers/time_integrator.hpp>

#include "test_support.hpp"

using namespace bendlab;

namespace {
// A 0.2 m square sheet (5 × 5 cells) pinned at the two corners of its y = 0 edge, released from horizontal.
struct Swing {
  test::SheetProblem p;
  DofMap dofs;
  Eigen::VectorXd mass;
  explicit Swing(const Material& material = Material{})
      : p(make_rectangle(0.2, 0.2, 5, 5), material), dofs(3 * p.mesh.num_vertices(), vertex_dofs({0, 5})),
        mass(lumped_masses(p.mesh, p.material.areal_density)) {}
  // ω_max = sqrt(λ_max(M⁻¹K)) on the free DOFs at the rest state: the explicit limit is h < 2/ω_max.
  double omega_max() const {
    Eigen::VectorXd g;
    Eigen::SparseMatrix<double> h, hf;
    p.total->hessian(p.rest(), g, h);
    dofs.restrict_matrix(h, hf);
    const Eigen::VectorXd m = dofs.restrict(mass).cwiseInverse().cwiseSqrt();
    const Eigen::MatrixXd a = m.asDiagonal() * Eigen::MatrixXd(hf) * m.asDiagonal();
    return std::sqrt(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(a).eigenvalues().maxCoeff());
  }
};
}  // namespace

TEST_CASE("lumped_masses: vertex masses sum to the sheet's mass", "[solvers]") {
  const TriangleMesh mesh = make_rectangle(0.5, 0.2, 4, 3);
  const Eigen::VectorXd m = lumped_masses(mesh, 0.3);
  CHECK(m.sum() == Approx(3 * 0.3 * 0.5 * 0.2).epsilon(1e-12));  // ρ_A·area, three DOFs per vertex
  CHECK_THROWS_WITH(lumped_masses(mesh, 0.0), Catch::Contains("areal_density"));
}

TEST_CASE("Backward Euler: an undamped swinging sheet loses total energy monotonically - BDF2 loses less",
          "[solvers]") {
  Swing swing;
  const ObjectiveFunction f(*swing.p.total);
  double be_loss = 0.0, bdf2_loss = 0.0;
  for (IntegratorScheme scheme : {IntegratorScheme::BackwardEuler, IntegratorScheme::BDF2}) {
    TimeIntegratorOptions o;
    o.scheme = scheme;
    o.time_step = 0.01;
    TimeIntegrator integrator(f, swing.dofs, swing.mass, swing.p.rest(), Eigen::VectorXd::Zero(swing.mass.size()), o);
    const double e0 = integrator.potential_energy() + integrator.kinetic_energy();
    double previous = e0;
    int increases = 0;
    double lowest_z = 0.0;
    for (int k = 0; k < 40; ++k) {
      const SolverSummary s = integrator.step();
      REQUIRE(s.converged());
      const double total = integrator.potential_energy() + integrator.kinetic_energy();
      // Backward Euler is dissipative step by step; allow round-off of the energy sum (1e-12 of the
      // energy's scale, the weight m g L ≈ 0.08 J·m… here |E| ~ 1e-3 J) and Newton's tolerance.
      if (scheme == IntegratorScheme::BackwardEuler && total > previous + 1e-10 * std::abs(e0) + 1e-12) ++increases;
      previous = total;
      lowest_z = std::min(lowest_z, integrator.positions().minCoeff());
    }
    CHECK(increases == 0);
    CHECK(lowest_z < -0.1);  // it really swings down (the free edge is 0.2 m from the pins)
    (scheme == IntegratorScheme::BackwardEuler ? be_loss : bdf2_loss) = e0 - previous;
    CHECK(integrator.time() == Approx(0.4));
  }
  CHECK(be_loss > 0.0);
  CHECK(bdf2_loss < be_loss);  // second order: less numerical dissipation
}

TEST_CASE("Symplectic Euler blows up above its stability limit - backward Euler stays bounded there",
          "[solvers]") {
  Swing swing;
  const ObjectiveFunction f(*swing.p.total);
  const double omega = swing.omega_max();
  const double h_limit = 2.0 / omega;  // linear stability limit of symplectic Euler (leapfrog): h ω < 2
  UNSCOPED_INFO("omega_max = " << omega << " rad/s, 2/omega_max = " << h_limit << " s");
  auto run = [&](IntegratorScheme scheme, double h, int steps) {
    TimeIntegratorOptions o;
    o.scheme = scheme;
    o.time_step = h;
    TimeIntegrator integrator(f, swing.dofs, swing.mass, swing.p.rest(), Eigen::VectorXd::Zero(swing.mass.size()), o);
    double worst = 0.0;
    for (int k = 0; k < steps; ++k) {
      const SolverSummary s = integrator.step();
      if (!s.usable) return std::numeric_limits<double>::infinity();
      worst = std::max(worst, integrator.kinetic_energy());
      if (!std::isfinite(worst) || worst > 1e6) return std::numeric_limits<double>::infinity();
    }
    return worst;
  };
  // The weight does work m g Δz ≤ 0.2·0.04·9.81·0.2 ≈ 0.016 J: a bounded run has kinetic energy below that.
  const double bound = 0.02;
  const int steps_explicit = static_cast<int>(0.05 / (0.5 * h_limit));
  CHECK(run(IntegratorScheme::SymplecticEuler, 0.5 * h_limit, steps_explicit) < bound);
  CHECK(run(IntegratorScheme::SymplecticEuler, 1.5 * h_limit, 200) == std::numeric_limits<double>::infinity());
  CHECK(run(IntegratorScheme::BackwardEuler, 1.5 * h_limit, 200) < bound);
}

TEST_CASE("Stiff cloth at film rate: backward Euler and BDF2 stay stable at dt = 1/24 s", "[solvers][slow]") {
  // 100x the default membrane and bending stiffness (E h = 1e5 N/m, D = 2.3e-3 N m): the explicit limit
  // 2/omega_max is far below the film-rate step, so only an unconditionally stable implicit scheme can take it.
  Material stiff;
  stiff.youngs_modulus = 2.0e8;
  Swing swing(stiff);
  const ObjectiveFunction f(*swing.p.total);
  const double dt = 1.0 / 24.0;
  const double explicit_limit = 2.0 / swing.omega_max();
  UNSCOPED_INFO("explicit limit 2/omega_max = " << explicit_limit << " s; dt = " << dt << " s");
  CHECK(dt > 100.0 * explicit_limit);
  // Gravity does work m g Δz ≤ (0.008 kg)(9.81 m/s²)(0.2·√2 m) ≈ 0.022 J on a sheet hanging from two corners:
  // kinetic energy above that would be energy made by the integrator.
  const double work_bound = 0.008 * 9.81 * 0.2 * std::sqrt(2.0);
  const Eigen::Vector3d pin = swing.p.mesh.V.row(0).transpose();
  for (IntegratorScheme scheme : {IntegratorScheme::BackwardEuler, IntegratorScheme::BDF2}) {
    TimeIntegratorOptions o;
    o.scheme = scheme;
    o.time_step = dt;
    TimeIntegrator integrator(f, swing.dofs, swing.mass, swing.p.rest(), Eigen::VectorXd::Zero(swing.mass.size()), o);
    double max_kinetic = 0.0, max_reach = 0.0;
    for (int k = 0; k < 48; ++k) {  // 2 s
      const SolverSummary s = integrator.step();
      INFO("step " << k << ": " << s.message);
      REQUIRE(s.converged());
      max_kinetic = std::max(max_kinetic, integrator.kinetic_energy());
      const Eigen::VectorXd& x = integrator.positions();
      for (int v = 0; v < swing.p.mesh.num_vertices(); ++v)
        max_reach = std::max(max_reach, (x.segment<3>(3 * v) - pin).norm());
    }
    CHECK(std::isfinite(max_kinetic));
    CHECK(max_kinetic < work_bound);
    // Stiff membrane: no vertex gets farther from a pin than the sheet's diagonal plus 1 % stretch.
    CHECK(max_reach < 1.01 * 0.2 * std::sqrt(2.0));
    CHECK(integrator.positions().minCoeff() < -0.1);  // it did swing down
  }
}

TEST_CASE("Rayleigh damping dissipates, and frames are written as frame_0000.obj …", "[solvers]") {
  Swing swing;
  const ObjectiveFunction f(*swing.p.total);
  TimeIntegratorOptions o;
  o.scheme = IntegratorScheme::BDF2;
  o.rayleigh_mass = 2.0;
  o.rayleigh_stiffness = 1e-3;
  TimeIntegrator damped(f, swing.dofs, swing.mass, swing.p.rest(), Eigen::VectorXd::Zero(swing.mass.size()), o);
  o.rayleigh_mass = o.rayleigh_stiffness = 0.0;
  TimeIntegrator free(f, swing.dofs, swing.mass, swing.p.rest(), Eigen::VectorXd::Zero(swing.mass.size()), o);
  const std::string dir = (std::filesystem::temp_directory_path() / "bendlab_test_frames").string();
  std::filesystem::remove_all(dir);
  const FrameWriter writer(dir, swing.p.mesh.F, true, true);
  for (int k = 0; k < 20; ++k) {
    REQUIRE(damped.step().converged());
    REQUIRE(free.step().converged());
    if (k < 3) writer.write(k, damped.positions(), damped.velocities());
  }
  const double e_damped = damped.potential_energy() + damped.kinetic_energy();
  const double e_free = free.potential_energy() + free.kinetic_energy();
  CHECK(e_damped < e_free);
  CHECK(std::filesystem::exists(dir + "/frame_0000.obj"));
  CHECK(std::filesystem::exists(dir + "/frame_0002.vtk"));
  CHECK_FALSE(std::filesystem::exists(dir + "/frame_0003.obj"));
  o.time_step = -1.0;
  CHECK_THROWS_WITH(TimeIntegrator(f, swing.dofs, swing.mass, swing.p.rest(), swing.mass, o),
                    Catch::Contains("time_step"));
}

namespace {
// A 10 cm × 2 cm strip clamped at x = 0 (its first two columns of vertices fixed: a clamp for hinge models),
// under gravity, with the stvk membrane and the bending model `bending`: one Objective from the registry.
struct ClampedStrip {
  TriangleMesh mesh = make_rectangle(0.1, 0.02, 10, 2);
  MeshTopology topology = build_topology(mesh.F, mesh.num_vertices());
  Material material;
  Objective objective;
  DofMap dofs;
  explicit ClampedStrip(const std::string& bending)
      : material(stiff()), objective(make_objective(ModelContext{mesh, topology, material}, {"stvk", bending, "gravity"})) {
    std::vector<int> clamped;
    for (int v = 0; v < mesh.num_vertices(); ++v)
      if (mesh.V(v, 0) < 0.011) clamped.push_back(v);
    dofs = DofMap(3 * mesh.num_vertices(), vertex_dofs(clamped));
  }
  // D = 0.01 N·m: the cantilever sag q L⁴/(8D) ≈ 2.5 mm keeps hinge angles small (≲ 0.03 rad).
  static Material stiff() {
    Material m;
    m.bending_stiffness_override = 0.01;
    return m;
  }
};
}  // namespace

TEST_CASE("Force models: backward Euler and BDF2 run BMF03 and follow GH+03 at small angles", "[solvers][bmf03]") {
  // BMF03 with k = 4D and GH+03 with k_B = D/6 have the same small-angle response (docs/models.md, BMF03); at
  // hinge angles ≲ 0.03 rad the forces differ by (sin(θ/2)/(θ/2) − 1) ≈ θ²/24 ≈ 4e-5 relative, plus the weight
  // change from membrane strain (≲ 1e-4 here), so the trajectories must agree to 1e-3 relative.
  for (IntegratorScheme scheme : {IntegratorScheme::BackwardEuler, IntegratorScheme::BDF2}) {
    double tip_z[2] = {0.0, 0.0};
    int k = 0;
    for (const char* bending : {"BMF03", "GH+03"}) {
      const ClampedStrip strip(bending);
      const ObjectiveFunction f(strip.objective);
      TimeIntegratorOptions o;
      o.scheme = scheme;
      o.time_step = 0.005;
      const Eigen::VectorXd mass = lumped_masses(strip.mesh, strip.material.areal_density);
      TimeIntegrator integrator(f, strip.dofs, mass, as_dof_vector(strip.mesh.V), Eigen::VectorXd::Zero(mass.size()),
                                o);
      for (int step = 0; step < 20; ++step) {
        const SolverSummary s = integrator.step();
        INFO(bending << " step " << step << ": " << s.message);
        REQUIRE(s.converged());
      }
      tip_z[k++] = integrator.positions()[3 * (strip.mesh.num_vertices() - 1) + 2];
    }
    INFO(to_string(scheme) << ": tip z BMF03 " << tip_z[0] << " m, GH+03 " << tip_z[1] << " m");
    CHECK(tip_z[1] < -1e-4);  // the strip has moved
    CHECK(std::abs(tip_z[0] - tip_z[1]) <= 1e-3 * std::abs(tip_z[1]));
  }
}

TEST_CASE("Force models: static solves refuse BMF03, naming it and pointing to dynamics", "[solvers][bmf03]") {
  const ClampedStrip strip("BMF03");
  const ObjectiveFunction f(strip.objective);
  Eigen::VectorXd x = as_dof_vector(strip.mesh.V);
  CHECK_THROWS_AS(solve_static(f, strip.dofs, x), ParameterError);
  CHECK_THROWS_WITH(solve_static(f, strip.dofs, x), Catch::Contains("BMF03") && Catch::Contains("dynamics"));
  CHECK_THROWS_WITH(newton_solve(f, strip.dofs, x, SolverOptions{}), Catch::Contains("BMF03"));
}
