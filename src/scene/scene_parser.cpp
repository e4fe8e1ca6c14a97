#include <bendlab/scene/scene_parser.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <bendlab/common/error.hpp>
#include <bendlab/energies/registry.hpp>
#include <bendlab/scene/json_reader.hpp>

namespace bendlab {

namespace {
constexpr double kInf = 1e300;
// Mesh lengths (m) are kept within [1e-50, 1e50] so that areas, normals and curvatures (lengths squared and their
// inverses) stay finite and normal; an overflowing width was reported as a sliver triangle.
constexpr double kMinLength = 1e-50, kMaxLength = 1e50;
constexpr int kMaxInt = std::numeric_limits<int>::max();

// A file named in the scene: relative paths are relative to the scene file's directory.
std::string resolve_path(const std::string& base_directory, const std::filesystem::path& path) {
  return path.is_absolute() ? path.string() : (std::filesystem::path(base_directory) / path).string();
}

// A name field parsed by the library's own from_string — whose error lists the valid names, so the scene format
// cannot fall behind the library's list — with the field's path on the error.
template <class Enum, class FromString>
Enum read_name(JsonObject& j, const std::string& key, Enum fallback, FromString from_string) {
  const std::string name = j.string(key, to_string(fallback));
  try {
    return from_string(name);
  } catch (const ParameterError& e) {
    j.fail(key, e.what());
  }
}

// The quantities the energies compute from the material, checked where the scene is read: each field may be in
// range while a product overflows to inf (E h^3 at E = 1e300) or underflows to 0 (h^3 at h = 1e-300), which the
// solve would meet only as a non-finite energy blamed on the positions.
void check_derived_material(const JsonObject& j, const Material& m) {
  const std::string fields = detail::concat(" (youngs_modulus = ", m.youngs_modulus, " Pa, poisson_ratio = ",
                                            m.poisson_ratio, ", thickness = ", m.thickness, " m)");
  // "overflows" (inf), "underflows" (0 or subnormal: D = 0 makes the bending energy vanish), or "" when fine.
  auto fault = [](double v) -> std::string {
    return !std::isfinite(v) ? "overflows" : !std::isnormal(v) ? "underflows" : "";
  };
  const double d = m.bending_stiffness();
  if (const std::string f = fault(d); !f.empty())
    j.fail("", detail::concat("the bending stiffness D = ",
                              m.bending_stiffness_override ? "bending_stiffness" : "E h^3/(12(1 - nu^2))", " = ", d,
                              " N m ", f, fields, "; choose values whose D is a normal double, or give "
                              "bending_stiffness"));
  const double stretch = m.youngs_modulus * m.thickness, mu = m.lame_mu() * m.thickness;
  for (const auto& [name, v] : {std::pair<const char*, double>{"E h", stretch}, {"Lame mu h", mu}})
    if (const std::string f = fault(v); !f.empty())
      j.fail("", detail::concat("the membrane stiffness ", name, " = ", v, " N/m ", f, fields));
  if (!std::isfinite(m.lame_lambda() * m.thickness))
    j.fail("", detail::concat("the membrane stiffness Lame lambda h = ", m.lame_lambda() * m.thickness, " N/m overflows",
                              fields));
}

// Reads the material fields present in `j` over `m` (the defaults, or the scene's material for a term).
void read_material(JsonObject j, Material& m) {
  m.youngs_modulus = j.number("youngs_modulus", m.youngs_modulus, 0.0, kInf, true);
  m.poisson_ratio = j.number("poisson_ratio", m.poisson_ratio, -1.0, 0.5, true, true);
  m.thickness = j.number("thickness", m.thickness, 0.0, kInf, true);
  m.areal_density = j.number("areal_density", m.areal_density, 0.0, kInf);
  const auto d = j.optional_number("bending_stiffness", 0.0, kInf, true);
  const auto kes = j.optional_number("bending_rigidity_kes", 0.0, kInf, true);
  if (d && kes) j.fail("bending_rigidity_kes", "give bending_stiffness (N m) or bending_rigidity_kes (gf cm^2/cm), not both");
  if (d) m.bending_stiffness_override = *d;
  if (kes) m.bending_stiffness_override = *kes * kKesBendingRigidityUnit;
  j.finish();
  check_derived_material(j, m);
}

MeshSpec read_mesh(JsonObject j, const std::string& base_directory) {
  MeshSpec s;
  const std::string generator =
      j.string("generator", std::nullopt,
               {"disk", "annulus", "rectangle", "equilateral", "unstructured-rectangle", "unstructured-disk", "obj"});
  if (generator == "disk" || generator == "annulus") {
    s.kind = generator == "disk" ? MeshSpec::Kind::Disk : MeshSpec::Kind::Annulus;
    s.radius = j.number("radius", s.radius, kMinLength, kMaxLength);
    if (s.kind == MeshSpec::Kind::Annulus) {
      s.inner_radius = j.number("inner_radius", std::nullopt, 0.0, s.radius, true, true);
      s.rings = j.integer("rings", s.rings, 1, 100000);
      s.segments = j.integer("segments", 96, 3, 1000000);
    } else {
      s.rings = j.integer("rings", s.rings, 1, 2000);
      s.segments = j.integer("segments", s.segments, 3, 64);
    }
    if (auto g = j.object("grading")) {
      s.grading_radius = g->number("radius", std::nullopt, 0.0, s.radius, true, true);
      s.grading_exponent = g->number("exponent", std::nullopt, 1.0, 100.0);
      g->finish();
    }
  } else if (generator == "rectangle") {
    s.kind = MeshSpec::Kind::Rectangle;
    s.width = j.number("width", s.width, kMinLength, kMaxLength);
    s.height = j.number("height", s.height, kMinLength, kMaxLength);
    s.nx = j.integer("nx", s.nx, 1, 4000);
    s.ny = j.integer("ny", s.ny, 1, 4000);
    s.pattern = read_name(j, "pattern", s.pattern, pattern_from_string);
  } else if (generator == "equilateral") {
    s.kind = MeshSpec::Kind::Equilateral;
    s.width = j.number("width", s.width, kMinLength, kMaxLength);
    s.height = j.number("height", s.height, kMinLength, kMaxLength);
    s.edge_length = j.number("edge_length", s.edge_length, kMinLength, kMaxLength);
  } else if (generator == "unstructured-rectangle") {
    // The generator's own limits (make_unstructured_rectangle), checked here so that errors carry the field path.
    s.kind = MeshSpec::Kind::UnstructuredRectangle;
    s.width = j.number("width", s.width, kMinLength, kMaxLength);
    s.height = j.number("height", s.height, kMinLength, kMaxLength);
    s.edge_length = j.number("edge_length", s.edge_length, 0.0, 0.5 * std::min(s.width, s.height), true);
    s.seed = static_cast<unsigned>(j.integer("seed", 1, 0, kMaxInt));
  } else if (generator == "unstructured-disk") {
    s.kind = MeshSpec::Kind::UnstructuredDisk;
    s.radius = j.number("radius", s.radius, kMinLength, kMaxLength);
    s.edge_length = j.number("edge_length", s.edge_length, 0.0, 0.5 * s.radius, true);
    s.seed = static_cast<unsigned>(j.integer("seed", 1, 0, kMaxInt));
    if (auto g = j.object("grading")) {  // RadialSizing's limits (make_unstructured_disk)
      RadialSizing sizing;
      sizing.focus_radius = g->number("radius", std::nullopt, 0.0, s.radius);
      sizing.width = g->number("width", std::nullopt, 2.0 * s.edge_length, kInf);
      sizing.ratio = g->number("ratio", std::nullopt, 0.05, 1.0);
      g->finish();
      s.sizing = sizing;
    }
  } else {
    s.kind = MeshSpec::Kind::Obj;
    s.path = resolve_path(base_directory, j.string("path", std::nullopt));
  }
  if (const double vertices = generated_vertex_bound(s); !(vertices <= kMaxSceneVertices))
    j.fail("generator", detail::concat("the ", generator, " would have up to ", vertices, " vertices, more than the ",
                                       kMaxSceneVertices, " a scene may generate; use fewer or larger cells"));
  j.finish();
  return s;
}

std::vector<EnergySpec> read_energies(JsonObject& root, const Material& material) {
  std::vector<std::string> ids;
  for (const ModelInfo& m : model_registry())
    if (m.kind != ModelKind::External) ids.push_back(m.id);
  std::vector<EnergySpec> out;
  for (JsonObject e : root.objects("energies")) {
    if (e.has("model") && e.raw("model") == "gravity")
      e.fail("model", "\"gravity\" is a load: write \"loads\": {\"gravity\": [0, 0, -9.81]} instead");
    EnergySpec spec{e.string("model", std::nullopt, ids), material};
    if (auto overrides = e.object("material")) read_material(*overrides, spec.material);
    e.finish();
    out.push_back(spec);
  }
  if (out.empty()) root.fail("energies", "at least one energy term is required (a membrane and/or a bending model)");
  return out;
}

ConstraintSpec read_constraints(JsonObject j) {
  ConstraintSpec s;
  s.pins = j.integers("pins", 0, kMaxInt);
  for (JsonObject d : j.objects("clamp_disks")) {
    ConstraintSpec::Disk disk;
    disk.center = d.vector("center", 2, Eigen::Vector2d(0.0, 0.0));
    disk.radius = d.number("radius", std::nullopt, 0.0, kInf, true);
    d.finish();
    s.clamp_disks.push_back(disk);
  }
  for (JsonObject b : j.objects("clamp_boxes")) {
    ConstraintSpec::Box box{b.vector("min", 3, std::nullopt), b.vector("max", 3, std::nullopt), std::nullopt};
    if ((box.min.array() > box.max.array()).any()) b.fail("max", "every entry of max must be >= the one of min");
    if (auto m = b.object("motion")) {
      const Eigen::Vector3d axis = m->vector("axis", 3, Eigen::Vector3d(0.0, 0.0, 1.0));
      const double angle = m->number("angle", 0.0);
      if (angle != 0.0 && axis.norm() == 0.0) m->fail("axis", "must be nonzero when the angle is");
      box.motion = linear_clamp_motion(axis, angle, m->vector("pivot", 3, Eigen::Vector3d::Zero()),
                                       m->vector("translation", 3, Eigen::Vector3d::Zero()));
      m->finish();
    }
    b.finish();
    s.clamp_boxes.push_back(box);
  }
  for (JsonObject u : j.objects("supports")) {
    using Support = ConstraintSpec::Support;
    Support support;
    support.type = u.string("type", std::nullopt, {"clamp", "simple"}) == "clamp" ? Support::Type::Clamp
                                                                                 : Support::Type::Simple;
    const int regions = u.has("boundary") + u.has("circle") + u.has("box") + u.has("vertices");
    if (regions != 1)
      u.fail("type", "a support names exactly one region: \"boundary\" (\"outer\", \"inner\" or a loop index), "
                     "\"circle\" {center, radius}, \"box\" {min, max} or \"vertices\" [indices]");
    if (u.has("boundary")) {
      support.region = Support::Region::Boundary;
      const nlohmann::json& loop = u.raw("boundary");
      if (loop.is_number_integer()) {
        support.loop = u.integer("boundary", std::nullopt, 0, kMaxInt);
      } else {
        support.loop = u.string("boundary", std::nullopt, {"outer", "inner"}) == "outer" ? Support::kOuterLoop
                                                                                          : Support::kInnerLoop;
      }
    } else if (auto c = u.object("circle")) {
      support.region = Support::Region::Circle;
      support.circle.center = c->vector("center", 2, Eigen::Vector2d(0.0, 0.0));
      support.circle.radius = c->number("radius", std::nullopt, 0.0, kInf, true);
      c->finish();
    } else if (auto b = u.object("box")) {
      support.region = Support::Region::Box;
      support.min = b->vector("min", 3, std::nullopt);
      support.max = b->vector("max", 3, std::nullopt);
      if ((support.min.array() > support.max.array()).any()) b->fail("max", "every entry of max must be >= the one of min");
      b->finish();
    } else {
      support.region = Support::Region::Vertices;
      support.vertices = u.integers("vertices", 0, kMaxInt);
      if (support.vertices.empty()) u.fail("vertices", "must list at least one vertex index");
    }
    u.finish();
    s.supports.push_back(support);
  }
  j.finish();
  return s;
}

LoadSpec read_loads(JsonObject j) {
  LoadSpec s;
  if (j.has("gravity")) s.gravity = Eigen::Vector3d(j.vector("gravity", 3, std::nullopt));
  for (JsonObject p : j.objects("point_loads")) {
    LoadSpec::Point point{p.integer("vertex", std::nullopt, 0, kMaxInt), p.vector("force", 3, std::nullopt)};
    p.finish();
    s.point_loads.push_back(point);
  }
  s.pressure = j.number("pressure", 0.0);
  j.finish();
  return s;
}

void read_solver_options(JsonObject& j, SolverOptions& o) {
  o.backend = read_name(j, "backend", o.backend, solver_backend_from_string);
  o.psd = read_name(j, "psd", o.psd, psd_strategy_from_string);
  o.linear_solver.type = read_name(j, "linear_solver", o.linear_solver.type, linear_solver_from_string);
  o.max_iterations = j.integer("max_iterations", o.max_iterations, 1, 10000000);
  o.gradient_tolerance = j.number("gradient_tolerance", o.gradient_tolerance, 0.0, 1.0);
  o.absolute_gradient_tolerance = j.number("absolute_gradient_tolerance", o.absolute_gradient_tolerance, 0.0, kInf);
  o.max_step = j.number("max_step", o.max_step, 0.0, kInf);
}

ObstacleSpec read_obstacle(JsonObject j, const LoadSpec& loads) {
  ObstacleSpec s;
  const std::string type = j.string("type", std::nullopt, {"plane", "sphere", "box", "cylinder"});
  // The fields first (their errors carry their paths), then the constructor's own checks (normal ≠ 0, min < max).
  auto build = [&](auto make) {
    try {
      s.obstacle = make();
    } catch (const ParameterError& e) {
      j.fail("", e.what());
    }
  };
  if (type == "plane") {
    const Eigen::Vector3d point = j.vector("point", 3, std::nullopt), normal = j.vector("normal", 3, std::nullopt);
    build([&] { return Obstacle(make_plane(point, normal)); });
  } else if (type == "sphere") {
    const Eigen::Vector3d center = j.vector("center", 3, std::nullopt);
    const double radius = j.number("radius", std::nullopt, 0.0, kInf, true);
    build([&] { return Obstacle(make_sphere(center, radius)); });
  } else if (type == "box") {
    const Eigen::Vector3d min = j.vector("min", 3, std::nullopt), max = j.vector("max", 3, std::nullopt);
    build([&] { return Obstacle(make_box(min, max)); });
  } else {
    const Eigen::Vector3d point = j.vector("axis_point", 3, std::nullopt), axis = j.vector("axis", 3, std::nullopt);
    const double radius = j.number("radius", std::nullopt, 0.0, kInf, true);
    const double length = j.number("length", std::numeric_limits<double>::infinity(), 0.0, kInf, true);
    build([&] { return Obstacle(make_cylinder(point, axis, radius, length)); });
  }
  ObstacleBarrierOptions& b = s.barrier;
  b.activation_distance = j.number("activation_distance", b.activation_distance, 0.0, kInf, true);
  b.stiffness_scale = j.number("stiffness_scale", b.stiffness_scale, 0.0, kInf, true);
  if (const auto k = j.optional_number("stiffness", 0.0, kInf, true)) b.stiffness = *k;
  if (loads.gravity && loads.gravity->norm() > 0.0) b.gravity = loads.gravity->norm();
  j.finish();
  return s;
}

StaticSpec read_static(JsonObject j) {
  StaticSpec s;
  read_solver_options(j, s.solver);
  s.load_steps = j.integer("load_steps", s.load_steps, 1, 100000);
  s.stability = j.boolean("stability", s.stability);
  j.finish();
  return s;
}

DynamicSpec read_dynamics(JsonObject j) {
  DynamicSpec s;
  TimeIntegratorOptions& o = s.integrator;
  o.scheme = read_name(j, "method", o.scheme, integrator_scheme_from_string);
  o.time_step = j.number("dt", o.time_step, 0.0, kInf, true);
  o.rayleigh_mass = j.number("rayleigh_alpha", o.rayleigh_mass, 0.0, kInf);
  o.rayleigh_stiffness = j.number("rayleigh_beta", o.rayleigh_stiffness, 0.0, kInf);
  s.frames = j.integer("frames", s.frames, 0, 1000000);
  s.steps_per_frame = j.integer("steps_per_frame", s.steps_per_frame, 1, 1000000);
  if (auto newton = j.object("newton")) {
    read_solver_options(*newton, o.newton);
    newton->finish();
  }
  j.finish();
  return s;
}

OutputSpec read_outputs(JsonObject j) {
  OutputSpec s;
  s.obj = j.boolean("obj", s.obj);
  s.vtk = j.boolean("vtk", s.vtk);
  s.frames = j.boolean("frames", s.frames);
  if (auto c = j.object("cusick")) {
    CusickSpec cusick;
    cusick.center = c->vector("center", 2, cusick.center);
    cusick.support_radius = c->number("support_radius", cusick.support_radius, 0.0, kInf, true);
    c->finish();
    s.cusick = cusick;
  }
  j.finish();
  return s;
}
}  // namespace

double generated_vertex_bound(const MeshSpec& s) {
  switch (s.kind) {
    case MeshSpec::Kind::Disk: return 1.0 + s.segments * (s.rings * (s.rings + 1.0)) / 2.0;
    case MeshSpec::Kind::Annulus: return (s.rings + 1.0) * s.segments;
    case MeshSpec::Kind::Rectangle:
      return (s.nx + 1.0) * (s.ny + 1.0) + (s.pattern == TriangulationPattern::CrissCross ? double(s.nx) * s.ny : 0.0);
    case MeshSpec::Kind::Equilateral:
      return (s.width / s.edge_length + 1.5) * (s.height / (s.edge_length * std::sqrt(3.0) / 2.0) + 1.5);
    case MeshSpec::Kind::UnstructuredRectangle:
      return unstructured_rectangle_vertex_bound(s.width, s.height, s.edge_length);
    case MeshSpec::Kind::UnstructuredDisk: return unstructured_disk_vertex_bound(s.radius, s.edge_length, s.sizing);
    case MeshSpec::Kind::Obj: return 0.0;
  }
  return 0.0;
}

Scene parse_scene(const nlohmann::json& document, const std::string& base_directory) {
  JsonObject root(document, "");
  Scene scene;
  scene.name = root.string("name", "scene");
  scene.description = root.string("description", "");
  auto mesh = root.object("mesh");
  if (!mesh) root.fail("mesh", "missing (an object with a \"generator\": disk, annulus, rectangle, equilateral or obj)");
  scene.mesh = read_mesh(*mesh, base_directory);
  if (auto m = root.object("material")) read_material(*m, scene.material);
  scene.energies = read_energies(root, scene.material);
  if (auto c = root.object("constraints")) scene.constraints = read_constraints(*c);
  if (auto l = root.object("loads")) scene.loads = read_loads(*l);
  for (JsonObject o : root.objects("obstacles")) scene.obstacles.push_back(read_obstacle(o, scene.loads));
  if (auto i = root.object("initial_state")) {
    const std::string path = i->string("positions_obj", "");
    if (!path.empty()) scene.initial_state.positions_obj = resolve_path(base_directory, path);
    if (auto t = i->object("transfer")) {
      if (!path.empty())
        i->fail("transfer", "cannot be given together with positions_obj (both set the start positions); keep one");
      scene.initial_state.transfer_rest_obj = resolve_path(base_directory, t->string("rest_obj", std::nullopt));
      scene.initial_state.transfer_positions_obj =
          resolve_path(base_directory, t->string("positions_obj", std::nullopt));
      t->finish();
    }
    scene.initial_state.perturbation = i->number("perturbation", 0.0, 0.0, kInf);
    scene.initial_state.perturbation_mode = i->integer("perturbation_mode", 0, 0, 1000);
    scene.initial_state.seed = static_cast<unsigned>(i->integer("seed", 1, 0, kMaxInt));  // mt19937 seed
    const std::vector<JsonObject> nested = i->objects("nested");
    for (std::size_t k = 0; k < nested.size(); ++k) {
      // The level's mesh: the scene's mesh object with this entry's members replaced, read like the mesh itself.
      nlohmann::json level = document.at("mesh");
      level.merge_patch(document.at("initial_state").at("nested").at(k));
      scene.initial_state.nested_meshes.push_back(
          read_mesh(JsonObject(level, detail::concat("initial_state.nested[", k, "]")), base_directory));
    }
    if (!nested.empty() && (!scene.initial_state.positions_obj.empty() ||
                            !scene.initial_state.transfer_rest_obj.empty()))
      i->fail("nested", "cannot be given together with positions_obj or transfer (the nested levels set the start "
                        "of the scene's mesh); keep one");
    i->finish();
  }
  auto solver = root.object("solver");
  auto integrator = root.object("integrator");
  if (solver && integrator)
    root.fail("integrator", "a scene has either \"solver\" (static equilibrium) or \"integrator\" (dynamics), not both");
  if (integrator) {
    for (std::size_t k = 0; k < scene.constraints.clamp_boxes.size(); ++k)
      if (scene.constraints.clamp_boxes[k].motion)
        root.fail(detail::concat("constraints.clamp_boxes[", k, "].motion"),
                  "prescribed motion is applied over the load steps of a static solve; a scene with an "
                  "\"integrator\" cannot have it");
    scene.dynamics = read_dynamics(*integrator);
  }
  else
    scene.static_solve = solver ? read_static(*solver) : StaticSpec{};
  if (auto o = root.object("outputs")) scene.outputs = read_outputs(*o);
  if (!scene.initial_state.nested_meshes.empty()) {
    if (scene.dynamics)
      root.fail("initial_state", "nested: nested iteration is for static solves (\"solver\"); a scene with an "
                                 "\"integrator\" starts from one state");
    const auto by_index = [](const ConstraintSpec::Support& s) {
      return s.region == ConstraintSpec::Support::Region::Vertices;
    };
    if (!scene.constraints.pins.empty() || std::ranges::any_of(scene.constraints.supports, by_index) ||
        !scene.loads.point_loads.empty())
      root.fail("initial_state", "nested: constraints.pins, supports by \"vertices\" and point loads name vertices "
                                 "of one mesh, and the nested levels are other meshes; select supports by region "
                                 "(boundary, circle, box) instead");
  }
  root.finish();
  return scene;
}

namespace {
// The deepest nesting of [ and { in `text` outside strings, stopping at the first level beyond kMaxJsonDepth
// (returns its byte offset through `where`). A linear scan, before the parser sees the text.
int json_depth(const std::string& text, std::size_t& where) {
  int depth = 0, deepest = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') ++i;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      deepest = std::max(deepest, ++depth);
      if (depth > kMaxJsonDepth) {
        where = i;
        return depth;
      }
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return deepest;
}
}  // namespace

Scene parse_scene_text(const std::string& text, const std::string& base_directory) {
  if (text.size() > kMaxSceneBytes)
    throw ParameterError(detail::concat("scene: ", text.size(), " bytes, more than the ", kMaxSceneBytes,
                                        " a scene file may have (a scene is a few kB; meshes belong in OBJ files)"));
  std::size_t where = 0;
  if (json_depth(text, where) > kMaxJsonDepth)
    throw ParameterError(detail::concat("scene: arrays and objects nested deeper than ", kMaxJsonDepth,
                                        " levels (at byte ", where, "); a scene needs at most 4"));
  nlohmann::json document;
  try {
    document = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    // Not only parse_error: a number too large for a double ("1e999") is an out_of_range error of the parser.
    throw ParameterError(detail::concat("scene: not valid JSON: ", e.what()));
  }
  return parse_scene(document, base_directory);
}

Scene read_scene(const std::string& path) {
  // Only a regular file: a directory reads as empty ("unexpected end of input"), /dev/zero never ends and a
  // FIFO blocks until a writer comes.
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(st))
    throw FileError(detail::concat("cannot read the scene file '", path, "': no such file"));
  if (std::filesystem::is_directory(st))
    throw FileError(detail::concat("'", path, "' is a directory, not a scene file (give the .json file in it)"));
  if (!std::filesystem::is_regular_file(st))
    throw FileError(detail::concat("'", path, "' is not a regular file (a device, FIFO or socket); give a scene "
                                   "file (JSON)"));
  if (const auto size = std::filesystem::file_size(path, ec); !ec && size > kMaxSceneBytes)
    throw FileError(detail::concat("scene file '", path, "': ", size, " bytes, more than the ", kMaxSceneBytes,
                                   " a scene file may have (a scene is a few kB; meshes belong in OBJ files)"));
  std::ifstream in(path);
  if (!in) throw FileError(detail::concat("cannot read the scene file '", path, "': ", std::strerror(errno)));
  std::stringstream text;
  text << in.rdbuf();
  try {
    return parse_scene_text(text.str(), std::filesystem::path(path).parent_path().string());
  } catch (const ParameterError& e) {
    throw ParameterError(detail::concat(path, ": ", e.what()));
  }
}

}  // namespace bendlab
