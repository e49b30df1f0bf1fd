#pragma once
// A depth camera as the rest of the program sees it: the live Kinect v2, a
// recorded session played back, or the simulator. Each hands out frames in
// order with their timestamps; a source that knows the true camera pose
// (the simulator, TUM sequences) gives it too.

#include <optional>
#include <string>

#include "engine/core/camera.h"

namespace headscan {

struct DepthFrame {
  int index = 0;     // 0, 1, 2 ... in the order next() returned them
  double t = 0;      // seconds on the session clock (the IMU's clock plus clock_offset_s)
  DepthImage depth;  // 16-bit, 0 = no measurement, units in depth.units_per_metre
  std::optional<Pose> ground_truth;  // T_world_camera where the source knows it
};

class DepthSource {
 public:
  virtual ~DepthSource() = default;
  virtual CameraIntrinsics intrinsics() const = 0;
  /// A device serial number, or a name that identifies the source ("sim-...").
  virtual std::string serial() const = 0;
  /// Nominal frames per second of the device (a replay may deliver fewer).
  virtual double frameRate() const = 0;
  /// Depth units per metre of the frames (1000 for the Kinect v2).
  virtual double unitsPerMetre() const = 0;
  /// Number of frames the source will deliver in all, when known in advance.
  virtual std::optional<int> frameCount() const { return std::nullopt; }
  /// The next frame, or nullopt at the end of the stream. Live sources block
  /// until a frame arrives. @throws InputError when the device or file fails.
  virtual std::optional<DepthFrame> next() = 0;
};

}  // namespace headscan
