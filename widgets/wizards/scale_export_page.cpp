#include "widgets/wizards/scale_export_page.h"

#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include "engine/core/error.h"
#include "engine/io/mesh_io.h"
#include "engine/print/upload.h"
#include "widgets/log_widget.h"
#include "widgets/studio_settings.h"
#include "widgets/task_runner.h"
#include "widgets/task_status.h"
#include "widgets/view3d.h"
#include "widgets/wizards/scale_wizard.h"

namespace headscan::studio {

ScaleExportPage::ScaleExportPage(ScaleWizard* wizard) : QWizardPage(wizard), wizard_(wizard) {
  setTitle(tr("Printable file"));
  setSubTitle(
      tr("The shell is closed and given a flat base, then written as an STL in millimetres."));
  tasks_ = new TaskRunner(this);
  auto* layout = new QHBoxLayout(this);
  auto* side = new QVBoxLayout();
  auto* fileBox = new QGroupBox(tr("STL file"), this);
  auto* ff = new QHBoxLayout(fileBox);
  path_ = new QLineEdit(fileBox);
  path_->setObjectName(QStringLiteral("stlPath"));
  auto* browse = new QPushButton(tr("Browse…"), fileBox);
  ff->addWidget(path_, 1);
  ff->addWidget(browse);
  side->addWidget(fileBox);
  write_ = new QPushButton(tr("Make printable and write STL"), this);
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
  time_ = new QLabel(sliceBox);
  time_->setWordWrap(true);
  host_ = new QComboBox(sliceBox);
  send_ = new QPushButton(tr("Send to printer host"), sliceBox);
  sf->addRow(slice_);
  sf->addRow(tr("Print time:"), time_);
  sf->addRow(tr("Host:"), host_);
  sf->addRow(send_);
  side->addWidget(sliceBox);
  side->addWidget(new TaskStatus(tasks_, this));
  side->addStretch(1);
  layout->addLayout(side);
  view_ = new View3D(this);
  view_->setUnits(QStringLiteral("mm"));
  layout->addWidget(view_, 1);

  connect(browse, &QPushButton::clicked, this, [this] {
    const QString p =
        QFileDialog::getSaveFileName(this, tr("Write STL"), path_->text(), tr("STL files (*.stl)"));
    if (!p.isEmpty()) path_->setText(p);
  });
  connect(write_, &QPushButton::clicked, this, [this] { writeStl(); });
  connect(slice_, &QPushButton::clicked, this, [this] { slice(); });
  connect(send_, &QPushButton::clicked, this, [this] { send(); });
  connect(tasks_, &TaskRunner::failed, this, [this](const QString& t, const QString& m) {
    result_->setText(tr("%1 failed: %2").arg(t, m));
    wizard_->context().log->error(tr("%1 failed: %2").arg(t, m));
  });
  connect(tasks_, &TaskRunner::cancelled, this, [this] { result_->setText(tr("Cancelled.")); });
  connect(tasks_, &TaskRunner::finished, this, [this] {
    const bool have = wizard_->state().printable != nullptr;
    slice_->setEnabled(have && slicerAvailable());
    send_->setEnabled(have && host_->count() > 0);
    write_->setEnabled(true);
    emit completeChanged();
  });
}

void ScaleExportPage::initializePage() {
  auto& s = wizard_->state();
  if (path_->text().isEmpty())
    path_->setText(wizard_->context().settings->lastFolder(QStringLiteral("print")) +
                   QLatin1Char('/') + s.name + QStringLiteral(".stl"));
  host_->clear();
  for (const auto& h : wizard_->context().settings->printerHosts())
    host_->addItem(h.name, h.url);
  slice_->setEnabled(false);
  send_->setEnabled(false);
  const bool slicer = slicerAvailable();
  slice_->setToolTip(slicer ? QString() : tr("PrusaSlicer is not installed"));
  time_->setText(slicer ? tr("slice to estimate") : tr("PrusaSlicer is not installed"));
  result_->setText(tr("Printed size: %1").arg(QString::fromStdString(s.decision.describe())));
}

void ScaleExportPage::cleanupPage() {
  tasks_->cancel();
}

bool ScaleExportPage::isComplete() const {
  return !tasks_->busy() && wizard_->state().printable != nullptr;
}

bool ScaleExportPage::writeStl() {
  auto& s = wizard_->state();
  const QString path = path_->text();
  if (path.isEmpty() || !s.mesh) return false;
  auto mesh = s.mesh;
  const double factor_mm = s.decision.factor * s.to_m * 1000.0;
  const bool rotate = s.decision.rotate_90;
  PrintableParams params;
  params.resolution = s.resolution;
  params.wall_thickness = s.wall_thickness_mm;
  // The engine's defaults are metres; the shell is built at print size (mm).
  params.base_cut = PrintableParams{}.base_cut * 1000.0;
  params.drain_hole_diameter = PrintableParams{}.drain_hole_diameter * 1000.0;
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
        result_->setText(tr("Wrote %1\n%2 × %3 × %4 mm, %5 triangles; %6 the %7.")
                             .arg(QDir::toNativeSeparators(path))
                             .arg(size.x(), 0, 'f', 1)
                             .arg(size.y(), 0, 'f', 1)
                             .arg(size.z(), 0, 'f', 1)
                             .arg(out.mesh->faces.size())
                             .arg(fits ? tr("fits") : tr("does NOT fit"))
                             .arg(QString::fromStdString(st.printer.name)));
        view_->setOverlayMesh(QStringLiteral("print"), out.mesh, QColor(120, 200, 160));
        view_->setStandardView(StandardView::Front);
        wizard_->context().log->info(result_->text());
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
                           .arg(r.layers)
                           .arg(r.filament_g, 0, 'f', 1));
      });
}

bool ScaleExportPage::send() {
  auto& s = wizard_->state();
  if (host_->currentIndex() < 0) return false;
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
        wizard_->context().log->info(result_->text());
      });
}

}  // namespace headscan::studio
