// bench_fusion_floor: the reconstruction's error floor and where it comes from.
//
//   bench_fusion_floor --session DIR [--session DIR ...] [--frames N]
//                      [--params JSON] [--tsdf JSON] [--worst FRACTION] [--clusters N]
//                      [--support-cut M] [--edge-keep K [--edge-near]] [--explain]
//                      [--csv DIR]
//
// Every frame of a simulated session is fused at its ground-truth pose (what
// `reconstruct` does with ground-truth poses, so tracking plays no part),
// meshed, and compared with groundtruth/visible.ply exactly as
// fusion::surfaceAccuracy measures it (printed: mean / RMS / max and each
// direction). Then the diagnosis of the worst samples (the top FRACTION of
// both directions together, default 0.1 %): which side they come from
// (reconstruction to truth: extra or misplaced surface; truth to
// reconstruction: missing surface), clustered within 1 cm; for each cluster
// its position, the truth's normal, how many frames measured that point (the
// frame's depth within 1 cm of the point's), the incidence angles of those
// rays, the mean depth residual, and the fused TSDF along the normal. --csv
// writes every worst sample with those figures (one file per session).
// --support-cut M: the replica and the worst samples leave out both sides
// below the manifest's support plane + M (the table top beside the
// subject's base); the default 0.005 is the metric's own cut, < 0 keeps all.
// --params: FusionParams fields (the session JSON's form) over the defaults;
// --tsdf: TsdfOptions fields over theirs, e.g. '{"mesh_min_weight": 2}'.
// --edge-keep K: removeDepthEdges' keep_smooth (0: both sides of every step
// dropped; default: the pipeline's, FusionParams::filter.edge_keep_near);
// --edge-near with it: near_side_only. Each worst sample also counts the
// frames whose pixel the edge filter kept ("kept", of "seen"); --explain
// prints the worst sample frame by frame (its pixel's and the 4 neighbours'
// depth against the point's, kept or not). The volume is placed as
// reconstructSession places it (from the first hardware pose), so the floor
// is bench_fusion's ground-truth row.
// Load-independent figures except the CPU ms/frame of integration.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/compare/distance.h"
#include "engine/compare/hausdorff.h"
#include "engine/compare/sampling.h"
#include "engine/core/error.h"
#include "engine/fusion/depth_pyramid.h"
#include "engine/fusion/hardware_pose.h"
#include "engine/fusion/kinect_fusion.h"
#include "engine/fusion/reconstruction.h"
#include "engine/fusion/tsdf_volume.h"
#include "engine/io/mesh_io.h"
#include "engine/session/session.h"

namespace fs = std::filesystem;
using namespace headscan;

