// headscan select / prepare-print / print on a code-built scene and a
// recorded session with its camera loop, through the built executable.

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "engine/io/mesh_io.h"
#include "engine/io/mesh_stats.h"
#include "engine/session/session.h"
#include "tests/engine/print/loopback_server.h"
#include "tests/engine/selection/test_scenes.h"
#include "tests/support/test_support.h"

namespace headscan {
namespace {

// A session with the scene's camera loop as ground truth (tiny blank frames).
std::filesystem::path writeSession(const std::filesystem::path& dir,
                                   const std::vector<Pose>& poses) {
  SessionManifest m;
  m.device = "test";
  m.intrinsics.width = 64;
  m.intrinsics.height = 48;
  m.intrinsics.cx = 32;
  m.intrinsics.cy = 24;
  SessionWriter w(dir, m);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const int f = w.addFrame(0.1 * i, DepthImage::zeros(m.intrinsics));
    w.addGroundTruthPose(f, poses[i]);
  }
  w.close();
  return dir;
}

struct Fixture {
  std::filesystem::path dir, scene, session;
};

const Fixture& fixture() {
  static const Fixture f = [] {
    Fixture x;
    // One folder per test: ctest runs the tests of this file in parallel processes.
    x.dir = test::scratchDir(std::string("cli_print_") +
                             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    const auto s = test::makeTableScene(test::testBust());
    x.scene = x.dir / "scene.ply";
    writeMesh(x.scene, s.mesh);
    x.session = writeSession(x.dir / "session", s.poses);
    return x;
  }();
  return f;
}

// Quoted for the shell (built by appending: GCC 12 warns falsely on "'" + s + "'").
std::string q(const std::filesystem::path& p) {
  std::string out(1, '\'');
  out.append(p.string());
  out.push_back('\'');
  return out;
}

TEST(CliPrint, SelectPreparePrintChain) {
  const Fixture& f = fixture();
  const auto bust = f.dir / "bust.ply";
  auto r = test::runCli("select " + q(f.scene) + " --session " + q(f.session) +
                        " --mode table --out " + q(bust) + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_GT(j["faces"].get<int>(), 1000);
  EXPECT_TRUE(j["recorded_in_session"].get<bool>());
  const Session s = Session::open(f.session);
  ASSERT_TRUE(s.manifest().stages.contains("select"));
  EXPECT_EQ(s.manifest().stages["select"]["selection"]["mode"], "table");

  // Re-applying the stored selection gives the same mesh.
  const auto again = f.dir / "again.ply";
  r = test::runCli("select " + q(f.scene) + " --session " + q(f.session) + " --reuse --out " +
                   q(again) + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(readMesh(again).faces.size(), readMesh(bust).faces.size());
  // Re-applying is not a new selection: nothing to undo yet. A second
  // selection pushes the first into the history, and undo brings it back.
  r = test::runCli("select " + q(f.scene) + " --session " + q(f.session) + " --undo --out " +
                   q(again));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no earlier selection"), std::string::npos) << r.err;
  r = test::runCli("select " + q(f.scene) + " --session " + q(f.session) + " --out " + q(again));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = test::runCli("select " + q(f.scene) + " --session " + q(f.session) + " --undo --out " +
                   q(again));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(readMesh(again).faces.size(), readMesh(bust).faces.size());

  const auto stl = f.dir / "bust.stl";
  r = test::runCli("prepare-print " + q(bust) +
                   " --printer prusa-mk4 --height 60 --resolution 128 --out " + q(stl) + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto p = nlohmann::json::parse(r.out);
  EXPECT_NEAR(p["size_mm"][2].get<double>(), 60.0, 1.0);
  EXPECT_TRUE(p["watertight"].get<bool>());
  const MeshStats st = computeMeshStats(readMesh(stl));
  EXPECT_TRUE(st.watertight);
  EXPECT_EQ(st.components, 1u);
  EXPECT_NEAR(st.bounds.size().z(), 60.0, 1.0);  // millimetres in the file

  // Default fit into the paper's printer with its margin; text output names the size.
  r = test::runCli("prepare-print " + q(bust) +
                   " --printer dimension-1200es --resolution 96 --out " + q(f.dir / "fit.stl"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find(" mm"), std::string::npos);
  const AxisBox fb = readMesh(f.dir / "fit.stl").bounds();
  EXPECT_LE(fb.size().x(), 254.0 - 20 + 1);
  EXPECT_LE(fb.size().z(), 305.0 - 10 + 1);

  // Life size does not fit an Ender-3's 250 mm height for this 0.45 m bust: refused.
  r = test::runCli("prepare-print " + q(bust) + " --printer creality-ender-3 --life-size --out " +
                   q(f.dir / "big.stl"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("does not fit"), std::string::npos) << r.err;

  // Upload to a loopback OctoPrint; the key comes from the environment and never shows.
  const std::string key = "cli-secret-key-987654321";
  std::string gotKey, gotName;
  test::LoopbackHttpServer server([&](const test::HttpRequest& req) {
    gotKey = req.headers.count("x-api-key") ? req.headers.at("x-api-key") : "";
    gotName = req.parts.count("file") ? req.parts.at("file").filename : "";
    if (gotKey != key) return test::HttpResponse{403, R"({"error":"Invalid API key"})"};
    return test::HttpResponse{201, R"({"done":true,"files":{"local":{"path":"bust.stl"}}})"};
  });
  const std::string to = " --to octoprint://127.0.0.1:" + std::to_string(server.port());
  r = test::runCli("print " + q(stl) + to + " --settings " + q(f.dir / "none.json"));
  EXPECT_EQ(r.exit_code, 1);  // no key anywhere
  EXPECT_NE(r.err.find("HEADSCAN_OCTOPRINT_API_KEY"), std::string::npos) << r.err;
  ::setenv("HEADSCAN_OCTOPRINT_API_KEY", key.c_str(), 1);
  r = test::runCli("print " + q(stl) + to + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(gotKey, key);
  EXPECT_EQ(gotName, "bust.stl");
  EXPECT_EQ(nlohmann::json::parse(r.out)["status"], 201);
  EXPECT_EQ(r.out.find(key), std::string::npos);
  EXPECT_EQ(r.err.find(key), std::string::npos);
  ::setenv("HEADSCAN_OCTOPRINT_API_KEY", "wrong-key-555", 1);
  r = test::runCli("print " + q(stl) + to);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("API key was refused"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("wrong-key-555"), std::string::npos) << r.err;
  ::unsetenv("HEADSCAN_OCTOPRINT_API_KEY");
}

TEST(CliPrint, BadArgumentsAreClear) {
  const Fixture& f = fixture();
  auto r = test::runCli("select " + q(f.scene) + " --session " + q(f.session) +
                        " --mode standing --out " + q(f.dir / "x.ply"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("standing"), std::string::npos);
  r = test::runCli("prepare-print " + q(f.scene) + " --printer no-such-printer --out " +
                   q(f.dir / "x.stl"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("known:"), std::string::npos) << r.err;
  r = test::runCli("print " + q(f.scene) + " --to ftp://somewhere");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--to"), std::string::npos);
}

}  // namespace
}  // namespace headscan

namespace headscan {
namespace {

TEST(CliPrint, PreparePrintWrites3mfWhenAsked) {
  const Fixture& f = fixture();
  const auto bust = f.dir / "bust.ply";
  auto r = test::runCli("select " + q(f.scene) + " --session " + q(f.session) +
                        " --mode table -q --out " + q(bust));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto out = f.dir / "bust.3mf";
  r = test::runCli("prepare-print " + q(bust) +
                   " --printer prusa-mk4 --height 40 --resolution 96 -q --json --out " + q(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(out, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  EXPECT_EQ(std::string(magic, 4), std::string("PK\x03\x04", 4));  // a ZIP (OPC package)
  FILE* p = ::popen(("prusa-slicer --info " + q(out) + " 2>&1").c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string info;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p))
    info += buf;
  ::pclose(p);
  EXPECT_NE(info.find("manifold = yes"), std::string::npos) << info;
  EXPECT_NE(info.find("number_of_parts =  1"), std::string::npos) << info;
}

}  // namespace
}  // namespace headscan
