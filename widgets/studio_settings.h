#pragma once
// The studio's persistent settings (QSettings): recent files, last folders
// per purpose, language, devices, printer hosts. A printer host's API key is
// stored but never handed to a widget for display: panels only learn
// whether a key is set (`PrinterHost::has_key`).

#include <QList>
#include <QSettings>
#include <QString>
#include <QStringList>
#include <memory>

namespace headscan::studio {

class StudioSettings {
 public:
  /// The user's settings (organisation "headscan", application "studio").
  StudioSettings();
  /// Settings in an INI file (tests).
  explicit StudioSettings(const QString& ini_file);

  static constexpr int kMaxRecentFiles = 10;
  QStringList recentFiles() const;
  /// Puts `path` first (removing an older entry of it), keeps at most kMaxRecentFiles.
  void addRecentFile(const QString& path);
  void clearRecentFiles();

  /// Last folder used for `purpose` ("open", "save", "session", "screenshot"...);
  /// the home folder when none yet.
  QString lastFolder(const QString& purpose) const;
  void setLastFolder(const QString& purpose, const QString& folder);

  /// "en", "fr", "zh_CN", or empty for the system's language.
  QString language() const;
  void setLanguage(const QString& code);

  /// Device identifiers ("sim-kinect2", "kinect2:<serial>") last chosen.
  QString depthDevice() const;
  void setDepthDevice(const QString& id);
  QString robotPort() const;  // serial port of the Arduino board, e.g. /dev/ttyACM0
  void setRobotPort(const QString& port);

  struct PrinterHost {
    QString name;
    QString url;
    bool has_key = false;
  };
  QList<PrinterHost> printerHosts() const;
  /// Adds or updates a host; an empty `api_key` keeps the stored one.
  void setPrinterHost(const QString& name, const QString& url, const QString& api_key);
  void removePrinterHost(const QString& name);
  /// The stored key, for the upload request only (never for display).
  QString printerHostKey(const QString& name) const;

  QSettings& raw() { return *settings_; }

 private:
  std::unique_ptr<QSettings> settings_;
};

}  // namespace headscan::studio