namespace {

double cpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

// The same cut as fusion::surfaceAccuracy (the bench prints both figures so
// a drift in the rest of the replica shows).
using fusion::cutMesh;

bool inside(const AxisBox& b, const Vec3f& p) {
  const Vec3d q = p.cast<double>();
  return (q.array() >= b.min.array()).all() && (q.array() <= b.max.array()).all();
}

struct Worst {
  bool recon_side = false;  // sample on the reconstruction (distance to truth)
  double dist = 0;
  Vec3d sample = Vec3d::Zero();  // the sample
  Vec3d truth = Vec3d::Zero();   // the truth point it concerns (closest truth point or itself)
  Vec3d normal = Vec3d::Zero();  // truth's face normal there
  int seen = 0;                  // frames whose depth lies within 1 cm of the truth point
  int kept = 0;                  // of those, frames whose pixel the edge filter kept
  int dropped = 0;               // frames where the point projects onto a pixel without depth
  int occluded = 0;              // frames whose depth lies > 1 cm in front of it
  double min_inc_deg = NAN, med_inc_deg = NAN;
  double mean_residual_mm = NAN;  // measured minus true depth over the seen frames
  double to_subject_mm = NAN;     // the sample's distance to the whole subject (seen or not)
  int cluster = -1;
};

// The segments where plane x = x0 cuts the mesh.
void sliceX(const TriangleMesh& m, double x0, std::vector<std::pair<Vec3d, Vec3d>>& out) {
  for (const Vec3i& f : m.faces) {
    Vec3d p[3];
    for (int k = 0; k < 3; ++k)
      p[k] = m.vertices[f[k]].cast<double>();
    Vec3d hit[2];
    int n = 0;
    for (int k = 0; k < 3 && n < 2; ++k) {
      const Vec3d& a = p[k];
      const Vec3d& b = p[(k + 1) % 3];
      if ((a.x() - x0) * (b.x() - x0) < 0)
        hit[n++] = a + (b - a) * ((x0 - a.x()) / (b.x() - a.x()));
    }
    if (n == 2) out.emplace_back(hit[0], hit[1]);
  }
}

// A picture of the plane x = centre.x (y right, z up, 0.25 mm a pixel, 6 cm
// wide): the fused TSDF (red in front, blue behind, brighter near 0, black
// unobserved), the reconstruction's mesh (yellow), the subject (green) and
// its seen part (white). PPM, for looking at, not for figures.
void writeSlice(const fs::path& file, const fusion::TsdfVolume& vol, const Vec3d& c,
                const std::vector<const TriangleMesh*>& meshes, double px = 0.00025) {
  constexpr int N = 240;
  std::vector<unsigned char> img(3 * N * N, 0);
  for (int r = 0; r < N; ++r)
    for (int q = 0; q < N; ++q) {
      const Eigen::Vector3f p(static_cast<float>(c.x()),
                              static_cast<float>(c.y() + (q - N / 2) * px),
                              static_cast<float>(c.z() + (N / 2 - r) * px));
      float f;
      if (!vol.sample(p, f)) continue;
      const auto lvl = static_cast<unsigned char>(255 * (1 - 0.8 * std::min(1.0f, std::fabs(f))));
      unsigned char* o = &img[3 * (r * N + q)];
      (f > 0 ? o[0] : o[2]) = lvl;
    }
  const unsigned char colours[3][3] = {{255, 255, 0}, {0, 255, 0}, {255, 255, 255}};
  for (std::size_t m = 0; m < meshes.size() && m < 3; ++m) {
    std::vector<std::pair<Vec3d, Vec3d>> seg;
    sliceX(*meshes[m], c.x(), seg);
    for (const auto& [a, b] : seg)
      for (int k = 0; k <= 20; ++k) {
        const Vec3d p = a + (b - a) * (k / 20.0);
        const int q = static_cast<int>(std::lround((p.y() - c.y()) / px)) + N / 2;
        const int r = N / 2 - static_cast<int>(std::lround((p.z() - c.z()) / px));
        if (q < 0 || r < 0 || q >= N || r >= N) continue;
        std::copy(colours[m], colours[m] + 3, &img[3 * (r * N + q)]);
      }
  }
  std::ofstream out(file, std::ios::binary);
  out << "P6\n" << N << " " << N << "\n255\n";
  out.write(reinterpret_cast<const char*>(img.data()), static_cast<std::streamsize>(img.size()));
}

struct Options {
  std::vector<fs::path> sessions;
  int frames = 0;
  std::string params_json;
  double worst = 0.001;
  int clusters = 6;
  fs::path csv_dir;
  fusion::TsdfOptions tsdf;
  double support_cut_m = 0.005;  // the metric's own; < 0: off
  double edge_keep = -1;         // removeDepthEdges' keep_smooth; < 0: its default
  bool explain = false;          // the worst sample frame by frame
  bool edge_near = false;        // removeDepthEdges' near_side_only
};

fusion::TsdfOptions tsdfOptions(const std::string& text) {
  fusion::TsdfOptions o;
  const nlohmann::json j = nlohmann::json::parse(text);
  o.incidence_weighting = j.value("incidence_weighting", o.incidence_weighting);
  o.max_incidence_deg = j.value("max_incidence_deg", o.max_incidence_deg);
  o.point_to_plane = j.value("point_to_plane", o.point_to_plane);
  o.mesh_min_weight = j.value("mesh_min_weight", o.mesh_min_weight);
  o.normal_radius_px = j.value("normal_radius_px", o.normal_radius_px);
  o.mesh_max_gradient = j.value("mesh_max_gradient", o.mesh_max_gradient);
  o.mesh_near_voxels = j.value("mesh_near_voxels", o.mesh_near_voxels);
  o.mesh_min_near_samples = j.value("mesh_min_near_samples", o.mesh_min_near_samples);
  o.mesh_max_view_angle_deg = j.value("mesh_max_view_angle_deg", o.mesh_max_view_angle_deg);
  return o;
}

void diagnose(const Session& s, const Options& opt) {
  fusion::FusionParams params;
  if (!opt.params_json.empty())
    params = fusion::FusionParams::fromJson(nlohmann::json::parse(opt.params_json), "--params");
  const auto first_gt = s.groundTruthPose(s.frame(0).index);
  if (!first_gt) throw InputError(s.directory(), "no ground-truth pose for the first frame");
  // The volume is placed as reconstructSession places it, from the first
  // hardware pose (the table's height is found in the first frame seen from
  // it), so this floor and bench_fusion's ground-truth row fuse into the
  // same grid: placed from the ground-truth pose instead, the grid moved by
  // a few millimetres and the bust's max differed (16.36 against 18.66 mm).
  Pose first = *first_gt;
  {
    const fusion::HardwarePoseEstimator hardware(s.manifest(), s.imu(), s.odometry(),
                                                 fusion::hardwarePoseOptions(s, params));
    if (auto hw = hardware.poseAt(s.frame(0).t)) first = *hw;
  }
  params = fusion::placeVolume(s, params, first);
  std::printf("volume origin (%.4f, %.4f, %.4f) m\n", params.volume.origin_m.x(),
              params.volume.origin_m.y(), params.volume.origin_m.z());
  // What KinectFusion::fuseFrameAtPose does, on a volume whose TsdfOptions
  // the command line sets.
  fusion::TsdfVolume volume(params.volume, opt.tsdf);
  const fusion::PinholeF cam = fusion::PinholeF::from(s.manifest().intrinsics);
  fusion::DepthMap metres, kept, strict;
  const int frames = opt.frames > 0 ? std::min(opt.frames, s.frameCount()) : s.frameCount();
  // The pipeline's edge filter (FusionParams::filter), or --edge-keep / --edge-near's.
  const float edge_keep =
      static_cast<float>(opt.edge_keep >= 0 ? opt.edge_keep : params.filter.edge_keep_near);
  const bool near_only = opt.edge_keep >= 0 ? opt.edge_near : params.filter.edge_keep_near > 0;
  const auto edgeFilter = [&](const fusion::DepthMap& in, fusion::DepthMap& out) {
    fusion::removeDepthEdges(in, static_cast<float>(params.filter.edge_jump_per_m), out, edge_keep,
                             near_only, static_cast<float>(params.filter.edge_near_min_gap),
                             near_only ? &strict : nullptr);
  };
  std::vector<double> cpu;
  std::vector<DepthImage> depth(static_cast<std::size_t>(frames));
  std::vector<Pose> pose(static_cast<std::size_t>(frames), Pose::Identity());
  std::vector<char> have(static_cast<std::size_t>(frames), 0);
  std::vector<char> fused(static_cast<std::size_t>(frames), 0);
  for (int i = 0; i < frames; ++i) {
    const auto gt = s.groundTruthPose(s.frame(i).index);
    if (!gt) continue;
    depth[i] = s.loadDepth(i);
    pose[i] = *gt;
    have[i] = 1;
    if (!fusion::frameRejectionReason(depth[i], s.manifest().intrinsics,
                                      params.loss.min_valid_fraction)
             .empty())
      continue;
    const double c0 = cpuMs();
    fusion::depthToMetres(depth[i], metres);
    edgeFilter(metres, kept);
    volume.integrate(kept, cam, *gt, near_only ? &strict : nullptr,
                     static_cast<float>(params.filter.edge_near_weight));
    cpu.push_back(cpuMs() - c0);
    fused[i] = 1;
  }
  TriangleMesh mesh = fusion::extractMesh(volume);
  // The reconstruction's last step, as reconstructSession takes it, on the
  // frames already in memory.
  int next = 0;
  const auto fusedFrame = [&](fusion::DepthMap& d, Pose& T) {
    for (; next < frames; ++next)
      if (fused[next]) {
        fusion::depthToMetres(depth[next], d);
        T = pose[next++];
        return true;
      }
    return false;
  };
  const int fused_count = static_cast<int>(std::count(fused.begin(), fused.end(), 1));
  const fusion::MeshFillReport fill =
      fusion::fillMeasuredHoles(mesh, params.fill, cam, fusedFrame, fused_count);
  const TriangleMesh subject = readMesh(s.groundTruthSubjectMesh());
  const TriangleMesh visible = readMesh(s.groundTruthVisibleMesh());
  const AxisBox box = fusion::volumeBox(params.volume);
  const fusion::SurfaceAccuracy acc = fusion::surfaceAccuracy(
      mesh, subject, visible, box, 0.02, Pose::Identity(), fusion::groundTruthSupportZ(s));
  std::sort(cpu.begin(), cpu.end());
  std::printf(
      "\n== %s: %d frames, fused at ground-truth poses (fuse CPU ms/frame median %.1f)\n"
      "surface mean / RMS / max %.3f / %.3f / %.2f mm; recon->truth mean %.3f max %.2f; "
      "truth->recon mean %.3f max %.2f; worst at (%.3f, %.3f, %.3f)\n",
      s.directory().filename().c_str(), frames, cpu.empty() ? NAN : cpu[cpu.size() / 2],
      1e3 * acc.mean_m, 1e3 * acc.rms_m, 1e3 * acc.max_m, 1e3 * acc.mean_reconstruction_to_truth_m,
      1e3 * acc.max_reconstruction_to_truth_m, 1e3 * acc.mean_truth_to_reconstruction_m,
      1e3 * acc.max_truth_to_reconstruction_m, acc.worst_point_m.x(), acc.worst_point_m.y(),
      acc.worst_point_m.z());
  std::printf("measured hole filling: %zu of %zu holes patched, %zu of %zu patch faces measured\n",
              fill.filled, fill.holes, fill.faces_measured, fill.faces_added);

  // The two cut meshes again, sampled as the metric samples them.
  // --support-cut: the diagnosis without the support (table top) that lies
  // within 2 cm of the subject's base, which the metric keeps.
  double support_min_z = -1e9;
  if (opt.support_cut_m >= 0) {
    const auto& sc = s.manifest().scene;
    if (sc.is_object() && sc.contains("support_z_m") && sc["support_z_m"].is_number())
      support_min_z = sc["support_z_m"].get<double>() + opt.support_cut_m;
  }
  AxisBox inner = box;
  inner.min += Vec3d::Constant(0.01);
  inner.max -= Vec3d::Constant(0.01);
  const compare::TriangleIndex subject_index(subject, "groundtruth/subject.ply");
  std::vector<char> keep(mesh.vertices.size(), 0);
  for (std::size_t i = 0; i < keep.size(); ++i)
    keep[i] = inside(inner, mesh.vertices[i]) &&
              subject_index.closest(mesh.vertices[i].cast<double>(), 0.02).face >= 0 &&
              mesh.vertices[i].z() >= support_min_z;
  const TriangleMesh near = cutMesh(mesh, keep);
  std::vector<char> keep_v(visible.vertices.size(), 0);
  for (std::size_t i = 0; i < keep_v.size(); ++i)
    keep_v[i] = inside(inner, visible.vertices[i]) && visible.vertices[i].z() >= support_min_z;
  const TriangleMesh seen = cutMesh(visible, keep_v);
  const compare::TriangleIndex near_index(near, "reconstruction");
  const compare::TriangleIndex seen_index(seen, "groundtruth/visible.ply");
  compare::SamplingParams sp;
  sp.method = compare::Sampling::Face;
  sp.samples = 200000;
  const auto a = compare::sampleSurface(near, sp);
  const auto b = compare::sampleSurface(seen, sp);

  std::vector<Worst> all;
  all.reserve(a.points.size() + b.points.size());
  for (const Vec3d& p : a.points) {
    const auto h = seen_index.closest(p);
    Worst w;
    w.recon_side = true;
    w.dist = h.distance;
    w.sample = p;
    w.truth = h.point;
    w.normal = h.normal;
    // Frames are asked about the subject where the reconstruction put surface.
    const auto hs = subject_index.closest(p);
    w.to_subject_mm = 1e3 * hs.distance;
    w.truth = hs.point;
    w.normal = hs.normal;
    all.push_back(w);
  }
  for (const Vec3d& p : b.points) {
    const auto h = near_index.closest(p);
    Worst w;
    w.dist = h.distance;
    w.sample = p;
    w.truth = p;
    w.normal = seen_index.closest(p).normal;
    w.to_subject_mm = 0;
    all.push_back(w);
  }
  {
    // The replica's own figures (same cut, sampling and exact maxima as
    // surfaceAccuracy, plus --support-cut): equal to the metric's without
    // the cut. Mean and RMS over the face samples; each direction's
    // farthest point joins the samples, so the diagnosis sees it.
    double sum = 0, sq = 0, mx = 0;
    for (const Worst& w : all) {
      sum += w.dist;
      sq += w.dist * w.dist;
      mx = std::max(mx, w.dist);
    }
    const double n = static_cast<double>(all.size());
    const compare::DirectedHausdorff to_truth =
        compare::directedHausdorff(near, seen, seen_index, 1e-5);
    const compare::DirectedHausdorff to_recon =
        compare::directedHausdorff(seen, near, near_index, 1e-5);
    {
      Worst w;
      w.recon_side = true;
      w.dist = to_truth.distance;
      w.sample = to_truth.where;
      const auto hs = subject_index.closest(to_truth.where);
      w.to_subject_mm = 1e3 * hs.distance;
      w.truth = hs.point;
      w.normal = hs.normal;
      all.push_back(w);
    }
    {
      Worst w;
      w.dist = to_recon.distance;
      w.sample = to_recon.where;
      w.truth = to_recon.where;
      w.normal = seen_index.closest(to_recon.where).normal;
      w.to_subject_mm = 0;
      all.push_back(w);
    }
    mx = std::max({mx, to_truth.distance, to_recon.distance});
    std::printf("replica%s: mean / RMS / max %.3f / %.3f / %.2f mm\n",
                opt.support_cut_m >= 0 ? " without the support" : "", 1e3 * sum / n,
                1e3 * std::sqrt(sq / n), 1e3 * mx);
  }
  std::sort(all.begin(), all.end(), [](const Worst& x, const Worst& y) { return x.dist > y.dist; });
  const std::size_t n_worst = std::max<std::size_t>(
      1, static_cast<std::size_t>(opt.worst * static_cast<double>(all.size())));
  all.resize(std::min(all.size(), n_worst));

  const fusion::PinholeF K = fusion::PinholeF::from(s.manifest().intrinsics);
  // Frames outer, samples inner: each frame's edge filter runs once, so the
  // diagnosis can tell a point the sensor measured from one the fusion kept.
  std::vector<std::vector<double>> inc(all.size());
  std::vector<double> res(all.size(), 0.0);
  std::vector<std::string> explain;  // the worst sample, frame by frame
  for (int i = 0; i < frames; ++i) {
    if (!have[i]) continue;
    fusion::depthToMetres(depth[i], metres);
    edgeFilter(metres, kept);
    for (std::size_t k = 0; k < all.size(); ++k) {
      Worst& w = all[k];
      const Vec3d pc = pose[i].inverse() * w.truth;
      if (pc.z() <= 0.1) continue;
      const int u = static_cast<int>(std::lround(K.fx * pc.x() / pc.z() + K.cx));
      const int v = static_cast<int>(std::lround(K.fy * pc.y() / pc.z() + K.cy));
      if (u < 0 || v < 0 || u >= K.width || v >= K.height) continue;
      const double d = depth[i].metres(u, v);
      const Vec3d ray = (pose[i].linear() * pc).normalized();
      const double inc_deg = std::acos(std::min(1.0, std::fabs(ray.dot(w.normal)))) * 180 / M_PI;
      if (k == 0 && ray.dot(w.normal) < 0 && inc_deg < 80) {
        // Every frame that faces the worst point: its pixel and the 4
        // neighbours' depth against the point's (mm), kept or dropped.
        char line[256];
        const auto rel = [&](int uu, int vv) {
          if (uu < 0 || vv < 0 || uu >= K.width || vv >= K.height) return double(NAN);
          const double e = depth[i].metres(uu, vv);
          return e > 0 ? 1e3 * (e - pc.z()) : double(NAN);
        };
        std::snprintf(line, sizeof line,
                      "    frame %3d px (%3d, %3d) inc %4.1f  d-z %7.1f  kept %d  left %7.1f right "
                      "%7.1f up %7.1f down %7.1f mm",
                      i, u, v, inc_deg, rel(u, v), kept(u, v) > 0, rel(u - 1, v), rel(u + 1, v),
                      rel(u, v - 1), rel(u, v + 1));
        explain.emplace_back(line);
      }
      if (!(d > 0)) {
        ++w.dropped;
        continue;
      }
      if (d < pc.z() - 0.01) {
        ++w.occluded;
        continue;
      }
      if (d > pc.z() + 0.01) continue;
      ++w.seen;
      w.kept += kept(u, v) > 0;
      inc[k].push_back(inc_deg);
      res[k] += d - pc.z();
    }
  }
  for (std::size_t k = 0; k < all.size(); ++k) {
    Worst& w = all[k];
    if (!inc[k].empty()) {
      std::sort(inc[k].begin(), inc[k].end());
      w.min_inc_deg = inc[k].front();
      w.med_inc_deg = inc[k][inc[k].size() / 2];
      w.mean_residual_mm = 1e3 * res[k] / static_cast<double>(inc[k].size());
    }
  }

  // Greedy clusters of 1 cm, worst first.
  std::vector<int> heads;
  for (std::size_t i = 0; i < all.size(); ++i) {
    for (int h : heads)
      if ((all[h].sample - all[i].sample).norm() < 0.01) {
        all[i].cluster = all[h].cluster;
        break;
      }
    if (all[i].cluster < 0) {
      all[i].cluster = static_cast<int>(heads.size());
      heads.push_back(static_cast<int>(i));
    }
  }
  std::size_t recon_side = 0;
  int seen0 = 0, seen_few = 0, grazing = 0, unseen_truth = 0;
  for (const Worst& w : all) {
    recon_side += w.recon_side;
    seen0 += w.seen == 0;
    seen_few += w.seen > 0 && w.seen < 5;
    grazing += w.seen > 0 && w.min_inc_deg > 60;
    unseen_truth += w.recon_side && w.to_subject_mm < 0.25 * 1e3 * w.dist;
  }
  std::printf(
      "worst %zu samples (>= %.2f mm): %zu recon->truth, %zu truth->recon; %zu clusters of 1 cm;\n"
      "  their truth point measured by 0 frames: %d, 1-4 frames: %d, only beyond 60 deg: %d;\n"
      "  recon->truth samples 4x nearer the whole subject than its seen part: %d\n",
      all.size(), 1e3 * all.back().dist, recon_side, all.size() - recon_side, heads.size(), seen0,
      seen_few, grazing, unseen_truth);
  std::printf(
      "  cl  n  side  max_mm  position (m)              normal            seen kept drop occl "
      "inc_min/med  resid_mm  to_subject_mm\n");
  for (int c = 0; c < std::min<int>(opt.clusters, static_cast<int>(heads.size())); ++c) {
    const Worst& w = all[heads[c]];
    int n = 0;
    for (const Worst& x : all)
      n += x.cluster == c;
    std::printf(
        "  %2d %3d  %s  %6.2f  (%6.3f, %6.3f, %6.3f)  (%5.2f %5.2f %5.2f)  %3d %3d %3d %3d  "
        "%4.0f/%4.0f  "
        "%6.2f  %6.2f\n",
        c, n, w.recon_side ? "r->t" : "t->r", 1e3 * w.dist, w.sample.x(), w.sample.y(),
        w.sample.z(), w.normal.x(), w.normal.y(), w.normal.z(), w.seen, w.kept, w.dropped,
        w.occluded, w.min_inc_deg, w.med_inc_deg, w.mean_residual_mm, w.to_subject_mm);
    // The fused TSDF along the truth normal through the truth point (mm, in
    // voxel steps): where its zero crossing lies against the truth (0).
    std::printf("       TSDF along n (mm at -8..+8 mm):");
    const float vs = volume.voxelSize();
    for (int k = -4; k <= 4; ++k) {
      float f;
      const Eigen::Vector3f p = (w.truth + w.normal * (k * static_cast<double>(vs))).cast<float>();
      if (volume.sample(p, f))
        std::printf(" %5.1f", f * volume.truncation() * 1e3);
      else
        std::printf("     .");
    }
    std::printf("\n");
  }
  if (opt.explain) {
    std::printf("  the worst sample, every frame that faces it within 80 degrees:\n");
    for (const std::string& line : explain)
      std::printf("%s\n", line.c_str());
  }
  if (!opt.csv_dir.empty()) {
    fs::create_directories(opt.csv_dir);
    std::ofstream out(opt.csv_dir / (s.directory().filename().string() + "_worst.csv"));
    out << "side,dist_mm,x,y,z,tx,ty,tz,nx,ny,nz,seen,kept,dropped,occluded,inc_min_deg,inc_med_"
           "deg,"
           "resid_mm,to_subject_mm,cluster\n";
    for (const Worst& w : all)
      out << (w.recon_side ? "r2t" : "t2r") << "," << 1e3 * w.dist << "," << w.sample.x() << ","
          << w.sample.y() << "," << w.sample.z() << "," << w.truth.x() << "," << w.truth.y() << ","
          << w.truth.z() << "," << w.normal.x() << "," << w.normal.y() << "," << w.normal.z() << ","
          << w.seen << "," << w.kept << "," << w.dropped << "," << w.occluded << ","
          << w.min_inc_deg << "," << w.med_inc_deg << "," << w.mean_residual_mm << ","
          << w.to_subject_mm << "," << w.cluster << "\n";
    writeMesh(opt.csv_dir / (s.directory().filename().string() + "_near.ply"), near);
    for (int c = 0; c < std::min<int>(opt.clusters, static_cast<int>(heads.size())); ++c)
      writeSlice(
          opt.csv_dir / (s.directory().filename().string() + "_slice" + std::to_string(c) + ".ppm"),
          volume, all[heads[c]].sample, {&mesh, &subject, &visible});
    // The whole cross-section through the worst point, 1 mm a pixel.
    const AxisBox sb = subject.bounds();
    writeSlice(opt.csv_dir / (s.directory().filename().string() + "_overview.ppm"), volume,
               Vec3d(all[0].sample.x(), sb.center().y(), sb.center().z()),
               {&mesh, &subject, &visible}, 0.001);
  }
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool more = i + 1 < argc;
    if (a == "--session" && more) {
      opt.sessions.emplace_back(argv[++i]);
    } else if (a == "--frames" && more) {
      opt.frames = std::atoi(argv[++i]);
    } else if (a == "--params" && more) {
      opt.params_json = argv[++i];
    } else if (a == "--worst" && more) {
      opt.worst = std::atof(argv[++i]);
    } else if (a == "--clusters" && more) {
      opt.clusters = std::atoi(argv[++i]);
    } else if (a == "--support-cut" && more) {
      opt.support_cut_m = std::atof(argv[++i]);
    } else if (a == "--edge-keep" && more) {
      opt.edge_keep = std::atof(argv[++i]);
    } else if (a == "--edge-near") {
      opt.edge_near = true;
    } else if (a == "--explain") {
      opt.explain = true;
    } else if (a == "--tsdf" && more) {
      opt.tsdf = tsdfOptions(argv[++i]);
    } else if (a == "--csv" && more) {
      opt.csv_dir = argv[++i];
    } else {
      std::cerr
          << "usage: bench_fusion_floor --session DIR [--session DIR ...] [--frames N] "
             "[--params JSON] [--tsdf JSON] [--edge-keep K] [--support-cut M] [--worst FRACTION] "
             "[--clusters N] [--explain] [--csv DIR]\n";
      return a == "--help" || a == "-h" ? 0 : 2;
    }
  }
  if (opt.sessions.empty() || !(opt.worst > 0 && opt.worst <= 1)) {
    std::cerr << "bench_fusion_floor: give at least one --session, --worst in (0, 1]\n";
    return 2;
  }
  try {
    for (const fs::path& dir : opt.sessions)
      diagnose(Session::open(dir), opt);
  } catch (const std::exception& e) {
    std::cerr << "bench_fusion_floor: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
