// The printable bust: one closed, manifold, outward shell from an open,
// holed, cluttered selection; checked by our own mesh statistics, by admesh
// and by PrusaSlicer's --info, then sliced.

#include "engine/print/printable.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

#include "engine/core/error.h"
#include "engine/io/mesh_io.h"
#include "engine/io/mesh_stats.h"
#include "engine/print/printer_profile.h"
#include "engine/print/slicer.h"
#include "engine/selection/selection.h"
#include "engine/subject/procedural_bust.h"
#include "tests/engine/selection/test_scenes.h"
#include "tests/support/test_support.h"

namespace headscan {
namespace {

std::string run(const std::string& cmd) {
  std::string out;
  FILE* p = ::popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return out;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p))
    out += buf;
  ::pclose(p);
  return out;
}

// The selected bust of the code-built table scene: open at the bottom (the
// table cut it off), z up, in metres.
const TriangleMesh& selectedBust() {
  static const TriangleMesh m = [] {
    const auto s = test::makeTableScene(test::testBust());
    const Selection sel = selectOnMesh(s.mesh, s.poses, SelectionMode::Table);
    return cropMesh(s.mesh, sel, {}, true);
  }();
  return m;
}

// Checks the contract and returns the stats.
MeshStats expectPrintable(const TriangleMesh& m) {
  const MeshStats st = computeMeshStats(m);
  EXPECT_TRUE(st.watertight);
  EXPECT_EQ(st.components, 1u);
  EXPECT_EQ(st.boundary_edges, 0u);
  EXPECT_EQ(st.non_manifold_edges, 0u);
  EXPECT_EQ(st.non_manifold_vertices, 0u);
  EXPECT_EQ(st.degenerate_faces, 0u);
  EXPECT_GT(st.volume, 0.0);  // outward
  return st;
}

void expectAdmeshAndSlicerAccept(const std::filesystem::path& stl, const PrinterProfile& printer) {
  const std::string ad = run("admesh '" + stl.string() + "'");
  EXPECT_NE(ad.find("Total disconnected facets        :     0"), std::string::npos) << ad;
  EXPECT_NE(ad.find("Number of parts       :     1"), std::string::npos) << ad;
  const SlicerMeshInfo info = slicerMeshInfo(stl);
  EXPECT_TRUE(info.manifold);
  EXPECT_EQ(info.open_edges, 0);
  EXPECT_EQ(info.parts, 1);
  for (int a = 0; a < 3; ++a)
    EXPECT_LE(info.size_mm[a], printer.build_volume_mm[a]);
}

TEST(Printable, SelectedBustBecomesOneClosedShellWithAFlatBase) {
  const TriangleMesh& in = selectedBust();
  ASSERT_GT(computeMeshStats(in).boundary_edges, 0u);  // open where the table was
  PrintableParams p;
  p.resolution = 160;
  PrintableReport rep;
  const TriangleMesh out = makePrintable(in, p, &rep);
  const MeshStats st = expectPrintable(out);
  // Placed on the bed: base at z = 0, centred.
  EXPECT_NEAR(st.bounds.min.z(), 0.0, 1e-6);
  EXPECT_NEAR(st.bounds.center().x(), 0.0, 1e-6);
  // The height is the input's above the cut.
  EXPECT_NEAR(st.bounds.size().z(), in.bounds().max.z() - (in.bounds().min.z() + p.base_cut),
              1.5 * rep.voxel);
  // The base is flat: many vertices lie exactly on z = 0.
  std::size_t onBase = 0;
  for (const auto& v : out.vertices)
    onBase += std::abs(v.z()) < 1e-6;
  EXPECT_GT(onBase, 100u);
  // The volume matches the closed procedural bust's above the same cut
  // (within the voxel's error on the surface).
  // Reference: Monte Carlo on the bust's signed distance above the same cut
  // (the selection put the table, and so the bust's base, at z = 0).
  const double cut = in.bounds().min.z() + p.base_cut;
  const AxisBox bb = bustBounds(test::testBustParams());
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ux(bb.min.x(), bb.max.x()), uy(bb.min.y(), bb.max.y()),
      uz(cut, bb.max.z());
  const int n = 200000;
  int insideCount = 0;
  for (int i = 0; i < n; ++i)
    insideCount += bustSignedDistance(test::testBustParams(), {ux(rng), uy(rng), uz(rng)}) < 0;
  const double ref = double(insideCount) / n * (bb.max.x() - bb.min.x()) *
                     (bb.max.y() - bb.min.y()) * (bb.max.z() - cut);
  EXPECT_NEAR(st.volume, ref, 0.03 * ref);
}

