// STL, binary and ASCII. Binary STL has no shared vertices; corners that are bit-identical are welded so
// that the mesh has topology. A binary file whose 80-byte header happens to start with "solid" (many
// exporters write that) is recognised by its size: 84 + 50 bytes per triangle.

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "calvaria/planning/error.hpp"
#include "calvaria/planning/mesh_io.hpp"
#include "calvaria/planning/mesh_repair.hpp"
#include "text_scanner.hpp"

namespace calvaria {
namespace {

static_assert(std::endian::native == std::endian::little, "STL I/O assumes a little-endian host");

constexpr std::size_t kHeaderBytes = 80;
constexpr std::size_t kTriangleBytes = 50;

bool startsWithSolid(std::string_view bytes) {
  std::size_t i = 0;
  while (i < bytes.size() && (bytes[i] == ' ' || bytes[i] == '\t')) ++i;
  return bytes.substr(i, 5) == "solid";
}

// Text STL has no NUL bytes and says "facet" (or "endsolid" when empty) early on.
bool looksLikeText(std::string_view bytes) {
  const std::string_view head = bytes.substr(0, 4096);
  if (head.find('\0') != std::string_view::npos) return false;
  return head.find("facet") != std::string_view::npos || head.find("endsolid") != std::string_view::npos;
}

TriMesh weldedTriangleSoup(Eigen::MatrixX3d&& corners, const std::filesystem::path& name) {
  TriMesh soup;
  soup.V = std::move(corners);
  const Eigen::Index triangles = soup.V.rows() / 3;
  soup.F.resize(triangles, 3);
  for (Eigen::Index t = 0; t < triangles; ++t) soup.F.row(t) << int(3 * t), int(3 * t + 1), int(3 * t + 2);
  for (Eigen::Index v = 0; v < soup.V.rows(); ++v)
    if (!soup.V.row(v).allFinite())
      throw FileError(name, "triangle " + std::to_string(v / 3) + " has a non-finite (NaN or infinite) coordinate");
  return weldVertices(soup, 0.0, /*keepCollapsedFaces=*/true).mesh;
}

TriMesh parseBinaryStl(std::string_view bytes, const std::filesystem::path& name) {
  std::uint32_t count = 0;
  std::memcpy(&count, bytes.data() + kHeaderBytes, sizeof count);
  Eigen::MatrixX3d corners(static_cast<Eigen::Index>(count) * 3, 3);
  const char* record = bytes.data() + kHeaderBytes + 4;
  for (std::uint32_t t = 0; t < count; ++t, record += kTriangleBytes) {
    float xyz[9];
    std::memcpy(xyz, record + 12, sizeof xyz);  // skip the stored normal: it is recomputed from the corners
    for (int c = 0; c < 3; ++c)
      corners.row(3 * Eigen::Index(t) + c) << xyz[3 * c], xyz[3 * c + 1], xyz[3 * c + 2];
  }
  return weldedTriangleSoup(std::move(corners), name);
}

TriMesh parseAsciiStl(std::string_view bytes, const std::filesystem::path& name) {
  detail::TextScanner in(bytes, name);
  std::vector<double> values;
  in.expect("solid");
  in.skipLine();  // the solid's name, possibly with spaces
  while (true) {
    const std::string_view keyword = in.word();
    if (keyword == "endsolid") {
      in.skipLine();
      if (in.atEnd()) break;
      in.expect("solid");  // several solids in one file
      in.skipLine();
      continue;
    }
    if (keyword != "facet") in.fail("expected 'facet' or 'endsolid', found " + in.describe(keyword));
    in.expect("normal");
    for (int k = 0; k < 3; ++k) in.word();  // the stored normal is recomputed from the corners
    in.expect("outer");
    in.expect("loop");
    for (int c = 0; c < 3; ++c) {
      in.expect("vertex");
      for (int k = 0; k < 3; ++k) values.push_back(in.number("a vertex coordinate"));
    }
    in.expect("endloop");
    in.expect("endfacet");
  }
  Eigen::MatrixX3d corners(static_cast<Eigen::Index>(values.size() / 3), 3);
  for (Eigen::Index v = 0; v < corners.rows(); ++v)
    corners.row(v) << values[3 * v], values[3 * v + 1], values[3 * v + 2];
  return weldedTriangleSoup(std::move(corners), name);
}

void appendFloat(std::string& out, float value) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, end);
}

}  // namespace

TriMesh parseStl(std::string_view bytes, const std::filesystem::path& name) {
  if (bytes.size() >= kHeaderBytes + 4) {
    std::uint32_t count = 0;
    std::memcpy(&count, bytes.data() + kHeaderBytes, sizeof count);
    const std::uint64_t expected = kHeaderBytes + 4 + std::uint64_t(count) * kTriangleBytes;
    if (bytes.size() == expected) return parseBinaryStl(bytes, name);
    if (startsWithSolid(bytes) && looksLikeText(bytes)) return parseAsciiStl(bytes, name);
    throw FileError(name, "binary STL header says " + std::to_string(count) + " triangles, which needs " +
                              std::to_string(expected) + " bytes, but the file has " + std::to_string(bytes.size()) +
                              (bytes.size() < expected ? " (truncated)" : " (trailing bytes or corrupt header)"));
  }
  if (startsWithSolid(bytes)) return parseAsciiStl(bytes, name);
  throw FileError(name, "truncated: a binary STL needs at least 84 bytes, the file has " + std::to_string(bytes.size()));
}

std::string formatStl(const TriMesh& mesh, bool ascii) {
  const Eigen::MatrixX3d normals = faceNormals(mesh);
  std::string out;
  if (ascii) {
    out.reserve(static_cast<std::size_t>(mesh.F.rows()) * 200);
    out += "solid calvaria\n";
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
      out += "  facet normal ";
      for (int k = 0; k < 3; ++k) {
        appendFloat(out, static_cast<float>(normals(f, k)));
        out += k < 2 ? ' ' : '\n';
      }
      out += "    outer loop\n";
      for (int c = 0; c < 3; ++c) {
        out += "      vertex ";
        for (int k = 0; k < 3; ++k) {
          appendFloat(out, static_cast<float>(mesh.V(mesh.F(f, c), k)));
          out += k < 2 ? ' ' : '\n';
        }
      }
      out += "    endloop\n  endfacet\n";
    }
    out += "endsolid calvaria\n";
    return out;
  }
  // The header must not start with "solid", or naive readers take the file for text.
  std::string header = "Calvaria binary STL, millimetres, patient LPS";
  header.resize(kHeaderBytes, ' ');
  out.reserve(kHeaderBytes + 4 + static_cast<std::size_t>(mesh.F.rows()) * kTriangleBytes);
  out += header;
  const auto count = static_cast<std::uint32_t>(mesh.F.rows());
  out.append(reinterpret_cast<const char*>(&count), sizeof count);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    float record[12];
    for (int k = 0; k < 3; ++k) record[k] = static_cast<float>(normals(f, k));
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) record[3 + 3 * c + k] = static_cast<float>(mesh.V(mesh.F(f, c), k));
    out.append(reinterpret_cast<const char*>(record), sizeof record);
    out.append(2, '\0');  // attribute byte count
  }
  return out;
}

}  // namespace calvaria
