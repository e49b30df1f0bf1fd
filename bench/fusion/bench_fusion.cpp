// bench_fusion: the reconstruction's speed and accuracy, with the peers on
// the same frames and volume, the ablation of the pose sources and every
// target of issue #5 with met / NOT met, printed in one run.
//
//   bench_fusion [--quick] [--work DIR | --session DIR ...] [--frames N]
//                [--rows default,flat,paper,icp,hardware,gt] [--head-rows LIST]
//                [--peers all|opencv|open3d|none] [--opencv-frames N]
//                [--open3d-frames N] [--tum DIR|none] [--trajectory-csv DIR]
//                [--params JSON]
//
// Without --session (the full run): simulated `table` scans (300 frames,
// Kinect v2 noise, seed 1) made once into --work DIR (default: the build
// tree's bench_fusion_data) and reused: the built-in bust; its head and
// neck alone with dark hair (`headscan simulate --head-only --hair`,
// devices/sim/hair.h: the session where ICP alone drifts round the back of
// the head); the same head without hair (ICP only: the control); each real
// head of ../shared/data/heads scaled to 0.23 m. Rows (--rows) on the bust
// and the hair session: our default, the paper's 0.8/0.2 absolute blend,
// ICP only (no hardware pose at all), hardware only, our default with the
// flat-floor tilt calibration (no camera up from the support: session 4's
// default), the ground-truth poses (the floor set by the volume, the noise
// and the meshing); --head-rows on the real heads (default:
// default,flat,gt). On the bust also OpenCV's KinectFusion parts assembled
// into the same loop (cv::kinfu::makeVolume TSDF integrate + raycast,
// cv::rgbd::FastICPOdometry frame to model, OpenCL off) and Open3D 0.16
// (ScalableTSDFVolume + point-to-plane ICP, a Python script), on their
// first frames (--opencv-frames, --open3d-frames). Then the TUM fr3/teddy
// ATE. Rows go to stderr as they are measured; the tables to stdout.
// --params: FusionParams fields (the session JSON's form) over the defaults
// for every row, e.g. '{"icp": {"finest_stride": 1}}', to try a variant.
// ATE is the RMSE after the rigid alignment of the TUM tools (the world of
// a reconstruction is fixed by its first pose); the surface errors are
// measured after the same alignment; "ATE unaligned" is in the world the
// first pose fixed.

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

