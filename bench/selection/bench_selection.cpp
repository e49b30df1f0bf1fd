// Selection on reconstructed meshes, measured against the simulator's ground
// truth: for each scene (table, seated) and subject (the built-in bust and
// the real heads of ../shared/data/heads at 0.23 m), `headscan simulate`,
// `headscan reconstruct`, `headscan select --world`, then scoreSelection
// (engine/selection/selection_score.h): the share of the subject's visible
// area above the cut that the selection keeps, within a tolerance, and the
// share of the selected area farther than that from the subject. The whole
// reconstruction's coverage is printed beside it (what a perfect selection
// could keep), and the reconstruction's own figures (ATE, accuracy).
//
//   bench_selection [--frames 300] [--voxel 0.002] [--size M] [--tolerance-mm 5]
//                   [--scenes table,seated] [--subjects bust,max-planck,...]
//                   [--pose-weights W] [--work DIR] [--reuse yes] [--align no]
//                   [--offset-head M] [--poses track|gt] [--dump yes]
//
// --reuse yes keeps the sessions and reconstructions already in DIR and
// redoes only the selection and the score. --poses gt fuses every frame at
// its ground-truth pose (in the engine, not the CLI) instead of tracking:
// what is left wrong then is the selection's or the TSDF's, not tracking's.
// Seated sessions hold groundtruth/person.ply (the torso under the bust);
// the score counts selected area on it as the person's ("person" column),
// not as other, and aligns onto subject and person together
// (selection_score.h). --dump yes writes the failed samples (visible ones
// not kept, selected ones that are other, visible ones that the whole
// reconstruction misses too) as x y z lines, missed.xyz, other.xyz and
// unreconstructed.xyz, into each case's folder.
//
// The cut: table, the subject's lowest point (the table top) + 15 mm
// clearance + the tolerance; seated, its highest point (the crown) - 0.30 m
// (offset_head) + the tolerance.

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "engine/fusion/reconstruction.h"
#include "engine/io/mesh_io.h"
#include "engine/selection/selection_score.h"
#include "engine/session/session.h"

using namespace headscan;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

std::string q(const fs::path& p) {
  std::string out(1, '\'');
  out.append(p.string());
  out.push_back('\'');
  return out;
}

// Runs the CLI with stdout to `json`; false on failure.
bool cli(const std::string& args, const fs::path& json) {
  // HEADSCAN_CLI: another build of the executable (a copy that a rebuild
  // during a long run does not replace).
  const char* exe = std::getenv("HEADSCAN_CLI");
  const std::string cmd = std::string(exe ? exe : HEADSCAN_BENCH_CLI) + " " + args + " --json > " +
                          q(json) + " 2> " + q(fs::path(json).replace_extension(".err"));
  return std::system(cmd.c_str()) == 0;
}

nlohmann::json readJson(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in, nullptr, false);
}

