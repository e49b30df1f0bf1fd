// PCD: every cloud of pcl_test loads, and its point count equals the number
// of finite points counted here by a decoder written for this test (LZF as
// liblzf defines it, PCD's field-major binary_compressed layout, plain
// ascii), independent of PCL.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <sstream>

#include "engine/io/mesh_io.h"
#include "tests/engine/io/io_test_util.h"
#include "tests/support/test_support.h"

namespace headscan {
namespace {

// liblzf's format: a control byte below 32 starts a literal run of ctrl+1
// bytes; otherwise its top 3 bits are a length (7 means another byte
// follows) and the rest with the next byte an offset back into the output.
std::string lzfDecompress(const unsigned char* in, std::size_t n, std::size_t outSize) {
  std::string out;
  out.reserve(outSize);
  std::size_t i = 0;
  while (i < n) {
    const unsigned ctrl = in[i++];
    if (ctrl < 32) {
      out.append(reinterpret_cast<const char*>(in + i), ctrl + 1);
      i += ctrl + 1;
    } else {
      std::size_t len = ctrl >> 5;
      if (len == 7) len += in[i++];
      const std::size_t back = ((ctrl & 0x1f) << 8) + in[i++] + 1;
      const std::size_t from = out.size() - back;
      for (std::size_t k = 0; k < len + 2; ++k)
        out.push_back(out[from + k]);
    }
  }
  return out;
}

// Finite (x, y, z) points of a PCD whose first three fields are x y z floats.
std::size_t countFinite(const std::filesystem::path& file) {
  const std::string bytes = test::readBytes(file);
  std::istringstream head(bytes);
  std::string line, data;
  std::size_t points = 0, step = 0;
  std::vector<std::size_t> sizes;
  std::size_t offset = 0;
  while (std::getline(head, line)) {
    offset += line.size() + 1;
    std::istringstream w(line);
    std::string key;
    w >> key;
    if (key == "SIZE")
      for (std::size_t s; w >> s;)
        sizes.push_back(s);
    if (key == "POINTS") w >> points;
    if (key == "DATA") {
      w >> data;
      break;
    }
  }
  for (std::size_t s : sizes)
    step += s;  // COUNT is 1 for every field of these files
  std::size_t finite = 0;
  if (data == "ascii") {
    std::istringstream body(bytes.substr(offset));
    while (std::getline(body, line)) {
      double x, y, z;
      if (std::sscanf(line.c_str(), "%lf %lf %lf", &x, &y, &z) == 3 && std::isfinite(x) &&
          std::isfinite(y) && std::isfinite(z))
        ++finite;
    }
    return finite;
  }
  EXPECT_EQ(data, "binary_compressed") << file;
  std::uint32_t sz[2];
  std::memcpy(sz, bytes.data() + offset, 8);
  const std::string raw = lzfDecompress(
      reinterpret_cast<const unsigned char*>(bytes.data() + offset + 8), sz[0], sz[1]);
  EXPECT_EQ(raw.size(), points * step) << file;
  // Field-major: all x, then all y, then all z (4-byte floats).
  for (std::size_t i = 0; i < points; ++i) {
    float v[3];
    for (int k = 0; k < 3; ++k)
      std::memcpy(&v[k], raw.data() + (k * points + i) * 4, 4);
    if (std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2])) ++finite;
  }
  return finite;
}

TEST(PcdTest, EveryTestCloudLoadsWithItsFinitePoints) {
  const auto root = test::dataDir() / "pointclouds" / "pcl_test";
  if (!std::filesystem::exists(root)) FAIL() << "missing " << root;
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    if (entry.path().extension() != ".pcd") continue;
    ++files;
    MeshReadReport report;
    const PointCloud c = readPointCloud(entry.path(), &report);
    EXPECT_EQ(report.format, "pcd");
    const std::size_t expected = countFinite(entry.path());
    EXPECT_GT(expected, 1000u) << entry.path();
    EXPECT_EQ(c.points.size(), expected) << entry.path();
    for (const auto& p : c.points)
      ASSERT_TRUE(p.allFinite());
    // Kinect frames (640 x 480) have pixels without depth: the warning says so.
    const bool dropped = !report.warnings.empty();
    EXPECT_EQ(dropped, c.points.size() < 307200u && c.points.size() > 100000u) << entry.path();
  }
  EXPECT_EQ(files, 10u);
}

TEST(PcdTest, ColourAndNormalsComeThrough) {
  const auto root = test::dataDir() / "pointclouds" / "pcl_test";
  if (!std::filesystem::exists(root)) FAIL() << "missing " << root;
  const PointCloud milk = readPointCloud(root / "milk_color.pcd");
  ASSERT_TRUE(milk.hasColors());
  std::size_t nonBlack = 0;
  for (const auto& c : milk.colors)
    if (c.cast<int>().sum() > 30) ++nonBlack;
  EXPECT_GT(nonBlack, milk.colors.size() / 2);
  const PointCloud plane = readPointCloud(root / "sac_plane_test.pcd");
  ASSERT_TRUE(plane.hasNormals());
  // The file's normals are unit length where PCL could estimate one; 15 of
  // its 3283 rows hold NaN normals (grep -c nan), kept as they are since the
  // points themselves are finite.
  std::size_t unit = 0;
  for (const auto& n : plane.normals)
    if (n.allFinite() && std::abs(n.norm() - 1.0f) < 1e-3f) ++unit;
  EXPECT_EQ(plane.points.size(), 3283u);
  EXPECT_EQ(unit, 3283u - 15u);
}

}  // namespace
}  // namespace headscan
