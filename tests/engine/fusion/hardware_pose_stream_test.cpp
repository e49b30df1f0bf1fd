// HardwarePoseStream fed sample by sample against the batch causal
// estimator built on the samples received so far (which runs the stream on
// all of them at once): fed the simulator's IMU and encoder samples as a
// live scan receives them, in any interleaving, across the standstill and
// the start-up calibrations, the pose at each frame time and round it is
// the same to the last bit. (That the refactored batch gives the previous
// implementation's results bit for bit was checked once by a dump of both;
// hardware_pose_test and hardware_pose_sim_test guard its behaviour.)
#include <gtest/gtest.h>

#include "devices/sim/imu_sim.h"
#include "devices/sim/robot_sim.h"
#include "devices/sim/simulator.h"
#include "engine/core/error.h"
#include "engine/fusion/hardware_pose.h"
#include "engine/fusion/hardware_pose_stream.h"

namespace headscan::fusion {
namespace {

struct Streams {
  SessionManifest manifest;
  std::vector<ImuSample> imu;
  std::vector<OdometrySample> odometry;
};

// A quarter of the table scene's loop (the built-in bust's geometry).
Streams simulated(std::uint64_t seed, double duration_s) {
  Streams s;
  const sim::RobotParams rp;
  const double sensor_height = 1.16;
  const sim::RobotTrajectory trajectory = sim::simulateRobot(rp, duration_s, seed);
  const Pose mount = sim::cameraMount(rp, sensor_height, Eigen::Vector3d(0, 0, 1.08));
  const sim::ImuParams ip;
  s.imu = sim::simulateImu(ip, trajectory, mount, seed).samples;
  s.odometry = trajectory.odometry();
  s.manifest.robot = rp.toJson();
  s.manifest.robot["sensor_height_m"] = sensor_height;
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r)
    rows.push_back({mount(r, 0), mount(r, 1), mount(r, 2), mount(r, 3)});
  s.manifest.robot["T_base_camera"] = rows;
  s.manifest.sensor["imu"] = ip.toJson();
  s.manifest.clock_offset_s = 0.013;
  return s;
}

// The same streams after a standstill of `still_s` seconds (no pulse; the
// sensor reads its first sample), as a robot that waits before it drives:
// the batch then calibrates the gyro bias on the standstill.
Streams withStandstill(const Streams& in, double still_s) {
  Streams s = in;
  s.imu.clear();
  s.odometry.clear();
  for (double t = 0; t < still_s; t += 0.02)
    s.odometry.push_back({t, in.odometry.front().left_ticks, in.odometry.front().right_ticks});
  for (double t = in.imu.front().t; t < still_s; t += 0.01) {
    ImuSample x = in.imu.front();
    x.t = t;
    s.imu.push_back(x);
  }
  for (OdometrySample o : in.odometry) {
    o.t += still_s;
    s.odometry.push_back(o);
  }
  for (ImuSample x : in.imu) {
    x.t += still_s;
    s.imu.push_back(x);
  }
  return s;
}

void expectSamePose(const std::optional<Pose>& a, const std::optional<Pose>& b, double t) {
  ASSERT_EQ(a.has_value(), b.has_value()) << "t = " << t;
  if (!a) return;
  // Exactly: the stream computes the batch's expressions in the batch's order.
  EXPECT_TRUE(a->matrix() == b->matrix()) << "t = " << t << "\n"
                                          << a->matrix() << "\n"
                                          << b->matrix();
}

void expectSameSigma(const std::optional<PoseSigma>& a, const std::optional<PoseSigma>& b,
                     double t) {
  ASSERT_EQ(a.has_value(), b.has_value()) << "t = " << t;
  if (!a) return;
  EXPECT_TRUE(a->rotation_rad == b->rotation_rad) << "t = " << t;
  EXPECT_TRUE(a->translation_m == b->translation_m) << "t = " << t;
  EXPECT_TRUE(a->rotation_rad.allFinite() && (a->rotation_rad.array() > 0).all()) << "t = " << t;
  EXPECT_TRUE(a->translation_m.allFinite() && (a->translation_m.array() > 0).all()) << "t = " << t;
}

// Feeds both streams up to each frame time (as the live scan does), and
// compares the stream's pose with a batch built on the samples so far,
// at the frame time and at a few times around it.
void compareAlong(const Streams& s, double frame_period_s, int every,
                  HardwarePoseOptions options = {}) {
  options.mode = HardwarePoseMode::Causal;
  HardwarePoseStream stream(s.manifest, options);
  std::vector<ImuSample> imu;
  std::vector<OdometrySample> odo;
  const double end = std::max(s.imu.back().t, s.odometry.back().t);
  int frame = 0, compared = 0;
  for (double t = 0; t <= end; t += frame_period_s, ++frame) {
    while (imu.size() < s.imu.size() && s.imu[imu.size()].t <= t) {
      imu.push_back(s.imu[imu.size()]);
      stream.addImu(imu.back());
    }
    while (odo.size() < s.odometry.size() && s.odometry[odo.size()].t <= t) {
      odo.push_back(s.odometry[odo.size()]);
      stream.addOdometry(odo.back());
    }
    if (frame % every != 0) continue;
    const HardwarePoseEstimator batch(s.manifest, imu, odo, options);
    for (double dt : {0.0, -0.37, -0.011, 0.004, 0.03, 0.2}) {
      const double tf = t + s.manifest.clock_offset_s + dt;
      expectSamePose(stream.poseAt(tf), batch.poseAt(tf), tf);
      // The causal sigmas too: the same model on the same running state.
      expectSameSigma(stream.sigmaAt(tf), batch.sigmaAt(tf), tf);
      const double tp = tf - every * frame_period_s;
      const auto ms = stream.motionBetween(tp, tf);
      const auto mb = batch.motionBetween(tp, tf);
      ASSERT_EQ(ms.has_value(), mb.has_value()) << "t = " << tf;
      if (ms) {
        EXPECT_TRUE(ms->delta.matrix() == mb->delta.matrix()) << "t = " << tf;
        expectSameSigma(ms->sigma, mb->sigma, tf);
      }
      // What the live scan asks each frame, in one call.
      const HardwarePoseStream::FrameHardware f = stream.frameAt(tf, tp);
      expectSamePose(f.pose, batch.poseAt(tf), tf);
      expectSameSigma(f.sigma, batch.sigmaAt(tf), tf);
      expectSameSigma(f.motion_sigma, mb ? std::optional<PoseSigma>(mb->sigma) : std::nullopt, tf);
    }
    ++compared;
  }
  EXPECT_GT(compared, 10);
  EXPECT_TRUE(stream.running());
  EXPECT_TRUE(stream.settled());
}

TEST(HardwarePoseStream, EqualsTheBatchCausalEstimatorFrameByFrame) {
  // Frames at 30 Hz but compared every 7th (the batch is the slow part).
  compareAlong(simulated(1, 30.0), 1.0 / 30, 7);
}

TEST(HardwarePoseStream, EqualsTheBatchAfterAStandstill) {
  // Frame times that fall between and on samples, after 1.5 s standing still.
  compareAlong(withStandstill(simulated(2, 12.0), 1.5), 0.0137, 23);
}

TEST(HardwarePoseStream, EqualsTheBatchWithoutHeadingBlendOrCompass) {
  // The options that turn stages off: no heading blend (the IMU's heading
  // alone), no compass, no accelerometer-offset prior.
  HardwarePoseOptions no_blend;
  no_blend.heading_odometry_tau_s = 0;
  compareAlong(simulated(5, 8.0), 0.05, 5, no_blend);
  HardwarePoseOptions no_mag;
  no_mag.filter.use_mag = false;
  no_mag.accel_bias_prior_mg = 0;
  Streams s = simulated(6, 8.0);
  s.manifest.sensor["imu"]["accel"].erase("bias_sigma_mg");
  compareAlong(s, 0.05, 5, no_mag);
}

TEST(HardwarePoseStream, EqualsTheBatchSampleBySample) {
  // One stream ahead of the other by whole seconds (IMU first, then the
  // encoders catch up), each sample compared at its own time.
  const Streams s = simulated(3, 6.0);
  HardwarePoseOptions options;
  options.mode = HardwarePoseMode::Causal;
  HardwarePoseStream stream(s.manifest, options);
  std::vector<ImuSample> imu;
  std::vector<OdometrySample> odo;
  std::size_t i = 0, j = 0;
  int step = 0;
  while (i < s.imu.size() || j < s.odometry.size()) {
    const bool imu_first = (step / 40) % 2 == 0;
    if ((imu_first && i < s.imu.size()) || j >= s.odometry.size()) {
      imu.push_back(s.imu[i++]);
      stream.addImu(imu.back());
    } else {
      odo.push_back(s.odometry[j++]);
      stream.addOdometry(odo.back());
    }
    if (++step % 37 == 0) {
      const HardwarePoseEstimator batch(s.manifest, imu, odo, options);
      const double t = (odo.empty() ? 0.0 : odo.back().t) + s.manifest.clock_offset_s;
      for (double dt : {0.0, -0.05, 0.01})
        expectSamePose(stream.poseAt(t + dt), batch.poseAt(t + dt), t + dt);
    }
  }
}

TEST(HardwarePoseStream, CausalSigmasFollowWhatTheRunningCalibrationsKnow) {
  // Early in the loop the running accelerometer offset has little driving
  // behind it: the tilt's sigma is large and shrinks as the robot drives;
  // the height's sigma grows with the travel (the early pitch error stays
  // in the integrated height); the motion's tilt sigma over one frame is
  // larger early (the offset estimate still moves) than late.
  const Streams s = simulated(7, 40.0);
  HardwarePoseStream stream(s.manifest);
  std::size_t i = 0, j = 0;
  std::vector<PoseSigma> sig, mot;
  for (double t : {3.0, 10.0, 39.0}) {
    for (; i < s.imu.size() && s.imu[i].t <= t; ++i)
      stream.addImu(s.imu[i]);
    for (; j < s.odometry.size() && s.odometry[j].t <= t; ++j)
      stream.addOdometry(s.odometry[j]);
    const double tf = t + s.manifest.clock_offset_s;
    const HardwarePoseStream::FrameHardware f = stream.frameAt(tf, tf - 1.0 / 30);
    ASSERT_TRUE(f.pose && f.sigma && f.motion_sigma) << t;
    sig.push_back(*f.sigma);
    mot.push_back(*f.motion_sigma);
  }
  EXPECT_GT(sig[0].rotation_rad.x(), 1.5 * sig[2].rotation_rad.x());
  EXPECT_GT(sig[1].rotation_rad.x(), sig[2].rotation_rad.x());
  EXPECT_LT(sig[0].translation_m.z(), sig[2].translation_m.z());
  EXPECT_GT(mot[0].rotation_rad.x(), 1.2 * mot[2].rotation_rad.x());
  // The batch estimator's causal sigma at an early time is the running
  // one, not the end of the session's: built on all 40 s, it gives the
  // sigma the stream gave at 3 s.
  HardwarePoseOptions causal;
  causal.mode = HardwarePoseMode::Causal;
  const HardwarePoseEstimator whole(s.manifest, s.imu, s.odometry, causal);
  const auto early = whole.sigmaAt(3.0 + s.manifest.clock_offset_s);
  ASSERT_TRUE(early);
  EXPECT_NEAR(early->rotation_rad.x(), sig[0].rotation_rad.x(), 1e-12);
}

TEST(HardwarePoseStream, CausalSigmasAreCalibratedOnTheTableScene) {
  // The error / sigma of the causal pose against the simulator's truth
  // over the frames of `headscan simulate --frames 300 --seed 1` (what
  // bench_hwpose --mode causal prints): about 1 for the motion and the
  // absolute rotation (the anchor's heading); the absolute translation is
  // conservative (the slip scale's 2 % prior against the simulator's 1 %),
  // never overconfident. Before the causal model the batch used the end of
  // the session's tilt at every time: 1.9 on the rotation, 1.3-2.2 on the
  // translation.
  sim::SimulationOptions so;
  so.frames = 300;
  so.seed = 1;
  const sim::SubjectChoice subject = sim::loadSubject(so);
  const sim::ScanSimulation run(so, subject.mesh, subject.head_height_m, subject.source);
  HardwarePoseOptions causal;
  causal.mode = HardwarePoseMode::Causal;
  const HardwarePoseEstimator hw(run.manifest(), run.imu().samples, run.trajectory().odometry(),
                                 causal);
  double zt = 0, zr = 0, mt = 0, mr = 0;
  int n = 0, nm = 0;
  for (int i = 0; i < run.frameCount(); ++i) {
    const double t = run.frameTime(i);
    const auto p = hw.poseAt(t);
    const auto sg = hw.sigmaAt(t);
    if (!p || !sg) continue;
    const Pose g = run.cameraPose(t);
    const Eigen::AngleAxisd ea(g.linear() * p->linear().transpose());
    zt += (p->translation() - g.translation()).cwiseQuotient(sg->translation_m).squaredNorm() / 3;
    zr += (ea.angle() * ea.axis()).cwiseQuotient(sg->rotation_rad).squaredNorm() / 3;
    ++n;
    if (i == 0) continue;
    const double t0 = run.frameTime(i - 1);
    const auto mo = hw.motionBetween(t0, t);
    ASSERT_TRUE(mo);
    const Pose gd = run.cameraPose(t0).inverse() * g;
    const Eigen::Matrix3d R0 = run.cameraPose(t0).linear();
    const Eigen::Vector3d et = R0 * (mo->delta.translation() - gd.translation());
    const Eigen::AngleAxisd em(gd.linear().transpose() * mo->delta.linear());
    mt += et.cwiseQuotient(mo->sigma.translation_m).squaredNorm() / 3;
    mr += (R0 * (em.angle() * em.axis())).cwiseQuotient(mo->sigma.rotation_rad).squaredNorm() / 3;
    ++nm;
  }
  ASSERT_GT(n, 290);
  zt = std::sqrt(zt / n);
  zr = std::sqrt(zr / n);
  mt = std::sqrt(mt / nm);
  mr = std::sqrt(mr / nm);
  EXPECT_GT(mt, 0.6);
  EXPECT_LT(mt, 1.3);
  EXPECT_GT(mr, 0.6);
  EXPECT_LT(mr, 1.3);
  EXPECT_GT(zr, 0.6);
  EXPECT_LT(zr, 1.3);
  EXPECT_GT(zt, 0.25);
  EXPECT_LT(zt, 1.3);
}

TEST(HardwarePoseStream, RefusesSamplesOutOfOrderAndHasNoPoseWithoutARobot) {
  const Streams s = simulated(4, 2.0);
  HardwarePoseStream stream(s.manifest);
  stream.addImu(s.imu[5]);
  EXPECT_THROW(stream.addImu(s.imu[4]), InputError);
  stream.addOdometry(s.odometry[5]);
  EXPECT_THROW(stream.addOdometry(s.odometry[4]), InputError);

  SessionManifest none;  // a hand-held scan: no robot, no pose
  HardwarePoseStream hand(none);
  for (const auto& x : s.imu)
    hand.addImu(x);
  for (const auto& x : s.odometry)
    hand.addOdometry(x);
  EXPECT_FALSE(hand.poseAt(1.0).has_value());
  EXPECT_FALSE(hand.running());
}

}  // namespace
}  // namespace headscan::fusion
