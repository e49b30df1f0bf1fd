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
//                   [--offset-head M]
//
// --reuse yes keeps the sessions and reconstructions already in DIR and
// redoes only the selection and the score.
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

#include "engine/io/mesh_io.h"
#include "engine/selection/selection_score.h"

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
  std::printf("frames %d, voxel %.1f mm, tolerance %.1f mm%s%s\n", frames, voxel * 1000, tolMm,
              weights.empty() ? "" : ", pose weights ", weights.c_str());
  std::printf(
      "| scene | subject | ATE mm | recon. mean mm | visible covered by recon. | visible kept | "
      "other | align shift mm / deg | wall s |\n|---|---|---|---|---|---|---|---|---|\n");
  int failures = 0;
  for (const std::string& scene : split(scenes))
    for (const std::string& subject : split(subjects)) {
      const auto t0 = std::chrono::steady_clock::now();
      const fs::path dir = work / (scene + "-" + subject + "-" + std::to_string(frames));
      const fs::path session = dir / "session", rec = dir / "reconstruction.ply",
                     sel = dir / "selected.ply";
      const bool again = reuse && fs::exists(rec);
      if (!again) {
        fs::remove_all(dir);
        fs::create_directories(dir);
      }
      std::string sim = "simulate --scene " + scene + " --frames " + std::to_string(frames) +
                        " --out " + q(session);
      if (!file(subject).empty())
        sim += " --subject " + q(file(subject)) + " --subject-height 0.23";
      std::string recArgs =
          "reconstruct " + q(session) + " --voxel " + std::to_string(voxel) + " --out " + q(rec);
      if (size > 0) recArgs += " --size " + std::to_string(size);
      if (!weights.empty()) recArgs += " --pose-weights " + weights;
      if ((!again &&
           (!cli(sim, dir / "simulate.json") || !cli(recArgs, dir / "reconstruct.json"))) ||
          !cli("select " + q(rec) + " --session " + q(session) + " --mode " + scene +
                   " --world --offset-head " + std::to_string(offset) + " --out " + q(sel),
               dir / "select.json")) {
        std::printf("| %s | %s | failed (see %s) |\n", scene.c_str(), subject.c_str(), dir.c_str());
        ++failures;
        continue;
      }
      const auto rj = readJson(dir / "reconstruct.json");
      try {
        const TriangleMesh gt = readMesh(session / "groundtruth" / "subject.ply");
        const TriangleMesh vis = readMesh(session / "groundtruth" / "visible.ply");
        const TriangleMesh recMesh = readMesh(rec);
        const TriangleMesh selMesh = readMesh(sel);
        const AxisBox b = gt.bounds();
        const double tol = tolMm / 1000;
        const double cut = scene == "table" ? b.min.z() + 0.015 + tol : b.max.z() - offset + tol;
        SelectionScoreParams sp;
        sp.tolerance_m = tol;
        sp.align = align;
        const SelectionScore s =
            scoreSelection(selMesh, gt, vis, Eigen::Vector3d::UnitZ(), cut, sp, &recMesh);
        std::printf(
            "| %s | %s | %.1f | %.1f | %.2f %% | %.2f %% | %.2f %% | %.1f / %.2f | %.0f |\n",
            scene.c_str(), subject.c_str(), rj.value("ate_rmse_m", 0.0) * 1000,
            rj.contains("accuracy_mm") ? rj["accuracy_mm"].value("mean", 0.0) : 0.0,
            100 * s.visible_reconstructed, 100 * s.visible_kept, 100 * s.other_fraction,
            s.align_shift_m * 1000, s.align_angle_deg, seconds(t0));
      } catch (const std::exception& e) {
        std::printf("| %s | %s | error: %s |\n", scene.c_str(), subject.c_str(), e.what());
        ++failures;
      }
      std::fflush(stdout);
    }
  return failures ? 1 : 0;
}
