#pragma once
// The studio's main window (Tiled's habit: a thin window). It owns the
// document, the settings and the log, lays out the 3D view and the docks,
// and wires menu actions to engine calls run by the TaskRunner. It holds no
// algorithm: reading, writing, building and analysing are engine calls.

#include <QMainWindow>
#include <QPointer>
#include <QStringList>
#include <map>
#include <memory>

#include "widgets/studio_context.h"

class QAction;
class QDockWidget;
class QLabel;
class QToolBar;
class QMenu;
class QUndoView;
class QWizard;

namespace headscan::studio {

class Document;
class LayerPanel;
class Log;
class PropertiesPanel;
class StudioSettings;
class TaskRunner;
class TaskStatus;
class View3D;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  /// `settings`: nullptr uses the user's QSettings; tests pass their own.
  explicit MainWindow(std::unique_ptr<StudioSettings> settings = nullptr,
                      QWidget* parent = nullptr);
  ~MainWindow() override;

  Document* document() const { return doc_; }
  View3D* view() const { return view_; }
  TaskRunner* tasks() const { return tasks_; }
  Log* log() const { return log_; }
  StudioSettings* settings() const { return settings_.get(); }
  LayerPanel* layerPanel() const { return layers_; }
  PropertiesPanel* propertiesPanel() const { return properties_; }
  /// The status bar's measurement ("Distance: 111,9 mm"; hidden without one).
  QLabel* measureStatus() const { return measure_status_; }
  StudioContext context() const;
  /// The action named `name` (objectName), for tests and shortcuts.
  QAction* action(const QString& name) const;

 public slots:
  /// Opens a mesh, cloud or session (directory) on a worker; the result
  /// becomes a layer. While a task runs, the path waits for it to end.
  /// Returns false when the path is not something the engine reads.
  bool openPath(const QString& path);
  /// Saves the current layer (by extension). Errors go to the log and a message box.
  bool saveCurrentLayer(const QString& path);
  /// Builds the procedural bust (engine/subject) as a new layer.
  bool addProceduralBust();
  bool saveScreenshot(const QString& path);
  /// Shows the wizard named "device-check", "robot-loop", "live-scan",
  /// "head-crop", "scale-to-printer" or "hausdorff" (built now, not at
  /// start-up); returns it (nullptr for another name).
  QWizard* showWizard(const QString& name);
  void setLanguage(const QString& code);

 protected:
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;
  void closeEvent(QCloseEvent* event) override;
  void changeEvent(QEvent* event) override;

 private:
  void createActions();
  void createMenus();
  void retranslate();
  void retranslateUndo();
  void updateMeasureStatus();
  void updateRecentMenu();
  void updateActions();
  void chooseColour(int id);
  void deleteLayer(int id);
  void openDialog();
  void openSessionDialog();
  void saveDialog();
  void screenshotDialog();
  void printerHostsDialog();
  void about();

  std::unique_ptr<StudioSettings> settings_;
  Document* doc_ = nullptr;
  Log* log_ = nullptr;
  TaskRunner* tasks_ = nullptr;
  View3D* view_ = nullptr;
  LayerPanel* layers_ = nullptr;
  PropertiesPanel* properties_ = nullptr;
  TaskStatus* status_ = nullptr;
  QUndoView* history_ = nullptr;
  QDockWidget* layers_dock_ = nullptr;
  QDockWidget* properties_dock_ = nullptr;
  QDockWidget* log_dock_ = nullptr;
  QDockWidget* history_dock_ = nullptr;
  std::map<QString, QAction*> actions_;
  QMenu* file_menu_ = nullptr;
  QMenu* recent_menu_ = nullptr;
  QMenu* edit_menu_ = nullptr;
  QMenu* view_menu_ = nullptr;
  QMenu* tools_menu_ = nullptr;
  QMenu* settings_menu_ = nullptr;
  QMenu* language_menu_ = nullptr;
  QMenu* help_menu_ = nullptr;
  QToolBar* toolbar_ = nullptr;
  QLabel* hint_ = nullptr;
  QLabel* measure_status_ = nullptr;  // the view's measured distance, while it lasts
  QStringList pending_;               // paths to open after the running task
  QString bust_name_;                 // the bust layer's default name in the present language
};

}  // namespace headscan::studio
