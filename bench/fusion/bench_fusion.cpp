// bench_fusion: the reconstruction's speed and accuracy, with the peers on
// the same frames and volume, printed side by side in one run.
//
//   bench_fusion [--quick] [--sessions-dir DIR | --session DIR ...] [--frames N]
//                [--rows default,paper,icp,hardware,gt] [--peers all|opencv|open3d|none]
//                [--open3d-frames N] [--tum DIR|none] [--trajectory-csv DIR]
//                [--params JSON]
//
// --params: FusionParams fields (the session JSON's form) over the defaults
// for every row, e.g. '{"icp": {"finest_stride": 1}}', to try a variant.
// ATE is the RMSE after the rigid alignment of the TUM tools (the world of
// a reconstruction is fixed by its first pose); the surface errors are
// measured after the same alignment; "ATE unaligned" is in the world the
// first pose fixed.
// Sessions: without --session, simulated `table` scans (300 frames, Kinect
// v2 noise, seed 1) of the built-in bust and of each real head of
// ../shared/data/heads scaled to 0.23 m, made once into DIR (default: the
// build tree's bench_fusion_data). Rows per session (the ablation): our
// default, the paper's 0.8/0.2 absolute blend, ICP only (no hardware pose
// at all), hardware only, and the ground-truth poses (the floor set by the
// volume, the noise and the meshing). On the first session also OpenCV's
// KinectFusion parts assembled into the same loop (cv::kinfu::makeVolume
// TSDF integrate + raycast, cv::rgbd::FastICPOdometry frame to model, OpenCL
// off) and Open3D 0.16 (ScalableTSDFVolume + point-to-plane ICP, a Python
// script). Then the TUM fr3/teddy ATE. --quick: the bust only, 60 frames,
// the default, paper and ICP rows, the OpenCV peer, 60 TUM frames.

#include <opencv2/core.hpp>
#include <opencv2/core/ocl.hpp>
#include <opencv2/rgbd.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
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
  double ate_mm = NAN;            // after the rigid alignment (TUM's ATE)
  double ate_unaligned_mm = NAN;  // in the world the first pose fixed
  fusion::SurfaceAccuracy acc;
  bool have_acc = false;
  std::string note;
};

fs::path dataDir() {
  if (const char* env = std::getenv("HEADSCAN_DATA_DIR")) return env;
  return HEADSCAN_DATA_DIR;
}

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

void evaluate(Row& row, const Session& s, const std::map<int, Pose>& poses,
              const TriangleMesh& mesh, const fusion::VolumeParams& volume) {
  row.ate_mm = 1000 * fusion::absoluteTrajectoryRmse(poses, s, true);
  // A TUM sequence's world is the motion capture's, not ours: unaligned means nothing.
  if (!s.isTum()) row.ate_unaligned_mm = 1000 * fusion::absoluteTrajectoryRmse(poses, s, false);
  if (!fs::is_regular_file(s.groundTruthSubjectMesh()) || mesh.empty()) return;
  try {
    // Read once per session: every row of a session compares with the same meshes.
    static fs::path cached;
    static std::optional<TriangleMesh> subject, visible;
    if (cached != s.directory()) {
      subject = readMesh(s.groundTruthSubjectMesh());
      visible = readMesh(s.groundTruthVisibleMesh());
      cached = s.directory();
    }
    row.acc = fusion::surfaceAccuracy(mesh, *subject, *visible, fusion::volumeBox(volume), 0.02,
                                      fusion::trajectoryAlignment(poses, s));
    row.have_acc = true;
  } catch (const InputError& e) {
    row.note = e.what();
  }
}

