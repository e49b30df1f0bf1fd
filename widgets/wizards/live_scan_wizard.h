#pragma once
// Live scan wizard: the depth camera (the simulated Kinect v2 today; live
// devices when the devices layer has them) feeds KinectFusion frame by
// frame (engine/fusion), with the hardware pose a live robot gives: the
// board's IMU and odometry samples received so far through the engine's
// causal HardwarePoseEstimator. The run page shows the depth image, the
// raycast of the model from the current pose, frames per second, the
// tracking state and how much of the loop is covered; Stop extracts the
// mesh, Finish adds it as a layer.

#include <QWizard>
#include <memory>

#include "devices/sim/simulator.h"
#include "engine/core/mesh.h"
#include "widgets/studio_context.h"

namespace headscan::studio {

class LiveScanSetupPage;
class LiveScanRunPage;

struct LiveScanSettings {
  bool seated = false;   // the simulator's scene: table (false) or seated person
  int frames = 120;      // frames of the loop kept
  int resolution = 256;  // TSDF voxels per side
  double voxel_mm = 2.0;
  double icp_weight = 0.8;  // the paper's 0.8 ICP / 0.2 hardware
  std::uint64_t seed = 1;
};

/// The simulator's options for the settings (scene, frames, seed): the
/// run page's scan and the tests' rebuilt copy of it are the same run.
sim::SimulationOptions simulationOptions(const LiveScanSettings& settings);

class LiveScanWizard : public QWizard {
  Q_OBJECT
 public:
  enum { SetupPage, RunPage };
  LiveScanWizard(const StudioContext& context, QWidget* parent = nullptr);
  ~LiveScanWizard() override;
  LiveScanSettings& settings() { return settings_; }
  const StudioContext& context() const { return context_; }
  LiveScanSetupPage* setupPage() const { return setup_; }
  LiveScanRunPage* runPage() const { return run_; }
  /// The mesh of the last run (nullptr before one ends).
  std::shared_ptr<const TriangleMesh> mesh;
  void accept() override;
  /// Cancels a running scan (nothing is kept) and closes.
  void reject() override;

 private:
  StudioContext context_;
  LiveScanSettings settings_;
  LiveScanSetupPage* setup_;
  LiveScanRunPage* run_;
};

}  // namespace headscan::studio
