#pragma once
/// \file
/// Writes a sequence of frames of one mesh (fixed faces, changing positions) as frame_0000.obj, frame_0001.obj,
/// … and/or frame_0000.vtk, … in one directory (ParaView opens the numbered VTK files as a time series).

#include <string>

#include <Eigen/Core>

#include <bendlab/mesh/triangle_mesh.hpp>

namespace bendlab {

class FrameWriter {
 public:
  /// Frames go to `directory` (created if missing; FileError naming it and the cause when it cannot be). `faces`
  /// #F by 3. At least one of obj/vtk. Every file write is checked (FileError).
  FrameWriter(std::string directory, Faces faces, bool obj = true, bool vtk = false);
  /// Writes frame number `index` with positions x (3·#V DOF vector, m) and, in the VTK file, the per-vertex
  /// velocity v (m/s) when it is not empty. Returns the path of the (last) file written.
  std::string write(int index, const Eigen::VectorXd& x, const Eigen::VectorXd& v = {}) const;

 private:
  std::string directory_;
  Faces faces_;
  bool obj_, vtk_;
};

}  // namespace bendlab
