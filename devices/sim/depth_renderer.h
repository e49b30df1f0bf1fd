#pragma once
// The simulated Kinect v2 depth camera: ray-casts a Scene with Embree 3 (one
// ray per pixel, in 4 x 4 packets, rows of packets spread over TBB threads)
// and applies the noise model of kinect_noise.h. The per-frame loop
// allocates nothing once the buffers have their size (design sketch: page
// faults of per-frame buffers cost more than the ray casting).

#include <cstdint>
#include <memory>
#include <vector>

#include "devices/sim/kinect_noise.h"
#include "devices/sim/scene.h"
#include "engine/core/camera.h"

namespace headscan::sim {

/// What one render gives, pixel by pixel (row-major, width * height). Keep
/// one instance per thread and reuse it: render() only resizes it once.
struct RenderBuffers {
  std::vector<float> depth_m;      // the measured depth (z, metres), 0 = no return
  std::vector<float> clean_m;      // the true z of the pixel's (jittered) ray, 0 = no return
  std::vector<float> sigma_m;      // the axial sigma the model gave the pixel
  std::vector<std::int32_t> part;  // scene part hit where a return was measured, else -1
  std::vector<std::int32_t> face;  // face of that part, else -1
  /// 1 where the flying-pixel effect replaced the return by a mix of two
  /// surfaces' depths: such a pixel reports a depth that lies on neither
  /// surface, so it measured none of them (part and face still name what
  /// its ray hit).
  std::vector<std::uint8_t> mixed;
};

/// Sets seen[f] = 1 for every face f of scene part `part` that a pixel of
/// `buffers` measured cleanly: its ray hit the face, the sensor returned a
/// depth for it (not dropped beyond the grazing angle or for a weak return)
/// and that depth was not a flying-pixel mix. This is the simulator's rule
/// for which faces of the subject a Kinect v2 measured (docs/simulator.md,
/// "What the ground truth counts as seen"). `seen` must have one entry per
/// face of the part (faces beyond its size are ignored).
void markCleanlySeenFaces(const RenderBuffers& buffers, int part, std::vector<std::uint8_t>& seen);

/// The same rule, counted: adds to pixels[f] the number of pixels of
/// `buffers` that measured face f of part `part` cleanly (faces beyond the
/// vector's size are ignored). How often a face was measured tells a face
/// one grazing pixel met from one that many frames saw.
void countCleanlySeenFaces(const RenderBuffers& buffers, int part, std::vector<int>& pixels);

class DepthRenderer {
 public:
  /// Copies the scene's meshes into an Embree scene and builds its BVH.
  /// @throws InputError when the intrinsics are invalid; std::runtime_error
  /// when Embree fails.
  DepthRenderer(const Scene& scene, const CameraIntrinsics& intrinsics,
                const KinectNoiseParams& noise);
  ~DepthRenderer();
  DepthRenderer(const DepthRenderer&) = delete;
  DepthRenderer& operator=(const DepthRenderer&) = delete;

  const CameraIntrinsics& intrinsics() const { return intrinsics_; }
  const KinectNoiseParams& noise() const { return noise_; }

  /// Renders the view of a camera at `T_world_camera`. The noise of a pixel
  /// is a function of (seed, frame_key, pixel) only: the same call gives the
  /// same buffers on any number of threads. Thread-safe (const).
  void render(const Pose& T_world_camera, std::uint64_t seed, std::uint64_t frame_key,
              RenderBuffers& out) const;

  /// The measured depth as a Kinect frame (16 bit, 1000 units per metre,
  /// rounded to the nearest unit; 0 = no return). `out` is resized once.
  void toDepthImage(const RenderBuffers& buffers, DepthImage& out) const;

  /// The noise-free depth of one ray through pixel (u, v) (centre at integer
  /// coordinates), or 0 when nothing is hit within range. For tests and tools.
  double trueDepth(const Pose& T_world_camera, double u, double v) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  CameraIntrinsics intrinsics_;
  KinectNoiseParams noise_;
};

}  // namespace headscan::sim
