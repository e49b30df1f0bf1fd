#include "widgets/main_window.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QColorDialog>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHeaderView>
#include <QHelpEvent>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPushButton>
#include <QStatusBar>
#include <QStyle>
#include <QStyledItemDelegate>
#include <QTableWidget>
#include <QToolBar>
#include <QToolTip>
#include <QUndoStack>
#include <QUndoView>
#include <QVBoxLayout>
#include <QWizard>
#include <algorithm>

#include "engine/core/error.h"
#include "widgets/document.h"
#include "widgets/file_formats.h"
#include "widgets/layer_panel.h"
#include "widgets/log_widget.h"
#include "widgets/properties_panel.h"
#include "widgets/studio_settings.h"
#include "widgets/task_runner.h"
#include "widgets/task_status.h"
#include "widgets/translations.h"
#include "widgets/undo_commands.h"
#include "widgets/view3d.h"
#include "widgets/wizards/wizards.h"

#include "engine/subject/procedural_bust.h"
#include "widgets/session_layer.h"

// Resources of a static library are registered by hand (the linker drops
// their static initialisers); Q_INIT_RESOURCE must be outside a namespace.
static void initStudioResources() {
  Q_INIT_RESOURCE(icons);
}

namespace headscan::studio {

namespace {
/// History entries as wide as the dock at most: a long one ("Ajouter le
/// calque « Buste procédural »") is elided at the right edge, with the whole
/// text as its tooltip, instead of widening the list under a horizontal
/// scroll bar.
class ElidingDelegate : public QStyledItemDelegate {
 public:
  using QStyledItemDelegate::QStyledItemDelegate;

  QSize sizeHint(const QStyleOptionViewItem& option, const QModelIndex& index) const override {
    QSize hint = QStyledItemDelegate::sizeHint(option, index);
    if (const auto* view = qobject_cast<const QAbstractItemView*>(option.widget))
      hint.setWidth(std::min(hint.width(), std::max(1, view->viewport()->width())));
    return hint;
  }

