#pragma once
// Device check, page 2: each chosen device tested on a worker: the camera
// gives a depth frame, the composite sensor streams samples, the robot's
// encoders answer. USB devices without a live driver in this build are
// reported as found but untested. Every figure shown is of this test: the
// samples and ticks of the half-second drive, and the time it took.

#include <QWizardPage>
#include <map>
#include <vector>

#include "engine/session/session.h"

class QTableWidget;

namespace headscan::studio {

/// Standard gravity, m/s^2: what an accelerometer at rest reads as |g|.
inline constexpr double kStandardGravityMps2 = 9.80665;
/// How far |g| may be from standard gravity for the accelerometer to pass,
/// m/s^2 (docs/studio.md, "Device check"): an MPU-6050 at 25 C may be 3 %
/// off in sensitivity and 80 mg off at zero g on its vertical axis (its
/// datasheet's limits, 1.13 m/s^2 together); a dead sensor (0), a wrong
/// range or scale (x2, x0.5) or an output in g (1.0) is far outside.
inline constexpr double kGravityToleranceMps2 = 1.2;

struct GravityCheck {
  double measured_mps2 = 0;  // |mean specific force| over the samples
  bool ok = false;           // within kGravityToleranceMps2 of standard gravity
};

/// |g| from accelerometer samples taken at rest or at the robot's slow
/// drive: the norm of their mean (the mean takes the noise off; the robot
/// reaches its 0.05 m/s at 13 / 16 rpm from rest, which averages to 0.1
/// m/s^2 over half a second, horizontal, so it adds under 0.001 m/s^2 to
/// the norm). No samples: not ok, 0.
GravityCheck checkGravity(const std::vector<ImuSample>& samples);

class DeviceCheckWizard;
class TaskRunner;

class DeviceTestPage : public QWizardPage {
  Q_OBJECT
 public:
  explicit DeviceTestPage(DeviceCheckWizard* wizard);
  void initializePage() override;
  void cleanupPage() override;
  bool isComplete() const override;
  /// True when the device in row `row` of the wizard's list passed its test.
  bool passed(int row) const;
  QTableWidget* table() const { return table_; }
  TaskRunner* tasks() const { return tasks_; }

 private:
  DeviceCheckWizard* wizard_;
  QTableWidget* table_;
  TaskRunner* tasks_;
  std::map<int, bool> passed_;
};

}  // namespace headscan::studio
