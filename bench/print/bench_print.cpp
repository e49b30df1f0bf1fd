// Post-processing time, mesh to STL: the selected bust of a reconstruction
// the size a 256^3 TSDF gives (the procedural bust meshed at 256 samples
// across a 0.5 m volume, about 2 mm, cut open at the base as a table scan
// leaves it) repaired into one shell at resolution 256 (solid, then hollow)
// and written as binary STL in millimetres. Target: under 3 s.
//
//   bench_print [--resolution N] [--voxel-m V] [--repeat K]

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/io/mesh_io.h"
#include "engine/io/mesh_stats.h"
#include "engine/print/printable.h"
#include "engine/subject/procedural_bust.h"

using namespace headscan;

namespace {
double seconds(std::chrono::steady_clock::time_point a) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
}

// Wall time between changes of the stage name makePrintable reports: where
// the post-processing time goes.
class StageClock final : public ProgressSink {
 public:
  void report(double, std::string_view stage) override {
    const auto now = std::chrono::steady_clock::now();
    if (stage == current_) return;
    close(now);
    current_ = std::string(stage);
    since_ = now;
    sinceCpu_ = std::clock();
  }
  void stop() { close(std::chrono::steady_clock::now()); }
  std::string summary() const {
    std::string s;
    char buf[96];
    for (const auto& [name, t] : stages_) {
      std::snprintf(buf, sizeof buf, "%s%s %.3f s (cpu %.3f s)", s.empty() ? "" : ", ",
                    name.c_str(), t.wall, t.cpu);
      s += buf;
    }
    return s;
  }

 private:
  void close(std::chrono::steady_clock::time_point now) {
    if (current_.empty()) return;
    const Times t{std::chrono::duration<double>(now - since_).count(),
                  double(std::clock() - sinceCpu_) / CLOCKS_PER_SEC};
    for (auto& [name, sum] : stages_)
      if (name == current_) {
        sum.wall += t.wall;
        sum.cpu += t.cpu;
        current_.clear();
        return;
      }
    stages_.emplace_back(current_, t);
    current_.clear();
  }
  std::string current_;
  struct Times {
    double wall, cpu;  // cpu: processor time of all threads, less sensitive to load
  };
  std::chrono::steady_clock::time_point since_;
  std::clock_t sinceCpu_ = 0;
  std::vector<std::pair<std::string, Times>> stages_;
};
}  // namespace

int main(int argc, char** argv) {
  int resolution = 256, repeat = 3;
  double voxel = 0.5 / 256;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--resolution"))
      resolution = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--voxel-m"))
      voxel = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--repeat"))
      repeat = std::atoi(argv[i + 1]);
  }
  BustParams bp;
  bp.voxel_m = voxel;
  TriangleMesh bust = makeProceduralBust(bp);
  // Open the base as a scan on a table leaves it: drop faces on z = 0.
  TriangleMesh open;
  open.vertices = bust.vertices;
  for (const auto& f : bust.faces)
    if (bust.vertices[f[0]].z() > 1e-4 || bust.vertices[f[1]].z() > 1e-4 ||
        bust.vertices[f[2]].z() > 1e-4)
      open.faces.push_back(f);
  std::printf("input: %zu triangles (bust meshed at %.2f mm), repair grid %d\n", open.faces.size(),
              voxel * 1000, resolution);
  const auto out = std::filesystem::temp_directory_path() / "headscan_bench_print.stl";
  for (int hollow = 0; hollow <= 1; ++hollow) {
    double best = 1e30, bestRepair = 0, bestWrite = 0;
    std::size_t tris = 0;
    std::string stages;
    bool watertight = false;
    for (int k = 0; k < repeat; ++k) {
      PrintableParams p;
      p.resolution = resolution;
      if (hollow) {
        p.wall_thickness = 0.01;
        p.drain_hole_diameter = 0.012;
      }
      StageClock clock;
      const auto t0 = std::chrono::steady_clock::now();
      PrintableReport rep;
      const TriangleMesh m = makePrintable(open, p, &rep, Progress(&clock));
      if (k == 0 && hollow == 0)
        std::printf("repair grid: %d x %d x %d samples of %.2f mm\n", rep.dims[0], rep.dims[1],
                    rep.dims[2], rep.voxel * 1000);
      const double tr = seconds(t0);
      clock.stop();
      const auto t1 = std::chrono::steady_clock::now();
      MeshWriteOptions w;
      w.scale = 1000;
      writeMesh(out, m, w);
      const double tw = seconds(t1);
      if (tr + tw < best) {
        best = tr + tw;
        bestRepair = tr;
        bestWrite = tw;
        tris = m.faces.size();
        watertight = computeMeshStats(m).watertight;
        stages = clock.summary();
      }
    }
    std::printf(
        "%s: %.3f s (repair %.3f s, STL %.3f s), %zu triangles, watertight %s, best of %d\n",
        hollow ? "hollow 10 mm" : "solid", best, bestRepair, bestWrite, tris,
        watertight ? "yes" : "no", repeat);
    std::printf("  stages: %s\n", stages.c_str());
  }
  std::filesystem::remove(out);
  return 0;
}
