// bench_sim [--frames N] [--voxel M] [--preview DIR]
// Prints simulated Kinect v2 frames per second for the table and seated
// scenes with the built-in bust: one frame = ray casting 512 x 424 pixels
// with Embree, the full noise model, and conversion to a 16-bit frame.
// Session writing (PNG encoding, fsync) is timed separately, because it is
// the disk's figure, not the simulator's. With --preview, writes one
// colour-mapped depth frame of each scene (docs/images/sim-<scene>.png).

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <string>
#include <thread>

#include "devices/sim/simulator.h"
#include "engine/io/png16.h"
#include "engine/subject/procedural_bust.h"

using namespace headscan;
using Clock = std::chrono::steady_clock;

namespace {

// CPU seconds of this process (all threads): on a shared, loaded machine the
// wall clock measures the neighbours; CPU time / cores is what we cost.
double cpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Depth as colour (near warm, far cool, on a log scale so the subject's
// metre and the walls' three metres both get a range of hues), shaded by
// the surface normal estimated from the depth image (3-pixel stencil, to
// see through the noise) so the face's relief
// shows; no return is black.
void writePreview(const std::filesystem::path& file, const DepthImage& d, double zmin,
                  double zmax) {
  const CameraIntrinsics& K = d.intrinsics;
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(d.width()) * d.height() * 3, 0);
  const Eigen::Vector3d light = Eigen::Vector3d(-0.4, -0.5, -1.0).normalized();
  for (int v = 3; v + 3 < d.height(); ++v)
    for (int u = 3; u + 3 < d.width(); ++u) {
      if (d.at(u, v) == 0) continue;
      const double z = d.metres(u, v);
      const double s = std::clamp(std::log(z / zmin) / std::log(zmax / zmin), 0.0, 1.0);
      double shade = 0.75;
      if (d.at(u + 3, v) && d.at(u - 3, v) && d.at(u, v + 3) && d.at(u, v - 3)) {
        const Eigen::Vector3d px =
            K.unproject(u + 3, v, d.metres(u + 3, v)) - K.unproject(u - 3, v, d.metres(u - 3, v));
        const Eigen::Vector3d py =
            K.unproject(u, v + 3, d.metres(u, v + 3)) - K.unproject(u, v - 3, d.metres(u, v - 3));
        const Eigen::Vector3d n = px.cross(py).normalized();
        if (n.allFinite()) shade = 0.5 + 0.5 * std::max(0.0, n.dot(light));
      }
      const double r = std::clamp(1.6 - 2.0 * s, 0.0, 1.0);
      const double g = std::clamp(1.2 - 2.2 * std::abs(s - 0.45), 0.0, 1.0);
      const double b = std::clamp(2.0 * s - 0.4, 0.0, 1.0);
      const std::size_t i = (static_cast<std::size_t>(v) * d.width() + u) * 3;
      rgb[i] = static_cast<std::uint8_t>(255 * shade * r);
      rgb[i + 1] = static_cast<std::uint8_t>(255 * shade * g);
      rgb[i + 2] = static_cast<std::uint8_t>(255 * shade * b);
    }
  writePngRgb8(file, d.width(), d.height(), rgb);
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 60;
  double voxel = 0.0022;  // about 200k bust triangles: the benchmark scene size
  std::filesystem::path preview;
  bool noise = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--frames" && i + 1 < argc)
      frames = std::max(2, std::atoi(argv[++i]));
    else if (a == "--voxel" && i + 1 < argc)
      voxel = std::atof(argv[++i]);
    else if (a == "--preview" && i + 1 < argc)
      preview = argv[++i];
    else if (a == "--noise-off")
      noise = false;
    else {
      std::fprintf(stderr,
                   "usage: bench_sim [--frames N] [--voxel M] [--noise-off] [--preview DIR]\n");
      return 2;
    }
  }
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  std::printf("bench_sim: %d frames per scene, %u hardware threads\n", frames, cores);
  BustParams bp;
  bp.voxel_m = voxel;
  const auto t0 = Clock::now();
  const TriangleMesh bust = makeProceduralBust(bp);
  std::printf("procedural bust: %zu triangles (voxel %.4f m) in %.2f s\n", bust.faces.size(), voxel,
              std::chrono::duration<double>(Clock::now() - t0).count());
  for (sim::SceneKind kind : {sim::SceneKind::Table, sim::SceneKind::Seated}) {
    sim::SimulationOptions o;
    o.scene = kind;
    o.frames = frames;
    if (!noise) o.noise = sim::KinectNoiseParams::off();
    const auto tb = Clock::now();
    const sim::ScanSimulation s(o, bust, bp.head_height_m, "procedural bust");
    const double build = std::chrono::duration<double>(Clock::now() - tb).count();
    sim::RenderBuffers buffers;
    DepthImage depth;
    s.renderFrame(0, buffers);  // warm-up: first-touch of the buffers
    const auto tr = Clock::now();
    const double c0 = cpuSeconds();
    for (int i = 0; i < s.frameCount(); ++i) {
      s.renderFrame(i, buffers);
      s.renderer().toDepthImage(buffers, depth);
    }
    const double render = std::chrono::duration<double>(Clock::now() - tr).count();
    const double cpu = cpuSeconds() - c0;
    // PNG encoding of the same frames (what a session write adds, fsync aside).
    const auto dir = std::filesystem::temp_directory_path() / "headscan-bench-sim";
    std::filesystem::create_directories(dir);
    Gray16Image g{depth.width(), depth.height(), depth.data};
    const auto tp = Clock::now();
    const int pngs = std::min(frames, 20);
    for (int i = 0; i < pngs; ++i)
      writePng16(dir / "f.png", g, false);
    const double png = std::chrono::duration<double>(Clock::now() - tp).count();
    std::filesystem::remove_all(dir);
    std::printf(
        "scene %-6s: %zu triangles, noise %s, setup (BVH, robot, IMU) %.2f s\n"
        "  wall: %d frames in %.3f s = %.1f simulated frames/s (%.2f ms/frame; target >= 60)\n"
        "  cpu:  %.2f ms/frame of CPU = %.1f frames/s on %u idle cores\n"
        "  PNG encode (session writing, not included above): %.1f frames/s\n",
        sim::toString(kind).c_str(), s.scene().triangleCount(), noise ? "kinect2" : "off", build,
        s.frameCount(), render, s.frameCount() / render, 1e3 * render / s.frameCount(),
        1e3 * cpu / s.frameCount(), s.frameCount() * cores / cpu, cores, pngs / png);
    if (!preview.empty()) {
      std::filesystem::create_directories(preview);
      s.renderFrame(s.frameCount() / 8, buffers);
      s.renderer().toDepthImage(buffers, depth);
      const auto file = preview / ("sim-" + sim::toString(kind) + ".png");
      writePreview(file, depth, 0.6, 4.0);
      std::printf("preview: %s\n", file.c_str());
    }
  }
  return 0;
}