  bool helpEvent(QHelpEvent* event, QAbstractItemView* view, const QStyleOptionViewItem& option,
                 const QModelIndex& index) override {
    if (event->type() != QEvent::ToolTip)
      return QStyledItemDelegate::helpEvent(event, view, option, index);
    const QString text = index.data(Qt::DisplayRole).toString();
    QStyleOptionViewItem full = option;
    initStyleOption(&full, index);
    const int needed = QStyledItemDelegate::sizeHint(full, index).width();
    if (needed > option.rect.width())
      QToolTip::showText(event->globalPos(), text, view);
    else
      QToolTip::hideText();
    return true;
  }
};
}  // namespace

MainWindow::MainWindow(std::unique_ptr<StudioSettings> settings, QWidget* parent)
    : QMainWindow(parent),
      settings_(settings ? std::move(settings) : std::make_unique<StudioSettings>()) {
  initStudioResources();
  setObjectName(QStringLiteral("headscanStudio"));
  setAcceptDrops(true);
  doc_ = new Document(this);
  log_ = new Log(this);
  tasks_ = new TaskRunner(this);

  view_ = new View3D(this);
  view_->setDocument(doc_);
  view_->setAcceptDrops(false);  // drops go to the window
  setCentralWidget(view_);

  layers_ = new LayerPanel(doc_, this);
  layers_dock_ = new QDockWidget(this);
  layers_dock_->setObjectName(QStringLiteral("layersDock"));
  layers_dock_->setWidget(layers_);
  addDockWidget(Qt::LeftDockWidgetArea, layers_dock_);

  properties_ = new PropertiesPanel(doc_, this);
  properties_dock_ = new QDockWidget(this);
  properties_dock_->setObjectName(QStringLiteral("propertiesDock"));
  properties_dock_->setWidget(properties_);
  addDockWidget(Qt::LeftDockWidgetArea, properties_dock_);

  history_ = new QUndoView(doc_->undoStack(), this);
  history_->setObjectName(QStringLiteral("history"));
  history_->setItemDelegate(new ElidingDelegate(history_));
  history_->setTextElideMode(Qt::ElideRight);
  history_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  history_->setResizeMode(QListView::Adjust);
  history_dock_ = new QDockWidget(this);
  history_dock_->setObjectName(QStringLiteral("historyDock"));
  history_dock_->setWidget(history_);
  addDockWidget(Qt::RightDockWidgetArea, history_dock_);

  auto* logWidget = new LogWidget(log_, this);
  log_dock_ = new QDockWidget(this);
  log_dock_->setObjectName(QStringLiteral("logDock"));
  log_dock_->setWidget(logWidget);
  addDockWidget(Qt::BottomDockWidgetArea, log_dock_);
  resizeDocks({layers_dock_, properties_dock_}, {260, 340}, Qt::Vertical);
  resizeDocks({layers_dock_, history_dock_}, {300, 220}, Qt::Horizontal);
  resizeDocks({log_dock_}, {140}, Qt::Vertical);

  status_ = new TaskStatus(tasks_, this);
  hint_ = new QLabel(this);
  statusBar()->addWidget(hint_, 1);
  measure_status_ = new QLabel(this);
  measure_status_->setObjectName(QStringLiteral("measureStatus"));
  measure_status_->hide();
  statusBar()->addPermanentWidget(measure_status_);
  statusBar()->addPermanentWidget(status_);

  createActions();
  createMenus();
  retranslate();
  updateRecentMenu();
  updateActions();

  connect(layers_, &LayerPanel::colourRequested, this, &MainWindow::chooseColour);
  connect(layers_, &LayerPanel::deleteRequested, this, &MainWindow::deleteLayer);
  connect(properties_, &PropertiesPanel::colourRequested, this, &MainWindow::chooseColour);
  connect(doc_, &Document::currentLayerChanged, this, [this](int id) {
    const Layer* l = doc_->find(id);
    view_->setUnits(l ? l->units : QStringLiteral("m"));
    updateActions();
  });
  connect(doc_, &Document::layerInserted, this, &MainWindow::updateActions);
  connect(doc_, &Document::layerRemoved, this, &MainWindow::updateActions);
  // The log lines name the task by its title function: they follow the language.
  connect(tasks_, &TaskRunner::started, this, [this](const QString&) {
    log_->info([t = tasks_->titleText()] { return tr("Started: %1").arg(t()); });
    updateActions();
  });
  connect(tasks_, &TaskRunner::succeeded, this, [this](const QString&) {
    log_->info([t = tasks_->titleText()] { return tr("Done: %1").arg(t()); });
  });
  connect(tasks_, &TaskRunner::cancelled, this, [this](const QString&) {
    log_->warning([t = tasks_->titleText()] {
      return tr("Cancelled: %1 (the document is unchanged)").arg(t());
    });
  });
  connect(tasks_, &TaskRunner::failed, this, [this](const QString& t, const QString& message) {
    // The message is the engine's (English); the rest is translated.
    log_->error(
        [tt = tasks_->titleText(), message] { return tr("%1 failed: %2").arg(tt(), message); });
    // The whole (engine, English) message is in the log; the status bar
    // only points there, and drops it on a language change.
    statusBar()->showMessage(tr("%1 failed (details in the log)").arg(t), 8000);
  });
  connect(tasks_, &TaskRunner::finished, this, [this] {
    updateActions();
    if (!pending_.isEmpty()) openPath(pending_.takeFirst());
  });
  // The status bar shows the view's measurement while it lasts: it goes
  // with the measured layer (removed, undone) and follows the language.
  connect(view_, &View3D::measurementChanged, this, &MainWindow::updateMeasureStatus);
  connect(view_, &View3D::measured, this, [this](double d, const QString&) {
    log_->info([d, units = view_->units()] { return View3D::distanceText(d, units); });
  });

  resize(1600, 960);
  restoreGeometry(settings_->raw().value(QStringLiteral("window/geometry")).toByteArray());
  restoreState(settings_->raw().value(QStringLiteral("window/state")).toByteArray());
  log_->info([] {
    return tr(
        "headscan studio ready. Open a mesh (Ctrl+O), drop files here, or build the procedural "
        "bust (Ctrl+B).");
  });
}

MainWindow::~MainWindow() {
  // The document (a child) outlives this class's members; its undo stack
  // signals on destruction must not reach retranslateUndo().
  doc_->undoStack()->disconnect(this);
}

StudioContext MainWindow::context() const {
  return {doc_, settings_.get(), log_};
}

QAction* MainWindow::action(const QString& name) const {
  auto it = actions_.find(name);
  return it == actions_.end() ? nullptr : it->second;
}

void MainWindow::createActions() {
  auto add = [this](const char* name, const QIcon& icon, const QKeySequence& key, auto slot) {
    auto* a = new QAction(icon, QString(), this);
    a->setObjectName(QString::fromLatin1(name));
    if (!key.isEmpty()) a->setShortcut(key);
    connect(a, &QAction::triggered, this, slot);
    actions_[a->objectName()] = a;
    addAction(a);
    return a;
  };
  QStyle* s = style();
  add("open", QIcon(QStringLiteral(":/icons/open.svg")), QKeySequence::Open,
      [this] { openDialog(); });
  add("openSession", QIcon(QStringLiteral(":/icons/session.svg")),
      QKeySequence(QStringLiteral("Ctrl+Shift+O")), [this] { openSessionDialog(); });
  add("save", QIcon(QStringLiteral(":/icons/save.svg")), QKeySequence::SaveAs,
      [this] { saveDialog(); });
  add("screenshot", QIcon(QStringLiteral(":/icons/screenshot.svg")), QKeySequence(Qt::Key_F12),
      [this] { screenshotDialog(); });
  add("bust", QIcon(QStringLiteral(":/icons/bust.svg")), QKeySequence(QStringLiteral("Ctrl+B")),
      [this] { addProceduralBust(); });
  add("quit", s->standardIcon(QStyle::SP_DialogCloseButton), QKeySequence::Quit,
      [this] { close(); });
  add("clearRecent", QIcon(), QKeySequence(), [this] {
    settings_->clearRecentFiles();
    updateRecentMenu();
  });

  // Our own undo/redo actions (not QUndoStack's), so that their text
  // follows the language menu.
  QUndoStack* stack = doc_->undoStack();
  QAction* undo = add("undo", QIcon(QStringLiteral(":/icons/undo.svg")), QKeySequence::Undo,
                      [stack] { stack->undo(); });
  QAction* redo = add("redo", QIcon(QStringLiteral(":/icons/redo.svg")), QKeySequence::Redo,
                      [stack] { stack->redo(); });
  redo->setShortcuts({QKeySequence::Redo, QKeySequence(QStringLiteral("Ctrl+Y"))});
  connect(stack, &QUndoStack::canUndoChanged, undo, &QAction::setEnabled);
  connect(stack, &QUndoStack::canRedoChanged, redo, &QAction::setEnabled);
  connect(stack, &QUndoStack::undoTextChanged, this, [this] { retranslateUndo(); });
  connect(stack, &QUndoStack::redoTextChanged, this, [this] { retranslateUndo(); });
  undo->setEnabled(false);
  redo->setEnabled(false);

  add("deleteLayer", s->standardIcon(QStyle::SP_TrashIcon), QKeySequence::Delete,
      [this] { deleteLayer(doc_->currentLayer()); });
  add("renameLayer", QIcon(), QKeySequence(Qt::Key_F2), [this] {
    const Layer* l = doc_->find(doc_->currentLayer());
    if (!l) return;
    bool ok = false;
    const QString name = QInputDialog::getText(this, tr("Rename layer"), tr("Name:"),
                                               QLineEdit::Normal, l->name, &ok);
    if (ok && !name.trimmed().isEmpty() && name != l->name)
      doc_->undoStack()->push(new RenameLayerCommand(doc_, l->id, name.trimmed()));
  });
  add("colourLayer", QIcon(QStringLiteral(":/icons/colour.svg")),
      QKeySequence(QStringLiteral("Ctrl+K")), [this] { chooseColour(doc_->currentLayer()); });
  add("toggleLayer", QIcon(), QKeySequence(QStringLiteral("Ctrl+H")), [this] {
    if (const Layer* l = doc_->find(doc_->currentLayer()))
      doc_->undoStack()->push(new SetVisibilityCommand(doc_, l->id, !l->visible));
  });

  add("resetView", QIcon(QStringLiteral(":/icons/reset.svg")), QKeySequence(Qt::Key_Home),
      [this] { view_->resetCamera(); });
  add("viewFront", QIcon(QStringLiteral(":/icons/front.svg")),
      QKeySequence(QStringLiteral("Ctrl+1")),
      [this] { view_->setStandardView(StandardView::Front); });
  add("viewLeft", QIcon(QStringLiteral(":/icons/left.svg")), QKeySequence(QStringLiteral("Ctrl+2")),
      [this] { view_->setStandardView(StandardView::Left); });
  add("viewRight", QIcon(QStringLiteral(":/icons/right.svg")),
      QKeySequence(QStringLiteral("Ctrl+3")),
      [this] { view_->setStandardView(StandardView::Right); });
  add("viewBack", QIcon(QStringLiteral(":/icons/back.svg")), QKeySequence(QStringLiteral("Ctrl+4")),
      [this] { view_->setStandardView(StandardView::Back); });
  add("viewTop", QIcon(QStringLiteral(":/icons/top.svg")), QKeySequence(QStringLiteral("Ctrl+5")),
      [this] { view_->setStandardView(StandardView::Top); });
  QAction* measure =
      add("measure", QIcon(QStringLiteral(":/icons/measure.svg")),
          QKeySequence(QStringLiteral("M")), [this](bool on) { view_->setMeasuring(on); });
  measure->setCheckable(true);
  add("cancelTask", s->standardIcon(QStyle::SP_BrowserStop), QKeySequence(Qt::Key_Escape),
      [this] { tasks_->cancel(); });

  struct WizardAction {
    const char* name;
    const char* icon;
    const char* key;
  };
  for (const WizardAction& w :
       {WizardAction{"device-check", ":/icons/device.svg", "Ctrl+Shift+D"},
        WizardAction{"robot-loop", ":/icons/robot.svg", "Ctrl+Shift+R"},
        WizardAction{"live-scan", ":/icons/scan.svg", "Ctrl+Shift+L"},
        WizardAction{"head-crop", ":/icons/crop.svg", "Ctrl+Shift+C"},
        WizardAction{"scale-to-printer", ":/icons/printer.svg", "Ctrl+Shift+P"},
        WizardAction{"hausdorff", ":/icons/compare.svg", "Ctrl+Shift+H"}}) {
    const QString name = QString::fromLatin1(w.name);
    QAction* a = add(w.name, QIcon(QString::fromLatin1(w.icon)),
                     QKeySequence(QString::fromLatin1(w.key)), [this, name] { showWizard(name); });
    a->setObjectName(QStringLiteral("wizard-") + name);
    actions_.erase(name);
    actions_[a->objectName()] = a;
  }
  add("printerHosts", QIcon(QStringLiteral(":/icons/printer.svg")), QKeySequence(),
      [this] { printerHostsDialog(); });
  add("about", s->standardIcon(QStyle::SP_MessageBoxInformation), QKeySequence::HelpContents,
      [this] { about(); });
}

void MainWindow::createMenus() {
  file_menu_ = menuBar()->addMenu(QString());
  file_menu_->addAction(action(QStringLiteral("open")));
  file_menu_->addAction(action(QStringLiteral("openSession")));
  recent_menu_ = file_menu_->addMenu(QString());
  file_menu_->addAction(action(QStringLiteral("bust")));
  file_menu_->addSeparator();
  file_menu_->addAction(action(QStringLiteral("save")));
  file_menu_->addAction(action(QStringLiteral("screenshot")));
  file_menu_->addSeparator();
  file_menu_->addAction(action(QStringLiteral("quit")));

  edit_menu_ = menuBar()->addMenu(QString());
  edit_menu_->addAction(action(QStringLiteral("undo")));
  edit_menu_->addAction(action(QStringLiteral("redo")));
  edit_menu_->addSeparator();
  edit_menu_->addAction(action(QStringLiteral("renameLayer")));
  edit_menu_->addAction(action(QStringLiteral("colourLayer")));
  edit_menu_->addAction(action(QStringLiteral("toggleLayer")));
  edit_menu_->addAction(action(QStringLiteral("deleteLayer")));

  view_menu_ = menuBar()->addMenu(QString());
  for (const char* n : {"resetView", "viewFront", "viewLeft", "viewRight", "viewBack", "viewTop"})
    view_menu_->addAction(action(QString::fromLatin1(n)));
  view_menu_->addSeparator();
  view_menu_->addAction(action(QStringLiteral("measure")));
  view_menu_->addSeparator();
  for (QDockWidget* d : {layers_dock_, properties_dock_, history_dock_, log_dock_})
    view_menu_->addAction(d->toggleViewAction());

  tools_menu_ = menuBar()->addMenu(QString());
  for (const char* n : {"wizard-device-check", "wizard-robot-loop", "wizard-live-scan"})
    tools_menu_->addAction(action(QString::fromLatin1(n)));
  tools_menu_->addSeparator();
  for (const char* n : {"wizard-head-crop", "wizard-scale-to-printer", "wizard-hausdorff"})
    tools_menu_->addAction(action(QString::fromLatin1(n)));
  tools_menu_->addSeparator();
  tools_menu_->addAction(action(QStringLiteral("cancelTask")));

  settings_menu_ = menuBar()->addMenu(QString());
  language_menu_ = settings_menu_->addMenu(QString());
  auto* group = new QActionGroup(this);
  for (const QString& code : availableLanguages()) {
    QAction* a = language_menu_->addAction(languageName(code));
    a->setObjectName(QStringLiteral("language-") + code);
    a->setCheckable(true);
    a->setChecked(code == installedLanguage());
    group->addAction(a);
    connect(a, &QAction::triggered, this, [this, code] { setLanguage(code); });
    actions_[a->objectName()] = a;
  }
  settings_menu_->addAction(action(QStringLiteral("printerHosts")));

  help_menu_ = menuBar()->addMenu(QString());
  help_menu_->addAction(action(QStringLiteral("about")));

  toolbar_ = addToolBar(QString());
  toolbar_->setObjectName(QStringLiteral("mainToolBar"));
  toolbar_->setIconSize(QSize(24, 24));
  for (const char* n : {"open",
                        "save",
                        "bust",
                        "",
                        "undo",
                        "redo",
                        "",
                        "resetView",
                        "viewFront",
                        "viewLeft",
                        "viewRight",
                        "viewBack",
                        "viewTop",
                        "measure",
                        "screenshot",
                        "",
                        "wizard-device-check",
                        "wizard-robot-loop",
                        "wizard-live-scan",
                        "wizard-head-crop",
                        "wizard-scale-to-printer",
                        "wizard-hausdorff"}) {
    if (!*n)
      toolbar_->addSeparator();
    else
      toolbar_->addAction(action(QString::fromLatin1(n)));
  }
}

void MainWindow::retranslate() {
  setWindowTitle(tr("headscan studio"));
  auto text = [this](const char* name, const QString& t, const QString& tip = {}) {
    if (QAction* a = action(QString::fromLatin1(name))) {
      a->setText(t);
      a->setToolTip(tip.isEmpty() ? QString(t).remove(QLatin1Char('&')).remove(QStringLiteral("…"))
                                  : tip);
      a->setStatusTip(a->toolTip());
    }
  };
  text("open", tr("&Open…"), tr("Open a mesh or point cloud (PLY, OBJ, STL, OFF, PCD)"));
  text("openSession", tr("Open &Session…"), tr("Open a scanning session or a TUM RGB-D sequence"));
  text("save", tr("&Save Layer As…"), tr("Save the current layer (PLY, STL, OBJ, OFF)"));
  text("screenshot", tr("Save Screens&hot…"), tr("Save the 3D view as a PNG image"));
  text("bust", tr("New Procedural &Bust"), tr("Build the built-in head-and-shoulders subject"));
  text("quit", tr("&Quit"));
  text("clearRecent", tr("Clear List"));
  text("renameLayer", tr("&Rename Layer…"));
  text("colourLayer", tr("Layer &Colour…"));
  text("toggleLayer", tr("Show/&Hide Layer"));
  text("deleteLayer", tr("&Delete Layer"));
  text("resetView", tr("&Reset View"), tr("Fit everything in the view (Home)"));
  text("viewFront", tr("&Front"), tr("Look at the face (Ctrl+1)"));
  text("viewLeft", tr("&Left"), tr("Look from the subject's left (Ctrl+2)"));
  text("viewRight", tr("R&ight"), tr("Look from the subject's right (Ctrl+3)"));
  text("viewBack", tr("&Back"), tr("Look at the back of the head (Ctrl+4)"));
  text("viewTop", tr("&Top"), tr("Look down on the crown (Ctrl+5)"));
  text("measure", tr("&Measure Distance"),
       tr("Click two points to measure the distance between them (M)"));
  text("cancelTask", tr("&Cancel Running Task"),
       tr("Stop the running task; the document stays as it was (Esc)"));
  text("wizard-device-check", tr("&Device Check…"), tr("List and test the attached devices"));
  text("wizard-robot-loop", tr("&Robot Loop…"), tr("Drive the robot round the subject"));
  text("wizard-live-scan", tr("&Live Scan…"),
       tr("Scan the subject (on the simulator or a live camera)"));
  text("wizard-head-crop", tr("&Head Crop…"), tr("Cut the head or bust out of a reconstruction"));
  text("wizard-scale-to-printer", tr("&Scale to Printer…"),
       tr("Scale, close and export the model for a printer"));
  text("wizard-hausdorff", tr("Hausdorff &Comparison…"),
       tr("Compare a mesh with a reference scan"));
  text("printerHosts", tr("&Printer Hosts…"));
  text("about", tr("&About headscan studio"));
  retranslateUndo();
  file_menu_->setTitle(tr("&File"));
  recent_menu_->setTitle(tr("Open &Recent"));
  edit_menu_->setTitle(tr("&Edit"));
  view_menu_->setTitle(tr("&View"));
  tools_menu_->setTitle(tr("&Tools"));
  settings_menu_->setTitle(tr("&Settings"));
  language_menu_->setTitle(tr("&Language"));
  help_menu_->setTitle(tr("&Help"));
  toolbar_->setWindowTitle(tr("Main toolbar"));
  layers_dock_->setWindowTitle(tr("Layers"));
  properties_dock_->setWindowTitle(tr("Properties"));
  history_dock_->setWindowTitle(tr("History"));
  log_dock_->setWindowTitle(tr("Log"));
  history_->setEmptyLabel(tr("<empty>"));
  // The bust's layer keeps its default name in the new language (a name the
  // technician gave stays as it is).
  const QString bust = tr("Procedural bust");
  if (!bust_name_.isEmpty() && bust_name_ != bust)
    for (int id : doc_->ids())
      if (const Layer* l = doc_->find(id); l && l->name == bust_name_) doc_->setName(id, bust);
  bust_name_ = bust;
  // History entries are rebuilt from their commands' arguments; the view
  // only rereads them when it is given its stack again.
  StudioCommand::retranslateStack(doc_->undoStack());
  history_->setStack(nullptr);
  history_->setStack(doc_->undoStack());
  statusBar()->clearMessage();
  hint_->setText(tr("Left drag: orbit · middle drag: pan · wheel: zoom · M: measure"));
  updateMeasureStatus();
}

void MainWindow::retranslateUndo() {
  QUndoStack* stack = doc_->undoStack();
  QAction* u = action(QStringLiteral("undo"));
  QAction* r = action(QStringLiteral("redo"));
  u->setText(stack->canUndo() ? tr("&Undo %1").arg(stack->undoText()) : tr("&Undo"));
  r->setText(stack->canRedo() ? tr("&Redo %1").arg(stack->redoText()) : tr("&Redo"));
  u->setToolTip(tr("Undo (Ctrl+Z)"));
  r->setToolTip(tr("Redo (Ctrl+Shift+Z)"));
}

void MainWindow::updateMeasureStatus() {
  const QString text = view_->measurementText();
  measure_status_->setText(text);
  measure_status_->setVisible(!text.isEmpty());
}

void MainWindow::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QMainWindow::changeEvent(event);
}

