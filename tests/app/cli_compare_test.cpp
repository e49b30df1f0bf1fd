// `headscan compare`: the JSON the bench and scripts read, alignment through
// the command line, the report files, and bad input refused with one line.

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/io/mesh_io.h"
#include "engine/meshing/primitives.h"
#include "tests/support/test_support.h"

namespace headscan {
namespace {

using test::quoted;

std::string command(const std::filesystem::path& a, const std::filesystem::path& b,
                    const std::string& options) {
  std::ostringstream s;
  s << "compare " << quoted(a) << ' ' << quoted(b) << ' ' << options;
  return s.str();
}

TriangleMesh sphere(int levels, double radius) {
  return icosphere(levels, radius);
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

TEST(CliCompare, ExactMaxFindsTheChordsSagThatVertexSamplesMiss) {
  // A coarse sphere's vertices lie on the fine one, so vertex samples see no
  // distance; the farthest points are where its faces sag inside, by
  // r - (the distance of the face's plane from the centre).
  const auto dir = test::scratchDir("cli_compare_exact");
  const TriangleMesh a = sphere(1, 0.1);
  writeMesh(dir / "a.ply", a);
  writeMesh(dir / "b.ply", sphere(6, 0.1));
  double sag = 0;
  for (const Vec3i& f : a.faces) {
    const Eigen::Vector3d p0 = a.vertices[f[0]].cast<double>(),
                          p1 = a.vertices[f[1]].cast<double>(),
                          p2 = a.vertices[f[2]].cast<double>();
    const Eigen::Vector3d n = (p1 - p0).cross(p2 - p0).normalized();
    sag = std::max(sag, 0.1 - std::fabs(n.dot(p0)));
  }
  const auto r =
      test::runCli(command(dir / "a.ply", dir / "b.ply", "--exact-max --units m --json -q"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto& e = j.at("exact_max");
  // The fine sphere's own chords lie within 0.01 mm of the true one.
  EXPECT_NEAR(e.at("a_to_b").get<double>(), sag, 2e-5);
  EXPECT_LT(j.at("a_to_b").at("max").get<double>(), 0.1 * sag);
  EXPECT_GE(e.at("hausdorff").get<double>(), e.at("b_to_a").get<double>());
  EXPECT_NEAR(e.at("mm").at("hausdorff").get<double>(), 1000 * e.at("hausdorff").get<double>(),
              1e-9);
  const auto text = test::runCli(
      command(dir / "a.ply", dir / "b.ply", "--exact-max --report " + quoted(dir / "report")));
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("exact max: A->B"), std::string::npos) << text.out;
  // The report's stats.json carries the same figures, and its page says so.
  std::ifstream stats(dir / "report" / "stats.json");
  const auto s = nlohmann::json::parse(stats);
  EXPECT_DOUBLE_EQ(s.at("exact_max").at("hausdorff").get<double>(),
                   e.at("hausdorff").get<double>());
  std::ifstream page(dir / "report" / "report.html");
  const std::string html((std::istreambuf_iterator<char>(page)), std::istreambuf_iterator<char>());
  EXPECT_NE(html.find("Over every point"), std::string::npos);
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

// What the dynamic loader maps for the `headscan` executable, without running
// it (LD_TRACE_LOADED_OBJECTS is what ldd sets).
std::string loadedLibraries() {
  return test::runShell("LD_TRACE_LOADED_OBJECTS=1 " + quoted(test::cliPath())).out;
}

// Start-up is a fifth of a 1M-sample compare when every verb's libraries are
// loaded (app/CMakeLists.txt): the headscan front must stay free of them.
TEST(CliCompare, TheFrontLoadsNeitherPclNorVtk) {
  const std::string libs = loadedLibraries();
  ASSERT_NE(libs.find("libembree3"), std::string::npos) << libs;  // the trace did run
  EXPECT_EQ(libs.find("libpcl"), std::string::npos) << libs;
  EXPECT_EQ(libs.find("libvtk"), std::string::npos) << libs;
  EXPECT_EQ(libs.find("libOpenNI"), std::string::npos) << libs;
  EXPECT_LT(std::count(libs.begin(), libs.end(), '\n'), 20) << libs;
}

TEST(CliCompare, TheFrontHandsOtherVerbsToTheFullProgram) {
  auto r = test::runCli("--help");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (const char* verb : {"compare", "mesh-info", "make-head", "select"})
    EXPECT_NE(r.out.find(verb), std::string::npos) << verb << " missing from\n" << r.out;
  const auto dir = test::scratchDir("cli_compare_front");
  writeMesh(dir / "a.ply", sphere(2, 1.0));
  r = test::runCli("mesh-info " + quoted(dir / "a.ply") + " --json -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("162"), std::string::npos) << r.out;  // 162 vertices at level 2
  r = test::runCli("no-such-verb");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_FALSE(r.err.empty());
  r = test::runCli("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("headscan"), std::string::npos) << r.out;
}

TEST(CliCompare, AMissingViewModuleIsAClearError) {
  const auto dir = test::scratchDir("cli_compare_module");
  writeMesh(dir / "a.ply", sphere(2, 1.0));
  // DISPLAY is set so that views are asked for; the module named is not
  // there, so nothing ever connects to that display.
  const std::filesystem::path missing = dir / "nowhere" / "headscan_report_views.so";
  const std::string line =
      "env DISPLAY=:999 HEADSCAN_REPORT_MODULE=" + quoted(missing) + " " + quoted(test::cliPath()) +
      " " + command(dir / "a.ply", dir / "a.ply", "--report " + quoted(dir / "rep3") + " -q");
  const test::CommandResult result = test::runShell(line);
  const std::string& out = result.out;
  EXPECT_EQ(result.exit_code, 1) << out;
  EXPECT_NE(out.find("headscan_report_views.so"), std::string::npos) << out;
  EXPECT_NE(out.find("HEADSCAN_REPORT_MODULE"), std::string::npos) << out;
  EXPECT_TRUE(std::filesystem::exists(dir / "rep3" / "stats.json"));  // written before the views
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
