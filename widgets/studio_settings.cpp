#include "widgets/studio_settings.h"

#include <QDir>
#include <algorithm>

namespace headscan::studio {

StudioSettings::StudioSettings()
    : settings_(std::make_unique<QSettings>(QStringLiteral("headscan"), QStringLiteral("studio"))) {
}

StudioSettings::StudioSettings(const QString& ini_file)
    : settings_(std::make_unique<QSettings>(ini_file, QSettings::IniFormat)) {}

QStringList StudioSettings::recentFiles() const {
  return settings_->value(QStringLiteral("files/recent")).toStringList();
}

void StudioSettings::addRecentFile(const QString& path) {
  QStringList list = recentFiles();
  const QString clean = QDir::cleanPath(path);
  list.removeAll(clean);
  list.prepend(clean);
  while (list.size() > kMaxRecentFiles)
    list.removeLast();
  settings_->setValue(QStringLiteral("files/recent"), list);
}

void StudioSettings::clearRecentFiles() {
  settings_->remove(QStringLiteral("files/recent"));
}

QString StudioSettings::lastFolder(const QString& purpose) const {
  const QString dir = settings_->value(QStringLiteral("folders/") + purpose).toString();
  return dir.isEmpty() || !QDir(dir).exists() ? QDir::homePath() : dir;
}

void StudioSettings::setLastFolder(const QString& purpose, const QString& folder) {
  settings_->setValue(QStringLiteral("folders/") + purpose, folder);
}

QString StudioSettings::language() const {
  return settings_->value(QStringLiteral("ui/language")).toString();
}
void StudioSettings::setLanguage(const QString& code) {
  settings_->setValue(QStringLiteral("ui/language"), code);
}

QString StudioSettings::depthDevice() const {
  return settings_->value(QStringLiteral("devices/depth"), QStringLiteral("sim-kinect2"))
      .toString();
}
void StudioSettings::setDepthDevice(const QString& id) {
  settings_->setValue(QStringLiteral("devices/depth"), id);
}
QString StudioSettings::robotPort() const {
  return settings_->value(QStringLiteral("devices/robot_port")).toString();
}
void StudioSettings::setRobotPort(const QString& port) {
  settings_->setValue(QStringLiteral("devices/robot_port"), port);
}

QList<StudioSettings::PrinterHost> StudioSettings::printerHosts() const {
  QList<PrinterHost> out;
  const int n = settings_->beginReadArray(QStringLiteral("printers"));
  for (int i = 0; i < n; ++i) {
    settings_->setArrayIndex(i);
    out.append({settings_->value(QStringLiteral("name")).toString(),
                settings_->value(QStringLiteral("url")).toString(),
                !settings_->value(QStringLiteral("key")).toString().isEmpty()});
  }
  settings_->endArray();
  return out;
}

namespace {
struct StoredHost {
  QString name, url, key;
};
QList<StoredHost> readHosts(QSettings& s) {
  QList<StoredHost> out;
  const int n = s.beginReadArray(QStringLiteral("printers"));
  for (int i = 0; i < n; ++i) {
    s.setArrayIndex(i);
    out.append({s.value(QStringLiteral("name")).toString(),
                s.value(QStringLiteral("url")).toString(),
                s.value(QStringLiteral("key")).toString()});
  }
  s.endArray();
  return out;
}
void writeHosts(QSettings& s, const QList<StoredHost>& hosts) {
  s.remove(QStringLiteral("printers"));
  s.beginWriteArray(QStringLiteral("printers"), static_cast<int>(hosts.size()));
  for (int i = 0; i < hosts.size(); ++i) {
    s.setArrayIndex(i);
    s.setValue(QStringLiteral("name"), hosts[i].name);
    s.setValue(QStringLiteral("url"), hosts[i].url);
    s.setValue(QStringLiteral("key"), hosts[i].key);
  }
  s.endArray();
}
}  // namespace

void StudioSettings::setPrinterHost(const QString& name, const QString& url,
                                    const QString& api_key) {
  auto hosts = readHosts(*settings_);
  bool found = false;
  for (auto& h : hosts) {
    if (h.name != name) continue;
    h.url = url;
    if (!api_key.isEmpty()) h.key = api_key;
    found = true;
  }
  if (!found) hosts.append({name, url, api_key});
  writeHosts(*settings_, hosts);
}

void StudioSettings::removePrinterHost(const QString& name) {
  auto hosts = readHosts(*settings_);
  hosts.erase(std::remove_if(hosts.begin(), hosts.end(),
                             [&](const StoredHost& h) { return h.name == name; }),
              hosts.end());
  writeHosts(*settings_, hosts);
}

QString StudioSettings::printerHostKey(const QString& name) const {
  for (const auto& h : readHosts(*settings_))
    if (h.name == name) return h.key;
  return {};
}

}  // namespace headscan::studio