Row runOurs(const std::string& name, const Session& s, fusion::ReconstructionOptions o,
            fusion::VolumeParams* placed = nullptr, std::map<int, Pose>* poses = nullptr) {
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
  if (poses) *poses = r.poses;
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
  row.ate_mm = 1000 * fusion::absoluteTrajectoryRmse(poses, s, true);
  row.ate_unaligned_mm = 1000 * fusion::absoluteTrajectoryRmse(poses, s, false);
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

struct Mode {
  std::string key;
  std::string name;
};

// The ablation's rows. "default" is FusionParams' defaults, whatever they are.
bool configure(const std::string& key, fusion::ReconstructionOptions& o) {
  if (key == "default") return true;
  if (key == "paper") {
    o.params.pose = fusion::PoseFusionParams{};
    o.params.pose.use_hardware = true;
    o.params.pose.icp_weight = 0.8;
    o.params.pose.hardware_weight = 0.2;
    o.params.pose.mode = fusion::BlendMode::Absolute;
    o.params.pose.prior_in_icp = false;
    return true;
  }
  if (key == "icp") {
    o.params.pose.use_hardware = false;
    return true;
  }
  if (key == "hardware") {
    o.params.pose.use_hardware = true;
    o.params.pose.icp_weight = 0;
    o.params.pose.hardware_weight = 1;
    o.params.pose.mode = fusion::BlendMode::Absolute;
    o.params.pose.prior_in_icp = false;
    return true;
  }
  if (key == "gt") {
    o.ground_truth_poses = true;
    return true;
  }
  return false;
}

std::string modeName(const std::string& key) {
  if (key == "default") return "headscan, our default";
  if (key == "paper") return "headscan, paper 0.8/0.2 blend";
  if (key == "icp") return "headscan, ICP only";
  if (key == "hardware") return "headscan, hardware only";
  if (key == "gt") return "headscan, ground-truth poses (floor)";
  return key;
}

void writeTrajectoryCsv(const fs::path& file, const Session& s, const std::map<int, Pose>& poses) {
  std::ofstream out(file);
  out << "frame,err_mm,err_deg,est_pose_rows,gt_pose_rows\n";
  out.precision(9);
  for (const auto& [i, p] : poses) {
    const auto gt = s.groundTruthPose(i);
    if (!gt) continue;
    out << i << "," << 1000 * translationDistanceBetween(p, *gt) << ","
        << rotationAngleBetween(p, *gt) * 180 / M_PI << ",";
    for (const Pose* q : {&p, &*gt}) {
      for (int k = 0; k < 12; ++k)
        out << (k ? " " : "") << (*q)(k / 4, k % 4);
      out << (q == &p ? "," : "\n");
    }
  }
}

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == ',') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

const char* kHeader =
    "| session | run | ms/frame | CPU ms/frame | filter | ICP | integrate | raycast | lost | ATE "
    "mm | ATE unaligned mm | mean mm | RMS mm | max mm |\n"
    "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";

void emit(const std::string& session, const Row& r) {
  std::printf("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n",
              session.c_str(), r.name.c_str(), f1(r.ms).c_str(), f1(r.cpu).c_str(),
              f1(r.filter).c_str(), f1(r.icp).c_str(), f1(r.integrate).c_str(),
              f1(r.raycast).c_str(), r.lost >= 0 ? std::to_string(r.lost).c_str() : "-",
              f2(r.ate_mm).c_str(), f2(r.ate_unaligned_mm).c_str(),
              r.have_acc ? f2(r.acc.mean_m * 1000).c_str() : "-",
              r.have_acc ? f2(r.acc.rms_m * 1000).c_str() : "-",
              r.have_acc ? f2(r.acc.max_m * 1000).c_str() : "-");
  if (std::getenv("BENCH_FUSION_DETAIL") && r.have_acc)
    std::printf(
        "    recon->truth mean %.2f max %.2f mm, truth->recon mean %.2f max %.2f mm, worst "
        "at (%.3f, %.3f, %.3f)\n",
        r.acc.mean_reconstruction_to_truth_m * 1000, r.acc.max_reconstruction_to_truth_m * 1000,
        r.acc.mean_truth_to_reconstruction_m * 1000, r.acc.max_truth_to_reconstruction_m * 1000,
        r.acc.worst_point_m.x(), r.acc.worst_point_m.y(), r.acc.worst_point_m.z());
  std::fflush(stdout);
}

