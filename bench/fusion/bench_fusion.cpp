// bench_fusion: the reconstruction's speed and accuracy, with the peers on
// the same frames and volume, printed side by side in one run.
//
//   bench_fusion [--session DIR] [--frames N] [--peers all|opencv|open3d|none]
//                [--open3d-frames N]
//
// Without --session it simulates a `table` scan of the built-in bust
// (300 frames, Kinect v2 noise) into the build tree first. Rows: our engine
// with the paper's 0.8/0.2 blend (the default), the ablation (ICP only,
// hardware only, relative blend), OpenCV's KinectFusion parts assembled into
// the same loop (cv::kinfu::makeVolume TSDF integrate + raycast,
// cv::rgbd::FastICPOdometry frame to model, OpenCL off) and Open3D 0.16
// (ScalableTSDFVolume + point-to-plane ICP, a Python script).

#include <opencv2/core.hpp>
#include <opencv2/core/ocl.hpp>
#include <opencv2/rgbd.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "devices/sim/simulator.h"
#include "engine/core/error.h"
#include "engine/fusion/reconstruction.h"
#include "engine/io/mesh_io.h"
#include "engine/session/session.h"

namespace fs = std::filesystem;
using namespace headscan;

namespace {

struct Row {
  std::string name;
  double ms = NAN, filter = NAN, icp = NAN, integrate = NAN, raycast = NAN, cpu = NAN;
  int lost = -1;
  double ate_mm = NAN;
  fusion::SurfaceAccuracy acc;
  bool have_acc = false;
  std::string note;
};

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

void evaluate(Row& row, const Session& s, const std::map<int, Pose>& poses,
              const TriangleMesh& mesh, const fusion::VolumeParams& volume) {
  row.ate_mm = 1000 * fusion::absoluteTrajectoryRmse(poses, s, s.isTum());
  if (!fs::is_regular_file(s.groundTruthSubjectMesh()) || mesh.empty()) return;
  try {
    static std::optional<TriangleMesh> subject, visible;
    if (!subject) subject = readMesh(s.groundTruthSubjectMesh());
    if (!visible) visible = readMesh(s.groundTruthVisibleMesh());
    row.acc = fusion::surfaceAccuracy(mesh, *subject, *visible, fusion::volumeBox(volume));
    row.have_acc = true;
  } catch (const InputError& e) {
    row.note = e.what();
  }
}

Row runOurs(const std::string& name, const Session& s, fusion::ReconstructionOptions o,
            fusion::VolumeParams* placed = nullptr) {
  Row row;
  row.name = name;
  const fusion::ReconstructionResult r = fusion::reconstructSession(s, o);
  row.ms = r.median_ms_per_frame;
  row.filter = r.median_stage_ms.filter_ms;
  row.icp = r.median_stage_ms.icp_ms;
  row.integrate = r.median_stage_ms.integrate_ms;
  row.raycast = r.median_stage_ms.raycast_ms;
  row.cpu = r.median_stage_ms.cpu_ms;
  row.lost = r.lost_frames;
  if (placed) *placed = r.params.volume;
  evaluate(row, s, r.poses, r.mesh, r.params.volume);
  return row;
}

cv::Matx44f toCv(const Pose& p) {
  cv::Matx44f m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      m(r, c) = static_cast<float>(p(r, c));
  return m;
}
Pose fromCv(const cv::Mat& m) {
  Pose p = Pose::Identity();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      p(r, c) = m.at<double>(r, c);
  return p;
}

// OpenCV's KinectFusion parts assembled into the KinectFusion loop: raycast
// the model at the last pose, FastICPOdometry from the model's depth to the
// new frame (its own bilateral filter and pyramids inside), TSDF integrate.
Row runOpenCv(const Session& s, const fusion::VolumeParams& vp, const Pose& first, int frames) {
  Row row;
  row.name = "OpenCV 4.6 kinfu parts";
  cv::ocl::setUseOpenCL(false);
  const CameraIntrinsics K = s.manifest().intrinsics;
  const cv::kinfu::Intr intr(static_cast<float>(K.fx), static_cast<float>(K.fy),
                             static_cast<float>(K.cx), static_cast<float>(K.cy));
  Pose volume_pose = Pose::Identity();
  // OpenCV's volume pose is its corner; ours is the centre of voxel 0.
  volume_pose.translation() = vp.origin_m - Eigen::Vector3d::Constant(0.5 * vp.voxel_size_m);
  auto volume = cv::kinfu::makeVolume(cv::kinfu::VolumeType::TSDF,
                                      static_cast<float>(vp.voxel_size_m), toCv(volume_pose), 0.25f,
                                      static_cast<float>(vp.truncation_m), vp.max_weight, 2.0f,
                                      cv::Vec3i(vp.resolution, vp.resolution, vp.resolution));
  const cv::Mat camera = (cv::Mat_<double>(3, 3) << K.fx, 0, K.cx, 0, K.fy, K.cy, 0, 0, 1);
  auto odometry = cv::rgbd::FastICPOdometry::create(camera, 0.03f, static_cast<float>(CV_PI / 6),
                                                    0.04f, 4.5f, 7, {10, 5, 4});
  Pose pose = first;
  std::map<int, Pose> poses;
  std::vector<double> total, icp, integ, ray, cpu;
  cv::Mat points, normals, model_depth(K.height, K.width, CV_32F);
  cv::Mat depth_mm(K.height, K.width, CV_32F), depth_m(K.height, K.width, CV_32F);
  const double upm = s.manifest().depth_units_per_metre;
  for (int i = 0; i < frames; ++i) {
    const DepthImage d = s.loadDepth(i);
    const cv::Mat raw(K.height, K.width, CV_16U, const_cast<std::uint16_t*>(d.data.data()));
    using C = std::chrono::steady_clock;
    timespec c0{}, c1{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c0);
    const auto t0 = C::now();
    raw.convertTo(depth_mm, CV_32F);  // raw units; the factor below is units per metre
    raw.convertTo(depth_m, CV_32F, 1.0 / upm);
    auto t1 = C::now();
    if (i > 0) {
      cv::Mat Rt;
      const bool ok =
          odometry->compute(cv::Mat(), model_depth, cv::Mat(), cv::Mat(), depth_m, cv::Mat(), Rt);
      // Rt maps the model's camera (the last pose) into the new camera.
      if (ok) pose = pose * fromCv(Rt).inverse();
    }
    auto t2 = C::now();
    volume->integrate(depth_mm, static_cast<float>(upm), toCv(pose), intr);
    auto t3 = C::now();
    volume->raycast(toCv(pose), intr, cv::Size(K.width, K.height), points, normals);
    // The model's depth for the next ICP: z of the raycast points (camera frame).
    const cv::Mat& pts = points;
    for (int v = 0; v < K.height; ++v)
      for (int u = 0; u < K.width; ++u) {
        const cv::Vec4f p = pts.at<cv::Vec4f>(v, u);
        model_depth.at<float>(v, u) = std::isfinite(p[2]) && p[2] > 0 ? p[2] : NAN;
      }
    auto t4 = C::now();
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c1);
    cpu.push_back((c1.tv_sec - c0.tv_sec) * 1e3 + (c1.tv_nsec - c0.tv_nsec) * 1e-6);
    const auto ms = [](auto a, auto b) {
      return std::chrono::duration<double, std::milli>(b - a).count();
    };
    total.push_back(ms(t0, t4));
    icp.push_back(ms(t1, t2));
    integ.push_back(ms(t2, t3));
    ray.push_back(ms(t3, t4));
    poses[s.frame(i).index] = pose;
  }
  row.ms = median(total);
  row.icp = median(icp);
  row.integrate = median(integ);
  row.raycast = median(ray);
  row.cpu = median(cpu);
  // Its mesh: OpenCV's TSDF gives points, not a mesh; ATE only (surface by
  // the points would not be the same measure).
  row.note = "surface: OpenCV's TSDF volume exports points only";
  row.ate_mm = 1000 * fusion::absoluteTrajectoryRmse(poses, s, s.isTum());
  return row;
}

