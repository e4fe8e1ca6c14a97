#include <bendlab/mesh/obj_io.hpp>

#include <tiny_obj_loader.h>

#include <array>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string_view>
#include <system_error>
#include <vector>

#include <bendlab/common/error.hpp>
#include <bendlab/mesh/validate.hpp>

namespace bendlab {
namespace {

using detail::concat;

bool is_blank(char c) { return c == ' ' || c == '\t'; }

// Splits a line into tokens separated by blanks.
std::vector<std::string_view> split_blanks(std::string_view s) {
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && is_blank(s[i])) ++i;
    const std::size_t start = i;
    while (i < s.size() && !is_blank(s[i])) ++i;
    if (i > start) tokens.push_back(s.substr(start, i - start));
  }
  return tokens;
}

// Parses all of `token` as a double; std::from_chars is correctly rounded, so written values come back exactly.
bool parse_double(std::string_view token, double& value) {
  const char* first = token.data();
  const char* last = token.data() + token.size();
  if (first != last && *first == '+') ++first;  // from_chars refuses a leading '+', which OBJ writers may emit
  const auto [ptr, ec] = std::from_chars(first, last, value);
  return ec == std::errc() && ptr == last && first != last;
}

bool parse_int(std::string_view token, int& value) {
  const char* first = token.data();
  const char* last = token.data() + token.size();
  if (first != last && *first == '+') ++first;
  const auto [ptr, ec] = std::from_chars(first, last, value);
  return ec == std::errc() && ptr == last && first != last;
}

// What the strict line scan of an OBJ text finds.
struct ScannedObj {
  std::vector<double> xyz;                // 3 per vertex
  std::vector<int> vertex_line;           // line of each vertex
  std::vector<std::array<int, 3>> faces;  // 0-based vertex indices (positive ones not yet range-checked)
  std::vector<int> face_line;             // line of each face
};

