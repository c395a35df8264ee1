// OBJ and ASCII PLY read in double precision: assimp stores single precision, which moves a
// vertex of a decimal file by up to half a float ulp, enough for a reported contact at
// 0.9998 thresholds to be 1.0008 thresholds apart on the model as the file gives it. Other
// formats go through assimp (binary STL and PLY store floats, which assimp keeps exactly).
#include "mesh_read_text.h"

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

namespace ccd {
namespace {

[[noreturn]] void fail(const std::string& path, std::size_t line, const std::string& what) {
  throw InputError(path + ": line " + std::to_string(line) + ": " + what);
}

double read_number(const char*& p, const std::string& path, std::size_t line) {
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(p, &end);
  if (end == p) fail(path, line, "expected a number");
  p = end;
  return x;
}

// A polygon as a fan of triangles from its first vertex, as assimp triangulates.
void add_polygon(const std::vector<std::int32_t>& corners, Mesh& mesh) {
  for (std::size_t k = 1; k + 1 < corners.size(); ++k) mesh.triangles.push_back({corners[0], corners[k], corners[k + 1]});
}

void read_obj(std::istream& in, const std::string& path, Mesh& mesh) {
  std::string text;
  std::vector<std::int32_t> corners;
  for (std::size_t line = 1; std::getline(in, text); ++line) {
    const char* p = text.c_str();
    while (*p == ' ' || *p == '\t') ++p;
    if (p[0] == 'v' && (p[1] == ' ' || p[1] == '\t')) {
      p += 2;
      Vec3 x;
      for (int k = 0; k < 3; ++k) x[k] = read_number(p, path, line);
      mesh.vertices.push_back(x);
    } else if (p[0] == 'f' && (p[1] == ' ' || p[1] == '\t')) {
      p += 2;
      corners.clear();
      for (;;) {
        while (*p == ' ' || *p == '\t' || *p == '\r') ++p;
        if (*p == '\0') break;
        char* end = nullptr;
        const long index = std::strtol(p, &end, 10);
        if (end == p || index == 0) fail(path, line, "expected a vertex index");
        // 1-based, or negative: counted back from the last vertex read.
        const long resolved = index > 0 ? index - 1 : static_cast<long>(mesh.vertices.size()) + index;
        if (resolved < 0 || resolved >= static_cast<long>(mesh.vertices.size()))
          fail(path, line, "vertex index " + std::to_string(index) + " out of range");
        corners.push_back(static_cast<std::int32_t>(resolved));
        p = end;
        while (*p != '\0' && *p != ' ' && *p != '\t' && *p != '\r') ++p;  // "/vt/vn"
      }
      if (corners.size() < 3) fail(path, line, "a face needs at least 3 vertices");
      add_polygon(corners, mesh);
    }
  }
}

struct PlyElement {
  std::string name;
  std::size_t count = 0;
  std::vector<std::string> properties;  // names; a list property is "list:NAME"
};

// Returns false for a binary PLY (left to assimp).
bool read_ply(std::istream& in, const std::string& path, Mesh& mesh) {
  std::string text;
  std::size_t line = 1;
  std::getline(in, text);  // "ply"
  std::vector<PlyElement> elements;
  bool ascii = false;
  for (++line; std::getline(in, text); ++line) {
    std::istringstream words(text);
    std::string word;
    words >> word;
    if (word == "format") {
      words >> word;
      ascii = word == "ascii";
      if (!ascii) return false;
    } else if (word == "element") {
      PlyElement e;
      words >> e.name >> e.count;
      elements.push_back(e);
    } else if (word == "property") {
      if (elements.empty()) fail(path, line, "property before any element");
      std::string type, name;
      words >> type;
      if (type == "list") {
        std::string count_type, item_type;
        words >> count_type >> item_type >> name;
        name = "list:" + name;
      } else {
        words >> name;
      }
      elements.back().properties.push_back(name);
    } else if (word == "end_header") {
      break;
    }
  }
  if (!ascii) fail(path, line, "no format line in the PLY header");
  for (const PlyElement& e : elements) {
    int x = -1, y = -1, z = -1;
    for (std::size_t k = 0; k < e.properties.size(); ++k) {
      if (e.properties[k] == "x") x = static_cast<int>(k);
      if (e.properties[k] == "y") y = static_cast<int>(k);
      if (e.properties[k] == "z") z = static_cast<int>(k);
    }
    const bool vertices = e.name == "vertex";
    const bool faces = e.name == "face";
    if (vertices && (x < 0 || y < 0 || z < 0)) fail(path, line, "the vertex element has no x, y and z");
    std::vector<std::int32_t> corners;
    for (std::size_t i = 0; i < e.count; ++i) {
      ++line;
      if (!std::getline(in, text)) fail(path, line, "the file ends inside element " + e.name);
      const char* p = text.c_str();
      Vec3 position = Vec3::Zero();
      for (std::size_t k = 0; k < e.properties.size(); ++k) {
        if (e.properties[k].compare(0, 5, "list:") == 0) {
          const long n = static_cast<long>(read_number(p, path, line));
          corners.clear();
          for (long c = 0; c < n; ++c) corners.push_back(static_cast<std::int32_t>(read_number(p, path, line)));
          if (faces && (e.properties[k] == "list:vertex_indices" || e.properties[k] == "list:vertex_index")) {
            if (corners.size() < 3) fail(path, line, "a face needs at least 3 vertices");
            add_polygon(corners, mesh);
          }
        } else {
          const double value = read_number(p, path, line);
          if (static_cast<int>(k) == x) position[0] = value;
          if (static_cast<int>(k) == y) position[1] = value;
          if (static_cast<int>(k) == z) position[2] = value;
        }
      }
      if (vertices) mesh.vertices.push_back(position);
    }
  }
  return true;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  if (s.size() < suffix.size()) return false;
  for (std::size_t k = 0; k < suffix.size(); ++k)
    if (std::tolower(static_cast<unsigned char>(s[s.size() - suffix.size() + k])) != suffix[k]) return false;
  return true;
}

}  // namespace

bool read_text_mesh(const std::string& path, Mesh& mesh) {
  const bool obj = ends_with(path, ".obj");
  const bool ply = ends_with(path, ".ply");
  if (!obj && !ply) return false;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open mesh file (" + std::strerror(errno) + ")");
  if (obj) {
    read_obj(in, path, mesh);
    return true;
  }
  std::string magic;
  std::getline(in, magic);
  if (magic.rfind("ply", 0) != 0) throw InputError(path + ": not a PLY file (no 'ply' on its first line)");
  in.seekg(0);
  return read_ply(in, path, mesh);
}

}  // namespace ccd
