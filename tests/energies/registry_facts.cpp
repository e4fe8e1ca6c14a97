// The registry's facts about each model (ModelInfo) are declared once, in registry.cpp, and read from there by
// every harness and study. Here each declared fact is checked against the model's behaviour, so that a wrong
// entry (or a model changed without its entry) fails a test instead of silently steering the studies.
#include <cmath>
#include <memory>

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include <bendlab/common/error.hpp>
#include <bendlab/energies/calibration.hpp>
#include <bendlab/energies/registry.hpp>
#include <bendlab/mesh/generators.hpp>
#include <bendlab/mesh/topology.hpp>

using namespace bendlab;

namespace {

// Whether the model's factory builds on this rest mesh (a ParameterError or MeshError is its refusal).
bool builds_on(const ModelInfo& model, const TriangleMesh& rest, const QuadGrid* grid) {
  const MeshTopology topology = build_topology(rest.F, rest.num_vertices());
  try {
    const ModelContext context{rest, topology, Material{}, grid};
    if (model.is_force_model())
      model.make_force(context);
    else
      model.make(context);
  } catch (const Error&) {
    return false;
  }
  return true;
}

}  // namespace

TEST_CASE("registry facts: needs_quad_grid is exactly the models that refuse a mesh without a grid",
          "[energies][registry]") {
  const TriangleMesh sheet = make_rectangle(1.0, 1.0, 4, 4, TriangulationPattern::Regular);
  const QuadGrid grid = quad_grid_view(4, 4);
  for (const ModelInfo& model : model_registry()) {
    INFO(model.id);
    CHECK(builds_on(model, sheet, &grid));
    CHECK(builds_on(model, sheet, nullptr) == !model.needs_quad_grid);
  }
}

TEST_CASE("registry facts: flat_rest_only is exactly the models that refuse a curved rest", "[energies][registry]") {
  // A gently rolled sheet (R = 2 m: dihedral angles ~0.1 rad): every model that accepts curved rests builds.
  const TriangleMesh flat = make_rectangle(1.0, 1.0, 4, 4, TriangulationPattern::Regular);
  const QuadGrid grid = quad_grid_view(4, 4);
  TriangleMesh curved = flat;
  curved.V = roll_onto_cylinder(flat.V, 2.0, 0.0);
  for (const ModelInfo& model : model_registry()) {
    if (model.kind == ModelKind::External) continue;  // a load has no rest shape
    INFO(model.id);
    CHECK(builds_on(model, curved, &grid) == !model.flat_rest_only);
  }
}

TEST_CASE("registry facts: small_deflection is exactly the bending models a rigid rotation changes",
          "[energies][registry]") {
  // A rigid rotation of the flat sheet moves w = (x − x̄)·n̄ affinely, which a linear plate does not see either;
  // so rotate a bent sheet. About the x axis (normal to the bending direction), a rotation by 1 rad scales a
  // linear plate's w_xx by cos 1, its energy by cos²1 ≈ 0.29, while a rotation-invariant model keeps its energy
  // to round-off (1e-6 relative is 1e10 ulps of margin and far below 0.7).
  const TriangleMesh sheet = make_rectangle(1.0, 1.0, 4, 4, TriangulationPattern::Regular);
  const QuadGrid grid = quad_grid_view(4, 4);
  const MeshTopology topology = build_topology(sheet.F, sheet.num_vertices());
  const Eigen::Matrix3d rotation = Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Positions bent = small_deflection_cylinder(sheet.V, 2.0, 0.0);
  for (const ModelInfo& model : model_registry()) {
    if (model.kind != ModelKind::Bending || model.is_force_model()) continue;
    INFO(model.id);
    const Objective objective = make_objective(ModelContext{sheet, topology, Material{}, &grid}, {model.id});
    // Director models: zero directors (the mid-edge normals of the positions alone), a rotation-invariant state.
    const auto value = [&](const Positions& p) {
      return objective.value(objective.layout().with_zero_scalars(as_dof_vector(p)));
    };
    const double e0 = value(bent), e1 = value(Positions(bent * rotation.transpose()));
    REQUIRE(e0 > 0.0);
    CHECK((std::abs(e1 - e0) > 1e-6 * e0) == model.small_deflection);
  }
}

TEST_CASE("registry facts: exact lattices belong to calibrated models, consistency to continuum ones",
          "[energies][registry]") {
  for (const ModelInfo& model : model_registry()) {
    INFO(model.id);
    if (model.kind != ModelKind::Bending) {
      CHECK(model.exact_lattices.empty());
      CHECK(model.consistency == MeshConsistency::CalibratedLattices);
    }
    // A model consistent on a class of meshes has no lattice constant to be exact on.
    if (model.consistency != MeshConsistency::CalibratedLattices) CHECK(model.exact_lattices.empty());
    // Edge unknowns (the director shells) are what makes a mid-edge shell consistent on every mesh.
    CHECK(model.edge_unknowns == (model.consistency == MeshConsistency::AnyMesh));
  }
}
