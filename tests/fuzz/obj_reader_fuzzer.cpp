// libFuzzer target for the OBJ reader: any byte string must either give a valid mesh or throw a bendlab::Error —
// never crash, hang, leak or trip a sanitizer. A mesh that is returned must pass validate_mesh.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include <bendlab/common/error.hpp>
#include <bendlab/mesh/obj_io.hpp>
#include <bendlab/mesh/validate.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const bendlab::TriangleMesh mesh = bendlab::read_obj_from_string(text, "fuzz.obj");
    if (bendlab::find_mesh_problem(mesh)) std::abort();  // read_obj must never return an invalid mesh
  } catch (const bendlab::Error&) {
    // A clear error is the expected outcome for malformed input.
  }
  return 0;
}
