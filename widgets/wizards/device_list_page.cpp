#include "widgets/wizards/device_list_page.h"

#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include "widgets/task_runner.h"
#include "widgets/task_status.h"
#include "widgets/wizards/device_check_wizard.h"

namespace headscan::studio {

namespace {
QString kindName(const DeviceEntry& d) {
  switch (d.kind) {
    case DeviceEntry::SimKinect:
      return DeviceListPage::tr("Depth camera (simulated)");
    case DeviceEntry::SimSensor:
      return DeviceListPage::tr("Composite sensor (simulated)");
    case DeviceEntry::SimRobot:
      return DeviceListPage::tr("Robot (simulated)");
    case DeviceEntry::Usb:
      break;
  }
  switch (d.usb.kind) {
    case UsbKind::KinectV2:
      return DeviceListPage::tr("Depth camera (Kinect v2)");
    case UsbKind::Arduino:
      return DeviceListPage::tr("Arduino: composite sensor or robot");
    case UsbKind::DepthCamera:
      return DeviceListPage::tr("Depth camera");
    case UsbKind::Other:
      break;
  }
  return DeviceListPage::tr("Other USB device");
}
}  // namespace

DeviceListPage::DeviceListPage(DeviceCheckWizard* wizard) : QWizardPage(wizard), wizard_(wizard) {
  setTitle(tr("Attached devices"));
  setSubTitle(
      tr("Devices headscan knows are checked for testing. The simulated devices are always "
         "available."));
  tasks_ = new TaskRunner(this);
  auto* layout = new QVBoxLayout(this);
  table_ = new QTableWidget(0, 4, this);
  table_->setObjectName(QStringLiteral("deviceTable"));
  table_->setHorizontalHeaderLabels({tr("Device"), tr("Kind"), tr("USB id"), tr("Bus / address")});
  table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
  table_->horizontalHeader()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
  table_->verticalHeader()->setVisible(false);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionMode(QAbstractItemView::NoSelection);
  layout->addWidget(table_, 1);
  note_ = new QLabel(this);
  note_->setWordWrap(true);
  layout->addWidget(note_);
  auto* again = new QPushButton(tr("Scan again"), this);
  layout->addWidget(again, 0, Qt::AlignLeft);
  layout->addWidget(new TaskStatus(tasks_, this));
  connect(again, &QPushButton::clicked, this, &DeviceListPage::rescan);
  connect(tasks_, &TaskRunner::finished, this, &QWizardPage::completeChanged);
  connect(table_, &QTableWidget::itemChanged, this, &QWizardPage::completeChanged);
}

void DeviceListPage::initializePage() {
  rescan();
}

void DeviceListPage::rescan() {
  tasks_->run<UsbScan>(
      tr("Scanning USB"), [](const Progress&) { return scanUsb(); },
      [this](UsbScan& scan) {
        auto& list = wizard_->devices;
        list.clear();
        list.push_back(
            {DeviceEntry::SimKinect, tr("Simulated Kinect v2"), QStringLiteral("sim-kinect2"), {}});
        list.push_back({DeviceEntry::SimSensor,
                        tr("Simulated composite sensor (IMU, compass, encoders)"),
                        QStringLiteral("sim-sensor"),
                        {}});
        list.push_back({DeviceEntry::SimRobot,
                        tr("Simulated robot (13/16 rpm)"),
                        QStringLiteral("sim-robot"),
                        {}});
        int known = 0;
        for (const UsbDevice& u : scan.devices) {
          DeviceEntry e;
          e.kind = DeviceEntry::Usb;
          e.usb = u;
          e.name = u.name.isEmpty() ? tr("USB device") : u.name;
          e.id = QStringLiteral("usb:%1:%2@%3.%4")
                     .arg(u.vendor, 4, 16, QLatin1Char('0'))
                     .arg(u.product, 4, 16, QLatin1Char('0'))
                     .arg(u.bus)
                     .arg(u.address);
          if (u.kind != UsbKind::Other) ++known;
          list.push_back(e);
        }
        table_->setRowCount(int(list.size()));
        for (int r = 0; r < int(list.size()); ++r) {
          const DeviceEntry& d = list[std::size_t(r)];
          auto* name = new QTableWidgetItem(d.name);
          name->setFlags(Qt::ItemIsEnabled | Qt::ItemIsUserCheckable);
          const bool relevant = d.kind != DeviceEntry::Usb || d.usb.kind != UsbKind::Other;
          name->setCheckState(relevant ? Qt::Checked : Qt::Unchecked);
          table_->setItem(r, 0, name);
          table_->setItem(r, 1, new QTableWidgetItem(kindName(d)));
          table_->setItem(
              r, 2,
              new QTableWidgetItem(d.kind == DeviceEntry::Usb
                                       ? QStringLiteral("%1:%2")
                                             .arg(d.usb.vendor, 4, 16, QLatin1Char('0'))
                                             .arg(d.usb.product, 4, 16, QLatin1Char('0'))
                                       : QStringLiteral("—")));
          table_->setItem(
              r, 3,
              new QTableWidgetItem(d.kind == DeviceEntry::Usb
                                       ? QStringLiteral("%1 / %2").arg(d.usb.bus).arg(d.usb.address)
                                       : QStringLiteral("—")));
        }
        if (!scan.error.isEmpty())
          note_->setText(
              tr("USB could not be enumerated (%1); only the simulated devices are offered.")
                  .arg(scan.error));
        else
          note_->setText(tr("%1 USB devices found, %2 of them known to headscan.")
                             .arg(scan.devices.size())
                             .arg(known));
      });
}

bool DeviceListPage::isComplete() const {
  if (tasks_->busy()) return false;
  for (int r = 0; r < table_->rowCount(); ++r)
    if (table_->item(r, 0) && table_->item(r, 0)->checkState() == Qt::Checked) return true;
  return false;
}

bool DeviceListPage::validatePage() {
  wizard_->chosen.clear();
  for (int r = 0; r < table_->rowCount(); ++r)
    if (table_->item(r, 0)->checkState() == Qt::Checked) wizard_->chosen.push_back(r);
  return !wizard_->chosen.empty();
}

}  // namespace headscan::studio