void MainWindow::setLanguage(const QString& code) {
  if (!installLanguage(code)) {
    log_->warning([code] { return tr("No translation found for %1.").arg(languageName(code)); });
    return;
  }
  settings_->setLanguage(code);
  retranslate();  // now, not when the posted LanguageChange arrives
  if (QAction* a = action(QStringLiteral("language-") + code)) a->setChecked(true);
  // The language named in the reader's language (a Chinese log says 法语, not Français).
  log_->info([code] { return tr("Language: %1").arg(translatedLanguageName(code)); });
}

void MainWindow::updateRecentMenu() {
  recent_menu_->clear();
  const QStringList files = settings_->recentFiles();
  for (int i = 0; i < files.size(); ++i) {
    const QString path = files[i];
    QAction* a = recent_menu_->addAction(
        QStringLiteral("&%1 %2").arg(i + 1).arg(QFileInfo(path).fileName()));
    a->setToolTip(path);
    connect(a, &QAction::triggered, this, [this, path] { openPath(path); });
  }
  if (!files.isEmpty()) recent_menu_->addSeparator();
  recent_menu_->addAction(action(QStringLiteral("clearRecent")));
  recent_menu_->setEnabled(true);
}

void MainWindow::updateActions() {
  const Layer* l = doc_->find(doc_->currentLayer());
  const bool busy = tasks_->busy();
  const bool geometry = l && ((l->mesh && !l->mesh->empty()) || (l->cloud && !l->cloud->empty()));
  action(QStringLiteral("save"))->setEnabled(geometry);
  action(QStringLiteral("deleteLayer"))->setEnabled(l != nullptr);
  action(QStringLiteral("renameLayer"))->setEnabled(l != nullptr);
  action(QStringLiteral("colourLayer"))->setEnabled(l != nullptr);
  action(QStringLiteral("toggleLayer"))->setEnabled(l != nullptr);
  action(QStringLiteral("cancelTask"))->setEnabled(busy);
  action(QStringLiteral("bust"))->setEnabled(!busy);
}

