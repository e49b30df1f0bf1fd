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
#include "engine/fusion/fusion_params.h"
#include "widgets/studio_context.h"

namespace headscan::studio {

class LiveScanSetupPage;
class LiveScanRunPage;

struct LiveScanSettings {
  bool seated = false;   // the simulator's scene: table (false) or seated person
  int frames = 120;      // frames of the loop kept
  int resolution = 256;  // TSDF voxels per side
  double voxel_mm = 2.0;
  /// 1: the hardware pose inside ICP (its motion as a prior, its absolute
  /// pose as the anchor), as `reconstruct` by default; below 1: the paper's
  /// blend of the ICP and hardware poses (0.8 / 0.2), ICP without the hardware.
  double icp_weight = 1.0;
  std::uint64_t seed = 1;
};

/// The simulator's options for the settings (scene, frames, seed): the
/// run page's scan and the tests' rebuilt copy of it are the same run.
sim::SimulationOptions simulationOptions(const LiveScanSettings& settings);

/// The anchor's scale for the live scan (PoseFusionParams::absolute_prior_scale
/// with the causal hardware pose's sigmas; docs/fusion.md "The live scan's
/// anchor" gives the figures it was chosen from).
inline constexpr double kLiveAnchorScale = 0.3;

/// The fusion parameters of a live scan with these settings, its volume
/// centred on `look_target` (world, metres): the run page's and the tests'.
fusion::FusionParams liveFusionParams(const LiveScanSettings& settings,
                                      const Eigen::Vector3d& look_target);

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
