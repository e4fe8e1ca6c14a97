#include <bendlab/solvers/frame_writer.hpp>

#include <cstdio>
#include <filesystem>

#include <bendlab/common/error.hpp>
#include <bendlab/mesh/obj_io.hpp>
#include <bendlab/mesh/vtk_writer.hpp>

namespace bendlab {

FrameWriter::FrameWriter(std::string directory, Faces faces, bool obj, bool vtk)
    : directory_(std::move(directory)), faces_(std::move(faces)), obj_(obj), vtk_(vtk) {
  if (!obj_ && !vtk_) throw ParameterError("FrameWriter: choose at least one of obj and vtk");
  std::error_code ec;
  std::filesystem::create_directories(directory_, ec);
  if (ec) throw FileError(detail::concat("'", directory_, "': cannot create the frames directory: ", ec.message()));
}

std::string FrameWriter::write(int index, const Eigen::VectorXd& x, const Eigen::VectorXd& v) const {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%04d", index);
  const TriangleMesh mesh{as_positions(x), faces_};
  const std::string base = (std::filesystem::path(directory_) / name).string();
  std::string last;
  if (obj_) write_obj(last = base + ".obj", mesh);
  if (vtk_) {
    VtkFields fields;
    if (v.size() == x.size()) fields.vertex_vectors.emplace_back("velocity_m_per_s", as_positions(v));
    write_vtk(last = base + ".vtk", mesh, fields);
  }
  return last;
}

}  // namespace bendlab