bool MainWindow::openPath(const QString& path) {
  if (tasks_->busy()) {
    // One task at a time: the file opens when the running task ends.
    pending_ << path;
    return true;
  }
  const QFileInfo info(path);
  if (info.isDir()) {
    settings_->setLastFolder(QStringLiteral("session"), info.absolutePath());
    settings_->addRecentFile(info.absoluteFilePath());
    updateRecentMenu();
    const QString dir = info.absoluteFilePath();
    return tasks_->run<Layer>(
        [name = info.fileName()] { return tr("Opening session %1").arg(name); },
        [dir](const Progress& p) { return loadSessionLayer(dir, p); },
        [this](Layer& layer) {
          doc_->undoStack()->push(new AddLayerCommand(doc_, layer));
          log_->info([source = layer.source] { return tr("Session %1 opened").arg(source); });
        });
  }
  if (!isReadable(path)) {
    log_->error([path] {
      return tr("%1: not a format headscan reads (PLY, OBJ, STL, OFF, PCD)").arg(path);
    });
    return false;
  }
  settings_->setLastFolder(QStringLiteral("open"), info.absolutePath());
  settings_->addRecentFile(info.absoluteFilePath());
  updateRecentMenu();
  const QString file = info.absoluteFilePath();
  return tasks_->run<LoadedGeometry>(
      [name = info.fileName()] { return tr("Opening %1").arg(name); },
      [file](const Progress& p) { return loadGeometry(file, p); },
      [this, file](LoadedGeometry& g) {
        Layer layer;
        layer.name = QFileInfo(file).completeBaseName();
        layer.source = file;
        layer.units = tr("file units");
        if (g.mesh) {
          layer.kind = LayerKind::Mesh;
          layer.use_vertex_colours = g.mesh->hasColors();
          layer.mesh = g.mesh;
        } else {
          layer.kind = LayerKind::PointCloud;
          layer.colour = QColor(120, 190, 255);
          layer.cloud = g.cloud;
        }
        for (const QString& w : g.warnings)
          log_->warning(w);
        doc_->undoStack()->push(new AddLayerCommand(doc_, layer));
      });
}

