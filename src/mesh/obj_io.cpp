#include <bendlab/mesh/obj_io.hpp>

#include <tiny_obj_loader.h>

#include <algorithm>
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

// tinyobjloader is the parser: it recognises the statements, reads the corner forms v, v/t, v/t/n and v//n,
// resolves relative indices, checks texture and normal indices, and merges objects and groups. What it does not
// give comes from one walk over the lines, in its line model (lines end at "\n", "\r\n" or "\r"; a statement is
// known by its first token), kept because tinyobjloader cannot supply it:
//  - the line of every `v` and `f` statement: tinyobjloader numbers lines only in its own error messages, and
//    bendlab's messages name the line of the vertex or face at fault (an index out of range, a degenerate face);
//  - the coordinates, by std::from_chars: tinyobjloader's number parser is not correctly rounded (measured with
//    Debian's 2rc10: 1944 of 3000 random 17-digit values came back off by an ulp), which would break the bit-exact
//    write_obj → read_obj round trip, and it reads a token that is not a number ("abc", "nan") as 0 silently;
//  - the checks it skips: a `v` line with fewer than 3 numbers (it fills in 0), a face with other than 3 corners
//    (it drops a 2-corner face with a warning naming no line), a corner index that is not an integer (it reads
//    "2.5" as 2), vertex index 0 (its message says only "e.g. zero value"), a comment after a statement.
struct ObjLines {
  std::vector<double> xyz;   // 3 per vertex, exactly as written
  std::vector<int> vertex_line;  // line of each `v` statement
  std::vector<int> face_line;    // line of each `f` statement
};

// A face corner as OBJ writes it: v, v/t, v/t/n or v//n, each an integer, v nonzero (tinyobjloader checks t and n).
bool valid_corner(std::string_view token, int& vertex_index) {
  const std::size_t slash = token.find('/');
  if (!parse_int(token.substr(0, slash), vertex_index)) return false;
  if (slash == std::string_view::npos) return true;
  const std::string_view rest = token.substr(slash + 1);
  const std::size_t slash2 = rest.find('/');
  int ignored = 0;
  if (slash2 == std::string_view::npos) return parse_int(rest, ignored);  // v/t
  const std::string_view t_part = rest.substr(0, slash2), n_part = rest.substr(slash2 + 1);
  return (t_part.empty() || parse_int(t_part, ignored)) && parse_int(n_part, ignored);  // v/t/n, v//n
}

ObjLines check_lines(const std::string& text, const std::string& name) {
  ObjLines lines;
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
    if (tokens.empty() || (tokens[0] != "v" && tokens[0] != "f")) continue;
    const auto where = [&]() { return concat(name, ": line ", line_number, ": "); };
    for (const auto& token : tokens)
      if (token[0] == '#')
        throw FileError(concat(where(), "a comment after a statement is not supported; put comments on lines "
                               "of their own (\"", line, "\")"));

    if (tokens[0] == "v") {
      if (tokens.size() < 4)
        throw FileError(concat(where(), "a vertex needs 3 coordinates (v x y z), this line has ", tokens.size() - 1,
                               ": \"", line, "\""));
      for (std::size_t t = 1; t < tokens.size(); ++t) {  // numbers after the third (w, colours): checked, ignored
        double value = 0.0;
        if (!parse_double(tokens[t], value))
          throw FileError(concat(where(), "\"", tokens[t], "\" is not a number (vertex ",
                                 lines.vertex_line.size(), ", \"", line, "\")"));
        if (t <= 3) lines.xyz.push_back(value);
      }
      lines.vertex_line.push_back(line_number);
      continue;
    }
    const std::size_t face = lines.face_line.size();
    if (tokens.size() < 4)
      throw FileError(concat(where(), "a face needs 3 vertex indices (f a b c), this line has ", tokens.size() - 1,
                             ": \"", line, "\""));
    if (tokens.size() > 4)
      throw FileError(concat(where(), "face ", face, " has ", tokens.size() - 1,
                             " vertices; only triangles are accepted. Polygons are refused, not triangulated, "
                             "because the choice of diagonals would silently change the hinge set (the bending "
                             "stencils); triangulate the mesh in your modeller"));
    for (std::size_t k = 1; k < 4; ++k) {
      int index = 0;
      if (!valid_corner(tokens[k], index))
        throw FileError(concat(where(), "\"", tokens[k], "\" is not a valid face corner (v, v/t, v/t/n or v//n, "
                               "each an integer)"));
      if (index == 0)
        throw FileError(concat(where(), "vertex index 0 is invalid; OBJ indices start at 1 (negative ones count "
                               "back from the last vertex defined above the line)"));
    }
    lines.face_line.push_back(line_number);
  }
  if (lines.face_line.empty())
    throw FileError(concat(name, ": contains no faces (", lines.vertex_line.size(),
                           " vertices); bendlab needs a triangle mesh (f a b c lines)"));
  return lines;
}

