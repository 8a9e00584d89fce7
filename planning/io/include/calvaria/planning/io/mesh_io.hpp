#pragma once
// Mesh files: STL (binary and ASCII), OBJ, PLY (ASCII, binary little and big endian).
//
// Readers return a mesh with shared vertices (STL's per-triangle corners are welded where bit-identical)
// and reject bad input with a FileError naming the file and the problem: truncation, a triangle count
// that does not match the size, non-finite coordinates, indices out of range, an empty mesh.
// Writers write atomically (see file_io.hpp) and deterministically: no dates or random bytes.

#include <filesystem>
#include <string>
#include <string_view>

#include "calvaria/planning/mesh/tri_mesh.hpp"

namespace calvaria {

enum class MeshFormat { Stl, Obj, Ply };

// The format a file name's extension stands for (case-insensitive). Throws Error for other extensions.
MeshFormat meshFormatOf(const std::filesystem::path& path);

struct MeshWriteOptions {
  bool ascii = false;  // STL and PLY: text instead of binary (OBJ is always text)
};

TriMesh readMesh(const std::filesystem::path& path);

// A mesh, or a point cloud as a scanner writes it (a mesh with no faces): a PLY without faces, or
// text of x y z per line (.xyz, .txt, .asc, .pts, .csv; further columns such as normals are read
// past). Throws FileError for a file with no points, or as readMesh.
TriMesh readMeshOrPointCloud(const std::filesystem::path& path);
void writeMesh(const std::filesystem::path& path, const TriMesh& mesh, const MeshWriteOptions& options = {});

// The same, on bytes in memory; `name` is used in error messages.
TriMesh parseStl(std::string_view bytes, const std::filesystem::path& name);
TriMesh parseObj(std::string_view bytes, const std::filesystem::path& name);
TriMesh parsePly(std::string_view bytes, const std::filesystem::path& name);
std::string formatStl(const TriMesh& mesh, bool ascii);
std::string formatObj(const TriMesh& mesh);
std::string formatPly(const TriMesh& mesh, bool ascii);

}  // namespace calvaria
