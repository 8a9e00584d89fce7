// Wavefront OBJ: `v` positions and `f` faces (polygons are fanned into triangles); texture coordinates,
// normals, groups and materials are read past. Indices may be negative (relative to the end).

#include <charconv>
#include <vector>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/io/mesh_io.hpp"
#include "number_text.hpp"
#include "text_scanner.hpp"

namespace calvaria {
TriMesh parseObj(std::string_view bytes, const std::filesystem::path& name) {
  detail::TextScanner in(bytes, name);
  std::vector<double> positions;
  std::vector<int> faces;
  std::vector<int> polygon;
  while (!in.atEnd()) {
    const std::string_view keyword = in.wordOnLine();
    if (keyword == "v") {
      for (int k = 0; k < 3; ++k) positions.push_back(in.toNumber(in.wordOnLine(), "a vertex coordinate"));
    } else if (keyword == "f") {
      polygon.clear();
      const long long defined = static_cast<long long>(positions.size() / 3);
      for (std::string_view token = in.wordOnLine(); !token.empty(); token = in.wordOnLine()) {
        const std::string_view indexText = token.substr(0, token.find('/'));
        long long index = 0;
        const auto [end, ec] = std::from_chars(indexText.data(), indexText.data() + indexText.size(), index);
        if (ec != std::errc() || end != indexText.data() + indexText.size() || index == 0)
          in.fail("expected a vertex index, found '" + std::string(token) + "'");
        const long long resolved = index > 0 ? index - 1 : defined + index;
        if (resolved < 0 || resolved >= defined)
          in.fail("vertex index " + std::to_string(index) + " is out of range (" + std::to_string(defined) +
                  " vertices defined so far)");
        polygon.push_back(static_cast<int>(resolved));
      }
      if (polygon.size() < 3) in.fail("a face needs at least 3 vertices, this one has " + std::to_string(polygon.size()));
      for (std::size_t i = 1; i + 1 < polygon.size(); ++i) faces.insert(faces.end(), {polygon[0], polygon[i], polygon[i + 1]});
    }
    in.skipLine();  // the rest of a `v` line (w, colours) and every other statement
  }
  return meshFromArrays(positions, faces);
}

std::string formatObj(const TriMesh& mesh) {
  std::string out = "# Calvaria mesh, millimetres, patient LPS\n";
  out.reserve(static_cast<std::size_t>(mesh.V.rows()) * 60 + static_cast<std::size_t>(mesh.F.rows()) * 30);
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) {
    out += 'v';
    for (int k = 0; k < 3; ++k) {
      out += ' ';
      detail::appendShortest(out, mesh.V(v, k));
    }
    out += '\n';
  }
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    out += 'f';
    for (int c = 0; c < 3; ++c) {
      out += ' ';
      out += std::to_string(mesh.F(f, c) + 1);
    }
    out += '\n';
  }
  return out;
}

}  // namespace calvaria
