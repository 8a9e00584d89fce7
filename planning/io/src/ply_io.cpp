// PLY: ASCII, binary little endian and binary big endian. The `vertex` element gives x, y, z (any
// numeric type); the `face` element's list `vertex_indices` (or `vertex_index`) gives polygons, fanned
// into triangles. Every other element and property is read past by its declared type.

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <optional>
#include <vector>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/io/mesh_io.hpp"
#include "number_text.hpp"
#include "text_scanner.hpp"

namespace calvaria {
namespace {

enum class Encoding { Ascii, LittleEndian, BigEndian };
enum class Scalar { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

std::optional<Scalar> scalarNamed(std::string_view name) {
  if (name == "char" || name == "int8") return Scalar::Int8;
  if (name == "uchar" || name == "uint8") return Scalar::UInt8;
  if (name == "short" || name == "int16") return Scalar::Int16;
  if (name == "ushort" || name == "uint16") return Scalar::UInt16;
  if (name == "int" || name == "int32") return Scalar::Int32;
  if (name == "uint" || name == "uint32") return Scalar::UInt32;
  if (name == "float" || name == "float32") return Scalar::Float32;
  if (name == "double" || name == "float64") return Scalar::Float64;
  return std::nullopt;
}

std::size_t sizeOf(Scalar s) {
  switch (s) {
    case Scalar::Int8: case Scalar::UInt8: return 1;
    case Scalar::Int16: case Scalar::UInt16: return 2;
    case Scalar::Int32: case Scalar::UInt32: case Scalar::Float32: return 4;
    case Scalar::Float64: return 8;
  }
  return 0;
}

struct Property {
  std::string name;
  Scalar type = Scalar::Float32;
  bool isList = false;
  Scalar countType = Scalar::UInt8;
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> properties;
};

template <typename T>
T load(const char* p, bool swap) {
  T value;
  std::memcpy(&value, p, sizeof value);
  if (swap) {
    auto bytes = std::bit_cast<std::array<unsigned char, sizeof(T)>>(value);
    std::reverse(bytes.begin(), bytes.end());
    value = std::bit_cast<T>(bytes);
  }
  return value;
}

// Reads one scalar of the body, in whichever encoding, as a double.
class BodyReader {
 public:
  BodyReader(std::string_view body, std::size_t bodyOffset, Encoding encoding, const std::filesystem::path& name,
             detail::TextScanner* text)
      : body_(body), offset_(bodyOffset), encoding_(encoding), name_(name), text_(text) {}

  double next(Scalar type, std::string_view what) {
    if (encoding_ == Encoding::Ascii) return text_->number(what);
    const std::size_t size = sizeOf(type);
    if (pos_ + size > body_.size())
      throw FileError(name_, "truncated at byte " + std::to_string(offset_ + body_.size()) + " while reading " +
                                 std::string(what));
    const char* p = body_.data() + pos_;
    pos_ += size;
    const bool swap = (encoding_ == Encoding::BigEndian) != (std::endian::native == std::endian::big);
    switch (type) {
      case Scalar::Int8: return load<std::int8_t>(p, swap);
      case Scalar::UInt8: return load<std::uint8_t>(p, swap);
      case Scalar::Int16: return load<std::int16_t>(p, swap);
      case Scalar::UInt16: return load<std::uint16_t>(p, swap);
      case Scalar::Int32: return load<std::int32_t>(p, swap);
      case Scalar::UInt32: return load<std::uint32_t>(p, swap);
      case Scalar::Float32: return load<float>(p, swap);
      case Scalar::Float64: return load<double>(p, swap);
    }
    return 0.0;
  }

  bool finished() const { return encoding_ == Encoding::Ascii ? text_->atEnd() : pos_ == body_.size(); }

