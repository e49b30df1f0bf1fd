#include "widgets/wizards/scale_export_page.h"

#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QPainter>
#include <QPushButton>
#include <QVBoxLayout>
#include <utility>
#include <vector>

#include "engine/core/error.h"
#include "engine/io/mesh_io.h"
#include "engine/print/upload.h"
#include "widgets/log_widget.h"
#include "widgets/studio_settings.h"
#include "widgets/task_runner.h"
#include "widgets/task_status.h"
#include "widgets/view3d.h"
#include "widgets/wizards/scale_wizard.h"
#include "widgets/wizards/wizards.h"

namespace headscan::studio {

void ElidedPathLabel::setPath(const QString& path) {
  path_ = path;
  setToolTip(QDir::toNativeSeparators(path));
  updateGeometry();
  update();
}

QSize ElidedPathLabel::sizeHint() const {
  return {fontMetrics().averageCharWidth() * 30, fontMetrics().height() + 8};
}

QSize ElidedPathLabel::minimumSizeHint() const {
  return {fontMetrics().averageCharWidth() * 10, fontMetrics().height() + 8};
}

void ElidedPathLabel::paintEvent(QPaintEvent*) {
  QPainter p(this);
  // Drawn like a read-only field: the path is chosen with Browse….
  p.fillRect(rect(), palette().color(QPalette::Base));
  p.setPen(palette().color(QPalette::Mid));
  p.drawRect(rect().adjusted(0, 0, -1, -1));
  p.setPen(palette().color(QPalette::Text));
  const QRect r = rect().adjusted(6, 0, -6, 0);
  // The middle goes, so that both the folder's start and the file name show.
  p.drawText(r, Qt::AlignLeft | Qt::AlignVCenter,
             fontMetrics().elidedText(QDir::toNativeSeparators(path_), Qt::ElideMiddle, r.width()));
}

QString ElidedPathLabel::shownText() const {
  return fontMetrics().elidedText(QDir::toNativeSeparators(path_), Qt::ElideMiddle,
                                  rect().adjusted(6, 0, -6, 0).width());
}

ScaleExportPage::ScaleExportPage(ScaleWizard* wizard) : QWizardPage(wizard), wizard_(wizard) {
  setTitle(tr("Printable file"));
  setSubTitle(
      tr("The shell is closed and given a flat base, then written as an STL in millimetres."));
  tasks_ = new TaskRunner(this);
  auto* layout = new QHBoxLayout(this);
  auto* side = new QVBoxLayout();
  auto* fileBox = new QGroupBox(tr("STL file"), this);
  auto* ff = new QVBoxLayout(fileBox);
  path_ = new ElidedPathLabel(fileBox);
  path_->setObjectName(QStringLiteral("stlPath"));
  auto* browse = new QPushButton(tr("Browse…"), fileBox);
  padButton(browse);
  auto* browseRow = new QHBoxLayout();
  browseRow->addStretch(1);
  browseRow->addWidget(browse);
  ff->addWidget(path_);
  ff->addLayout(browseRow);
  side->addWidget(fileBox);
  write_ = new QPushButton(tr("Make printable and write STL"), this);
  padButton(write_);
  write_->setObjectName(QStringLiteral("writeStl"));
  side->addWidget(write_);
  result_ = new QLabel(this);
  result_->setObjectName(QStringLiteral("printResult"));
  result_->setWordWrap(true);
  result_->setMinimumWidth(340);
  side->addWidget(result_);
  auto* sliceBox = new QGroupBox(tr("Slice and send"), this);
  auto* sf = new QFormLayout(sliceBox);
  slice_ = new QPushButton(tr("Slice (PrusaSlicer)"), sliceBox);
  padButton(slice_);
  time_ = new QLabel(sliceBox);
  time_->setWordWrap(true);
  host_ = new QComboBox(sliceBox);
  host_->setObjectName(QStringLiteral("printerHost"));
  host_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  host_->setMinimumContentsLength(12);
  send_ = new QPushButton(tr("Send to printer host"), sliceBox);
  padButton(send_);
  sf->addRow(slice_);
  sf->addRow(tr("Print time:"), time_);
  sf->addRow(tr("Host:"), host_);
  sf->addRow(send_);
  side->addWidget(sliceBox);
  side->addWidget(new TaskStatus(tasks_, this));
  side->addStretch(1);
  // The side column is wide enough for a path and the result; the view takes the rest.
  auto* sideWidget = new QWidget(this);
  sideWidget->setLayout(side);
  side->setContentsMargins(0, 0, 0, 0);
  sideWidget->setMinimumWidth(fontMetrics().averageCharWidth() * 52);
  sideWidget->setMaximumWidth(fontMetrics().averageCharWidth() * 95);
  layout->addWidget(sideWidget);
  view_ = new View3D(this);
  view_->setObjectName(QStringLiteral("printView"));
  view_->setUnits(QStringLiteral("mm"));
  layout->addWidget(view_, 1);

  connect(browse, &QPushButton::clicked, this, [this] {
    const QString p =
        QFileDialog::getSaveFileName(this, tr("Write STL"), path(), tr("STL files (*.stl)"));
    if (!p.isEmpty()) setPath(p);
  });
  connect(write_, &QPushButton::clicked, this, [this] { writeStl(); });
  connect(slice_, &QPushButton::clicked, this, [this] { slice(); });
  connect(send_, &QPushButton::clicked, this, [this] { send(); });
  connect(tasks_, &TaskRunner::failed, this, [this](const QString& t, const QString& m) {
    result_->setText(tr("%1 failed: %2").arg(t, m));
    wizard_->context().log->error([t, m] { return tr("%1 failed: %2").arg(t, m); });
  });
  connect(tasks_, &TaskRunner::cancelled, this, [this] { result_->setText(tr("Cancelled.")); });
  connect(tasks_, &TaskRunner::finished, this, [this] {
    const bool have = wizard_->state().printable != nullptr;
    slice_->setEnabled(have && slicerAvailable());
    send_->setEnabled(have && hasHost());
    write_->setEnabled(true);
    emit completeChanged();
  });
}

void ScaleExportPage::initializePage() {
  auto& s = wizard_->state();
  if (path().isEmpty())
    setPath(wizard_->context().settings->lastFolder(QStringLiteral("print")) + QLatin1Char('/') +
            s.name + QStringLiteral(".stl"));
  host_->clear();
  for (const auto& h : wizard_->context().settings->printerHosts()) {
    host_->addItem(h.name, h.url);
    host_->setItemData(host_->count() - 1, h.url, Qt::ToolTipRole);
  }
  host_->setEnabled(hasHost());
  if (!hasHost()) host_->addItem(tr("No printer host - add one in Settings"));
  slice_->setEnabled(false);
  send_->setEnabled(false);
  const bool slicer = slicerAvailable();
  slice_->setToolTip(slicer ? QString() : tr("PrusaSlicer is not installed"));
  time_->setText(slicer ? tr("slice to estimate") : tr("PrusaSlicer is not installed"));
  result_->setText(
      tr("Printed size (scaled model): %1\n%2\nThe printable shell is measured "
         "when it is written.")
          .arg(scaledSizeText(s.decision, locale()), scaleFactorText(s.decision, locale())));
  // Until the shell exists the preview shows the scaled model on the bed, so
  // the page never opens on an empty view.
  if (s.mesh) {
    auto placed = std::make_shared<TriangleMesh>(
        placedOnBed(*s.mesh, s.decision.factor * s.to_m * 1000.0, s.decision.rotate_90));
    showOnBed(placed, QColor(150, 170, 165));
  }
}

bool ScaleExportPage::hasHost() const {
  return host_->count() > 0 && host_->itemData(0).isValid();
}

QString ScaleExportPage::path() const {
  return path_->path();
}

void ScaleExportPage::setPath(const QString& path) {
  path_->setPath(path);
}

void ScaleExportPage::showOnBed(std::shared_ptr<const TriangleMesh> mesh, const QColor& colour) {
  view_->setOverlayMesh(QStringLiteral("print"), std::move(mesh), colour);
  const Eigen::Vector3d v = wizard_->state().printer.build_volume_mm;
  view_->setOverlayLines(QStringLiteral("volume"), buildVolumeEdges(v), QColor(80, 160, 255), 2.0);
  view_->setStandardView(StandardView::Front);
}

void ScaleExportPage::cleanupPage() {
  tasks_->cancel();
}

bool ScaleExportPage::isComplete() const {
  return !tasks_->busy() && wizard_->state().printable != nullptr;
}

bool ScaleExportPage::writeStl() {
  auto& s = wizard_->state();
  const QString path = this->path();
  if (path.isEmpty() || !s.mesh) return false;
  auto mesh = s.mesh;
  const double factor_mm = s.decision.factor * s.to_m * 1000.0;
  const bool rotate = s.decision.rotate_90;
  const PrintableParams params = printableParams(s);
  struct Out {
    std::shared_ptr<TriangleMesh> mesh;
    PrintableReport report;
  };
  write_->setEnabled(false);
  result_->setText(tr("Building the printable shell…"));
  return tasks_->run<Out>(
      tr("Making the print"),
      [mesh, factor_mm, rotate, params, path](const Progress& p) {
        Out out;
        const TriangleMesh placed = placedOnBed(*mesh, factor_mm, rotate);
        out.mesh = std::make_shared<TriangleMesh>(
            makePrintable(placed, params, &out.report, p.sub(0, 0.9)));
        MeshWriteOptions w;
        w.comment = "headscan studio";
        writeMesh(path.toStdString(), *out.mesh, w);
        p.report(1.0, "written");
        return out;
      },
      [this, path](Out& out) {
        auto& st = wizard_->state();
        st.printable = out.mesh;
        st.printable_report = out.report;
        st.stl = path;
        wizard_->context().settings->setLastFolder(QStringLiteral("print"),
                                                   QFileInfo(path).absolutePath());
        const Vec3d size = out.mesh->bounds().size();
        const Eigen::Vector3d v = st.printer.build_volume_mm;
        const bool fits = (size.array() <= v.array() + 1e-6).all();
        // A function of the language: the log line is written again after a
        // language change.
        const auto shellText = [size, faces = qulonglong(out.mesh->faces.size())] {
          const QLocale loc;
          return tr("Printed size (printable shell): %1 × %2 × %3 mm, %4 triangles.")
              .arg(loc.toString(size.x(), 'f', 1), loc.toString(size.y(), 'f', 1),
                   loc.toString(size.z(), 'f', 1), loc.toString(faces));
        };
        const QString shell = shellText();
        const QString printer = QString::fromStdString(st.printer.name);
        result_->setText(shell + QLatin1Char('\n') +
                         (fits ? tr("It fits the %1.").arg(printer)
                               : tr("It does NOT fit the %1.").arg(printer)) +
                         QLatin1Char('\n') + tr("Written to %1").arg(QFileInfo(path).fileName()));
        result_->setToolTip(QDir::toNativeSeparators(path));
        showOnBed(out.mesh, QColor(120, 200, 160));
        wizard_->context().log->info([path, shellText] {
          return tr("%1 written: %2").arg(QDir::toNativeSeparators(path), shellText());
        });
      });
}

bool ScaleExportPage::slice() {
  auto& s = wizard_->state();
  if (s.stl.isEmpty()) return false;
  const std::filesystem::path stl = s.stl.toStdString();
  const std::filesystem::path gcode = std::filesystem::path(stl).replace_extension(".gcode");
  const PrinterProfile printer = s.printer;
  return tasks_->run<SliceResult>(
      tr("Slicing"),
      [stl, gcode, printer](const Progress& p) {
        return sliceWithPrusaSlicer(stl, printer, gcode, {}, p);
      },
      [this](SliceResult& r) {
        wizard_->state().slice = r;
        time_->setText(tr("%1 (%2 layers, %3 g of filament)")
                           .arg(QString::fromStdString(r.print_time_text))
                           .arg(locale().toString(r.layers))
                           .arg(locale().toString(r.filament_g, 'f', 1)));
      });
}

bool ScaleExportPage::send() {
  auto& s = wizard_->state();
  if (!hasHost() || host_->currentIndex() < 0) return false;
  const QString name = host_->currentText();
  const std::string url = host_->currentData().toString().toStdString();
  // The key goes from the settings into the request only; nothing shows it.
  const std::string key = wizard_->context().settings->printerHostKey(name).toStdString();
  const std::filesystem::path file =
      s.slice ? s.slice->gcode : std::filesystem::path(s.stl.toStdString());
  return tasks_->run<UploadResult>(
      tr("Sending to %1").arg(name),
      [url, key, file](const Progress& p) {
        const UploadTarget target = UploadTarget::parse(url);
        UploadCredentials credentials = loadUploadCredentials(target);
        if (!key.empty()) credentials.api_key = key;
        return uploadFile(file, target, credentials, {}, p);
      },
      [this](UploadResult& r) {
        result_->setText(tr("Sent: %1").arg(QString::fromStdString(r.url)));
        wizard_->context().log->info(
            [url = QString::fromStdString(r.url)] { return tr("Sent: %1").arg(url); });
      });
}

}  // namespace headscan::studio