bool MainWindow::saveCurrentLayer(const QString& path) {
  const Layer* l = doc_->find(doc_->currentLayer());
  if (!l) return false;
  try {
    writeLayerGeometry(*l, path);
  } catch (const std::exception& e) {
    log_->error(QString::fromUtf8(e.what()));
    return false;
  }
  settings_->setLastFolder(QStringLiteral("save"), QFileInfo(path).absolutePath());
  log_->info([name = l->name, path] { return tr("Saved %1 to %2").arg(name, path); });
  return true;
}

bool MainWindow::addProceduralBust() {
  return tasks_->run<std::shared_ptr<TriangleMesh>>(
      [] { return tr("Building the procedural bust"); },
      [](const Progress& p) {
        return std::make_shared<TriangleMesh>(makeProceduralBust(BustParams{}, p));
      },
      [this](std::shared_ptr<TriangleMesh>& mesh) {
        Layer layer;
        layer.name = tr("Procedural bust");
        bust_name_ = layer.name;
        layer.kind = LayerKind::Mesh;
        layer.colour = QColor(224, 190, 160);
        layer.mesh = mesh;
        doc_->undoStack()->push(new AddLayerCommand(doc_, layer));
      });
}

bool MainWindow::saveScreenshot(const QString& path) {
  view_->render();
  const QImage image = view_->grabImage();
  if (image.isNull() || !image.save(path)) {
    log_->error([path] { return tr("%1: the screenshot could not be written").arg(path); });
    return false;
  }
  settings_->setLastFolder(QStringLiteral("screenshot"), QFileInfo(path).absolutePath());
  log_->info([path] { return tr("Screenshot saved to %1").arg(path); });
  return true;
}

