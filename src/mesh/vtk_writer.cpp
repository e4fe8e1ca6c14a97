#include <bendlab/mesh/vtk_writer.hpp>

#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <set>

#include <bendlab/common/error.hpp>

namespace bendlab {
namespace {

using detail::concat;

std::string sanitise(const std::string& name) {
  std::string out = name.empty() ? std::string("field") : name;
  for (char& c : out) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
                    c == '-' || c == '.';
    if (!ok) c = '_';
  }
  return out;
}

// ParaView keys arrays by name, so a repeated name would hide a field.
std::string unique_name(const std::string& name, std::set<std::string>& used) {
  std::string candidate = sanitise(name);
  for (int suffix = 2; used.count(candidate); ++suffix) candidate = sanitise(name) + "_" + std::to_string(suffix);
  used.insert(candidate);
  return candidate;
}

void append_double(std::string& text, double value) {
  char number[64];
  const auto result = std::to_chars(number, number + sizeof(number), value, std::chars_format::general, 17);
  text.append(number, result.ptr);
}

void check_scalars(const std::string& kind, const std::string& element, const std::string& name,
                   const Eigen::VectorXd& values, Eigen::Index expected) {
  if (values.size() != expected)
    throw ParameterError(concat("write_vtk: ", kind, " field \"", name, "\" has ", values.size(),
                                " values; expected ", expected, " (one per ", element, ")"));
  for (Eigen::Index i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]))
      throw ParameterError(concat("write_vtk: ", kind, " field \"", name, "\" is ", values[i], " at ", element, " ",
                                  i, "; legacy ASCII VTK cannot store non-finite values (ParaView would not open "
                                  "the file)"));
}

void check_vectors(const std::string& kind, const std::string& element, const std::string& name,
                   const Positions& values, Eigen::Index expected) {
  if (values.rows() != expected)
    throw ParameterError(concat("write_vtk: ", kind, " field \"", name, "\" has ", values.rows(),
                                " rows; expected ", expected, " (one 3-vector per ", element, ")"));
  for (Eigen::Index i = 0; i < values.rows(); ++i)
    for (int d = 0; d < 3; ++d)
      if (!std::isfinite(values(i, d)))
        throw ParameterError(concat("write_vtk: ", kind, " field \"", name, "\" is ", values(i, d), " at ", element,
                                    " ", i, ", component ", d, "; legacy ASCII VTK cannot store non-finite values "
                                    "(ParaView would not open the file)"));
}

void append_section(std::string& text, const char* header, Eigen::Index count,
                    const std::vector<std::pair<std::string, Eigen::VectorXd>>& scalars,
                    const std::vector<std::pair<std::string, Positions>>& vectors) {
  if (scalars.empty() && vectors.empty()) return;
  text += concat(header, " ", count, "\n");
  std::set<std::string> used;
  for (const auto& [name, values] : scalars) {
    text += concat("SCALARS ", unique_name(name, used), " double 1\nLOOKUP_TABLE default\n");
    for (Eigen::Index i = 0; i < values.size(); ++i) {
      append_double(text, values[i]);
      text += '\n';
    }
  }
  for (const auto& [name, values] : vectors) {
    text += concat("VECTORS ", unique_name(name, used), " double\n");
    for (Eigen::Index i = 0; i < values.rows(); ++i) {
      for (int d = 0; d < 3; ++d) {
        if (d) text += ' ';
        append_double(text, values(i, d));
      }
      text += '\n';
    }
  }
}

}  // namespace

void write_vtk(const std::string& path, const TriangleMesh& mesh, const VtkFields& fields) {
  const Eigen::Index nv = mesh.V.rows(), nf = mesh.F.rows();
  for (Eigen::Index v = 0; v < nv; ++v)
    for (int d = 0; d < 3; ++d)
      if (!std::isfinite(mesh.V(v, d)))
        throw MeshError(concat("write_vtk(", path, "): vertex ", v, " has coordinate ", d, " = ", mesh.V(v, d),
                               "; legacy ASCII VTK cannot store non-finite values"));
  for (Eigen::Index f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k)
      if (mesh.F(f, k) < 0 || mesh.F(f, k) >= nv)
        throw MeshError(concat("write_vtk(", path, "): face ", f, ", corner ", k, " has vertex index ", mesh.F(f, k),
                               "; valid vertex indices are 0 to ", nv - 1));
  for (const auto& [name, values] : fields.vertex_scalars) check_scalars("vertex scalar", "vertex", name, values, nv);
  for (const auto& [name, values] : fields.face_scalars) check_scalars("face scalar", "face", name, values, nf);
  for (const auto& [name, values] : fields.vertex_vectors) check_vectors("vertex vector", "vertex", name, values, nv);
  for (const auto& [name, values] : fields.face_vectors) check_vectors("face vector", "face", name, values, nf);

  std::string text;
  text += "# vtk DataFile Version 3.0\nbendlab mesh\nASCII\nDATASET POLYDATA\n";
  text += concat("POINTS ", nv, " double\n");
  for (Eigen::Index v = 0; v < nv; ++v) {
    for (int d = 0; d < 3; ++d) {
      if (d) text += ' ';
      append_double(text, mesh.V(v, d));
    }
    text += '\n';
  }
  text += concat("POLYGONS ", nf, " ", 4 * nf, "\n");
  for (Eigen::Index f = 0; f < nf; ++f) text += concat("3 ", mesh.F(f, 0), " ", mesh.F(f, 1), " ", mesh.F(f, 2), "\n");
  append_section(text, "POINT_DATA", nv, fields.vertex_scalars, fields.vertex_vectors);
  append_section(text, "CELL_DATA", nf, fields.face_scalars, fields.face_vectors);

  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw FileError(concat(path, ": cannot open for writing: ", std::strerror(errno)));
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if (!out) throw FileError(concat(path, ": write failed: ", std::strerror(errno)));
}

}  // namespace bendlab
