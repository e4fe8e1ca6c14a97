// constraints.supports: supports by region, and what each model makes of them (scene_builder.cpp).
#include <algorithm>
#include <string>

#include <catch2/catch.hpp>

#include <bendlab/common/error.hpp>
#include <bendlab/scene/scene_builder.hpp>
#include <bendlab/scene/scene_parser.hpp>

using namespace bendlab;
using Catch::Matchers::Contains;

namespace {
// A 1 m × 0.25 m strip of 8 × 2 cells with the given bending model and constraints.
std::string strip(const std::string& bending, const std::string& constraints) {
  return R"({"mesh": {"generator": "rectangle", "width": 1.0, "height": 0.25, "nx": 8, "ny": 2},
             "energies": [{"model": "stvk"}, {"model": ")" + bending + R"("}],
             "constraints": )" + constraints + "}";
}

std::string build_error(const std::string& text) {
  try {
    build_scene(parse_scene_text(text));
  } catch (const ParameterError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST_CASE("Supports: a one-row clamp of a director model holds the row and its boundary directors",
          "[scene][supports]") {
  // The box covers the column x = 0 (3 vertices, 2 boundary edges between them).
  const auto b = build_scene(parse_scene_text(strip(
      "KL-director-tan", R"({"supports": [{"type": "clamp", "box": {"min": [0, 0, 0], "max": [0, 0.25, 0]}}]})")));
  CHECK(b->fixed_vertices == std::vector<int>{0, 9, 18});
  REQUIRE(b->clamped_edges.size() == 2);
  const DofLayout& layout = b->objective.layout();
  CHECK(layout.num_scalars == static_cast<int>(b->topology.edges.size()));
  for (int e : b->clamped_edges) CHECK(b->dofs.is_fixed(layout.num_position_dofs() + e));
  CHECK(b->dofs.num_fixed() == 3 * 3 + 2);
  CHECK(b->start.size() == layout.num_dofs());
  CHECK(b->masses.tail(layout.num_scalars).isZero());  // directors carry no inertia
}

TEST_CASE("Supports: a simple support holds positions only", "[scene][supports]") {
  const auto b = build_scene(parse_scene_text(strip(
      "KL-director-tan", R"({"supports": [{"type": "simple", "vertices": [0, 9, 18]}]})")));
  CHECK(b->fixed_vertices == std::vector<int>{0, 9, 18});
  CHECK(b->clamped_edges.empty());
  CHECK(b->dofs.num_fixed() == 9);
}

TEST_CASE("Supports: boundary loops by name and index", "[scene][supports]") {
  // An annulus has two loops: "inner" is the hole (the ring at the inner radius), "outer" the rim.
  const std::string annulus = R"({"mesh": {"generator": "annulus", "inner_radius": 0.05, "radius": 0.15,
                                           "rings": 3, "segments": 12},
                                  "energies": [{"model": "stvk"}, {"model": "KL-director-sin"}],
                                  "constraints": {"supports": [{"type": "clamp", "boundary": "inner"}]}})";
  const auto b = build_scene(parse_scene_text(annulus));
  REQUIRE(b->fixed_vertices.size() == 12);
  for (int v : b->fixed_vertices) CHECK(b->rest.V.row(v).head<2>().norm() == Approx(0.05));
  CHECK(b->clamped_edges.size() == 12);
  // A rectangle has one loop: "inner" is refused with the count, an index past it too.
  CHECK_THAT(build_error(strip("KL-director-tan", R"({"supports": [{"type": "clamp", "boundary": "inner"}]})")),
             Contains("constraints.supports[0].boundary") && Contains("exactly two boundary loops"));
  CHECK_THAT(build_error(strip("KL-director-tan", R"({"supports": [{"type": "simple", "boundary": 3}]})")),
             Contains("loop 3") && Contains("1 boundary loop"));
}

TEST_CASE("Supports: a boundary clamp is refused for a model that cannot hold the tangent plane there",
          "[scene][supports]") {
  // GH+03 holds positions only on a boundary: a clamp would silently be a simple support.
  CHECK_THAT(build_error(strip("GH+03", R"({"supports": [{"type": "clamp", "boundary": "outer"}]})")),
             Contains("constraints.supports[0]") && Contains("GH+03") && Contains("simple support"));
  // An area clamp (two rows) is what such a model can do, and is accepted.
  CHECK(build_error(strip("GH+03", R"({"supports": [{"type": "clamp", "box": {"min": [0, 0, 0],
                                                                            "max": [0.125, 0.25, 0]}}]})")) ==
        "no error");
}

TEST_CASE("Supports: malformed supports are clear errors", "[scene][supports]") {
  CHECK_THAT(build_error(strip("KL-director-tan", R"({"supports": [{"type": "clamp"}]})")),
             Contains("exactly one region"));
  CHECK_THAT(build_error(strip("KL-director-tan", R"({"supports": [{"type": "weld", "vertices": [0]}]})")),
             Contains("type"));
  CHECK_THAT(build_error(strip("KL-director-tan",
                               R"({"supports": [{"type": "simple", "circle": {"center": [5, 5], "radius": 0.01}}]})")),
             Contains("constraints.supports[0]") && Contains("holds no rest vertex"));
  CHECK_THAT(build_error(strip("KL-director-tan", R"({"supports": [{"type": "simple", "vertices": [999]}]})")),
             Contains("vertices[0]") && Contains("999"));
}