QWizard* MainWindow::showWizard(const QString& name) {
  QWizard* w = createWizard(name, context(), this);
  if (!w) {
    log_->warning([name] { return tr("There is no wizard named %1.").arg(name); });
    return nullptr;
  }
  w->setAttribute(Qt::WA_DeleteOnClose);
  w->setWindowModality(Qt::NonModal);
  w->show();
  return w;
}

void MainWindow::openDialog() {
  const QStringList files =
      QFileDialog::getOpenFileNames(this, tr("Open meshes or point clouds"),
                                    settings_->lastFolder(QStringLiteral("open")), openFilter());
  for (const QString& f : files)
    openPath(f);
}

void MainWindow::openSessionDialog() {
  const QString dir = QFileDialog::getExistingDirectory(
      this, tr("Open session folder"), settings_->lastFolder(QStringLiteral("session")));
  if (!dir.isEmpty()) openPath(dir);
}

void MainWindow::saveDialog() {
  const Layer* l = doc_->find(doc_->currentLayer());
  if (!l) return;
  const bool cloud = !l->mesh && l->cloud;
  const QString path =
      QFileDialog::getSaveFileName(this, tr("Save layer"),
                                   settings_->lastFolder(QStringLiteral("save")) +
                                       QLatin1Char('/') + l->name + QStringLiteral(".ply"),
                                   cloud ? saveCloudFilter() : saveMeshFilter());
  if (!path.isEmpty() && !saveCurrentLayer(path))
    QMessageBox::warning(this, tr("Save layer"),
                         log_->lines().isEmpty() ? QString() : log_->lines().last());
}