Row runOpen3d(const Session& s, const fs::path& script, const fusion::VolumeParams& vp,
              const Pose& first, int frames, const fs::path& scratch) {
  Row row;
  row.name = "Open3D 0.16 (Python), first " + std::to_string(frames) + " frames";
  const fs::path mesh = scratch / "open3d_mesh.ply";
  const fs::path out = scratch / "open3d.json";
  std::string cmd = "/usr/bin/python3 '" + script.string() + "' '" + s.directory().string() +
                    "' '" + mesh.string() + "' --voxel " + std::to_string(vp.voxel_size_m) +
                    " --trunc " + std::to_string(vp.truncation_m) + " --frames " +
                    std::to_string(frames) + " --depth-trunc 1.3 --first-pose";
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      cmd += " " + std::to_string(first(r, c));
  cmd += " > '" + out.string() + "'";
  if (std::system(cmd.c_str()) != 0) {
    row.note = "the Open3D script failed (is python3-open3d installed?)";
    return row;
  }
  std::ifstream in(out);
  nlohmann::json j;
  in >> j;
  row.ms = j["median_ms_per_frame"];
  row.icp = j["median_icp_ms"];
  row.integrate = j["median_integrate_ms"];
  row.cpu = j["median_cpu_ms"];
  std::map<int, Pose> poses;
  for (int i = 0; i < static_cast<int>(j["poses"].size()); ++i) {
    Pose p = Pose::Identity();
    for (int k = 0; k < 16; ++k)
      p(k / 4, k % 4) = j["poses"][i][k].get<double>();
    poses[s.frame(i).index] = p;
  }
  evaluate(row, s, poses, readMesh(mesh), vp);
  return row;
}

