// Algorithms 1 and 2 on scenes built in code, on the simulator's scene and on
// a real Kinect tabletop; the selection value's JSON and edits.

#include "engine/selection/selection.h"

#include <gtest/gtest.h>

#include <random>

#include "engine/core/error.h"
#include "engine/io/mesh_io.h"
#include "tests/engine/selection/test_scenes.h"
#include "tests/support/test_support.h"

#ifdef HEADSCAN_HAVE_SIM
#include "devices/sim/scene.h"
#include "engine/subject/procedural_bust.h"
#endif

namespace headscan {
namespace {

using test::LabelledScene;

struct Score {
  double subject_kept = 0;  // fraction of the subject's area above the cut
  double other_ratio = 0;   // other parts' kept area / subject's kept area
};

Score scoreCrop(const LabelledScene& s, const TriangleMesh& cropped, double cut_z) {
  const auto keep = test::keptFaces(s, cropped);
  Score sc;
  const double subjectAll = test::labelArea(s, 0, cut_z);
  const double subjectKept = test::labelArea(s, 0, cut_z, keep);
  const double otherKept = test::labelArea(s, -1, -1e9, keep);
  sc.subject_kept = subjectKept / subjectAll;
  sc.other_ratio = otherKept / std::max(subjectKept, 1e-12);
  return sc;
}

TEST(SelectionTable, CodeBuiltSceneKeepsTheBustAndDropsTableRoomAndChair) {
  const LabelledScene s = test::makeTableScene(test::testBust());
  SelectionParams params;
  const Selection sel = selectOnMesh(s.mesh, s.poses, SelectionMode::Table, params);
  // The support is the table top (z = 0.75), not the floor nor the chair seat.
  EXPECT_NEAR(sel.plane_normal.z(), 1.0, 1e-3);
  EXPECT_NEAR(sel.plane_origin.z(), 0.75, 0.005);
  CropReport rep;
  const TriangleMesh out = cropMesh(s.mesh, sel, params, false, &rep);
  const Score sc = scoreCrop(s, out, s.support_z + params.table_clearance_m + 0.005);
  EXPECT_GE(sc.subject_kept, 0.99);
  EXPECT_LE(sc.other_ratio, 0.01);
  EXPECT_GT(rep.components_in_prism, 0u);
}

TEST(SelectionTable, PlaneFrameOutputIsZUpWithTheTableAtZero) {
  const LabelledScene s = test::makeTableScene(test::testBust());
  const Selection sel = selectOnMesh(s.mesh, s.poses, SelectionMode::Table);
  const TriangleMesh out = cropMesh(s.mesh, sel, {}, true);
  const AxisBox b = out.bounds();
  EXPECT_NEAR(b.min.z(), 0.015, 0.006);
  EXPECT_NEAR(b.max.z(), s.crown_z - 0.75, 0.01);
  EXPECT_LT(std::abs(b.center().x()), 0.05);
  EXPECT_LT(std::abs(b.center().y()), 0.05);
}

TEST(SelectionSeated, CodeBuiltSceneKeepsTheBustDownToOffsetHead) {
  const LabelledScene s = test::makeSeatedScene(test::testBust());
  SelectionParams params;
  const Selection sel = selectOnMesh(s.mesh, s.poses, SelectionMode::Seated, params);
  // The crown plane is near the head's top, level.
  EXPECT_GT(sel.plane_normal.z(), 0.98);
  EXPECT_NEAR(sel.plane_origin.z(), s.crown_z, 0.02);
  EXPECT_DOUBLE_EQ(sel.offsetHead(), params.offset_head_m);
  const TriangleMesh out = cropMesh(s.mesh, sel, params);
  const double cut = sel.plane_origin.z() - params.offset_head_m;
  const Score sc = scoreCrop(s, out, cut + 0.005);
  EXPECT_GE(sc.subject_kept, 0.99);
  EXPECT_LE(sc.other_ratio, 0.01);
  EXPECT_GE(out.bounds().min.z(), cut - 0.005);
}

TEST(SelectionSeated, EditedOffsetIsReappliedAtOnce) {
  const LabelledScene s = test::makeSeatedScene(test::testBust());
  Selection sel = selectOnMesh(s.mesh, s.poses, SelectionMode::Seated);
  const double full = cropMesh(s.mesh, sel).bounds().size().z();
  sel.setOffsetHead(0.15);
  const TriangleMesh shorter = cropMesh(s.mesh, sel);
  EXPECT_NEAR(shorter.bounds().size().z(), 0.15 + (s.crown_z - sel.plane_origin.z()), 0.01);
  EXPECT_LT(shorter.bounds().size().z(), full - 0.1);
}

TEST(SelectionSeated, ALoopBelowTheCrownStillKeepsTheTopOfTheHead) {
  // The camera loop 12 cm lower (eye level of a taller sitter): the points
  // nearest its centroid lie round the head, the crown plane at the loop's
  // height, and a fixed 5 cm margin above it cut the top of the head off.
  // A lamp 20 cm over the head must stay out: the head's top is followed
  // up only while the points' heights leave no gap.
  LabelledScene s = test::makeSeatedScene(test::testBust());
  for (Pose& p : s.poses)
    p.translation().z() -= 0.12;
  const TriangleMesh lamp =
      test::gridQuad({-0.1, -0.1, s.crown_z + 0.2}, {0.2, 0, 0}, {0, 0.2, 0}, 0.01);
  s.names.push_back("lamp");
  s.mesh.append(lamp);
  s.face_label.insert(s.face_label.end(), lamp.faces.size(), static_cast<int>(s.names.size()) - 1);

  SelectionParams params;
  const Selection sel = selectOnMesh(s.mesh, s.poses, SelectionMode::Seated, params);
  EXPECT_LT(sel.plane_origin.z(), s.crown_z - 0.06);  // the "crown" is not the top here
  EXPECT_GT(sel.plane_origin.z() + sel.top_m, s.crown_z);
  EXPECT_LT(sel.plane_origin.z() + sel.top_m, s.crown_z + 0.2);
  const TriangleMesh out = cropMesh(s.mesh, sel, params);
  const double cut = sel.plane_origin.z() - params.offset_head_m;
  const Score sc = scoreCrop(s, out, cut + 0.005);
  EXPECT_GE(sc.subject_kept, 0.99);
  // The bust reaches 12 cm deeper into the torso below it (the person, kept
  // as in the simulator's scoring); nothing else: chair, room, lamp.
  const auto keep = test::keptFaces(s, out);
  double others = 0;
  for (int label = 2; label < static_cast<int>(s.names.size()); ++label)
    others += test::labelArea(s, label, -1e9, keep);
  EXPECT_LE(others, 0.01 * test::labelArea(s, 0, cut, keep));
  EXPECT_EQ(test::labelArea(s, static_cast<int>(s.names.size()) - 1, -1e9, keep), 0.0);
  EXPECT_NEAR(out.bounds().max.z(), s.crown_z, 0.005);

  // The paper's fixed margin alone loses the top of the head.
  params.head_top_radius_m = 0;
  const Selection fixed = selectOnMesh(s.mesh, s.poses, SelectionMode::Seated, params);
  EXPECT_LT(cropMesh(s.mesh, fixed, params).bounds().max.z(), s.crown_z - 0.03);
  EXPECT_THROW(SelectionParams::fromJson({{"head_top_gap_m", 0}}, "t"), InputError);
}

TEST(SelectionSeated, NeedsACameraLoop) {
  const LabelledScene s = test::makeSeatedScene(test::testBust());
  std::vector<Pose> one(s.poses.begin(), s.poses.begin() + 1);
  EXPECT_THROW(selectOnMesh(s.mesh, one, SelectionMode::Seated), InputError);
}

TEST(SelectionTable, NoSupportBelowTheCamerasIsAClearError) {
  // A ball floating at table height, nothing under it: its lower cap is
  // nearly flat but is no table.
  const LabelledScene s = test::makeTableScene(test::testBust());
  TriangleMesh ball;
  const int rings = 60;
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j < 2 * rings; ++j) {
      const double th = M_PI * i / rings, ph = M_PI * j / rings;
      ball.vertices.emplace_back(0.12 * std::sin(th) * std::cos(ph),
                                 0.12 * std::sin(th) * std::sin(ph), 0.9 + 0.12 * std::cos(th));
    }
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < 2 * rings; ++j) {
      const int a = i * 2 * rings + j, b = i * 2 * rings + (j + 1) % (2 * rings);
      ball.faces.emplace_back(a, a + 2 * rings, b);
      ball.faces.emplace_back(b, a + 2 * rings, b + 2 * rings);
    }
  try {
    selectOnMesh(ball, s.poses, SelectionMode::Table);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("plane"), std::string::npos) << e.what();
  }
}