// The faces as tinyobjloader parses them (0-based vertex indices, relative ones resolved), checked against the
// vertices the file defines; `lines` supplies the line numbers.
Faces parse_faces(const std::string& text, const std::string& name, const ObjLines& lines) {
  tinyobj::ObjReaderConfig config;
  config.triangulate = false;  // a polygon must reach us as a polygon, to be refused
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromString(text, std::string(), config)) {
    std::string message = reader.Error();
    while (!message.empty() && (message.back() == '\n' || message.back() == '\r')) message.pop_back();
    throw FileError(concat(name, ": ", message.empty() ? std::string("tinyobjloader could not parse the file")
                                                       : "tinyobjloader: " + message));
  }
  // Both walks see the same statements; a difference is a construct one of them reads differently.
  const std::size_t num_vertices = reader.GetAttrib().vertices.size() / 3;
  std::size_t num_faces = 0;
  for (const auto& shape : reader.GetShapes()) num_faces += shape.mesh.num_face_vertices.size();
  if (num_vertices != lines.vertex_line.size() || num_faces != lines.face_line.size())
    throw FileError(concat(name, ": tinyobjloader read ", num_vertices, " vertices and ", num_faces,
                           " faces, the line check ", lines.vertex_line.size(), " `v` and ", lines.face_line.size(),
                           " `f` lines; the file has a construct bendlab does not understand"));

  const int nv = static_cast<int>(num_vertices);
  Faces faces(static_cast<Eigen::Index>(num_faces), 3);
  int f = 0;
  for (const auto& shape : reader.GetShapes()) {
    std::size_t offset = 0;
    for (const auto count : shape.mesh.num_face_vertices) {
      const int line = lines.face_line[f];
      if (count != 3)  // the line check allows only 3 corners; kept against a disagreement of the two walks
        throw FileError(concat(name, ": line ", line, ": face ", f, " has ", int(count),
                               " vertices; only triangles are accepted (polygons are refused, not triangulated)"));
      for (int k = 0; k < 3; ++k) {
        const int v = shape.mesh.indices[offset + k].vertex_index;
        if (v >= nv)  // only a positive index can be too large: a relative one resolves below the count
          throw FileError(concat(name, ": line ", line, ": vertex index ", v + 1,
                                 " is out of range; the file defines ", nv, " vertices (valid: 1 to ", nv,
                                 ", or -1 to -", nv, " counting back)"));
        if (v < 0) {  // a relative index r resolves to (vertices above the line) + r
          const int above = static_cast<int>(
              std::lower_bound(lines.vertex_line.begin(), lines.vertex_line.end(), line) - lines.vertex_line.begin());
          throw FileError(concat(name, ": line ", line, ": relative vertex index ", v - above,
                                 " points before the first vertex (", above,
                                 " vertices are defined above this line; valid: -1 to -", above, ")"));
        }
        faces(f, k) = v;
      }
      offset += count;
      ++f;
    }
  }
  return faces;
}

}  // namespace

TriangleMesh read_obj_from_string(const std::string& file_text, const std::string& name_for_errors) {
  const std::string& name = name_for_errors;
  // A byte-order mark would hide the first statement from both walks, shifting every vertex index.
  std::string without_bom;
  if (file_text.rfind("\xEF\xBB\xBF", 0) == 0) without_bom = file_text.substr(3);
  const std::string& text = without_bom.empty() ? file_text : without_bom;
  // The line check first: it refuses malformed `v` and `f` lines before tinyobjloader reads them silently.
  const ObjLines lines = check_lines(text, name);

  TriangleMesh mesh;
  mesh.V = Eigen::Map<const Positions>(lines.xyz.data(), static_cast<Eigen::Index>(lines.vertex_line.size()), 3);
  mesh.F = parse_faces(text, name, lines);

  if (auto problem = find_mesh_problem(mesh)) {
    std::string where;
    for (const int f : problem->faces) where += concat(where.empty() ? "" : ", ", "face ", f, " is line ",
                                                       lines.face_line[f]);
    if (problem->vertex >= 0)
      where += concat(where.empty() ? "" : ", ", "vertex ", problem->vertex, " is line ",
                      lines.vertex_line[problem->vertex]);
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