std::string f1(double v) {
  if (!std::isfinite(v)) return "-";
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", v);
  return b;
}
std::string f2(double v) {
  if (!std::isfinite(v)) return "-";
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  std::string session_dir, peers = "all";
  int frames = 300;
  // Open3D's hashed volume at 2 mm takes seconds a frame here: its row runs
  // on the first frames only (its ATE and surface are then partial figures).
  int open3d_frames = 20;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--session" && i + 1 < argc)
      session_dir = argv[++i];
    else if (a == "--frames" && i + 1 < argc)
      frames = std::atoi(argv[++i]);
    else if (a == "--peers" && i + 1 < argc)
      peers = argv[++i];
    else if (a == "--open3d-frames" && i + 1 < argc)
      open3d_frames = std::atoi(argv[++i]);
    else {
      std::cerr << "usage: bench_fusion [--session DIR] [--frames N] [--peers "
                   "all|opencv|open3d|none] [--open3d-frames N]\n";
      return 2;
    }
  }
  try {
    const fs::path scratch = fs::path(HEADSCAN_BENCH_BUILD_DIR) / "bench_fusion_data";
    fs::create_directories(scratch);
    if (session_dir.empty()) {
      session_dir = (scratch / ("table_bust_" + std::to_string(frames))).string();
      if (!fs::exists(fs::path(session_dir) / "manifest.json")) {
        std::cerr << "simulating a table scan of the built-in bust (" << frames << " frames) into "
                  << session_dir << "\n";
        fs::remove_all(session_dir);
        sim::SimulationOptions so;
        so.frames = frames;
        sim::simulateSession(so, session_dir);
      }
    }
    const Session s = Session::open(session_dir);
    const int n = std::min(frames, s.frameCount());
    std::vector<Row> rows;
    fusion::ReconstructionOptions base;
    base.max_frames = n;
    fusion::VolumeParams placed;
    rows.push_back(runOurs("headscan, 0.8/0.2 blend (default)", s, base, &placed));
    std::printf("session %s, %d frames of %d x %d, volume %d^3 x %.1f mm\n", session_dir.c_str(), n,
                s.manifest().intrinsics.width, s.manifest().intrinsics.height, placed.resolution,
                placed.voxel_size_m * 1000);
    std::printf(
        "| run | ms/frame | CPU ms/frame | filter | ICP | integrate | raycast | lost | ATE mm | "
        "mean mm | RMS mm | max mm |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    const auto emit = [&](const Row& r) {
      std::printf("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", r.name.c_str(),
                  f1(r.ms).c_str(), f1(r.cpu).c_str(), f1(r.filter).c_str(), f1(r.icp).c_str(),
                  f1(r.integrate).c_str(), f1(r.raycast).c_str(),
                  r.lost >= 0 ? std::to_string(r.lost).c_str() : "-", f2(r.ate_mm).c_str(),
                  r.have_acc ? f2(r.acc.mean_m * 1000).c_str() : "-",
                  r.have_acc ? f2(r.acc.rms_m * 1000).c_str() : "-",
                  r.have_acc ? f2(r.acc.max_m * 1000).c_str() : "-");
      std::fflush(stdout);
    };
    emit(rows.back());
    {
      fusion::ReconstructionOptions o = base;
      o.params.pose.use_hardware = false;
      {
        rows.push_back(runOurs("headscan, ICP only", s, o));
        emit(rows.back());
      }
    }
    {
      fusion::ReconstructionOptions o = base;
      o.params.pose.icp_weight = 0;
      o.params.pose.hardware_weight = 1;
      {
        rows.push_back(runOurs("headscan, hardware only", s, o));
        emit(rows.back());
      }
    }
    {
      fusion::ReconstructionOptions o = base;
      o.params.pose.mode = fusion::BlendMode::Relative;
      {
        rows.push_back(runOurs("headscan, 0.8/0.2 relative blend", s, o));
        emit(rows.back());
      }
    }
    // The peers start where we start and fuse into the same volume.
    Pose first = Pose::Identity();
    if (auto gt = s.groundTruthPose(s.frame(0).index)) first = *gt;
    if (peers == "all" || peers == "opencv") {
      rows.push_back(runOpenCv(s, placed, first, n));
      emit(rows.back());
    }
    if (peers == "all" || peers == "open3d")
      rows.push_back(runOpen3d(s, fs::path(HEADSCAN_BENCH_SOURCE_DIR) / "open3d_peer.py", placed,
                               first, std::min(n, open3d_frames), scratch));
    if (peers == "all" || peers == "open3d") emit(rows.back());

    for (const Row& r : rows)
      if (!r.note.empty()) std::printf("note (%s): %s\n", r.name.c_str(), r.note.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "bench_fusion: " << e.what() << "\n";
    return 1;
  }
}
