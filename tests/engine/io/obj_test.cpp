// OBJ: the forms real files use, checked against hand-counted triangles, and
// the real OBJ heads checked against assimp (an independent reader).

#include <gtest/gtest.h>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include "engine/io/mesh_io.h"
#include "engine/io/mesh_stats.h"
#include "tests/engine/io/io_test_util.h"
#include "tests/support/test_support.h"

namespace headscan {
namespace {

TEST(ObjTest, CommentsMaterialsCornerFormsPolygonsNegativeIndices) {
  const auto dir = test::scratchDir("obj_forms");
  const std::string text =
      "# a comment\nmtllib cube.mtl\no cube\ng side\n"
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
      "vt 0 0\nvt 1 0\nvn 0 0 1\n"
      "usemtl red\ns off\n"
      "f 1/1/1 2/2/1 3/1/1 4/2/1\n"  // a quad with v/vt/vn: 2 triangles
      "v 0 0 1\nv 1 0 1\nv 1 1 1\n"
      "f -3//1 -2//1 -1//1\n"  // negative indices, v//vn: vertices 4 5 6
      "v 0.5 0.5 2\nv 0.5 -0.5 2\n\n"
      "f 5/1 6/2 7/1 8 9\r\n"  // pentagon, v/vt and plain, CRLF: 3 triangles
      "l 1 2\np 3\n";
  test::writeBytes(dir / "forms.obj", text);
  MeshReadReport report;
  const TriangleMesh m = readMesh(dir / "forms.obj", &report);
  EXPECT_EQ(report.format, "obj");
  ASSERT_EQ(m.vertices.size(), 9u);
  ASSERT_EQ(m.faces.size(), 6u);
  EXPECT_EQ(m.faces[0], Vec3i(0, 1, 2));
  EXPECT_EQ(m.faces[1], Vec3i(0, 2, 3));
  EXPECT_EQ(m.faces[2], Vec3i(4, 5, 6));
  EXPECT_EQ(m.faces[3], Vec3i(4, 5, 6));
  EXPECT_EQ(m.faces[5], Vec3i(4, 7, 8));
  EXPECT_EQ(m.vertices[7], Vec3f(0.5f, 0.5f, 2.0f));
}

TEST(ObjTest, RoundTripExact) {
  const auto dir = test::scratchDir("obj_roundtrip");
  TriangleMesh m = test::unitCube();
  for (std::size_t i = 0; i < m.vertices.size(); ++i)
    m.vertices[i] = m.vertices[i] * 0.123456789f + Vec3f::Constant(1e-7f * static_cast<float>(i));
  writeMesh(dir / "c.obj", m);
  const TriangleMesh r = readMesh(dir / "c.obj");
  EXPECT_EQ(r.vertices, m.vertices);
  EXPECT_EQ(r.faces, m.faces);
  for (std::size_t i = 0; i < m.vertices.size(); ++i)
    m.colors.emplace_back(static_cast<std::uint8_t>(i * 36), 0, 255);
  writeMesh(dir / "colored.obj", m);
  EXPECT_EQ(readMesh(dir / "colored.obj").colors, m.colors);
}

TEST(ObjTest, RealHeadsAgreeWithAssimp) {
  for (const char* name :
       {"max-planck.obj", "nefertiti-nefertitihack-lowres.obj", "demosthenes-low-res.obj"}) {
    const auto path = test::dataDir() / "heads" / name;
    if (!std::filesystem::exists(path)) continue;
    const MeshStats s = computeMeshStats(readMesh(path));
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(path.string(), aiProcess_Triangulate);
    ASSERT_NE(scene, nullptr) << importer.GetErrorString();
    std::size_t faces = 0;
    double area = 0;
    for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
      const aiMesh* mesh = scene->mMeshes[i];
      faces += mesh->mNumFaces;
      for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
        const aiFace& face = mesh->mFaces[f];
        const aiVector3D a = mesh->mVertices[face.mIndices[0]];
        const aiVector3D e1 = mesh->mVertices[face.mIndices[1]] - a;
        const aiVector3D e2 = mesh->mVertices[face.mIndices[2]] - a;
        area += 0.5 * static_cast<double>((e1 ^ e2).Length());
      }
    }
    EXPECT_EQ(s.faces, faces) << name;
    EXPECT_NEAR(s.area, area, 1e-5 * area) << name;
  }
}

}  // namespace
}  // namespace headscan
