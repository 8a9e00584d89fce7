// STL, binary and ASCII. Binary STL has no shared vertices; corners that are bit-identical are welded so
// that the mesh has topology. A binary file whose 80-byte header happens to start with "solid" (many
// exporters write that) is recognised by its size: 84 + 50 bytes per triangle.

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/io/mesh_io.hpp"
#include "number_text.hpp"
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

// Welds STL corners as they are read: each corner's three float bit patterns are the key of an
// open-addressing table that stores keys inline, so a million triangles weld without a triangle soup
// in memory and without chasing pointers. Only bit-identical corners merge (-0 and +0 count as one).
class CornerWelder {
 public:
  CornerWelder(std::size_t triangles, const std::filesystem::path& name) : name_(name) {
    resize(std::bit_ceil(std::max<std::size_t>(64, triangles)));  // a closed mesh has about F/2 vertices
    faces_.reserve(3 * triangles);
  }

  void addTriangle(const float* xyz, std::size_t triangle) {
    for (int c = 0; c < 3; ++c) {
      const float* p = xyz + 3 * c;
      if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
        throw FileError(name_, "triangle " + std::to_string(triangle) + " has a non-finite (NaN or infinite) coordinate");
      faces_.push_back(indexOf(p));
    }
  }

  TriMesh finish() {
    TriMesh mesh;
    const auto count = static_cast<Eigen::Index>(positions_.size() / 3);
    mesh.V = Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor>>(positions_.data(), count, 3)
                 .cast<double>();
    mesh.F = Eigen::Map<const Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>>(
        faces_.data(), static_cast<Eigen::Index>(faces_.size() / 3), 3);
    return mesh;
  }

 private:
  struct Slot {
    std::uint32_t key[3];
    int index;  // -1: empty
  };

  static std::uint32_t bitsOf(float value) { return std::bit_cast<std::uint32_t>(value + 0.0f); }  // folds -0 into +0

  static std::uint64_t hash(const std::uint32_t* key) {
    std::uint64_t h = (std::uint64_t(key[0]) << 32 | key[1]) * 0x9e3779b97f4a7c15ull;
    h ^= (h >> 29) ^ (std::uint64_t(key[2]) * 0xbf58476d1ce4e5b9ull);
    h *= 0x94d049bb133111ebull;
    return h ^ (h >> 32);
  }

  int indexOf(const float* p) {
    const std::uint32_t key[3] = {bitsOf(p[0]), bitsOf(p[1]), bitsOf(p[2])};
    std::size_t slot = hash(key) & mask_;
    while (true) {
      Slot& s = slots_[slot];
      if (s.index < 0) break;
      if (s.key[0] == key[0] && s.key[1] == key[1] && s.key[2] == key[2]) return s.index;
      slot = (slot + 1) & mask_;
    }
    const int index = static_cast<int>(positions_.size() / 3);
    slots_[slot] = {{key[0], key[1], key[2]}, index};
    positions_.insert(positions_.end(), {p[0] + 0.0f, p[1] + 0.0f, p[2] + 0.0f});
    if (2 * positions_.size() / 3 > slots_.size()) grow();  // keep the load below one half
    return index;
  }

  void resize(std::size_t capacity) {
    slots_.assign(capacity, Slot{{0, 0, 0}, -1});
    mask_ = capacity - 1;
  }

  void grow() {
    std::vector<Slot> old = std::move(slots_);
    resize(2 * old.size());
    for (const Slot& s : old) {
      if (s.index < 0) continue;
      std::size_t slot = hash(s.key) & mask_;
      while (slots_[slot].index >= 0) slot = (slot + 1) & mask_;
      slots_[slot] = s;
    }
  }

  const std::filesystem::path& name_;
  std::vector<Slot> slots_;
  std::size_t mask_ = 0;
  std::vector<float> positions_;
  std::vector<int> faces_;
};

TriMesh parseBinaryStl(std::string_view bytes, const std::filesystem::path& name) {
  std::uint32_t count = 0;
  std::memcpy(&count, bytes.data() + kHeaderBytes, sizeof count);
  CornerWelder welder(count, name);
  const char* record = bytes.data() + kHeaderBytes + 4;
  for (std::uint32_t t = 0; t < count; ++t, record += kTriangleBytes) {
    float xyz[9];
    std::memcpy(xyz, record + 12, sizeof xyz);  // skip the stored normal: it is recomputed from the corners
    welder.addTriangle(xyz, t);
  }
  return welder.finish();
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
  // Text STL is read as float, like binary STL, so that both weld the same way.
  CornerWelder welder(values.size() / 9, name);
  for (std::size_t t = 0; t < values.size() / 9; ++t) {
    float xyz[9];
    for (int k = 0; k < 9; ++k) xyz[k] = static_cast<float>(values[9 * t + k]);
    welder.addTriangle(xyz, t);
  }
  return welder.finish();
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
        detail::appendShortest(out, static_cast<float>(normals(f, k)));
        out += k < 2 ? ' ' : '\n';
      }
      out += "    outer loop\n";
      for (int c = 0; c < 3; ++c) {
        out += "      vertex ";
        for (int k = 0; k < 3; ++k) {
          detail::appendShortest(out, static_cast<float>(mesh.V(mesh.F(f, c), k)));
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
