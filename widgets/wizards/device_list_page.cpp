#include "widgets/wizards/device_list_page.h"

#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QToolButton>
#include <QVBoxLayout>

#include "devices/arduino/serial_robot.h"
#include "widgets/studio_settings.h"
#include "widgets/task_runner.h"
#include "widgets/task_status.h"
#include "widgets/wizards/device_check_wizard.h"
#include "widgets/wizards/wizards.h"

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
    case DeviceEntry::SerialBoard:
      return DeviceListPage::tr("Robot board (serial port)");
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
/// What the worker finds: the USB bus and the serial ports.
struct DeviceScan {
  UsbScan usb;
  QStringList ports;
};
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
  table_->setHorizontalHeaderLabels(
      {tr("Device"), tr("Kind"), tr("USB id"), tr("Bus / address or port")});
  table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
  for (int c = 1; c < 4; ++c)
    table_->horizontalHeader()->setSectionResizeMode(c, QHeaderView::ResizeToContents);
  table_->verticalHeader()->setVisible(false);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionMode(QAbstractItemView::NoSelection);
  layout->addWidget(table_, 1);
  note_ = new QLabel(this);
  note_->setWordWrap(true);
  layout->addWidget(note_);
  // A board the scan cannot see by its USB vendor (another bridge, a pty):
  // its serial port typed in.
  auto* row = new QHBoxLayout();
  row->addWidget(new QLabel(tr("Robot board on serial port:"), this));
  port_ = new QLineEdit(this);
  port_->setObjectName(QStringLiteral("serialPort"));
  port_->setPlaceholderText(QStringLiteral("/dev/ttyACM0"));
  row->addWidget(port_, 1);
  auto* add = new QPushButton(tr("Add"), this);
  padButton(add);
  add->setObjectName(QStringLiteral("addSerialPort"));
  row->addWidget(add);
  auto* again = new QPushButton(tr("Scan again"), this);
  padButton(again);
  row->addWidget(again);
  layout->addLayout(row);
  // The progress without its own Cancel: the wizard's Cancel (or Stop) ends the task.
  auto* progress = new TaskStatus(tasks_, this);
  progress->cancelButton()->hide();
  layout->addWidget(progress);
  connect(again, &QPushButton::clicked, this, &DeviceListPage::rescan);
  connect(add, &QPushButton::clicked, this, [this] { addSerialPort(port_->text().trimmed()); });
  connect(port_, &QLineEdit::returnPressed, this,
          [this] { addSerialPort(port_->text().trimmed()); });
  connect(tasks_, &TaskRunner::finished, this, &QWizardPage::completeChanged);
  connect(table_, &QTableWidget::itemChanged, this, &QWizardPage::completeChanged);
}

void DeviceListPage::initializePage() {
  rescan();
}

void DeviceListPage::addSerialPort(const QString& port) {
  if (port.isEmpty()) return;
  if (!extra_ports_.contains(port)) extra_ports_.append(port);
  port_->clear();
  rescan();
}

void DeviceListPage::rescan() {
  QStringList extra = extra_ports_;
  // The board of the last passed test, while its port is there.
  const QString last =
      wizard_->context().settings ? wizard_->context().settings->robotPort() : QString();
  if (!last.isEmpty() && QFileInfo::exists(last) && !extra.contains(last)) extra.append(last);
  tasks_->run<DeviceScan>(
      tr("Scanning USB and serial ports"),
      [extra](const Progress&) {
        DeviceScan scan;
        scan.usb = scanUsb();
        for (const std::string& p : findArduinoPorts())
          scan.ports.append(QString::fromStdString(p));
        for (const QString& p : extra)
          if (!scan.ports.contains(p)) scan.ports.append(p);
        return scan;
      },
      [this](DeviceScan& found) {
        const UsbScan& scan = found.usb;
        auto& list = wizard_->devices;
        list.clear();
        list.push_back({DeviceEntry::SimKinect,
                        tr("Simulated Kinect v2"),
                        QStringLiteral("sim-kinect2"),
                        {},
                        {}});
        list.push_back({DeviceEntry::SimSensor,
                        tr("Simulated composite sensor (IMU, compass, encoders)"),
                        QStringLiteral("sim-sensor"),
                        {},
                        {}});
        list.push_back({DeviceEntry::SimRobot,
                        tr("Simulated robot (13/16 rpm)"),
                        QStringLiteral("sim-robot"),
                        {},
                        {}});
        for (const QString& port : found.ports) {
          DeviceEntry e;
          e.kind = DeviceEntry::SerialBoard;
          e.port = port;
          e.name = tr("Robot board (%1)").arg(QFileInfo(port).fileName());
          e.id = QStringLiteral("serial:") + port;
          list.push_back(e);
        }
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
                                   : d.kind == DeviceEntry::SerialBoard ? d.port
                                                                        : QStringLiteral("—")));
        }
        const QString ports =
            tr("%n serial port(s) that may be a robot board.", nullptr, int(found.ports.size()));
        if (!scan.error.isEmpty())
          // The reason says its own details in parentheses: not inside another pair.
          note_->setText(tr("USB could not be enumerated: %1. %2 The simulated devices are "
                            "always offered.")
                             .arg(scan.error, ports));
        else
          note_->setText(tr("%n USB device(s) found, %1 of them known to headscan. %2", nullptr,
                            int(scan.devices.size()))
                             .arg(locale().toString(known))
                             .arg(ports));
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