void MainWindow::screenshotDialog() {
  const QString path = QFileDialog::getSaveFileName(
      this, tr("Save screenshot"),
      settings_->lastFolder(QStringLiteral("screenshot")) + QStringLiteral("/headscan.png"),
      tr("PNG images (*.png)"));
  if (!path.isEmpty()) saveScreenshot(path);
}

void MainWindow::chooseColour(int id) {
  const Layer* l = doc_->find(id);
  if (!l) return;
  const QColor c = QColorDialog::getColor(l->colour, this, tr("Layer colour"));
  if (c.isValid() && c != l->colour) doc_->undoStack()->push(new SetColourCommand(doc_, id, c));
}

void MainWindow::deleteLayer(int id) {
  if (doc_->find(id)) doc_->undoStack()->push(new RemoveLayerCommand(doc_, id));
}

void MainWindow::printerHostsDialog() {
  QDialog dialog(this);
  dialog.setWindowTitle(tr("Printer hosts"));
  auto* layout = new QVBoxLayout(&dialog);
  auto* table = new QTableWidget(&dialog);
  table->setColumnCount(3);
  table->setHorizontalHeaderLabels({tr("Name"), tr("Address"), tr("API key")});
  table->horizontalHeader()->setStretchLastSection(true);
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  auto refresh = [this, table] {
    const auto hosts = settings_->printerHosts();
    table->setRowCount(static_cast<int>(hosts.size()));
    for (int i = 0; i < hosts.size(); ++i) {
      table->setItem(i, 0, new QTableWidgetItem(hosts[i].name));
      table->setItem(i, 1, new QTableWidgetItem(hosts[i].url));
      // The key itself is never shown, only whether one is stored.
      table->setItem(i, 2, new QTableWidgetItem(hosts[i].has_key ? tr("stored") : tr("none")));
    }
    table->resizeColumnsToContents();
  };
  refresh();
  layout->addWidget(table);
  auto* form = new QFormLayout();
  auto* name = new QLineEdit(&dialog);
  auto* url = new QLineEdit(&dialog);
  url->setPlaceholderText(QStringLiteral("octoprint://octopi.local"));
  auto* key = new QLineEdit(&dialog);
  key->setEchoMode(QLineEdit::Password);
  key->setPlaceholderText(tr("leave empty to keep the stored key"));
  form->addRow(tr("Name:"), name);
  form->addRow(tr("Address:"), url);
  form->addRow(tr("API key:"), key);
  layout->addLayout(form);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, &dialog);
  QPushButton* save = buttons->addButton(tr("Add or update"), QDialogButtonBox::ActionRole);
  QPushButton* remove = buttons->addButton(tr("Remove"), QDialogButtonBox::ActionRole);
  buttons->button(QDialogButtonBox::Close)->setText(tr("Close"));
  layout->addWidget(buttons);
  connect(save, &QPushButton::clicked, &dialog, [&] {
    if (name->text().trimmed().isEmpty()) return;
    settings_->setPrinterHost(name->text().trimmed(), url->text().trimmed(), key->text());
    key->clear();
    refresh();
  });
  connect(remove, &QPushButton::clicked, &dialog, [&] {
    settings_->removePrinterHost(name->text().trimmed());
    refresh();
  });
  connect(table, &QTableWidget::cellClicked, &dialog, [&](int row, int) {
    name->setText(table->item(row, 0)->text());
    url->setText(table->item(row, 1)->text());
  });
  connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  // A small table: under half the screen, never the fixed 620x360 it had.
  sizeDialogToScreen(&dialog, QSize(680, 400), 0.45);
  dialog.exec();
}