TEST(Printable, HolesAndIslandsAreRepaired) {
  // A sphere with punched holes, a stray sheet inside it and a floating chip.
  TriangleMesh m;
  const int rings = 80;
  const double R = 0.05;
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j < 2 * rings; ++j) {
      const double th = M_PI * i / rings, ph = M_PI * j / rings;
      m.vertices.emplace_back(R * std::sin(th) * std::cos(ph), R * std::sin(th) * std::sin(ph),
                              R + R * std::cos(th));
    }
  std::mt19937 rng(5);
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < 2 * rings; ++j) {
      if (i > 10 && i < rings - 10 && (rng() % 40) == 0) continue;  // holes (2.5% of the faces)
      const int a = i * 2 * rings + j, b = i * 2 * rings + (j + 1) % (2 * rings);
      m.faces.emplace_back(a, a + 2 * rings, b);
      m.faces.emplace_back(b, a + 2 * rings, b + 2 * rings);
    }
  m.append(test::gridQuad({-0.02, -0.02, 0.05}, {0.04, 0, 0}, {0, 0.04, 0}, 0.005));  // inner sheet
  m.append(test::gridBox({0.08, 0.08, 0.02}, {0.085, 0.085, 0.025}, 0.002));          // island
  PrintableParams p;
  p.resolution = 96;
  p.base_cut = 0.01;
  PrintableReport rep;
  const TriangleMesh out = makePrintable(m, p, &rep);
  expectPrintable(out);
  EXPECT_GT(rep.island_samples, 0u);
  // Every output vertex is within about a voxel of the true sphere (or the cut).
  for (const auto& v : out.vertices) {
    const Eigen::Vector3d q = v.cast<double>() - rep.offset;
    const double ds = std::abs((q - Eigen::Vector3d(0, 0, R)).norm() - R);
    const double dc = std::abs(q.z() - rep.cut_z);
    ASSERT_LT(std::min(ds, dc), 1.5 * rep.voxel) << q.transpose();
  }
}

TEST(Printable, HollowShellKeepsTheWallAndDrains) {
  const TriangleMesh& in = selectedBust();
  PrintableParams solid;
  solid.resolution = 160;
  const double vSolid = computeMeshStats(makePrintable(in, solid)).volume;
  PrintableParams hollow = solid;
  hollow.wall_thickness = 0.01;
  hollow.drain_hole_diameter = 0.012;
  PrintableReport rep;
  const TriangleMesh out = makePrintable(in, hollow, &rep);
  const MeshStats st = expectPrintable(out);  // one shell: the cavity opens through the drain
  EXPECT_TRUE(rep.hollowed);
  EXPECT_LT(st.volume, 0.75 * vSolid);
  EXPECT_GT(st.volume, 0.15 * vSolid);
  // The drain: the base has a rim round the hole (and the shell being one
  // piece above says the cavity opens through it).
  std::size_t rim = 0;
  for (const auto& v : out.vertices) {
    const double r = std::hypot(v.x() - rep.drain_hole_x, v.y() - rep.drain_hole_y);
    if (v.z() < rep.voxel && std::abs(r - 0.006) < 1.5 * rep.voxel) ++rim;
  }
  EXPECT_GT(rim, 8u);
  EXPECT_THROW(
      [&] {
        PrintableParams bad = hollow;
        bad.drain_hole_diameter = 0;
        makePrintable(in, bad);
      }(),
      InputError);
  EXPECT_THROW(
      [&] {
        PrintableParams thick = hollow;
        thick.wall_thickness = 0.2;
        makePrintable(in, thick);
      }(),
      InputError);
}

TEST(Printable, BadInputIsRefused) {
  EXPECT_THROW(makePrintable(TriangleMesh{}), InputError);
  PrintableParams p;
  p.resolution = 4;
  EXPECT_THROW(makePrintable(selectedBust(), p), InputError);
  PrintableParams q;
  q.cut_z = 10.0;
  EXPECT_THROW(makePrintable(selectedBust(), q), InputError);
}

