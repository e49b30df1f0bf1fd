// Printer profiles and the scale modes.

#include <gtest/gtest.h>

#include <fstream>

#include "engine/core/error.h"
#include "engine/print/printer_profile.h"
#include "tests/support/test_support.h"

namespace headscan {
namespace {

TEST(PrinterProfiles, BundledProfilesLoadWithRealVolumes) {
  const auto all = listPrinterProfiles();
  ASSERT_GE(all.size(), 6u);
  const PrinterProfile d = findPrinterProfile("dimension-1200es");
  EXPECT_EQ(d.build_volume_mm, Eigen::Vector3d(254, 254, 305));  // the paper's printer
  const PrinterProfile mk4 = findPrinterProfile("prusa-mk4");
  EXPECT_EQ(mk4.build_volume_mm, Eigen::Vector3d(250, 210, 220));
  for (const auto& p : all) {
    EXPECT_GT(p.nozzle_diameter_mm, 0);
    EXPECT_LE(p.default_layer_height_mm, p.max_layer_height_mm);
    EXPECT_EQ(PrinterProfile::fromJson(p.toJson(), "round trip").build_volume_mm,
              p.build_volume_mm);
  }
  try {
    findPrinterProfile("makerbot-9000");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("prusa-mk4"), std::string::npos);  // lists the known ids
  }
}

TEST(PrinterProfiles, BadFilesNameTheField) {
  const auto dir = test::scratchDir("bad_profiles");
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return dir / name;
  };
  auto expectField = [](const std::filesystem::path& f, const std::string& field) {
    try {
      loadPrinterProfile(f);
      FAIL() << f;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(f.string()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  expectField(write("a.json", "{"), "JSON");
  expectField(
      write("b.json", R"({"id":"x","name":"X","build_volume_mm":[0,1,1],"nozzle_diameter_mm":0.4,
    "layer_height_mm":{"min":0.1,"max":0.3,"default":0.2}})"),
      "build_volume_mm");
  expectField(
      write("c.json",
            R"({"id":"x","name":"X","build_volume_mm":[100,100,100],"nozzle_diameter_mm":0.4,
    "layer_height_mm":{"min":0.1,"max":0.3,"default":0.5}})"),
      "layer_height_mm");
  expectField(
      write("d.json",
            R"({"id":"x","name":"X","build_volume_mm":[100,100,100],"nozzle_diameter_mm":0.4,
    "layer_height_mm":{"min":0.1,"max":0.3,"default":0.2},"slicer":{"prusa-slicer":{"--evil; rm":"1"}}})"),
      "slicer option");
  expectField(dir / "none.json", "no such");
}

TEST(Scaling, FitUsesTheBuildVolumeWithMargin) {
  const PrinterProfile p = findPrinterProfile("dimension-1200es");
  const Eigen::Vector3d bust(0.40, 0.25, 0.45);  // m
  const ScaleDecision d = chooseScale(bust, p, {});
  EXPECT_TRUE(d.fits);
  // Limited by x: (254 - 20) / 400 mm; z would allow (305 - 10) / 450.
  EXPECT_NEAR(d.factor, 234.0 / 400.0, 1e-9);
  EXPECT_LE(d.size_mm.x(), 254 - 20 + 1e-9);
  // A long model turns 90 degrees if that fits it larger.
  const PrinterProfile mk4 = findPrinterProfile("prusa-mk4");
  const ScaleDecision t = chooseScale({0.10, 0.30, 0.10}, mk4, {});
  EXPECT_TRUE(t.rotate_90);
  EXPECT_NEAR(t.size_mm.x(), 230.0, 1e-6);
}

TEST(Scaling, HeightLifeSizeAndPaperRule) {
  const PrinterProfile p = findPrinterProfile("dimension-1200es");
  ScaleParams h;
  h.mode = ScaleMode::Height;
  h.height_mm = 150;
  const ScaleDecision a = chooseScale({0.4, 0.25, 0.45}, p, h);
  EXPECT_NEAR(a.size_mm.z(), 150, 1e-9);
  EXPECT_TRUE(a.fits);
  ScaleParams life;
  life.mode = ScaleMode::LifeSize;
  const ScaleDecision b = chooseScale({0.4, 0.25, 0.45}, p, life);
  EXPECT_DOUBLE_EQ(b.factor, 1.0);
  EXPECT_FALSE(b.fits);  // a life-size bust is larger than 254 mm
  ScaleParams paper;
  paper.mode = ScaleMode::Paper;
  paper.loop_extent_m = 2.0;  // the robot's 1 m radius loop
  const ScaleDecision c = chooseScale({0.4, 0.25, 0.45}, p, paper);
  EXPECT_NEAR(c.factor, 0.254 / 2.0, 1e-12);  // sf = l_vol / d_loop
  EXPECT_THROW(chooseScale({0.4, 0.25, 0.45}, p, ScaleParams{ScaleMode::Paper, 10, 0, 0}),
               InputError);
  EXPECT_THROW(chooseScale({0.4, 0.25, 0.45}, p, ScaleParams{ScaleMode::Height, 10, -5, 0}),
               InputError);
  EXPECT_THROW(chooseScale({0.0, 0.25, 0.45}, p, {}), InputError);
  EXPECT_NEAR(loopExtent({{1, 0, 1}, {-1, 0, 1}, {0, 0.9, 1}, {0, -0.9, 1}}), 2.0, 1e-12);
}

}  // namespace
}  // namespace headscan