TEST(SelectionPoints, PclPrismAgreesWithTheValueTypesTest) {
  const LabelledScene s = test::makeTableScene(test::testBust());
  const Selection sel = selectOnMesh(s.mesh, s.poses, SelectionMode::Table);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.5f, 1.5f), uz(0.5f, 2.0f);
  std::vector<Vec3f> pts(20000);
  for (auto& p : pts)
    p = Vec3f(u(rng), u(rng), uz(rng));
  const auto idx = selectPoints(pts, sel);
  std::vector<char> in(pts.size(), 0);
  for (auto i : idx)
    in[i] = 1;
  std::size_t disagree = 0, inside = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const bool mine = sel.contains(pts[i].cast<double>());
    inside += mine;
    disagree += mine != static_cast<bool>(in[i]);
  }
  EXPECT_GT(inside, 1000u);
  EXPECT_LE(disagree, 2u);  // only points on the boundary may differ
}

TEST(SelectionValue, JsonRoundTripAndValidation) {
  const LabelledScene s = test::makeTableScene(test::testBust());
  const Selection sel = selectOnMesh(s.mesh, s.poses, SelectionMode::Table);
  const Selection back = Selection::fromJson(sel.toJson(), "test");
  EXPECT_EQ(back.polygon.size(), sel.polygon.size());
  EXPECT_TRUE(back.plane_origin.isApprox(sel.plane_origin));
  EXPECT_DOUBLE_EQ(back.top_m, sel.top_m);
  EXPECT_EQ(cropMesh(s.mesh, back).faces.size(), cropMesh(s.mesh, sel).faces.size());

  auto j = sel.toJson();
  j["polygon"] = nlohmann::json::array({{0, 0}, {1, 0}});
  EXPECT_THROW(Selection::fromJson(j, "test"), InputError);
  j = sel.toJson();
  j["bottom_m"] = 5.0;
  EXPECT_THROW(Selection::fromJson(j, "test"), InputError);
  j = sel.toJson();
  j["mode"] = "standing";
  try {
    Selection::fromJson(j, "session/manifest.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("session/manifest.json"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("mode"), std::string::npos);
  }
  // A clockwise polygon is refused (containment assumes counter-clockwise).
  j = sel.toJson();
  auto poly = j["polygon"];
  std::reverse(poly.begin(), poly.end());
  j["polygon"] = poly;
  EXPECT_THROW(Selection::fromJson(j, "test"), InputError);
}

TEST(SelectionValue, ParamsJsonAndRecordHistory) {
  SelectionParams p;
  p.offset_head_m = 0.25;
  p.crown_k = 400;
  const SelectionParams q = SelectionParams::fromJson(p.toJson(), "t");
  EXPECT_DOUBLE_EQ(q.offset_head_m, 0.25);
  EXPECT_EQ(q.crown_k, 400);
  EXPECT_THROW(SelectionParams::fromJson({{"offset_head_m", -1}}, "t"), InputError);
  EXPECT_THROW(SelectionParams::fromJson({{"crown_k", "many"}}, "t"), InputError);

  Selection a;
  a.polygon = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  Selection b = a;
  b.top_m = 2.0;
  const auto r1 = makeSelectionRecord(p, a, {{"faces", 1}});
  const auto r2 = makeSelectionRecord(p, b, {{"faces", 2}}, r1);
  ASSERT_EQ(r2["history"].size(), 1u);
  EXPECT_DOUBLE_EQ(Selection::fromJson(r2["history"][0], "t").top_m, 1.0);  // undo target
  EXPECT_DOUBLE_EQ(Selection::fromJson(r2["selection"], "t").top_m, 2.0);
}

TEST(SelectionCrop, KeepsTheSubjectsSpecksNearItButNotLargerOrFartherPieces) {
  // The subject's top, a 0.2 m square at z = 0.2 (one welded component),
  // and above it the kind of specks a TSDF leaves of surface seen only at
  // grazing incidence: four 6 mm squares 5 mm over it, one 3 cm over it
  // (beyond fragment_gap_m); beside it, 5 mm off its edge, a 3 cm square
  // (2.25 % of its area: a chair's back, not a speck).
  TriangleMesh m = test::gridQuad({-0.1, -0.1, 0.2}, {0.2, 0, 0}, {0, 0.2, 0}, 0.005);
  const std::size_t subjectFaces = m.faces.size();
  const auto speck = [](double x, double y, double z) {
    return test::gridQuad({x, y, z}, {0.006, 0, 0}, {0, 0.006, 0}, 0.003);
  };
  std::size_t nearFaces = 0;
  for (const auto& [x, y] : {std::pair{-0.05, -0.05}, {0.03, -0.04}, {-0.02, 0.04}, {0.06, 0.06}}) {
    const TriangleMesh sp = speck(x, y, 0.205);
    nearFaces += sp.faces.size();
    m.append(sp);
  }
  m.append(speck(0.0, 0.0, 0.23));
  const TriangleMesh wall =
      test::gridQuad({0.105, -0.015, 0.17}, {0, 0.03, 0}, {0, 0, 0.03}, 0.005);
  const std::size_t wallFaces = wall.faces.size();
  m.append(wall);

  Selection sel;
  sel.polygon = {{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}};
  sel.bottom_m = 0.0;
  sel.top_m = 0.5;
  SelectionParams params;
  CropReport rep;
  const TriangleMesh out = cropMesh(m, sel, params, false, &rep);
  EXPECT_EQ(rep.components_in_prism, 7u);
  EXPECT_EQ(rep.fragments_kept, 4u);
  EXPECT_EQ(out.faces.size(), subjectFaces + nearFaces);
  EXPECT_LT(out.bounds().max.z(), 0.22);   // not the far speck
  EXPECT_LT(out.bounds().max.x(), 0.101);  // not the square beside it

  // A larger fragment allowance takes the square in; no gap, the top alone.
  params.max_fragment_fraction = 0.05;
  EXPECT_EQ(cropMesh(m, sel, params).faces.size(), subjectFaces + nearFaces + wallFaces);
  params.fragment_gap_m = 0;
  EXPECT_EQ(cropMesh(m, sel, params, false, &rep).faces.size(), subjectFaces);
  EXPECT_EQ(rep.fragments_kept, 0u);

  EXPECT_THROW(SelectionParams::fromJson({{"fragment_gap_m", -0.01}}, "t"), InputError);
  EXPECT_THROW(SelectionParams::fromJson({{"max_fragment_fraction", 2}}, "t"), InputError);
  SelectionParams q;
  q.fragment_gap_m = 0.004;
  EXPECT_DOUBLE_EQ(SelectionParams::fromJson(q.toJson(), "t").fragment_gap_m, 0.004);
}

TEST(SelectionRealData, KinectTabletopExtractsTheMilkCarton) {
  const auto dir = test::dataDir() / "pointclouds" / "pcl_test";
  const PointCloud scene = readPointCloud(dir / "milk_cartoon_all_small_clorox.pcd");
  const PointCloud milk = readPointCloud(dir / "milk.pcd");
  ASSERT_GT(scene.points.size(), 10000u);
  ASSERT_GT(milk.points.size(), 100u);
  // The single camera at the origin (camera frame: y down, so image up is -y).
  const std::vector<Pose> poses = {Pose::Identity()};
  SelectionParams params;
  params.max_plane_tilt_deg = 60;  // a tabletop Kinect looks down at the table
  const Selection sel = selectTable(scene.points, poses, params);
  const auto idx = selectPoints(scene.points, sel);
  ASSERT_FALSE(idx.empty());
  // The extraction holds the objects, not the table: far fewer points than the scene.
  EXPECT_LT(idx.size(), scene.points.size() / 2);
  // Most of milk.pcd has an extracted neighbour within 5 mm (a voxel hash).
  const double cell = 0.005;
  std::unordered_map<long long, std::vector<Vec3f>> grid;
  auto key = [&](int x, int y, int z) {
    return (long long)(x + 4096) * 1000003LL * 10007LL + (long long)(y + 4096) * 10007LL +
           (z + 4096);
  };
  for (auto i : idx) {
    const Vec3f& p = scene.points[i];
    grid[key(int(std::floor(p.x() / cell)), int(std::floor(p.y() / cell)),
             int(std::floor(p.z() / cell)))]
        .push_back(p);
  }
  std::size_t near = 0;
  for (const auto& m : milk.points) {
    const int cx = int(std::floor(m.x() / cell)), cy = int(std::floor(m.y() / cell)),
              cz = int(std::floor(m.z() / cell));
    bool found = false;
    for (int dx = -1; dx <= 1 && !found; ++dx)
      for (int dy = -1; dy <= 1 && !found; ++dy)
        for (int dz = -1; dz <= 1 && !found; ++dz) {
          auto it = grid.find(key(cx + dx, cy + dy, cz + dz));
          if (it == grid.end()) continue;
          for (const auto& p : it->second)
            if ((p - m).norm() <= 0.005f) {
              found = true;
              break;
            }
        }
    near += found;
  }
  const double fraction = double(near) / milk.points.size();
  RecordProperty("milk_fraction_within_5mm", std::to_string(fraction));
  EXPECT_GE(fraction, 0.9) << near << " of " << milk.points.size();
}

#ifdef HEADSCAN_HAVE_SIM
// The simulator's ground-truth scene: its subject and furniture as meshes,
// sampled into a point cloud like a fused scan (with Kinect-like noise), the
// selection found on the points and applied to the ground-truth meshes.
struct SimCase {
  LabelledScene scene;
};

LabelledScene fromSim(sim::SceneKind kind) {
  BustParams bp;
  bp.voxel_m = 0.003;
  const sim::Scene sc = sim::buildScene(kind, makeProceduralBust(bp), bp.head_height_m);
  LabelledScene s;
  for (const auto& part : sc.parts) {
    s.names.push_back(part.name);
    const int label = static_cast<int>(s.names.size()) - 1;
    s.mesh.append(part.mesh);
    s.face_label.insert(s.face_label.end(), part.mesh.faces.size(), label);
  }
  s.support_z = sc.support_z_m;
  s.crown_z = sc.subject().bounds().max.z();
  s.poses = test::cameraLoop(sc.look_target, 1.0, sc.sensor_height_m, 36);
  return s;
}

std::vector<Vec3f> samplePoints(const LabelledScene& s, double per_m2, double noise_m) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> n(0, noise_m);
  std::vector<Vec3f> pts;
  for (const auto& f : s.mesh.faces) {
    const Eigen::Vector3d a = s.mesh.vertices[f[0]].cast<double>(),
                          b = s.mesh.vertices[f[1]].cast<double>(),
                          c = s.mesh.vertices[f[2]].cast<double>();
    const double area = 0.5 * (b - a).cross(c - a).norm();
    double expect = area * per_m2;
    int k = static_cast<int>(expect);
    if (u(rng) < expect - k) ++k;
    for (int i = 0; i < k; ++i) {
      double r1 = u(rng), r2 = u(rng);
      if (r1 + r2 > 1) {
        r1 = 1 - r1;
        r2 = 1 - r2;
      }
      const Eigen::Vector3d p =
          a + r1 * (b - a) + r2 * (c - a) + Eigen::Vector3d(n(rng), n(rng), n(rng));
      pts.push_back(p.cast<float>());
    }
  }
  return pts;
}

