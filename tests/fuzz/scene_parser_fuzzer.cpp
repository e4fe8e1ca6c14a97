// libFuzzer target for the scene parser: any byte string, read as scene JSON, must either give a Scene or throw
// a bendlab::Error (a JSON syntax error is one too: parse_scene_text turns it into a ParameterError) — never
// crash, hang, leak, trip a sanitizer or throw anything else (libFuzzer reports an escaping exception as a
// crash). A parsed scene whose generated mesh is small is also built (build_scene: the mesh, the energy terms,
// the supports, the loads), which must again succeed or throw a bendlab::Error.
#include <cstddef>
#include <cstdint>
#include <string>

#include <bendlab/common/error.hpp>
#include <bendlab/scene/scene_builder.hpp>
#include <bendlab/scene/scene_parser.hpp>

namespace {
// Scenes up to this many vertices are built: enough for every support, load and energy path on a few cells,
// small enough that one input costs milliseconds under ASan (the parser's own limit, kMaxSceneVertices, is far
// larger: its check is what the parse-only inputs exercise).
constexpr double kMaxBuiltVertices = 400;

bool small_enough_to_build(const bendlab::Scene& scene) {
  // An OBJ mesh, start-position or transfer file is a path in the input: the fuzzer must not read arbitrary files.
  const bendlab::InitialStateSpec& start = scene.initial_state;
  if (scene.mesh.kind == bendlab::MeshSpec::Kind::Obj || !start.positions_obj.empty() ||
      !start.transfer_rest_obj.empty())
    return false;
  return bendlab::generated_vertex_bound(scene.mesh) <= kMaxBuiltVertices;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const bendlab::Scene scene = bendlab::parse_scene_text(text, "/nonexistent-fuzz-directory");
    if (small_enough_to_build(scene)) bendlab::build_scene(scene);
  } catch (const bendlab::Error&) {
    // A clear error is the expected outcome for a malformed or unfitting scene.
  }
  return 0;
}
