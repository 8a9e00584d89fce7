#include "calvaria/planning/io/mesh_io.hpp"

#include <algorithm>
#include <cctype>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/io/file_io.hpp"
#include "calvaria/planning/io/number_table.hpp"

namespace calvaria {
namespace {

// Checks every reader's result the same way, so that no format lets a bad mesh through.
void validate(const TriMesh& mesh, const std::filesystem::path& path) {
  if (mesh.F.rows() == 0) throw FileError(path, "contains no triangles");
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v)
    if (!mesh.V.row(v).allFinite())
      throw FileError(path, "vertex " + std::to_string(v) + " has a non-finite (NaN or infinite) coordinate");
  if (mesh.F.minCoeff() < 0 || mesh.F.maxCoeff() >= mesh.V.rows())
    throw FileError(path, "a face uses a vertex index out of range");
}

}  // namespace

MeshFormat meshFormatOf(const std::filesystem::path& path) {
  const std::string extension = lowerCaseExtension(path);
  if (extension == ".stl") return MeshFormat::Stl;
  if (extension == ".obj") return MeshFormat::Obj;
  if (extension == ".ply") return MeshFormat::Ply;
  throw FileError(path, "unknown mesh format '" + extension + "' (expected .stl, .obj or .ply)");
}

TriMesh readMesh(const std::filesystem::path& path) {
  const MeshFormat format = meshFormatOf(path);
  const MappedFile file(path);
  const std::string_view bytes = file.bytes();
  TriMesh mesh;
  switch (format) {
    case MeshFormat::Stl: mesh = parseStl(bytes, path); break;
    case MeshFormat::Obj: mesh = parseObj(bytes, path); break;
    case MeshFormat::Ply: mesh = parsePly(bytes, path); break;
  }
  validate(mesh, path);
  return mesh;
}

TriMesh readMeshOrPointCloud(const std::filesystem::path& path) {
  const std::string extension = lowerCaseExtension(path);
  if (extension == ".xyz" || extension == ".txt" || extension == ".asc" || extension == ".pts" || extension == ".csv") {
    const std::vector<std::vector<double>> rows = readNumberTable(path, 3);
    if (rows.empty()) throw FileError(path, "contains no points");
    TriMesh cloud;
    cloud.V.resize(static_cast<Eigen::Index>(rows.size()), 3);
    for (std::size_t i = 0; i < rows.size(); ++i) cloud.V.row(static_cast<Eigen::Index>(i)) << rows[i][0], rows[i][1], rows[i][2];
    return cloud;
  }
  if (extension == ".ply") {
    const MappedFile file(path);
    TriMesh mesh = parsePly(file.bytes(), path);
    if (mesh.V.rows() == 0) throw FileError(path, "contains no points");
    if (mesh.F.rows() > 0) validate(mesh, path);
    return mesh;
  }
  if (extension == ".stl" || extension == ".obj") return readMesh(path);
  throw FileError(path, "unknown mesh or point cloud format '" + extension + "' (expected .stl, .obj, .ply, .xyz, .txt, .asc, .pts or .csv)");
}

void writeMesh(const std::filesystem::path& path, const TriMesh& mesh, const MeshWriteOptions& options) {
  if (mesh.F.rows() == 0) throw FileError(path, "refusing to write an empty mesh");
  std::string bytes;
  switch (meshFormatOf(path)) {
    case MeshFormat::Stl: bytes = formatStl(mesh, options.ascii); break;
    case MeshFormat::Obj: bytes = formatObj(mesh); break;
    case MeshFormat::Ply: bytes = formatPly(mesh, options.ascii); break;
  }
  writeFileAtomically(path, bytes);
}

}  // namespace calvaria