void MainWindow::about() {
  QMessageBox::about(
      this, tr("About headscan studio"),
      tr("<h3>headscan studio %1</h3><p>Scan a head with a depth camera carried round it by a "
         "robot, fuse, crop, scale to a printer and compare with a reference scan.</p>"
         "<p>After Zhang, Han, Dong and El Saddik, <i>Development of an Automatic 3D Human Head "
         "Scanning-Printing System</i>.</p>")
          .arg(QCoreApplication::applicationVersion()));
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (!event->mimeData()->hasUrls()) return;
  for (const QUrl& url : event->mimeData()->urls()) {
    const QString path = url.toLocalFile();
    if (!path.isEmpty() && (isReadable(path) || QFileInfo(path).isDir())) {
      event->acceptProposedAction();
      return;
    }
  }
}

void MainWindow::dropEvent(QDropEvent* event) {
  for (const QUrl& url : event->mimeData()->urls()) {
    const QString path = url.toLocalFile();
    if (path.isEmpty()) continue;
    openPath(path);
  }
  event->acceptProposedAction();
}

void MainWindow::closeEvent(QCloseEvent* event) {
  settings_->raw().setValue(QStringLiteral("window/geometry"), saveGeometry());
  settings_->raw().setValue(QStringLiteral("window/state"), saveState());
  tasks_->cancel();
  event->accept();
}

}  // namespace headscan::studio