// Checks every `v` and `f` line, in the same line model as tinyobjloader: lines end at "\n", "\r\n" or "\r";
// a statement is recognised by its first token.
ScannedObj scan_obj(const std::string& text, const std::string& name) {
  ScannedObj scan;
  int line_number = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = pos;
    while (end < text.size() && text[end] != '\n' && text[end] != '\r') ++end;
    const std::string_view line(text.data() + pos, end - pos);
    pos = end;
    if (pos < text.size() && text[pos] == '\r') ++pos;
    if (pos < text.size() && text[pos] == '\n') ++pos;  // "\n" alone, or the "\n" of "\r\n"
    ++line_number;

    const auto tokens = split_blanks(line);
    if (tokens.empty() || tokens[0][0] == '#') continue;
    const auto where = [&]() { return concat(name, ": line ", line_number, ": "); };
    if (tokens[0] == "v" || tokens[0] == "f")
      for (const auto& token : tokens)
        if (token[0] == '#')  // tinyobjloader would read "#" as an index or a coordinate
          throw FileError(concat(where(), "a comment after a statement is not supported; put comments on lines "
                                 "of their own (\"", line, "\")"));

    if (tokens[0] == "v") {
      if (tokens.size() < 4)
        throw FileError(concat(where(), "a vertex needs 3 coordinates (v x y z), this line has ", tokens.size() - 1,
                               ": \"", line, "\""));
      for (std::size_t t = 1; t < tokens.size(); ++t) {
        double value = 0.0;
        if (!parse_double(tokens[t], value))
          throw FileError(concat(where(), "\"", tokens[t], "\" is not a number (vertex ",
                                 scan.vertex_line.size(), ", \"", line, "\")"));
        if (t <= 3) scan.xyz.push_back(value);
      }
      scan.vertex_line.push_back(line_number);
    } else if (tokens[0] == "f") {
      const int face = static_cast<int>(scan.faces.size());
      if (tokens.size() < 4)
        throw FileError(concat(where(), "a face needs 3 vertex indices (f a b c), this line has ", tokens.size() - 1,
                               ": \"", line, "\""));
      if (tokens.size() > 4)
        throw FileError(concat(where(), "face ", face, " has ", tokens.size() - 1,
                               " vertices; only triangles are accepted. Polygons are refused, not triangulated, "
                               "because the choice of diagonals would silently change the hinge set (the bending "
                               "stencils); triangulate the mesh in your modeller"));
      std::array<int, 3> corners{};
      for (int k = 0; k < 3; ++k) {
        const std::string_view token = tokens[k + 1];
        // Corner forms: v, v/t, v/t/n, v//n. Only v matters here; t and n must still be integers or empty.
        const std::size_t slash = token.find('/');
        int index = 0;
        if (!parse_int(token.substr(0, slash), index))
          throw FileError(concat(where(), "\"", token, "\" is not a vertex index (an integer, optionally followed by "
                                 "/texcoord/normal indices)"));
        if (slash != std::string_view::npos) {
          const std::string_view rest = token.substr(slash + 1);
          const std::size_t slash2 = rest.find('/');
          const std::string_view t_part = rest.substr(0, slash2);
          const std::string_view n_part =
              slash2 == std::string_view::npos ? std::string_view() : rest.substr(slash2 + 1);
          int ignored = 0;
          if ((!t_part.empty() && !parse_int(t_part, ignored)) || (!n_part.empty() && !parse_int(n_part, ignored)) ||
              (slash2 != std::string_view::npos && n_part.empty()))
            throw FileError(concat(where(), "\"", token, "\" is not a valid face corner (v, v/t, v/t/n or v//n)"));
        }
        const int defined = static_cast<int>(scan.vertex_line.size());
        if (index == 0)
          throw FileError(concat(where(), "vertex index 0 is invalid; OBJ indices start at 1 (negative ones count "
                                 "back from the last vertex defined above the line)"));
        if (index < 0) {
          if (defined + index < 0)
            throw FileError(concat(where(), "relative vertex index ", index, " points before the first vertex (",
                                   defined, " vertices are defined above this line; valid: -1 to -", defined, ")"));
          corners[k] = defined + index;
        } else {
          corners[k] = index - 1;
        }
      }
      scan.faces.push_back(corners);
      scan.face_line.push_back(line_number);
    }
  }

  const int num_vertices = static_cast<int>(scan.vertex_line.size());
  for (std::size_t f = 0; f < scan.faces.size(); ++f)
    for (const int v : scan.faces[f])
      if (v >= num_vertices)
        throw FileError(concat(name, ": line ", scan.face_line[f], ": vertex index ", v + 1,
                               " is out of range; the file defines ", num_vertices, " vertices (valid: 1 to ",
                               num_vertices, ", or -1 to -", num_vertices, " counting back)"));
  if (scan.faces.empty())
    throw FileError(concat(name, ": contains no faces (", num_vertices,
                           " vertices); bendlab needs a triangle mesh (f a b c lines)"));
  return scan;
}

// Parses with tinyobjloader and checks that it agrees with the line scan.
void cross_check_with_tinyobj(const std::string& text, const std::string& name, const ScannedObj& scan) {
  tinyobj::ObjReaderConfig config;
  config.triangulate = false;  // polygons must reach us as polygons, to be refused
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromString(text, std::string(), config)) {
    std::string message = reader.Error();
    while (!message.empty() && (message.back() == '\n' || message.back() == '\r')) message.pop_back();
    throw FileError(concat(name, ": ", message.empty() ? std::string("tinyobjloader could not parse the file")
                                                       : "tinyobjloader: " + message));
  }

  const std::size_t num_vertices = reader.GetAttrib().vertices.size() / 3;
  if (num_vertices != scan.vertex_line.size())
    throw FileError(concat(name, ": tinyobjloader read ", num_vertices, " vertices but the line scan read ",
                           scan.vertex_line.size(), "; the file has a construct bendlab does not understand"));
  std::size_t f = 0;
  for (const auto& shape : reader.GetShapes()) {
    std::size_t offset = 0;
    for (const auto count : shape.mesh.num_face_vertices) {
      if (f >= scan.faces.size())
        throw FileError(concat(name, ": tinyobjloader read more faces than the ", scan.faces.size(),
                               " f lines the line scan found"));
      if (count != 3)
        throw FileError(concat(name, ": line ", scan.face_line[f], ": face ", f, " has ", int(count),
                               " vertices; only triangles are accepted (polygons are refused, not triangulated)"));
      for (int k = 0; k < 3; ++k)
        if (shape.mesh.indices[offset + k].vertex_index != scan.faces[f][k])
          throw FileError(concat(name, ": line ", scan.face_line[f], ": tinyobjloader and the line scan disagree "
                                 "about face ", f, "; the file has a construct bendlab does not understand"));
      offset += count;
      ++f;
    }
  }
  if (f != scan.faces.size())
    throw FileError(concat(name, ": tinyobjloader read ", f, " faces but the file has ", scan.faces.size(),
                           " f lines"));
}

}  // namespace

