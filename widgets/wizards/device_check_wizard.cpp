#include "widgets/wizards/device_check_wizard.h"

#include <QLocale>

#include "widgets/log_widget.h"
#include "widgets/studio_settings.h"
#include "widgets/task_runner.h"
#include "widgets/translations.h"
#include "widgets/wizards/device_list_page.h"
#include "widgets/wizards/device_test_page.h"

namespace headscan::studio {

DeviceCheckWizard::DeviceCheckWizard(const StudioContext& context, QWidget* parent)
    : QWizard(parent), context_(context) {
  setObjectName(QStringLiteral("deviceCheckWizard"));
  setWindowTitle(tr("Device check"));
  // Numbers in the language's own form (a decimal comma in French).
  setLocale(QLocale(installedLanguage()));
  list_ = new DeviceListPage(this);
  test_ = new DeviceTestPage(this);
  setPage(ListPage, list_);
  setPage(TestPage, test_);
  resize(1100, 700);
}

DeviceCheckWizard::~DeviceCheckWizard() = default;

void DeviceCheckWizard::accept() {
  // The first depth camera that passed becomes the default of the live scan.
  for (int row : chosen) {
    const DeviceEntry& d = devices[std::size_t(row)];
    if ((d.kind == DeviceEntry::SimKinect || d.usb.kind == UsbKind::KinectV2) &&
        test_->passed(row)) {
      context_.settings->setDepthDevice(d.id);
      context_.log->info([name = d.name] { return tr("Depth camera: %1").arg(name); });
      break;
    }
  }
  // The first robot board that answered becomes the robot's port.
  for (int row : chosen) {
    const DeviceEntry& d = devices[std::size_t(row)];
    if (d.kind == DeviceEntry::SerialBoard && test_->passed(row)) {
      context_.settings->setRobotPort(d.port);
      context_.log->info([port = d.port] { return tr("Robot board: %1").arg(port); });
      break;
    }
  }
  QWizard::accept();
}

void DeviceCheckWizard::reject() {
  list_->tasks()->cancel();
  test_->tasks()->cancel();
  QWizard::reject();
}

}  // namespace headscan::studio