#include <unistd.h>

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
  double volume_mb = NAN;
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
                                      fusion::trajectoryAlignment(poses, s),
                                      fusion::groundTruthSupportZ(s));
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
  row.volume_mb = r.volume_bytes / 1e6;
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
  if (key == "flat") {  // session 4's tilt: no camera up from the support
    o.params.pose.camera_up_frames = 0;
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
  if (key == "flat") return "headscan, default with the flat-floor tilt";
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

void emit(FILE* out, const std::string& session, const Row& r) {
  std::fprintf(out, "| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n",
               session.c_str(), r.name.c_str(), f1(r.ms).c_str(), f1(r.cpu).c_str(),
               f1(r.filter).c_str(), f1(r.icp).c_str(), f1(r.integrate).c_str(),
               f1(r.raycast).c_str(), r.lost >= 0 ? std::to_string(r.lost).c_str() : "-",
               f2(r.ate_mm).c_str(), f2(r.ate_unaligned_mm).c_str(),
               r.have_acc ? f2(r.acc.mean_m * 1000).c_str() : "-",
               r.have_acc ? f2(r.acc.rms_m * 1000).c_str() : "-",
               r.have_acc ? f2(r.acc.max_m * 1000).c_str() : "-");
  if (std::getenv("BENCH_FUSION_DETAIL") && r.have_acc)
    std::fprintf(
        out,
        "    recon->truth mean %.2f max %.2f mm, truth->recon mean %.2f max %.2f mm, worst "
        "at (%.3f, %.3f, %.3f)\n",
        r.acc.mean_reconstruction_to_truth_m * 1000, r.acc.max_reconstruction_to_truth_m * 1000,
        r.acc.mean_truth_to_reconstruction_m * 1000, r.acc.max_truth_to_reconstruction_m * 1000,
        r.acc.worst_point_m.x(), r.acc.worst_point_m.y(), r.acc.worst_point_m.z());
  if (!r.note.empty()) std::fprintf(out, "    (%s: %s)\n", r.name.c_str(), r.note.c_str());
  std::fflush(out);
}

// A session of the full run: what it is and which rows run on it.
struct BenchSession {
  std::string name;
  fs::path dir;
  std::string role;  // "bust", "drift", "control", "head" or "given"
};

// The simulated sessions of the targets, made once with fixed seeds (seed 1,
// `table` scene, Kinect v2 noise) into `dir` and reused: the built-in bust,
// the bust with dark hair (hair.h: the session where ICP alone drifts), and
// each real head of ../shared/data/heads scaled to 0.23 m. Written to a
// temporary name and renamed, so a reader never sees half a session.
std::vector<BenchSession> benchSessions(const fs::path& dir, int frames, bool quick) {
  struct Spec {
    std::string name, role;
    std::optional<fs::path> file;
    bool hair = false, head_only = false, z_up = false;
  };
  // The drift session is the bust's head and neck alone (a head model on the
  // table, as the paper's standard head) with hair: with the shoulders in the
  // volume their shape alone holds ICP's heading (ICP only: 2.6 mm ATE on
  // the bust with hair); "head", the same head without hair, is the control.
  std::vector<Spec> specs = {{"bust", "bust", std::nullopt, false, false},
                             {"head-hair", "drift", std::nullopt, true, true},
                             {"head", "control", std::nullopt, false, true}};
  if (!quick) {
    const fs::path heads = dataDir() / "heads";
    for (const auto& [name, file] : std::vector<std::pair<std::string, std::string>>{
             {"max-planck", "max-planck.obj"},
             {"igea", "igea.ply"},
             {"nefertiti", "nefertiti-nefertitihack-lowres.obj"},
             {"demosthenes", "demosthenes-low-res.obj"},
             {"mannequin-zup", "mannequin.ply"}})
      // mannequin.ply is +Z up (the others +Y): "-zup" names the session
      // made with --subject-up z (the one without lay on its back).
      specs.push_back({name, "head", heads / file, false, false, name == "mannequin-zup"});
  }
  std::vector<BenchSession> out;
  fs::create_directories(dir);
  for (const Spec& sp : specs) {
    const std::string base = frames == 300 ? sp.name : sp.name + "-f" + std::to_string(frames);
    const fs::path d = dir / base;
    if (!fs::exists(d / "manifest.json")) {
      std::fprintf(stderr, "simulating a table scan of %s (%d frames, seed 1%s%s) into %s\n",
                   sp.name.c_str(), frames, sp.head_only ? ", --head-only" : "",
                   sp.hair ? ", --hair" : "", d.string().c_str());
      const fs::path tmp = dir / (".tmp-" + base + "-" + std::to_string(::getpid()));
      fs::remove_all(tmp);
      sim::SimulationOptions so;
      so.frames = frames;
      so.seed = 1;
      so.hair.enabled = sp.hair;
      so.bust_shoulders = !sp.head_only;
      so.subject_z_up = sp.z_up;
      if (sp.file) {
        so.subject_file = *sp.file;
        so.subject_height_m = 0.23;
      }
      sim::simulateSession(so, tmp);
      std::error_code ec;
      fs::rename(tmp, d, ec);
      if (ec) fs::remove_all(tmp);  // another run made it meanwhile: use theirs
    }
    out.push_back({sp.name, d, sp.role});
  }
  return out;
}

std::string loadAverage() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

// "0.81 <= 1.0 met" / "1.20 <= 1.0 NOT met"; "-" when there is no figure.
std::string target(double value, double limit, int digits = 2) {
  if (!std::isfinite(value)) return "- (no figure)";
  char b[96];
  std::snprintf(b, sizeof b, "%.*f <= %g %s", digits, value, limit,
                value <= limit ? "met" : "NOT met");
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> session_dirs;
  std::string peers = "all", rows_arg = "default,flat,paper,icp,hardware,gt", tum;
  std::string head_rows_arg = "default,flat,gt";
  std::string work_dir, csv_dir, params_json;
  int frames = 300;
  bool quick = false;
  // Open3D's hashed volume at 2 mm takes seconds a frame here, OpenCV's
  // loop over a second: their rows run on the first frames only (their ATE
  // and surface are then partial figures, their speed is not).
  int open3d_frames = 10;
  int opencv_frames = 100;
  bool frames_given = false, rows_given = false, peers_given = false, opencv_given = false;
  const char* usage =
      "usage: bench_fusion [--quick] [--work DIR | --session DIR ...] [--frames N]\n"
      "                    [--rows default,flat,paper,icp,hardware,gt] [--head-rows LIST]\n"
      "                    [--peers all|opencv|open3d|none] [--opencv-frames N]\n"
      "                    [--open3d-frames N] [--tum DIR|none] [--trajectory-csv DIR]\n"
      "                    [--params JSON]\n"
      "Without --session: simulates (once, cached in --work DIR) the bust, its head alone\n"
      "with dark hair (the drift session: --head-only --hair) and without (ICP only, the\n"
      "control) and the five real heads, 300 frames, seed 1; runs --rows on the bust and\n"
      "the drift session, --head-rows (default: default,flat,gt) on the heads, the peers on\n"
      "the bust, TUM fr3/teddy; prints the speed, accuracy and ablation tables and each\n"
      "target with met / NOT met. --quick: bust, drift session and control, 60 frames,\n"
      "rows default,icp,hardware, the OpenCV peer on 30 frames, 60 TUM frames.\n";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "bench_fusion: %s needs a value\n%s", a.c_str(), usage);
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--session") {
      session_dirs.push_back(value());
    } else if (a == "--work" || a == "--sessions-dir") {
      work_dir = value();
    } else if (a == "--frames") {
      frames = std::atoi(value().c_str());
      frames_given = true;
    } else if (a == "--rows") {
      rows_arg = value();
      rows_given = true;
    } else if (a == "--head-rows") {
      head_rows_arg = value();
    } else if (a == "--peers") {
      peers = value();
      peers_given = true;
    } else if (a == "--open3d-frames") {
      open3d_frames = std::atoi(value().c_str());
    } else if (a == "--opencv-frames") {
      opencv_frames = std::atoi(value().c_str());
      opencv_given = true;
    } else if (a == "--tum") {
      tum = value();
    } else if (a == "--trajectory-csv") {
      csv_dir = value();
    } else if (a == "--params") {
      params_json = value();
    } else if (a == "--quick") {
      quick = true;
    } else {
      std::fprintf(stderr, "%s", usage);
      return a == "--help" || a == "-h" ? 0 : 2;
    }
  }
  if (quick) {
    if (!frames_given) frames = 60;
    if (!rows_given) rows_arg = "default,icp,hardware";
    if (!peers_given) peers = "opencv";
    if (!opencv_given) opencv_frames = 30;
  }
  if (frames < 3) {
    std::fprintf(stderr, "bench_fusion: --frames must be at least 3\n");
    return 2;
  }
  if (open3d_frames < 2 || opencv_frames < 2) {
    std::fprintf(stderr, "bench_fusion: --open3d-frames and --opencv-frames must be at least 2\n");
    return 2;
  }
  if (peers != "all" && peers != "opencv" && peers != "open3d" && peers != "none") {
    std::fprintf(stderr, "bench_fusion: --peers must be all, opencv, open3d or none\n");
    return 2;
  }
  const std::vector<std::string> modes = splitList(rows_arg);
  const std::vector<std::string> head_modes = splitList(head_rows_arg);
  for (const auto* list : {&modes, &head_modes})
    for (const std::string& m : *list) {
      fusion::ReconstructionOptions probe;
      if (!configure(m, probe)) {
        std::fprintf(stderr, "bench_fusion: unknown row '%s' (default, paper, icp, hardware, gt)\n",
                     m.c_str());
        return 2;
      }
    }
  try {
    const auto started = std::chrono::steady_clock::now();
    const std::string load_start = loadAverage();
    const fs::path scratch = fs::path(HEADSCAN_BENCH_BUILD_DIR) / "bench_fusion_data";
    fs::create_directories(scratch);
    if (!csv_dir.empty()) fs::create_directories(csv_dir);
    std::vector<BenchSession> sessions;
    for (const std::string& d : session_dirs)
      sessions.push_back({fs::path(d).filename().string(), d, "given"});
    const bool full = sessions.empty();
    if (full)
      sessions = benchSessions(work_dir.empty() ? scratch : fs::path(work_dir), frames, quick);

    // Every row as it is measured (stderr, so a long run shows its progress),
    // then the tables.
    std::fprintf(stderr, "%s", kHeader);
    struct Result {
      std::string session, role, mode;
      Row row;
    };
    std::vector<Result> results;
    std::vector<Row> peer_rows;
    std::string bust_geometry;
    bool first_session = true;
    for (const BenchSession& bs : sessions) {
      const Session s = Session::open(bs.dir);
      const int n = std::min(frames, s.frameCount());
      fusion::VolumeParams placed;
      const std::vector<std::string> control_modes = {"icp"};
      for (const std::string& m : bs.role == "head"      ? head_modes
                                  : bs.role == "control" ? control_modes
                                                         : modes) {
        fusion::ReconstructionOptions o;
        o.max_frames = n;
        if (!params_json.empty())
          o.params = fusion::FusionParams::fromJson(nlohmann::json::parse(params_json), "--params");
        configure(m, o);
        std::map<int, Pose> poses;
        Row r = runOurs(modeName(m), s, o, &placed, &poses);
        if (!csv_dir.empty())
          writeTrajectoryCsv(fs::path(csv_dir) / (bs.name + "_" + m + ".csv"), s, poses);
        emit(stderr, bs.name, r);
        results.push_back({bs.name, bs.role, m, r});
      }
      if (first_session) {
        // The peers start where we start and fuse into the same volume.
        Pose first = Pose::Identity();
        if (auto gt = s.groundTruthPose(s.frame(0).index)) first = *gt;
        if (!placed.origin_m.allFinite()) {
          fusion::ReconstructionOptions o;
          placed = fusion::placeVolume(s, o.params, first).volume;
        }
        if (peers == "all" || peers == "opencv") {
          Row r = runOpenCv(s, placed, first, std::min(n, opencv_frames));
          if (std::min(n, opencv_frames) < n)
            r.name += ", first " + std::to_string(std::min(n, opencv_frames)) + " frames";
          emit(stderr, bs.name, r);
          peer_rows.push_back(r);
        }
        if (peers == "all" || peers == "open3d") {
          Row r = runOpen3d(s, fs::path(HEADSCAN_BENCH_SOURCE_DIR) / "open3d_peer.py", placed,
                            first, std::min(n, open3d_frames), scratch);
          emit(stderr, bs.name, r);
          peer_rows.push_back(r);
        }
        char g[200];
        std::snprintf(g, sizeof g, "%s: %d frames of %d x %d, volume %d^3 x %.1f mm",
                      bs.name.c_str(), n, s.manifest().intrinsics.width,
                      s.manifest().intrinsics.height, placed.resolution,
                      placed.voxel_size_m * 1000);
        bust_geometry = g;
        first_session = false;
      }
    }

    std::optional<Row> tum_row;
    int tum_frames = 0;
    if (tum != "none") {
      const fs::path tum_dir = tum.empty() ? dataDir() / "rgbd" / "tum_fr3_teddy" : fs::path(tum);
      const Session t = Session::open(tum_dir);
      fusion::ReconstructionOptions o;
      tum_frames = quick ? std::min(60, t.frameCount()) : t.frameCount();
      o.max_frames = tum_frames;
      o.extract_mesh = false;
      tum_row = runOurs("headscan, our default (TUM, no IMU)", t, o);
      emit(stderr, "tum_fr3_teddy", *tum_row);
    }
    const double elapsed_min =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() / 60;

    // --- the tables ---
    std::printf("bench_fusion: %s%s, load average %s at the start, %s at the end, %.1f min\n",
                full ? (quick ? "quick run" : "full run") : "given sessions",
                params_json.empty() ? "" : (", --params " + params_json).c_str(),
                load_start.c_str(), loadAverage().c_str(), elapsed_min);
    if (!bust_geometry.empty()) std::printf("(%s)\n", bust_geometry.c_str());

    std::printf(
        "\n## Speed (%s; ms/frame: median wall clock; CPU: processor time summed over "
        "threads)\n\n",
        sessions.front().name.c_str());
    std::printf(
        "| run | ms/frame | CPU ms/frame | filter | ICP | integrate | raycast | volume MB |\n"
        "|---|---|---|---|---|---|---|---|\n");
    const Row* ours_default = nullptr;
    for (const Result& r : results)
      if (r.session == sessions.front().name) {
        std::printf("| %s | %s | %s | %s | %s | %s | %s | %s |\n", r.row.name.c_str(),
                    f1(r.row.ms).c_str(), f1(r.row.cpu).c_str(), f1(r.row.filter).c_str(),
                    f1(r.row.icp).c_str(), f1(r.row.integrate).c_str(), f1(r.row.raycast).c_str(),
                    f1(r.row.volume_mb).c_str());
        if (r.mode == "default") ours_default = &r.row;
      }
    const Row* fastest_peer = nullptr;
    for (const Row& r : peer_rows) {
      std::printf("| %s | %s | %s | - | %s | %s | %s | - |\n", r.name.c_str(), f1(r.ms).c_str(),
                  f1(r.cpu).c_str(), f1(r.icp).c_str(), f1(r.integrate).c_str(),
                  f1(r.raycast).c_str());
      if (std::isfinite(r.ms) && (!fastest_peer || r.ms < fastest_peer->ms)) fastest_peer = &r;
    }

    std::printf(
        "\n## Accuracy and trajectory (surface: mean / RMS / max mm, two-sided, within "
        "2 cm of the subject; ATE after Horn alignment)\n\n");
    std::printf(
        "| session | run | lost | ATE mm | ATE unaligned mm | mean mm | RMS mm | max mm |\n"
        "|---|---|---|---|---|---|---|---|\n");
    for (const Result& r : results)
      std::printf("| %s | %s | %d | %s | %s | %s | %s | %s |\n", r.session.c_str(),
                  r.row.name.c_str(), r.row.lost, f2(r.row.ate_mm).c_str(),
                  f2(r.row.ate_unaligned_mm).c_str(),
                  r.row.have_acc ? f2(r.row.acc.mean_m * 1000).c_str() : "-",
                  r.row.have_acc ? f2(r.row.acc.rms_m * 1000).c_str() : "-",
                  r.row.have_acc ? f2(r.row.acc.max_m * 1000).c_str() : "-");
    for (const Row& r : peer_rows)
      std::printf("| %s | %s | - | %s | %s | %s | %s | %s |\n", sessions.front().name.c_str(),
                  r.name.c_str(), f2(r.ate_mm).c_str(), f2(r.ate_unaligned_mm).c_str(),
                  r.have_acc ? f2(r.acc.mean_m * 1000).c_str() : "-",
                  r.have_acc ? f2(r.acc.rms_m * 1000).c_str() : "-",
                  r.have_acc ? f2(r.acc.max_m * 1000).c_str() : "-");

    // The ablation: the same four pose sources on the bust and on the drift session.
    bool have_ablation = false;
    for (const Result& r : results)
      have_ablation |= r.role == "drift";
    if (have_ablation) {
      std::printf(
          "\n## Ablation (ATE mm / surface mean, RMS, max mm; head: the drift session's head "
          "without hair, ICP only)\n\n");
      std::vector<std::string> cols;
      for (const Result& r : results)
        if ((r.role == "bust" || r.role == "drift" || r.role == "control") &&
            std::find(cols.begin(), cols.end(), r.session) == cols.end())
          cols.push_back(r.session);
      std::printf("| pose source |");
      for (const auto& c : cols)
        std::printf(" %s |", c.c_str());
      std::printf("\n|---|");
      for (std::size_t i = 0; i < cols.size(); ++i)
        std::printf("---|");
      std::printf("\n");
      for (const char* m : {"icp", "hardware", "paper", "flat", "default", "gt"}) {
        bool any = false;
        std::string line = std::string("| ") + modeName(m) + " |";
        for (const auto& c : cols) {
          const Result* hit = nullptr;
          for (const Result& r : results)
            if (r.session == c && r.mode == m) hit = &r;
          if (!hit) {
            line += " - |";
            continue;
          }
          any = true;
          const Row& x = hit->row;
          line += " " + f2(x.ate_mm) + " / " +
                  (x.have_acc ? f2(x.acc.mean_m * 1000) + ", " + f2(x.acc.rms_m * 1000) + ", " +
                                    f2(x.acc.max_m * 1000)
                              : std::string("-")) +
                  (x.lost > 0 ? " (" + std::to_string(x.lost) + " lost)" : "") + " |";
        }
        if (any) std::printf("%s\n", line.c_str());
      }
    }

    if (tum_row)
      std::printf(
          "\n## TUM fr3/teddy (%d real frames, no IMU): ATE %s mm, %d lost, %s ms/frame "
          "(%s CPU)\n",
          tum_frames, f2(tum_row->ate_mm).c_str(), tum_row->lost, f1(tum_row->ms).c_str(),
          f1(tum_row->cpu).c_str());

    std::printf("\n## Targets (issue #5), our default\n\n");
    if (ours_default) {
      std::printf("- speed, median ms/frame (wall clock, this machine now, load above): %s\n",
                  target(ours_default->ms, 33, 1).c_str());
      std::printf(
          "- speed, CPU ms/frame / 2 (the least wall clock two idle cores could give; the "
          "idle rerun decides): %s\n",
          target(ours_default->cpu / 2, 33, 1).c_str());
      std::printf("- volume memory MB: %s\n", target(ours_default->volume_mb, 150, 1).c_str());
      if (fastest_peer) {
        const double x_wall = fastest_peer->ms / ours_default->ms;
        const double x_cpu = fastest_peer->cpu / ours_default->cpu;
        std::printf("- at least 4x faster than the faster peer (%s): %.1fx wall, %.1fx CPU: %s\n",
                    fastest_peer->name.c_str(), x_wall, x_cpu,
                    std::min(x_wall, x_cpu) >= 4 ? "met" : "NOT met");
      }
    }
    std::printf(
        "\n| session | mean <= 1.0 mm | RMS <= 1.5 mm | max <= 6 mm | ATE <= 3 mm | lost |\n"
        "|---|---|---|---|---|---|\n");
    for (const Result& r : results) {
      if (r.mode != "default") continue;
      const Row& x = r.row;
      const double nan = NAN;
      std::printf("| %s | %s | %s | %s | %s | %d |\n", r.session.c_str(),
                  target(x.have_acc ? x.acc.mean_m * 1000 : nan, 1.0).c_str(),
                  target(x.have_acc ? x.acc.rms_m * 1000 : nan, 1.5).c_str(),
                  target(x.have_acc ? x.acc.max_m * 1000 : nan, 6.0).c_str(),
                  target(x.ate_mm, 3.0).c_str(), x.lost);
    }
    if (tum_row)
      std::printf("\n- TUM fr3/teddy ATE mm (aim): %s\n", target(tum_row->ate_mm, 20, 2).c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_fusion: %s\n", e.what());
    return 1;
  }
}