 private:
  std::string_view body_;
  std::size_t offset_;
  std::size_t pos_ = 0;
  Encoding encoding_;
  const std::filesystem::path& name_;
  detail::TextScanner* text_;
};

}  // namespace

TriMesh parsePly(std::string_view bytes, const std::filesystem::path& name) {
  // Header: lines up to "end_header".
  const std::size_t headerEnd = bytes.find("end_header");
  if (bytes.substr(0, 3) != "ply") throw FileError(name, "not a PLY file: it does not start with 'ply'");
  if (headerEnd == std::string_view::npos) throw FileError(name, "truncated: the PLY header has no 'end_header'");
  std::size_t bodyStart = bytes.find('\n', headerEnd);
  bodyStart = bodyStart == std::string_view::npos ? bytes.size() : bodyStart + 1;

  detail::TextScanner header(bytes.substr(0, headerEnd), name);
  header.expect("ply");
  std::optional<Encoding> encoding;
  std::vector<Element> elements;
  while (!header.atEnd()) {
    const std::string_view keyword = header.wordOnLine();
    if (keyword == "format") {
      const std::string_view kind = header.wordOnLine();
      if (kind == "ascii") encoding = Encoding::Ascii;
      else if (kind == "binary_little_endian") encoding = Encoding::LittleEndian;
      else if (kind == "binary_big_endian") encoding = Encoding::BigEndian;
      else header.fail("unknown PLY format '" + std::string(kind) + "'");
    } else if (keyword == "element") {
      Element element;
      element.name = header.wordOnLine();
      const double count = header.toNumber(header.wordOnLine(), "an element count");
      if (count < 0 || count != std::floor(count)) header.fail("element count must be a whole number");
      element.count = static_cast<std::uint64_t>(count);
      elements.push_back(std::move(element));
    } else if (keyword == "property") {
      if (elements.empty()) header.fail("a property before any element");
      Property property;
      std::string_view type = header.wordOnLine();
      if (type == "list") {
        property.isList = true;
        const auto countType = scalarNamed(header.wordOnLine());
        if (!countType) header.fail("unknown list count type");
        property.countType = *countType;
        type = header.wordOnLine();
      }
      const auto scalar = scalarNamed(type);
      if (!scalar) header.fail("unknown property type '" + std::string(type) + "'");
      property.type = *scalar;
      property.name = header.wordOnLine();
      elements.back().properties.push_back(std::move(property));
    } else if (keyword != "comment" && keyword != "obj_info") {
      header.fail("unexpected '" + std::string(keyword) + "' in the PLY header");
    }
    header.skipLine();
  }
  if (!encoding) throw FileError(name, "the PLY header has no 'format' line");

  const auto headerLines = static_cast<std::size_t>(std::count(bytes.begin(), bytes.begin() + bodyStart, '\n'));
  detail::TextScanner text(bytes.substr(bodyStart), name, headerLines + 1);
  BodyReader body(bytes.substr(bodyStart), bodyStart, *encoding, name, &text);
  std::vector<double> positions;
  std::vector<int> faces;
  std::vector<long long> polygon;
  std::uint64_t vertexCount = 0;
  bool sawVertices = false;
  for (const Element& element : elements) {
    const bool isVertex = element.name == "vertex";
    const bool isFace = element.name == "face";
    int axis[3] = {-1, -1, -1};
    if (isVertex) {
      sawVertices = true;
      vertexCount = element.count;
      for (std::size_t p = 0; p < element.properties.size(); ++p)
        for (int k = 0; k < 3; ++k)
          if (element.properties[p].name == std::string(1, char('x' + k)) && !element.properties[p].isList)
            axis[k] = static_cast<int>(p);
      if (axis[0] < 0 || axis[1] < 0 || axis[2] < 0) throw FileError(name, "the vertex element lacks x, y or z");
      positions.reserve(3 * element.count);
    }
    for (std::uint64_t i = 0; i < element.count; ++i) {
      double xyz[3] = {0, 0, 0};
      for (std::size_t p = 0; p < element.properties.size(); ++p) {
        const Property& property = element.properties[p];
        if (!property.isList) {
          const double value = body.next(property.type, "a " + element.name + " property");
          for (int k = 0; k < 3; ++k)
            if (isVertex && axis[k] == static_cast<int>(p)) xyz[k] = value;
          continue;
        }
        const double n = body.next(property.countType, "a list length");
        if (n < 0 || n > 1e6) throw FileError(name, element.name + " " + std::to_string(i) + " has an invalid list length");
        const bool isIndexList = isFace && (property.name == "vertex_indices" || property.name == "vertex_index");
        polygon.clear();
        for (int j = 0; j < static_cast<int>(n); ++j) {
          const double index = body.next(property.type, "a face index");
          if (isIndexList) polygon.push_back(static_cast<long long>(index));
        }
        if (!isIndexList) continue;
        if (polygon.size() < 3) throw FileError(name, "face " + std::to_string(i) + " has fewer than 3 vertices");
        for (long long index : polygon)
          if (!sawVertices || index < 0 || static_cast<std::uint64_t>(index) >= vertexCount)
            throw FileError(name, "face " + std::to_string(i) + " uses vertex index " + std::to_string(index) +
                                      ", out of range (" + std::to_string(vertexCount) + " vertices)");
        for (std::size_t j = 1; j + 1 < polygon.size(); ++j)
          faces.insert(faces.end(), {int(polygon[0]), int(polygon[j]), int(polygon[j + 1])});
      }
      if (isVertex) {
        for (int k = 0; k < 3; ++k)
          if (!std::isfinite(xyz[k]))
            throw FileError(name, "vertex " + std::to_string(i) + " has a non-finite (NaN or infinite) coordinate");
        positions.insert(positions.end(), xyz, xyz + 3);
      }
    }
  }
  return meshFromArrays(positions, faces);
}

std::string formatPly(const TriMesh& mesh, bool ascii) {
  std::string out = "ply\nformat ";
  out += ascii ? "ascii" : "binary_little_endian";
  out += " 1.0\ncomment Calvaria mesh, millimetres, patient LPS\nelement vertex " + std::to_string(mesh.V.rows()) +
         "\nproperty double x\nproperty double y\nproperty double z\nelement face " + std::to_string(mesh.F.rows()) +
         "\nproperty list uchar int vertex_indices\nend_header\n";
  if (ascii) {
    for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) {
      for (int k = 0; k < 3; ++k) {
        detail::appendShortest(out, mesh.V(v, k));
        out += k < 2 ? ' ' : '\n';
      }
    }
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
      out += "3 " + std::to_string(mesh.F(f, 0)) + ' ' + std::to_string(mesh.F(f, 1)) + ' ' + std::to_string(mesh.F(f, 2)) + '\n';
    return out;
  }
  static_assert(std::endian::native == std::endian::little, "binary PLY writing assumes a little-endian host");
  out.reserve(out.size() + static_cast<std::size_t>(mesh.V.rows()) * 24 + static_cast<std::size_t>(mesh.F.rows()) * 13);
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v)
    for (int k = 0; k < 3; ++k) {
      const double value = mesh.V(v, k);
      out.append(reinterpret_cast<const char*>(&value), sizeof value);
    }
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    out += char(3);
    for (int c = 0; c < 3; ++c) {
      const std::int32_t index = mesh.F(f, c);
      out.append(reinterpret_cast<const char*>(&index), sizeof index);
    }
  }
  return out;
}

}  // namespace calvaria