// The simulated sessions of the accuracy targets, made once with fixed seeds.
std::vector<std::pair<std::string, fs::path>> benchSessions(const fs::path& dir, int frames,
                                                            bool quick) {
  std::vector<std::pair<std::string, fs::path>> out;
  std::vector<std::pair<std::string, std::optional<fs::path>>> subjects = {{"bust", std::nullopt}};
  if (!quick) {
    const fs::path heads = dataDir() / "heads";
    for (const char* f : {"max-planck.obj", "igea.ply", "nefertiti-nefertitihack-lowres.obj",
                          "demosthenes-low-res.obj", "mannequin.ply"}) {
      std::string name = f;
      name = name.substr(0, name.find_first_of(".-"));
      subjects.emplace_back(name, heads / f);
    }
  }
  for (const auto& [name, file] : subjects) {
    const fs::path d = dir / (name + "_" + std::to_string(frames));
    if (!fs::exists(d / "manifest.json")) {
      std::cerr << "simulating a table scan of " << name << " (" << frames << " frames) into " << d
                << "\n";
      fs::remove_all(d);
      sim::SimulationOptions so;
      so.frames = frames;
      so.seed = 1;
      if (file) {
        so.subject_file = *file;
        so.subject_height_m = 0.23;
      }
      sim::simulateSession(so, d);
    }
    out.emplace_back(name, d);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> session_dirs;
  std::string peers = "all", rows_arg = "default,paper,icp,hardware,gt", tum;
  std::string sessions_dir, csv_dir, params_json;
  int frames = 300;
  bool quick = false;
  // Open3D's hashed volume at 2 mm takes seconds a frame here: its row runs
  // on the first frames only (its ATE and surface are then partial figures).
  int open3d_frames = 20;
  bool frames_given = false, rows_given = false, peers_given = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--session" && i + 1 < argc) {
      session_dirs.push_back(argv[++i]);
    } else if (a == "--sessions-dir" && i + 1 < argc) {
      sessions_dir = argv[++i];
    } else if (a == "--frames" && i + 1 < argc) {
      frames = std::atoi(argv[++i]);
      frames_given = true;
    } else if (a == "--rows" && i + 1 < argc) {
      rows_arg = argv[++i];
      rows_given = true;
    } else if (a == "--peers" && i + 1 < argc) {
      peers = argv[++i];
      peers_given = true;
    } else if (a == "--open3d-frames" && i + 1 < argc) {
      open3d_frames = std::atoi(argv[++i]);
    } else if (a == "--tum" && i + 1 < argc) {
      tum = argv[++i];
    } else if (a == "--trajectory-csv" && i + 1 < argc) {
      csv_dir = argv[++i];
    } else if (a == "--params" && i + 1 < argc) {
      params_json = argv[++i];
    } else if (a == "--quick") {
      quick = true;
    } else {
      std::cerr << "usage: bench_fusion [--quick] [--sessions-dir DIR | --session DIR ...] "
                   "[--frames N] [--rows default,paper,icp,hardware,gt] "
                   "[--peers all|opencv|open3d|none] [--open3d-frames N] [--tum DIR|none] "
                   "[--trajectory-csv DIR] [--params JSON]\n";
      return 2;
    }
  }
  if (quick) {
    if (!frames_given) frames = 60;
    if (!rows_given) rows_arg = "default,paper,icp";
    if (!peers_given) peers = "opencv";
  }
  if (frames < 3) {
    std::cerr << "bench_fusion: --frames must be at least 3\n";
    return 2;
  }
  const std::vector<std::string> modes = splitList(rows_arg);
  for (const std::string& m : modes) {
    fusion::ReconstructionOptions probe;
    if (!configure(m, probe)) {
      std::cerr << "bench_fusion: unknown row '" << m << "' (default, paper, icp, hardware, gt)\n";
      return 2;
    }
  }
  try {
    const fs::path scratch = fs::path(HEADSCAN_BENCH_BUILD_DIR) / "bench_fusion_data";
    fs::create_directories(scratch);
    if (!csv_dir.empty()) fs::create_directories(csv_dir);
    std::vector<std::pair<std::string, fs::path>> sessions;
    for (const std::string& d : session_dirs)
      sessions.emplace_back(fs::path(d).filename().string(), d);
    if (sessions.empty())
      sessions =
          benchSessions(sessions_dir.empty() ? scratch : fs::path(sessions_dir), frames, quick);

    std::printf("%s", kHeader);
    std::vector<std::pair<std::string, Row>> summary;
    bool first_session = true;
    for (const auto& [name, dir] : sessions) {
      const Session s = Session::open(dir);
      const int n = std::min(frames, s.frameCount());
      fusion::VolumeParams placed;
      for (const std::string& m : modes) {
        fusion::ReconstructionOptions o;
        o.max_frames = n;
        if (!params_json.empty())
          o.params = fusion::FusionParams::fromJson(nlohmann::json::parse(params_json), "--params");
        configure(m, o);
        std::map<int, Pose> poses;
        Row r = runOurs(modeName(m), s, o, &placed, &poses);
        if (!csv_dir.empty())
          writeTrajectoryCsv(fs::path(csv_dir) / (name + "_" + m + ".csv"), s, poses);
        emit(name, r);
        if (m == "default") summary.emplace_back(name, r);
      }
      if (first_session) {
        // The peers start where we start and fuse into the same volume.
        Pose first = Pose::Identity();
        if (auto gt = s.groundTruthPose(s.frame(0).index)) first = *gt;
        if (!placed.origin_m.allFinite()) {
          fusion::ReconstructionOptions o;
          placed = fusion::placeVolume(s, o.params, first).volume;
        }
        if (peers == "all" || peers == "opencv") emit(name, runOpenCv(s, placed, first, n));
        if (peers == "all" || peers == "open3d")
          emit(name, runOpen3d(s, fs::path(HEADSCAN_BENCH_SOURCE_DIR) / "open3d_peer.py", placed,
                               first, std::min(n, open3d_frames), scratch));
        std::printf("(%s: %d frames of %d x %d, volume %d^3 x %.1f mm)\n", name.c_str(), n,
                    s.manifest().intrinsics.width, s.manifest().intrinsics.height,
                    placed.resolution, placed.voxel_size_m * 1000);
        first_session = false;
      }
    }

    if (tum != "none") {
      const fs::path tum_dir = tum.empty() ? dataDir() / "rgbd" / "tum_fr3_teddy" : fs::path(tum);
      const Session t = Session::open(tum_dir);
      fusion::ReconstructionOptions o;
      o.max_frames = quick ? std::min(60, t.frameCount()) : t.frameCount();
      o.extract_mesh = false;
      Row r = runOurs("headscan, our default (TUM, no IMU)", t, o);
      emit("tum_fr3_teddy", r);
      std::printf("(tum_fr3_teddy: %d frames of %d x %d, ATE after Horn alignment)\n", o.max_frames,
                  t.manifest().intrinsics.width, t.manifest().intrinsics.height);
    }

    std::printf(
        "\nsummary, our default (targets: mean <= 1.0, RMS <= 1.5, max <= 6 mm, ATE <= 3 "
        "mm, median <= 33 ms/frame):\n");
    for (const auto& [name, r] : summary)
      std::printf("  %-12s ATE %s mm, surface %s / %s / %s mm, %s ms/frame (%s CPU), lost %d\n",
                  name.c_str(), f2(r.ate_mm).c_str(),
                  r.have_acc ? f2(r.acc.mean_m * 1000).c_str() : "-",
                  r.have_acc ? f2(r.acc.rms_m * 1000).c_str() : "-",
                  r.have_acc ? f2(r.acc.max_m * 1000).c_str() : "-", f1(r.ms).c_str(),
                  f1(r.cpu).c_str(), r.lost);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "bench_fusion: " << e.what() << "\n";
    return 1;
  }
}
