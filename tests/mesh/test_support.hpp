#pragma once
// Helpers shared by the mesh tests: independent (brute-force) reference computations and temporary files.

#include <array>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <utility>

#include <Eigen/Geometry>

#include <bendlab/mesh/triangle_mesh.hpp>

namespace bendlab::test {

// Unique undirected edges counted with a std::set, independently of build_topology.
inline int count_edges(const Faces& F) {
  std::set<std::pair<int, int>> edges;
  for (int f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3);
      edges.insert({std::min(a, b), std::max(a, b)});
    }
  return static_cast<int>(edges.size());
}

inline int euler_characteristic(const TriangleMesh& m) {
  return m.num_vertices() - count_edges(m.F) + m.num_faces();
}

// Whether face f of F traverses a → b (a directly followed by b, cyclically).
inline bool face_has_directed_edge(const Faces& F, int f, int a, int b) {
  for (int k = 0; k < 3; ++k)
    if (F(f, k) == a && F(f, (k + 1) % 3) == b) return true;
  return false;
}

// The vertex of face f that is neither a nor b.
inline int third_vertex(const Faces& F, int f, int a, int b) {
  for (int k = 0; k < 3; ++k)
    if (F(f, k) != a && F(f, k) != b) return F(f, k);
  return -1;
}

inline Eigen::Vector3d face_normal(const TriangleMesh& m, int f) {  // |n| = 2·area
  const Eigen::Vector3d x0 = m.V.row(m.F(f, 0)), x1 = m.V.row(m.F(f, 1)), x2 = m.V.row(m.F(f, 2));
  return (x1 - x0).cross(x2 - x0);
}

inline Eigen::Vector3d face_centroid(const TriangleMesh& m, int f) {
  return (m.V.row(m.F(f, 0)) + m.V.row(m.F(f, 1)) + m.V.row(m.F(f, 2))).transpose() / 3.0;
}

// Sum of face normals, each of length 2·area: for a flat sheet, 2·area·(normal).
inline Eigen::Vector3d sum_of_face_normals(const TriangleMesh& m) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int f = 0; f < m.num_faces(); ++f) sum += face_normal(m, f);
  return sum;
}

inline double total_area(const TriangleMesh& m) {
  double area = 0.0;
  for (int f = 0; f < m.num_faces(); ++f) area += 0.5 * face_normal(m, f).norm();
  return area;
}

// Signed volume enclosed by a closed mesh (divergence theorem); positive for outward normals.
inline double signed_volume(const TriangleMesh& m) {
  double volume = 0.0;
  for (int f = 0; f < m.num_faces(); ++f) {
    const Eigen::Vector3d x0 = m.V.row(m.F(f, 0)), x1 = m.V.row(m.F(f, 1)), x2 = m.V.row(m.F(f, 2));
    volume += x0.dot(x1.cross(x2)) / 6.0;
  }
  return volume;
}

// A fresh directory under the system temporary directory, removed when the object goes out of scope.
class TempDir {
 public:
  TempDir() {
    std::random_device device;
    const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
    path_ = std::filesystem::temp_directory_path() /
            ("bendlab_test_mesh_" + std::to_string(stamp) + "_" + std::to_string(device()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  std::string file(const std::string& name) const { return (path_ / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(file(name), std::ios::binary) << text;
    return file(name);
  }

 private:
  std::filesystem::path path_;
};

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace bendlab::test