TEST(PrintExport, StlPassesAdmeshAndPrusaSlicerAndSlices) {
  if (!slicerAvailable()) FAIL() << "prusa-slicer not installed (scripts/install-deps installs it)";
  const PrinterProfile printer = findPrinterProfile("prusa-mk4");
  const TriangleMesh& in = selectedBust();
  // Small, so that slicing stays short: 40 mm high.
  ScaleParams sp;
  sp.mode = ScaleMode::Height;
  sp.height_mm = 40;
  TriangleMesh scaled = in;
  const ScaleDecision d = chooseScale(in.bounds().size(), printer, sp);
  ASSERT_TRUE(d.fits);
  scaled.scale(d.factor);
  PrintableParams p;
  p.resolution = 128;
  p.base_cut = 0.001;
  const TriangleMesh out = makePrintable(scaled, p);
  expectPrintable(out);
  const auto dir = test::scratchDir("print_export");
  const auto stl = dir / "bust.stl";
  MeshWriteOptions w;
  w.scale = 1000.0;
  writeMesh(stl, out, w);
  expectAdmeshAndSlicerAccept(stl, printer);
  const SlicerMeshInfo info = slicerMeshInfo(stl);
  EXPECT_NEAR(info.size_mm[2], out.bounds().size().z() * 1000, 0.01);

  const SliceResult r = sliceWithPrusaSlicer(stl, printer, dir / "bust.gcode");
  // 0.3 mm first layer, then 0.2 mm layers up to the top.
  const double h = info.size_mm[2];
  // Support layers interleave with the object's: at least one layer per
  // 0.2 mm, and not wildly more.
  EXPECT_GE(r.layers, (h - 0.3) / 0.2);
  EXPECT_LE(r.layers, 1.5 * (1 + (h - 0.3) / 0.2));
  EXPECT_GT(r.filament_mm, 100.0);
  EXPECT_GT(r.filament_g, 1.0);
  EXPECT_GT(r.print_time_s, 60.0);
  EXPECT_FALSE(r.print_time_text.empty());
  EXPECT_NEAR(r.max_z_mm, h, 0.3);
}

TEST(Slicer, GcodeSummaryAndTimes) {
  EXPECT_DOUBLE_EQ(parsePrintTime("18m 8s"), 1088);
  EXPECT_DOUBLE_EQ(parsePrintTime("1d 2h 3m 4s"), 93784);
  EXPECT_LT(parsePrintTime("soon"), 0);
  const auto dir = test::scratchDir("gcode_parse");
  {
    std::ofstream g(dir / "a.gcode");
    g << ";LAYER_CHANGE\n;Z:0.3\nG1 X1\n;LAYER_CHANGE\n;Z:0.5\n; filament used [mm] = 12.5\n"
         "; filament used [cm3] = 0.03\n; total filament used [g] = 0.04\n"
         "; estimated printing time (normal mode) = 7h 2m 11s\n";
  }
  const SliceResult r = parsePrusaGcode(dir / "a.gcode");
  EXPECT_EQ(r.layers, 2);
  EXPECT_DOUBLE_EQ(r.filament_mm, 12.5);
  EXPECT_DOUBLE_EQ(r.print_time_s, 7 * 3600 + 2 * 60 + 11);
  EXPECT_DOUBLE_EQ(r.max_z_mm, 0.5);
  {
    std::ofstream g(dir / "b.gcode");
    g << "G1 X1\n";
  }
  EXPECT_THROW(parsePrusaGcode(dir / "b.gcode"), InputError);
  EXPECT_THROW(parsePrusaGcode(dir / "missing.gcode"), InputError);
  const PrinterProfile printer = findPrinterProfile("prusa-mk4");
  SliceParams sp;
  sp.layer_height_mm = 1.0;  // outside the profile's range
  EXPECT_THROW(sliceWithPrusaSlicer(dir / "a.gcode", printer, dir / "x.gcode", sp), InputError);
  sp = {};
  sp.executable = "no-such-slicer-here";
  {
    std::ofstream s(dir / "x.stl");
    s << "solid x\nendsolid x\n";
  }
  try {
    sliceWithPrusaSlicer(dir / "x.stl", printer, dir / "x.gcode", sp);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not installed"), std::string::npos);
  }
}

}  // namespace
}  // namespace headscan
