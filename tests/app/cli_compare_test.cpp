// `headscan compare`: the JSON the bench and scripts read, alignment through
// the command line, the report files, and bad input refused with one line.

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/io/mesh_io.h"
#include "tests/support/test_support.h"

namespace headscan {
namespace {

std::string quoted(const std::filesystem::path& p) {
  std::ostringstream s;
  s << '\'' << p.string() << '\'';
  return s.str();
}

std::string command(const std::filesystem::path& a, const std::filesystem::path& b,
                    const std::string& options) {
  std::ostringstream s;
  s << "compare " << quoted(a) << ' ' << quoted(b) << ' ' << options;
  return s.str();
}

// An octahedron subdivided `levels` times onto a sphere (closed, outward).
TriangleMesh sphere(int levels, double radius) {
  TriangleMesh m;
  std::vector<Vec3d> v = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  std::vector<Vec3i> f = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                          {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto at = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      if (auto it = mid.find(key); it != mid.end()) return it->second;
      v.push_back((v[a] + v[b]).normalized());
      return mid[key] = static_cast<int>(v.size()) - 1;
    };
    std::vector<Vec3i> next;
    for (const Vec3i& t : f) {
      const int ab = at(t[0], t[1]), bc = at(t[1], t[2]), ca = at(t[2], t[0]);
      next.insert(next.end(), {{t[0], ab, ca}, {t[1], bc, ab}, {t[2], ca, bc}, {ab, bc, ca}});
    }
    f = std::move(next);
  }
  for (const Vec3d& p : v)
    m.vertices.push_back((radius * p).cast<float>());
  m.faces = f;
  return m;
}

TEST(CliCompare, JsonHasBothDirectionsHausdorffAndTheDiagonal) {
  const auto dir = test::scratchDir("cli_compare_json");
  const TriangleMesh a = sphere(5, 0.100);
  writeMesh(dir / "a.ply", a);
  writeMesh(dir / "b.ply", sphere(5, 0.102));
  const auto r = test::runCli(command(dir / "a.ply", dir / "b.ply", "--units m --json -q"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("units").get<std::string>(), "m");
  for (const char* side : {"a_to_b", "b_to_a"}) {
    const auto& s = j.at(side);
    EXPECT_NEAR(s.at("mean").get<double>(), 0.002, 0.002 * 2e-3) << side;
    EXPECT_NEAR(s.at("rms").get<double>(), 0.002, 0.002 * 2e-3) << side;
    EXPECT_LE(s.at("min").get<double>(), s.at("mean").get<double>());
    EXPECT_GE(s.at("max").get<double>(), s.at("rms").get<double>());
    EXPECT_EQ(s.at("samples").get<std::size_t>(), a.vertices.size());
    EXPECT_NEAR(s.at("mm").at("mean").get<double>(), 2.0, 2.0 * 2e-3);
  }
  EXPECT_NEAR(j.at("hausdorff").get<double>(), 0.002, 0.002 * 2e-3);
  EXPECT_NEAR(j.at("bbox_diagonal").get<double>(), 0.2 * std::sqrt(3.0), 1e-3);
  EXPECT_TRUE(j.at("alignment").is_null());
}

TEST(CliCompare, OneWayFaceSamplingHonoursTheSampleCount) {
  const auto dir = test::scratchDir("cli_compare_oneway");
  writeMesh(dir / "a.ply", sphere(3, 1.0));
  writeMesh(dir / "b.ply", sphere(3, 1.5));
  const auto r = test::runCli(
      command(dir / "a.ply", dir / "b.ply", "--sampling face --samples 5000 --one-way --json -q"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("a_to_b").at("samples").get<std::size_t>(), 5000u);
  EXPECT_TRUE(j.at("b_to_a").is_null());
}

TEST(CliCompare, ScaleAlignsMetresOntoAMillimetreScan) {
  const auto nefertiti = test::dataDir() / "heads" / "nefertiti-nefertitihack-lowres.obj";
  TriangleMesh a = readMesh(nefertiti);
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.17, Eigen::Vector3d::UnitY()).toRotationMatrix();
  a.transform(r, Eigen::Vector3d(20.0, -30.0, 10.0));
  a.scale(0.001);  // the same head, in metres
  const auto dir = test::scratchDir("cli_compare_scale");
  writeMesh(dir / "a_m.ply", a);
  const auto res =
      test::runCli(command(dir / "a_m.ply", nefertiti, "--scale --units mm --json -q"));
  ASSERT_EQ(res.exit_code, 0) << res.err;
  const auto j = nlohmann::json::parse(res.out);
  const auto& al = j.at("alignment");
  EXPECT_NEAR(al.at("scale").get<double>(), 1000.0, 0.1);
  EXPECT_NEAR(al.at("rotation_deg").get<double>(), 0.17 * 180.0 / M_PI, 0.1);
  EXPECT_TRUE(al.at("converged").get<bool>());
  EXPECT_LT(j.at("a_to_b").at("max").get<double>(), 0.05);  // mm, after alignment
  EXPECT_LT(j.at("b_to_a").at("max").get<double>(), 0.05);
}

TEST(CliCompare, ReportWritesStatsHistogramColouredPlyAndHtml) {
  const auto dir = test::scratchDir("cli_compare_report");
  writeMesh(dir / "a.ply", sphere(4, 0.100));
  writeMesh(dir / "b.ply", sphere(4, 0.101));
  const auto out = dir / "report";
  const auto r = test::runCli(
      command(dir / "a.ply", dir / "b.ply", "--units m --report " + quoted(out) + " -q"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto stats = nlohmann::json::parse(std::ifstream(out / "stats.json"));
  // Level 4: faces tilt by a few degrees round each vertex, so d cos(tilt) is 0.3% short of 1 mm.
  EXPECT_NEAR(stats.at("a_to_b").at("mm").at("mean").get<double>(), 1.0, 5e-3);
  std::ifstream csv(out / "histogram.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "direction,bin_low_mm,bin_high_mm,count,fraction");
  const TriangleMesh coloured = readMesh(out / "a_distance.ply");
  ASSERT_TRUE(coloured.hasQuality());
  ASSERT_TRUE(coloured.hasColors());
  for (float q : coloured.quality)
    EXPECT_NEAR(q, 1.0, 0.01);  // mm
  std::stringstream html;
  html << std::ifstream(out / "report.html").rdbuf();
  EXPECT_NE(html.str().find("A &rarr; B"), std::string::npos);
  EXPECT_NE(html.str().find("B &rarr; A"), std::string::npos);
  const char* display = std::getenv("DISPLAY");
  if (display && *display) {
    for (const char* view : {"front", "left", "right", "back"}) {
      const auto png = out / (std::string("view_") + view + ".png");
      ASSERT_TRUE(std::filesystem::exists(png)) << png;
      EXPECT_GT(std::filesystem::file_size(png), 10000u);
      EXPECT_NE(html.str().find(png.filename().string()), std::string::npos);
    }
  } else {
    EXPECT_NE(html.str().find("xvfb-run"), std::string::npos);  // says why there are no views
  }
}

TEST(CliCompare, BadInputIsOneClearLine) {
  const auto dir = test::scratchDir("cli_compare_bad");
  writeMesh(dir / "a.ply", sphere(2, 1.0));
  auto r = test::runCli(command(dir / "missing.ply", dir / "a.ply", "-q"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("missing.ply"), std::string::npos) << r.err;
  r = test::runCli(command(dir / "a.ply", dir / "a.ply", "--sampling random -q"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--sampling"), std::string::npos) << r.err;
  r = test::runCli(command(dir / "a.ply", dir / "a.ply", "--units inch -q"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("inch"), std::string::npos) << r.err;
  std::ofstream(dir / "pairs.txt") << "0 0 0 0 0 0\n1 2 3\n";
  r = test::runCli(
      command(dir / "a.ply", dir / "a.ply", "--pairs " + quoted(dir / "pairs.txt") + " -q"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("line 2"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace headscan
