// Round trips through every mesh format, format detection, and the good-file corpus.
#include <gtest/gtest.h>

#include <filesystem>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/io/file_io.hpp"
#include "calvaria/planning/io/mesh_io.hpp"
#include "calvaria/planning/mesh/mesh_topology.hpp"
#include "synthetic_meshes.hpp"

namespace calvaria {
namespace {

namespace fs = std::filesystem;
const fs::path kData = CALVARIA_TEST_DATA;

fs::path scratch(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / ("calvaria_mesh_io_" + std::to_string(::getpid()));
  fs::create_directories(folder);
  return folder / name;
}

// A sphere whose coordinates are not exactly representable in float, to see precision rules.
TriMesh testSphere() { return testing::uvSphere(12.345678901, 16, 32, Eigen::Vector3d(101.1, -57.3, 33.3)); }

TEST(MeshIo, ObjAndPlyRoundTripExactly) {
  // OBJ and PLY keep doubles: shortest round-trip text and binary doubles are exact.
  const TriMesh sphere = testSphere();
  for (const char* name : {"sphere.obj", "sphere.ply", "sphere_ascii.ply"}) {
    const fs::path path = scratch(name);
    writeMesh(path, sphere, MeshWriteOptions{std::string(name).find("ascii") != std::string::npos});
    const TriMesh back = readMesh(path);
    EXPECT_EQ(back.V, sphere.V) << name;
    EXPECT_EQ(back.F, sphere.F) << name;
  }
}

TEST(MeshIo, StlRoundTripsToFloatPrecision) {
  // STL stores floats: each coordinate comes back within half a float ulp (< 1e-5 mm at 200 mm).
  const TriMesh sphere = testSphere();
  for (bool ascii : {false, true}) {
    const fs::path path = scratch(ascii ? "sphere_ascii.stl" : "sphere.stl");
    writeMesh(path, sphere, MeshWriteOptions{ascii});
    const TriMesh back = readMesh(path);
    ASSERT_EQ(back.F.rows(), sphere.F.rows());
    ASSERT_EQ(back.V.rows(), sphere.V.rows()) << "welding restores the shared vertices";
    for (Eigen::Index f = 0; f < back.F.rows(); ++f)
      for (int c = 0; c < 3; ++c)
        EXPECT_LT((back.V.row(back.F(f, c)) - sphere.V.row(sphere.F(f, c))).norm(), 1e-5);
    EXPECT_TRUE(meshStatistics(back).watertight);
  }
}

TEST(MeshIo, BinaryStlHeaderNeverStartsWithSolid) {
  const fs::path path = scratch("cube.stl");
  writeMesh(path, testing::cube());
  EXPECT_NE(readFileBytes(path).substr(0, 5), "solid");
}

TEST(MeshIo, EveryEncodingOfTheCubeReadsTheSame) {
  // The corpus holds one cube in six encodings, including a binary STL whose header says "solid",
  // big-endian PLY with an extra colour property, and OBJ quads with negative indices.
  for (const char* name : {"cube_binary_solid_header.stl", "cube_ascii.stl", "cube_be.ply", "cube_le.ply",
                           "cube_ascii.ply", "cube_quads.obj"}) {
    const TriMesh mesh = readMesh(kData / "good" / name);
    const MeshStatistics stats = meshStatistics(mesh);
    EXPECT_EQ(stats.faces, 12u) << name;
    EXPECT_EQ(stats.vertices, 8u) << name;
    EXPECT_TRUE(stats.watertight) << name;
    EXPECT_NEAR(stats.volume, 1000.0, 1e-9) << name;
  }
}

TEST(MeshIo, UnknownExtensionIsRefused) {
  EXPECT_THROW(meshFormatOf("skull.3ds"), FileError);
  EXPECT_EQ(meshFormatOf("SKULL.STL"), MeshFormat::Stl);
}

TEST(MeshIo, MissingFileNamesTheFile) {
  try {
    readMesh("/nonexistent/skull.stl");
    FAIL() << "no error";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/skull.stl: cannot open"), std::string::npos) << e.what();
  }
}

TEST(MeshIo, BundledSkullMeshIsAClosedMillimetreSkull) {
  // The bundled skull was scaled to mm and turned to LPS: about 182 mm front to back (y) and taller
  // than wide, with the face towards -y (anterior).
  const TriMesh skull = readMesh(fs::path(CALVARIA_ASSETS) / "meshes" / "skull.obj");
  const MeshStatistics stats = meshStatistics(skull);
  EXPECT_EQ(stats.faces, 100002u);
  EXPECT_TRUE(stats.watertight);
  EXPECT_NEAR(stats.bounds.size().y(), 181.7, 1.0);
  EXPECT_NEAR(stats.bounds.size().x(), 130.3, 1.0);
  EXPECT_GT(stats.volume, 0.0);
}

TEST(MeshIo, PointCloudsAsScannersWriteThem) {
  // x y z text with a header, comments, commas or spaces and extra columns (normals); a PLY of
  // vertices only; each comes back as points without faces. Meshes read as before.
  const fs::path xyz = scratch("scan.xyz");
  writeFileAtomically(xyz, "x y z nx ny nz\n# scanner LC50\n1.5 2 3 0 0 1\n\n4,5,6.25,0,0,1\n-1e1\t0 0\n");
  const TriMesh cloud = readMeshOrPointCloud(xyz);
  ASSERT_EQ(cloud.V.rows(), 3);
  EXPECT_EQ(cloud.F.rows(), 0);
  EXPECT_EQ(cloud.V.row(1), Eigen::RowVector3d(4.0, 5.0, 6.25));
  EXPECT_EQ(cloud.V(2, 0), -10.0);

  const fs::path ply = scratch("scan.ply");
  writeFileAtomically(ply, "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\nend_header\n1 2 3\n4 5 6\n");
  EXPECT_EQ(readMeshOrPointCloud(ply).V.rows(), 2);
  EXPECT_EQ(readMeshOrPointCloud(ply).F.rows(), 0);
  const fs::path mesh = scratch("sphere_as_cloud_test.ply");
  writeMesh(mesh, testSphere());
  EXPECT_EQ(readMeshOrPointCloud(mesh).F, testSphere().F);

  // Bad clouds: the file and the line named.
  const auto refusal = [&](const std::string& name, const std::string& text) {
    const fs::path path = scratch(name);
    writeFileAtomically(path, text);
    try {
      readMeshOrPointCloud(path);
    } catch (const FileError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(refusal("empty.xyz", "# nothing\n").find("contains no points"), std::string::npos);
  EXPECT_NE(refusal("short.xyz", "1 2 3\n4 5\n").find("line 2: expected 3 numbers, found 2"), std::string::npos);
  EXPECT_NE(refusal("nan.xyz", "1 2 3\nnan 5 6\n").find("line 2 has a non-finite"), std::string::npos);
  EXPECT_NE(refusal("word.xyz", "1 2 3\n4 five 6\n").find("line 2"), std::string::npos);
  EXPECT_NE(refusal("cloud.las", "").find("unknown mesh or point cloud format"), std::string::npos);
}

}  // namespace
}  // namespace calvaria
