#include "engine/core/mesh.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

namespace headscan {
namespace {

TriangleMesh unitTetrahedron() {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return m;
}

TEST(TriangleMesh, BoundsAndDiagonal) {
  const auto m = unitTetrahedron();
  const auto b = m.bounds();
  EXPECT_EQ(b.min, Vec3d(0, 0, 0));
  EXPECT_EQ(b.max, Vec3d(1, 1, 1));
  EXPECT_NEAR(b.diagonal(), std::sqrt(3.0), 1e-12);
  EXPECT_TRUE(TriangleMesh{}.bounds().empty());
}

TEST(TriangleMesh, VertexNormalsPointOutwards) {
  auto m = unitTetrahedron();
  m.computeVertexNormals();
  ASSERT_TRUE(m.hasNormals());
  // Vertex 0 is the corner at the origin: its normal points to (-1,-1,-1).
  EXPECT_LT(m.normals[0].x(), 0);
  EXPECT_LT(m.normals[0].y(), 0);
  EXPECT_LT(m.normals[0].z(), 0);
  EXPECT_NEAR(m.normals[0].norm(), 1.0f, 1e-6);
}

TEST(TriangleMesh, AppendReindexesFaces) {
  auto a = unitTetrahedron();
  const auto b = unitTetrahedron();
  a.append(b);
  EXPECT_EQ(a.vertices.size(), 8u);
  EXPECT_EQ(a.faces.size(), 8u);
  EXPECT_EQ(a.faces[4], Vec3i(4, 6, 5));
  TriangleMesh empty;
  empty.append(b);
  EXPECT_EQ(empty.faces.size(), 4u);
}

TEST(TriangleMesh, TransformRotatesNormals) {
  auto m = unitTetrahedron();
  m.computeVertexNormals();
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Vec3f n1 = m.normals[1];
  m.transform(R, Eigen::Vector3d(0, 0, 2));
  EXPECT_NEAR(m.vertices[1].y(), 1.0f, 1e-6);
  EXPECT_NEAR(m.vertices[1].z(), 2.0f, 1e-6);
  EXPECT_NEAR((m.normals[1] - (R.cast<float>() * n1)).norm(), 0.0f, 1e-6);
}

}  // namespace
}  // namespace headscan