TEST(SelectionSim, TableSceneOfTheSimulator) {
  const LabelledScene s = fromSim(sim::SceneKind::Table);
  const auto pts = samplePoints(s, 4000, 0.002);
  SelectionParams params;
  const Selection sel = selectTable(pts, s.poses, params);
  EXPECT_NEAR(sel.plane_origin.z(), s.support_z, 0.005);
  const TriangleMesh out = cropMesh(s.mesh, sel, params);
  const Score sc = scoreCrop(s, out, s.support_z + params.table_clearance_m + 0.006);
  EXPECT_GE(sc.subject_kept, 0.99);
  EXPECT_LE(sc.other_ratio, 0.01);
}

TEST(SelectionSim, SeatedSceneOfTheSimulator) {
  const LabelledScene s = fromSim(sim::SceneKind::Seated);
  const auto pts = samplePoints(s, 20000, 0.001);
  SelectionParams params;
  const Selection sel = selectSeated(pts, s.poses, params);
  const TriangleMesh out = cropMesh(s.mesh, sel, params);
  const double cut = sel.plane_origin.z() - params.offset_head_m;
  const Score sc = scoreCrop(s, out, cut + 0.006);
  EXPECT_GE(sc.subject_kept, 0.99);
  EXPECT_LE(sc.other_ratio, 0.01);
}
#endif

}  // namespace
}  // namespace headscan