double seconds(std::chrono::steady_clock::time_point a) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 300;
  bool reuse = false, align = true;
  double voxel = 0.002, size = 0, tolMm = 5, offset = 0.30;
  bool gtPoses = false, dump = false;
  std::string scenes = "table,seated",
              subjects = "bust,max-planck,igea,nefertiti,demosthenes,mannequin", weights;
  fs::path work = fs::path(argv[0]).parent_path() / "bench_selection_work";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--frames")
      frames = std::atoi(v.c_str());
    else if (a == "--voxel")
      voxel = std::atof(v.c_str());
    else if (a == "--offset-head")
      offset = std::atof(v.c_str());
    else if (a == "--size")
      size = std::atof(v.c_str());
    else if (a == "--tolerance-mm")
      tolMm = std::atof(v.c_str());
    else if (a == "--scenes")
      scenes = v;
    else if (a == "--subjects")
      subjects = v;
    else if (a == "--pose-weights")
      weights = v;
    else if (a == "--work")
      work = v;
    else if (a == "--align")
      align = v == "1" || v == "yes";
    else if (a == "--reuse")
      reuse = v == "1" || v == "yes";
    else if (a == "--dump")
      dump = v == "1" || v == "yes";
    else if (a == "--poses" && (v == "gt" || v == "track"))
      gtPoses = v == "gt";
    else {
      std::fprintf(stderr, "unknown option %s\n", a.c_str());
      return 2;
    }
  }
  const fs::path heads = fs::path(HEADSCAN_BENCH_DATA_DIR) / "heads";
  const auto file = [&](const std::string& s) -> std::string {
    if (s == "bust") return "";
    if (s == "nefertiti") return (heads / "nefertiti-nefertitihack-lowres.obj").string();
    if (s == "demosthenes") return (heads / "demosthenes-low-res.obj").string();
    if (s == "max-planck") return (heads / "max-planck.obj").string();
    return (heads / (s + ".ply")).string();
  };
  std::printf("frames %d, voxel %.1f mm, tolerance %.1f mm%s%s%s\n", frames, voxel * 1000, tolMm,
              weights.empty() ? "" : ", pose weights ", weights.c_str(),
              gtPoses ? ", ground-truth poses" : "");
  std::printf(
      "| scene | subject | ATE mm | recon. mean mm | visible covered by recon. | visible kept | "
      "other | person | align shift mm / deg | wall s |\n|---|---|---|---|---|---|---|---|---|---|"
      "\n");
  int failures = 0;
  for (const std::string& scene : split(scenes))
    for (const std::string& subject : split(subjects)) {
      const auto t0 = std::chrono::steady_clock::now();
      // One session per scene and subject; the ground-truth-pose run writes
      // its own reconstruction and selection beside the tracked one's.
      const fs::path dir = work / (scene + "-" + subject + "-" + std::to_string(frames));
      const std::string tag = gtPoses ? "-gt" : "";
      const fs::path session = dir / "session", rec = dir / ("reconstruction" + tag + ".ply"),
                     sel = dir / ("selected" + tag + ".ply");
      const bool again = reuse && fs::exists(rec);
      const bool haveSession = (reuse || gtPoses) && fs::exists(session / "groundtruth");
      if (!again && !haveSession) {
        fs::remove_all(dir);
        fs::create_directories(dir);
      }
      std::string sim = "simulate --scene " + scene + " --frames " + std::to_string(frames) +
                        " --out " + q(session);
      if (!file(subject).empty())
        sim += " --subject " + q(file(subject)) + " --subject-height 0.23";
      // mannequin.ply is +Z up: read as +Y up it lay on its back, the open
      // neck towards the camera and both sides of its shell fused (55d2954).
      if (subject == "mannequin") sim += " --subject-up z";
      std::string recArgs =
          "reconstruct " + q(session) + " --voxel " + std::to_string(voxel) + " --out " + q(rec);
      if (size > 0) recArgs += " --size " + std::to_string(size);
      if (!weights.empty()) recArgs += " --pose-weights " + weights;
      const auto reconstruct = [&]() {
        if (!gtPoses) return cli(recArgs, dir / "reconstruct.json");
        // In the engine: the CLI has no ground-truth-pose option.
        try {
          const Session s = Session::open(session);
          fusion::ReconstructionOptions o;
          o.ground_truth_poses = true;
          o.voxel_size_m = voxel;
          if (size > 0) o.size_m = size;
          writeMesh(rec, fusion::reconstructSession(s, o).mesh);
          std::ofstream(dir / "reconstruct-gt.json") << "{}";
          return true;
        } catch (const std::exception& e) {
          std::fprintf(stderr, "%s: %s\n", session.c_str(), e.what());
          return false;
        }
      };
      if ((!again && ((!haveSession && !cli(sim, dir / "simulate.json")) || !reconstruct())) ||
          !cli("select " + q(rec) + " --session " + q(session) + " --mode " + scene +
                   " --world --offset-head " + std::to_string(offset) + " --out " + q(sel),
               dir / ("select" + tag + ".json"))) {
        std::printf("| %s | %s | failed (see %s) |\n", scene.c_str(), subject.c_str(), dir.c_str());
        ++failures;
        continue;
      }
      const auto rj = readJson(dir / ("reconstruct" + tag + ".json"));
      try {
        const TriangleMesh gt = readMesh(session / "groundtruth" / "subject.ply");
        const TriangleMesh vis = readMesh(session / "groundtruth" / "visible.ply");
        const TriangleMesh recMesh = readMesh(rec);
        const TriangleMesh selMesh = readMesh(sel);
        const fs::path personFile = session / "groundtruth" / "person.ply";
        TriangleMesh person;
        if (fs::exists(personFile)) person = readMesh(personFile);
        const AxisBox b = gt.bounds();
        const double tol = tolMm / 1000;
        const double cut = scene == "table" ? b.min.z() + 0.015 + tol : b.max.z() - offset + tol;
        SelectionScoreParams sp;
        sp.tolerance_m = tol;
        sp.align = align;
        sp.keep_failed_samples = dump;
        const SelectionScore s =
            scoreSelection(selMesh, gt, vis, Eigen::Vector3d::UnitZ(), cut, sp, &recMesh,
                           Progress(), person.faces.empty() ? nullptr : &person);
        if (dump) {
          // x y z per line, the simulator's world, metres: where it fails.
          for (const auto& [name, pts] :
               {std::pair{"missed", &s.missed_samples}, std::pair{"other", &s.other_samples},
                std::pair{"unreconstructed", &s.unreconstructed_samples}}) {
            std::ofstream out(dir / (std::string(name) + tag + ".xyz"));
            for (const Vec3d& p : *pts)
              out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
          }
        }
        std::printf(
            "| %s | %s | %.1f | %.1f | %.2f %% | %.2f %% | %.2f %% | %.2f %% | %.1f / %.2f | %.0f "
            "|\n",
            scene.c_str(), subject.c_str(), rj.value("ate_rmse_m", 0.0) * 1000,
            rj.contains("accuracy_mm") ? rj["accuracy_mm"].value("mean", 0.0) : 0.0,
            100 * s.visible_reconstructed, 100 * s.visible_kept, 100 * s.other_fraction,
            100 * s.person_fraction, s.align_shift_m * 1000, s.align_angle_deg, seconds(t0));
      } catch (const std::exception& e) {
        std::printf("| %s | %s | error: %s |\n", scene.c_str(), subject.c_str(), e.what());
        ++failures;
      }
      std::fflush(stdout);
    }
  return failures ? 1 : 0;
}