TriangleMesh read_obj_from_string(const std::string& file_text, const std::string& name_for_errors) {
  const std::string& name = name_for_errors;
  // A byte-order mark would hide the first statement from both parsers, shifting every vertex index.
  std::string without_bom;
  if (file_text.rfind("\xEF\xBB\xBF", 0) == 0) without_bom = file_text.substr(3);
  const std::string& text = without_bom.empty() ? file_text : without_bom;
  const ScannedObj scan = scan_obj(text, name);
  cross_check_with_tinyobj(text, name, scan);

  TriangleMesh mesh;
  const int nv = static_cast<int>(scan.vertex_line.size()), nf = static_cast<int>(scan.faces.size());
  mesh.V = Eigen::Map<const Positions>(scan.xyz.data(), nv, 3);
  mesh.F.resize(nf, 3);
  for (int f = 0; f < nf; ++f) mesh.F.row(f) << scan.faces[f][0], scan.faces[f][1], scan.faces[f][2];

  if (auto problem = find_mesh_problem(mesh)) {
    std::string where;
    for (const int f : problem->faces) where += concat(where.empty() ? "" : ", ", "face ", f, " is line ",
                                                       scan.face_line[f]);
    if (problem->vertex >= 0)
      where += concat(where.empty() ? "" : ", ", "vertex ", problem->vertex, " is line ",
                      scan.vertex_line[problem->vertex]);
    throw MeshError(concat(name, ": ", problem->message, " [faces and vertices are numbered from 0 in file order",
                           where.empty() ? "" : "; ", where, "]"));
  }
  return mesh;
}

TriangleMesh read_obj(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw FileError(concat(path, ": is a directory, not an OBJ file"));
  // A device (/dev/zero: read until memory runs out) or a FIFO (blocks) is not a mesh file.
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  if (std::filesystem::exists(st) && !std::filesystem::is_regular_file(st))
    throw FileError(concat(path, ": is not a regular file (a device, FIFO or socket), not an OBJ file"));
  if (const auto size = std::filesystem::file_size(path, ec); !ec && size > kMaxObjBytes)
    throw FileError(concat(path, ": ", size, " bytes, more than the ", kMaxObjBytes, " an OBJ file may have"));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(concat(path, ": cannot open for reading: ", std::strerror(errno)));
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw FileError(concat(path, ": read error: ", std::strerror(errno)));
  return read_obj_from_string(buffer.str(), path);
}

void write_obj(const std::string& path, const TriangleMesh& mesh) {
  const int nv = mesh.num_vertices(), nf = mesh.num_faces();
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k)
      if (mesh.F(f, k) < 0 || mesh.F(f, k) >= nv)
        throw MeshError(concat("write_obj(", path, "): face ", f, ", corner ", k, " has vertex index ", mesh.F(f, k),
                               "; valid vertex indices are 0 to ", nv - 1));

  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw FileError(concat(path, ": cannot open for writing: ", std::strerror(errno)));

  // to_chars is locale-independent and, at 17 significant digits, exact for every double.
  std::string text;
  text.reserve(static_cast<std::size_t>(nv) * 60 + static_cast<std::size_t>(nf) * 24 + 64);
  text += concat("# bendlab OBJ: ", nv, " vertices, ", nf, " faces\n");
  char number[64];
  for (int v = 0; v < nv; ++v) {
    text += 'v';
    for (int d = 0; d < 3; ++d) {
      const auto result = std::to_chars(number, number + sizeof(number), mesh.V(v, d), std::chars_format::general, 17);
      text += ' ';
      text.append(number, result.ptr);
    }
    text += '\n';
  }
  for (int f = 0; f < nf; ++f) {
    text += 'f';
    for (int k = 0; k < 3; ++k) {
      const auto result = std::to_chars(number, number + sizeof(number), mesh.F(f, k) + 1);
      text += ' ';
      text.append(number, result.ptr);
    }
    text += '\n';
  }
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if (!out) throw FileError(concat(path, ": write failed: ", std::strerror(errno)));
}

}  // namespace bendlab
