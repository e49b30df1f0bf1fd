#include "widgets/view3d.h"

#include <QVTKOpenGLNativeWidget.h>
#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellPicker.h>
#include <vtkFloatArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkIdTypeArray.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkMapper.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkPropCollection.h>
#include <vtkProperty.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt32Array.h>
#include <vtkUnsignedCharArray.h>
#include <QElapsedTimer>
#include <QEvent>
#include <QFutureWatcher>
#include <QLabel>
#include <QLocale>
#include <QTimer>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <mutex>
#include <string>
#include <unordered_map>

#include "widgets/document.h"
#include "widgets/lod_proxy.h"

namespace headscan::studio {

namespace {

/// VTK's cell picker keeps what it hit (actors, their data) referenced until
/// its next pick; forget() lets go of it once the result is read, so that a
/// deleted layer's mesh is released at once.
class ForgetfulPicker : public vtkCellPicker {
 public:
  static ForgetfulPicker* New();
  vtkTypeMacro(ForgetfulPicker, vtkCellPicker);
  void forget() { Initialize(); }
};
vtkStandardNewMacro(ForgetfulPicker);

vtkSmartPointer<vtkPoints> toPoints(const std::vector<Vec3f>& pts) {
  auto arr = vtkSmartPointer<vtkFloatArray>::New();
  arr->SetNumberOfComponents(3);
  arr->SetNumberOfTuples(static_cast<vtkIdType>(pts.size()));
  static_assert(sizeof(Vec3f) == 3 * sizeof(float));
  if (!pts.empty()) std::memcpy(arr->GetPointer(0), pts.data(), pts.size() * sizeof(Vec3f));
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(arr);
  return points;
}

vtkSmartPointer<vtkUnsignedCharArray> toColours(const std::vector<Rgb8>& colours) {
  auto arr = vtkSmartPointer<vtkUnsignedCharArray>::New();
  arr->SetNumberOfComponents(3);
  arr->SetName("colours");
  arr->SetNumberOfTuples(static_cast<vtkIdType>(colours.size()));
  static_assert(sizeof(Rgb8) == 3);
  if (!colours.empty()) std::memcpy(arr->GetPointer(0), colours.data(), colours.size() * 3);
  return arr;
}

/// Cells of one size (1: vertices, 2: lines, 3: triangles) from flat indices.
vtkSmartPointer<vtkCellArray> toCells(const std::vector<vtkIdType>& flat, int size) {
  const vtkIdType n = static_cast<vtkIdType>(flat.size()) / size;
  auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
  offsets->SetNumberOfTuples(n + 1);
  for (vtkIdType i = 0; i <= n; ++i)
    offsets->SetValue(i, i * size);
  auto conn = vtkSmartPointer<vtkIdTypeArray>::New();
  conn->SetNumberOfTuples(static_cast<vtkIdType>(flat.size()));
  if (!flat.empty()) std::memcpy(conn->GetPointer(0), flat.data(), flat.size() * sizeof(vtkIdType));
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(offsets, conn);
  return cells;
}

// Zero-copy views. A layer's mesh is immutable and shared, so VTK can draw
// from its own buffers: copying the bust's 250k vertices and 500k faces into
// VTK arrays took about 0.1 s of the GUI thread, most of it page faults, right
// before the bust's first frame (issue 7: start-up). Each view keeps its mesh
// alive in this registry until VTK releases the array.
// Never destroyed: VTK may release an array while statics are torn down.
std::mutex& viewsMutex() {
  static auto* m = new std::mutex;
  return *m;
}
std::unordered_multimap<void*, std::shared_ptr<const void>>& viewOwners() {
  static auto* owners = new std::unordered_multimap<void*, std::shared_ptr<const void>>;
  return *owners;
}
void releaseView(void* data) {
  std::shared_ptr<const void> owner;  // dropped outside the lock
  std::lock_guard<std::mutex> lock(viewsMutex());
  if (auto it = viewOwners().find(data); it != viewOwners().end()) {
    owner = std::move(it->second);
    viewOwners().erase(it);
  }
}
/// A VTK array of `tuples` tuples (one a T, e.g. a Vec3f of 3 floats) that
/// reads `data` in place (VTK never writes into a mapper's input here) while
/// `owner` lives.
template <class Array, class T>
vtkSmartPointer<Array> viewOf(const std::shared_ptr<const void>& owner, const T* data,
                              std::size_t tuples) {
  using Value = typename Array::ValueType;
  static_assert(sizeof(T) % sizeof(Value) == 0);
  constexpr int components = static_cast<int>(sizeof(T) / sizeof(Value));
  auto arr = vtkSmartPointer<Array>::New();
  arr->SetNumberOfComponents(components);
  if (tuples == 0) return arr;
  Value* values = reinterpret_cast<Value*>(const_cast<T*>(data));
  {
    std::lock_guard<std::mutex> lock(viewsMutex());
    viewOwners().emplace(values, owner);
  }
  arr->SetArray(values, static_cast<vtkIdType>(tuples) * components, 0,
                vtkAbstractArray::VTK_DATA_ARRAY_USER_DEFINED);
  arr->SetArrayFreeFunction(&releaseView);
  return arr;
}

vtkSmartPointer<vtkPolyData> meshToPolyData(std::shared_ptr<const TriangleMesh> mesh,
                                            bool vertex_colours) {
  static_assert(sizeof(Vec3f) == 3 * sizeof(float) && sizeof(Vec3i) == 3 * sizeof(std::int32_t));
  static_assert(sizeof(Rgb8) == 3);
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(viewOf<vtkFloatArray>(mesh, mesh->vertices.data(), mesh->vertices.size()));
  poly->SetPoints(points);
  // Triangles: the faces are the connectivity as they are (32-bit cell
  // storage); only the offsets are written.
  const std::size_t n = mesh->faces.size();
  auto offsets = vtkSmartPointer<vtkTypeInt32Array>::New();
  offsets->SetNumberOfTuples(static_cast<vtkIdType>(n + 1));
  std::int32_t* o = offsets->GetPointer(0);
  for (std::size_t i = 0; i <= n; ++i)
    o[i] = static_cast<std::int32_t>(3 * i);
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  // Connectivity is one value a tuple.
  cells->SetData(offsets,
                 viewOf<vtkTypeInt32Array>(
                     mesh, reinterpret_cast<const std::int32_t*>(mesh->faces.data()), 3 * n));
  poly->SetPolys(cells);
  if (mesh->hasNormals())
    poly->GetPointData()->SetNormals(
        viewOf<vtkFloatArray>(mesh, mesh->normals.data(), mesh->normals.size()));
  if (vertex_colours && mesh->hasColors()) {
    auto colours = viewOf<vtkUnsignedCharArray>(mesh, mesh->colors.data(), mesh->colors.size());
    colours->SetName("colours");
    poly->GetPointData()->SetScalars(colours);
  }
  return poly;
}

vtkSmartPointer<vtkPolyData> cloudToPolyData(const PointCloud& cloud) {
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(toPoints(cloud.points));
  std::vector<vtkIdType> flat(cloud.points.size());
  for (std::size_t i = 0; i < flat.size(); ++i)
    flat[i] = static_cast<vtkIdType>(i);
  poly->SetVerts(toCells(flat, 1));
  if (cloud.hasColors()) poly->GetPointData()->SetScalars(toColours(cloud.colors));
  return poly;
}

vtkSmartPointer<vtkActor> actorFor(vtkSmartPointer<vtkPolyData> poly, bool smooth_normals) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  if (smooth_normals && !poly->GetPointData()->GetNormals() && poly->GetNumberOfPolys() > 0) {
    // Files without normals would otherwise render faceted.
    auto normals = vtkSmartPointer<vtkPolyDataNormals>::New();
    normals->SetInputData(poly);
    normals->SplittingOff();
    normals->ConsistencyOff();
    normals->Update();
    mapper->SetInputData(normals->GetOutput());
  } else {
    mapper->SetInputData(poly);
  }
  mapper->SetColorModeToDirectScalars();
  mapper->SetScalarVisibility(poly->GetPointData()->GetScalars() != nullptr);
  // The data never changes under a mapper (an edit builds a new one), so a
  // frame need not ask the pipeline whether it is up to date.
  mapper->Update();
  mapper->StaticOn();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}

void setColour(vtkActor* actor, const QColor& c, double opacity = 1.0) {
  actor->GetProperty()->SetColor(c.redF(), c.greenF(), c.blueF());
  actor->GetProperty()->SetOpacity(opacity);
}

}  // namespace

struct View3D::Impl {
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window;
  vtkSmartPointer<vtkRenderer> renderer;
  // Layer 1 of the window, on the same camera: what must never hide behind
  // a surface (the measured segment and its ends) is drawn there, after the
  // layers, on a cleared depth buffer.
  vtkSmartPointer<vtkRenderer> front;
  vtkSmartPointer<ForgetfulPicker> picker;
  vtkSmartPointer<vtkCallbackCommand> click;
  std::map<int, vtkSmartPointer<vtkActor>> layers;
  std::map<int, const void*> layer_geometry;  // what each layer actor was built from
  // Level of detail: the full mapper of each layer that has a proxy, and the
  // proxy's; the actor holds one of the two.
  std::map<int, vtkSmartPointer<vtkMapper>> full_mappers;
  std::map<int, vtkSmartPointer<vtkMapper>> proxy_mappers;
  vtkSmartPointer<vtkCallbackCommand> interaction;
  QTimer still;  // the full meshes come back when the mouse rests
  std::map<QString, vtkSmartPointer<vtkActor>> overlays;
  vtkSmartPointer<vtkActor> measure_actor;
  vtkSmartPointer<vtkCallbackCommand> frame_start, frame_end;
  QElapsedTimer frame_timer;
  // Proxies asked for since the last frame: started once a frame has shown
  // their layer, so that building them does not compete with that frame
  // (start-up: the bust's first frame) for the processor.
  struct PendingProxy {
    int id;
    std::shared_ptr<const TriangleMesh> mesh;
    bool vertex_colours;
  };
  std::vector<PendingProxy> pending_proxies;
  bool renderer_checked = false;
};

namespace {
/// Whether VTK draws with a software rasteriser (Mesa's llvmpipe under Xvfb
/// or on a machine without a GPU driver), read once a context exists.
bool softwareRenderer(vtkRenderWindow* window) {
  const char* caps = window->ReportCapabilities();
  if (!caps) return false;
  const std::string c(caps);
  for (const char* name : {"llvmpipe", "softpipe", "swrast", "SWR"})
    if (c.find(std::string("renderer string:  ") + name) != std::string::npos ||
        c.find(std::string("renderer string: ") + name) != std::string::npos)
      return true;
  return false;
}
}  // namespace

View3D::View3D(QWidget* parent) : QWidget(parent), impl_(std::make_unique<Impl>()) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  vtk_ = new QVTKOpenGLNativeWidget(this);
  layout->addWidget(vtk_);
  impl_->window = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  vtk_->setRenderWindow(impl_->window);
  impl_->renderer = vtkSmartPointer<vtkRenderer>::New();
  impl_->renderer->GradientBackgroundOn();
  impl_->renderer->SetBackground(0.20, 0.22, 0.26);
  impl_->renderer->SetBackground2(0.52, 0.56, 0.62);
  impl_->window->AddRenderer(impl_->renderer);
  impl_->front = vtkSmartPointer<vtkRenderer>::New();
  impl_->window->SetNumberOfLayers(2);
  impl_->front->SetLayer(1);
  impl_->front->SetActiveCamera(impl_->renderer->GetActiveCamera());
  impl_->front->InteractiveOff();
  impl_->window->AddRenderer(impl_->front);
  auto style = vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New();
  vtk_->interactor()->SetInteractorStyle(style);
  // Orbit, pan, dolly and wheel steps start and end an interaction on the
  // style: proxies while it lasts, full meshes once the mouse rests.
  impl_->interaction = vtkSmartPointer<vtkCallbackCommand>::New();
  impl_->interaction->SetClientData(this);
  impl_->interaction->SetCallback([](vtkObject*, unsigned long event, void* client, void*) {
    auto* self = static_cast<View3D*>(client);
    if (event == vtkCommand::StartInteractionEvent) {
      self->impl_->still.stop();
      self->setInteracting(true);
    } else {
      self->impl_->still.start();
    }
  });
  style->AddObserver(vtkCommand::StartInteractionEvent, impl_->interaction);
  style->AddObserver(vtkCommand::EndInteractionEvent, impl_->interaction);
  impl_->still.setSingleShot(true);
  impl_->still.setInterval(250);
  connect(&impl_->still, &QTimer::timeout, this, [this] { setInteracting(false); });
  impl_->picker = vtkSmartPointer<ForgetfulPicker>::New();
  impl_->picker->SetTolerance(0.002);

  // In measuring mode a left click picks a point instead of starting an orbit.
  impl_->click = vtkSmartPointer<vtkCallbackCommand>::New();
  impl_->click->SetClientData(this);
  impl_->click->SetCallback([](vtkObject* caller, unsigned long, void* client, void*) {
    auto* self = static_cast<View3D*>(client);
    if (!self->measuring_ && !self->picking_) return;
    auto* iren = static_cast<vtkRenderWindowInteractor*>(caller);
    const int* pos = iren->GetEventPosition();
    if (self->impl_->picker->Pick(pos[0], pos[1], 0, self->impl_->renderer)) {
      double p[3];
      self->impl_->picker->GetPickPosition(p);
      const int layer = self->layerOfActor(self->impl_->picker->GetActor());
      self->impl_->picker->forget();
      if (self->measuring_)
        self->addMeasurePoint(Vec3d(p[0], p[1], p[2]), layer);
      else
        emit self->pointPicked(Vec3d(p[0], p[1], p[2]));
    }
    self->impl_->click->SetAbortFlag(1);
  });
  vtk_->interactor()->AddObserver(vtkCommand::LeftButtonPressEvent, impl_->click, 10.0f);

  impl_->frame_start = vtkSmartPointer<vtkCallbackCommand>::New();
  impl_->frame_start->SetClientData(this);
  impl_->frame_start->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    auto* self = static_cast<View3D*>(client);
    self->impl_->frame_timer.start();
    // VTK's frame buffer takes 8 samples a pixel by default: free on a GPU,
    // but on a software rasteriser every frame shades and resolves them all.
    // There, one sample and FXAA (a screen-space pass, Lottes 2009) keep the
    // edges smooth at a fraction of the cost (issue 7: the orbit). Decided
    // here, with the context current but before the frame creates its
    // buffers: decided after the first frame, that frame cleared 8 samples a
    // pixel (about 0.2 s on llvmpipe at start-up) and the next one built the
    // buffers again, one sample and the FXAA pass, as the bust came in.
    if (!self->impl_->renderer_checked) {
      self->impl_->renderer_checked = true;
      if (softwareRenderer(self->impl_->window)) {
        self->impl_->window->SetMultiSamples(0);
        self->impl_->renderer->UseFXAAOn();
        self->software_ = true;
      }
    }
  });
  impl_->frame_end = vtkSmartPointer<vtkCallbackCommand>::New();
  impl_->frame_end->SetClientData(this);
  impl_->frame_end->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    auto* self = static_cast<View3D*>(client);
    const qint64 ns =
        self->impl_->frame_timer.isValid() ? self->impl_->frame_timer.nsecsElapsed() : 0;
    emit self->frameRendered(double(ns) / 1e6);
    if (!self->impl_->pending_proxies.empty())
      QTimer::singleShot(0, self, [self] {
        auto pending = std::move(self->impl_->pending_proxies);
        self->impl_->pending_proxies.clear();
        for (auto& p : pending)
          self->requestProxy(p.id, std::move(p.mesh), p.vertex_colours);
      });
  });
  impl_->window->AddObserver(vtkCommand::StartEvent, impl_->frame_start);
  impl_->window->AddObserver(vtkCommand::EndEvent, impl_->frame_end);

  measure_label_ = new QLabel(vtk_);
  measure_label_->setObjectName(QStringLiteral("measureLabel"));
  measure_label_->setStyleSheet(
      QStringLiteral("QLabel { background: rgba(20,20,24,190); color: white; padding: 4px 8px; "
                     "border-radius: 3px; }"));
  measure_label_->move(8, 8);
  measure_label_->hide();
  setMinimumSize(320, 240);
}

View3D::~View3D() = default;

void View3D::setDocument(Document* doc) {
  if (doc_) {
    disconnect(doc_, nullptr, this, nullptr);
    for (auto& [id, actor] : impl_->layers)
      impl_->renderer->RemoveActor(actor);
    impl_->layers.clear();
    impl_->layer_geometry.clear();
  }
  // Points measured on another document's layers mean nothing here.
  if (!measure_points_.empty()) clearMeasurement();
  doc_ = doc;
  if (!doc) return;
  connect(doc, &Document::layerInserted, this, [this](int id, int) {
    syncLayer(id);
    if (!first_fit_done_) {
      first_fit_done_ = true;
      resetCamera();
    }
    render();
  });
  connect(doc, &Document::layerRemoved, this, [this](int id) {
    removeLayerActor(id);
    clearMeasurementOn(id);
    render();
  });
  connect(doc, &Document::layerChanged, this, [this](int id, int) {
    // New geometry (a crop, a scale) moves the surface under the points.
    if (auto it = impl_->layer_geometry.find(id); it != impl_->layer_geometry.end()) {
      const Layer* l = doc_->find(id);
      const void* now = !l        ? nullptr
                        : l->mesh ? static_cast<const void*>(l->mesh.get())
                                  : static_cast<const void*>(l->cloud.get());
      if (now != it->second) clearMeasurementOn(id);
    }
    syncLayer(id);
    render();
  });
  for (int id : doc->ids())
    syncLayer(id);
  if (doc->count() > 0) {
    first_fit_done_ = true;
    resetCamera();
  }
}

void View3D::removeLayerActor(int id) {
  if (auto it = impl_->layers.find(id); it != impl_->layers.end()) {
    impl_->renderer->RemoveActor(it->second);
    impl_->layers.erase(it);
    impl_->layer_geometry.erase(id);
  }
  impl_->full_mappers.erase(id);
  impl_->proxy_mappers.erase(id);
  auto& pending = impl_->pending_proxies;
  pending.erase(std::remove_if(pending.begin(), pending.end(),
                               [id](const Impl::PendingProxy& p) { return p.id == id; }),
                pending.end());
}

void View3D::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange && (measuring_ || !measure_points_.empty()))
    updateMeasureLabel();
  QWidget::changeEvent(event);
}

void View3D::requestProxy(int id, std::shared_ptr<const TriangleMesh> mesh, bool vertex_colours) {
  // The worker reads the immutable mesh and builds its own VTK data; only the
  // finished poly data crosses to this thread.
  auto* watcher = new QFutureWatcher<vtkSmartPointer<vtkPolyData>>(this);
  const void* geometry = mesh.get();
  connect(watcher, &QFutureWatcher<vtkSmartPointer<vtkPolyData>>::finished, this,
          [this, watcher, id, geometry, vertex_colours] {
            watcher->deleteLater();
            vtkSmartPointer<vtkPolyData> poly = watcher->result();
            auto it = impl_->layers.find(id);
            if (!poly || it == impl_->layers.end() || impl_->layer_geometry[id] != geometry)
              return;  // the layer changed meanwhile
            vtkSmartPointer<vtkActor> proxy = actorFor(poly, false);
            proxy->GetMapper()->SetScalarVisibility(
                it->second->GetMapper()->GetScalarVisibility() && vertex_colours);
            impl_->full_mappers[id] = it->second->GetMapper();
            impl_->proxy_mappers[id] = proxy->GetMapper();
            if (interacting_) it->second->SetMapper(proxy->GetMapper());
            emit proxyReady(id);
          });
  watcher->setFuture(QtConcurrent::run([mesh, vertex_colours]() -> vtkSmartPointer<vtkPolyData> {
    try {
      return meshToPolyData(
          std::make_shared<const TriangleMesh>(makeInteractionProxy(*mesh, lodTargetTriangles())),
          vertex_colours);
    } catch (const std::exception&) {
      return nullptr;  // no proxy: the full mesh is drawn while dragging too
    }
  }));
}

void View3D::setInteracting(bool on) {
  if (on == interacting_) return;
  interacting_ = on;
  for (auto& [id, actor] : impl_->layers) {
    auto proxy = impl_->proxy_mappers.find(id);
    if (proxy == impl_->proxy_mappers.end()) continue;
    actor->SetMapper(on ? proxy->second : impl_->full_mappers[id]);
  }
  if (!on) render();
}

bool View3D::hasProxy(int id) const {
  return impl_->proxy_mappers.count(id) > 0;
}

std::size_t View3D::drawnTriangles() const {
  std::size_t n = 0;
  auto count = [&n](vtkActor* a) {
    if (!a->GetVisibility() || !a->GetMapper()) return;
    if (auto* poly = vtkPolyData::SafeDownCast(a->GetMapper()->GetInputDataObject(0, 0)))
      n += static_cast<std::size_t>(poly->GetNumberOfPolys());
  };
  for (auto& [id, actor] : impl_->layers)
    count(actor);
  for (auto& [key, actor] : impl_->overlays)
    count(actor);
  return n;
}

void View3D::orbit(double azimuth_deg, double elevation_deg) {
  vtkCamera* cam = impl_->renderer->GetActiveCamera();
  cam->Azimuth(azimuth_deg);
  cam->Elevation(elevation_deg);
  cam->OrthogonalizeViewUp();
  impl_->renderer->ResetCameraClippingRange();
  renderNow();
}

void View3D::syncLayer(int id) {
  const Layer* l = doc_ ? doc_->find(id) : nullptr;
  if (!l) {
    removeLayerActor(id);
    return;
  }
  const void* geometry = l->mesh ? static_cast<const void*>(l->mesh.get()) : l->cloud.get();
  auto it = impl_->layers.find(id);
  const bool rebuild = it == impl_->layers.end() || impl_->layer_geometry[id] != geometry ||
                       (it->second->GetMapper()->GetScalarVisibility() != 0) !=
                           (l->use_vertex_colours && l->mesh && l->mesh->hasColors());
  if (rebuild) {
    removeLayerActor(id);
    vtkSmartPointer<vtkActor> actor;
    if (l->mesh && !l->mesh->empty()) {
      actor = actorFor(meshToPolyData(l->mesh, l->use_vertex_colours), true);
    } else if (l->cloud && !l->cloud->empty()) {
      actor = actorFor(cloudToPolyData(*l->cloud), false);
      actor->GetProperty()->SetPointSize(2);
    }
    if (!actor) return;
    actor->GetProperty()->SetSpecular(0.15);
    impl_->renderer->AddActor(actor);
    impl_->layers[id] = actor;
    impl_->layer_geometry[id] = geometry;
    it = impl_->layers.find(id);
    if (l->mesh && l->mesh->faces.size() > lodThreshold())
      impl_->pending_proxies.push_back({id, l->mesh, l->use_vertex_colours});
  }
  setColour(it->second, l->colour);
  it->second->SetVisibility(l->visible);
}

void View3D::setOverlayMesh(const QString& key, std::shared_ptr<const TriangleMesh> mesh,
                            const QColor& colour, double opacity, bool vertex_colours) {
  removeOverlay(key);
  if (!mesh || mesh->empty()) return;
  auto actor = actorFor(meshToPolyData(mesh, vertex_colours), true);
  setColour(actor, colour, opacity);
  impl_->renderer->AddActor(actor);
  impl_->overlays[key] = actor;
}

void View3D::setOverlayLines(const QString& key,
                             const std::vector<std::pair<Vec3d, Vec3d>>& segments,
                             const QColor& colour, double width_px) {
  removeOverlay(key);
  if (segments.empty()) return;
  std::vector<Vec3f> pts;
  std::vector<vtkIdType> flat;
  for (const auto& [a, b] : segments) {
    flat.push_back(static_cast<vtkIdType>(pts.size()));
    pts.push_back(a.cast<float>());
    flat.push_back(static_cast<vtkIdType>(pts.size()));
    pts.push_back(b.cast<float>());
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(toPoints(pts));
  poly->SetLines(toCells(flat, 2));
  auto actor = actorFor(poly, false);
  setColour(actor, colour);
  actor->GetProperty()->SetLineWidth(static_cast<float>(width_px));
  actor->GetProperty()->LightingOff();
  impl_->renderer->AddActor(actor);
  impl_->overlays[key] = actor;
}

void View3D::removeOverlay(const QString& key) {
  if (auto it = impl_->overlays.find(key); it != impl_->overlays.end()) {
    impl_->renderer->RemoveActor(it->second);
    impl_->overlays.erase(it);
  }
}

void View3D::clearOverlays() {
  for (auto& [key, actor] : impl_->overlays)
    impl_->renderer->RemoveActor(actor);
  impl_->overlays.clear();
}

void View3D::resetCamera() {
  impl_->renderer->ResetCamera();
  render();
}

void View3D::frameBox(const AxisBox& box) {
  if (box.empty()) return;
  double b[6] = {box.min.x(), box.max.x(), box.min.y(), box.max.y(), box.min.z(), box.max.z()};
  impl_->renderer->ResetCamera(b);
  // The clipping range must still hold everything drawn, not only the box.
  impl_->renderer->ResetCameraClippingRange();
  render();
}

QRectF View3D::projectedBox(const AxisBox& box) const {
  if (box.empty()) return {};
  vtkRenderer* r = impl_->renderer;
  const double ratio = devicePixelRatioF();
  const double h = r->GetSize()[1];
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (int i = 0; i < 8; ++i) {
    r->SetWorldPoint(i & 1 ? box.max.x() : box.min.x(), i & 2 ? box.max.y() : box.min.y(),
                     i & 4 ? box.max.z() : box.min.z(), 1.0);
    r->WorldToDisplay();
    const double* d = r->GetDisplayPoint();
    // VTK's display y runs up from the bottom, in device pixels.
    const double x = d[0] / ratio, y = (h - d[1]) / ratio;
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  }
  return QRectF(QPointF(x0, y0), QPointF(x1, y1));
}

void View3D::setStandardView(StandardView view) {
  vtkCamera* cam = impl_->renderer->GetActiveCamera();
  double fp[3];
  cam->GetFocalPoint(fp);
  // Subject frame: z up, face along +y, the subject's right along +x.
  Vec3d dir(0, 1, 0), up(0, 0, 1);
  switch (view) {
    case StandardView::Front:
      dir = {0, 1, 0};
      break;
    case StandardView::Back:
      dir = {0, -1, 0};
      break;
    case StandardView::Left:
      dir = {-1, 0, 0};
      break;
    case StandardView::Right:
      dir = {1, 0, 0};
      break;
    case StandardView::Top:
      dir = {0, 0, 1};
      up = {0, 1, 0};
      break;
  }
  cam->SetFocalPoint(fp);
  cam->SetPosition(fp[0] + dir.x(), fp[1] + dir.y(), fp[2] + dir.z());
  cam->SetViewUp(up.x(), up.y(), up.z());
  impl_->renderer->ResetCamera();
  render();
}

void View3D::setMeasuring(bool on) {
  measuring_ = on;
  if (!on) clearMeasurement();
  setCursor(on ? Qt::CrossCursor : Qt::ArrowCursor);
}

void View3D::setPicking(bool on) {
  picking_ = on;
  setCursor(on || measuring_ ? Qt::CrossCursor : Qt::ArrowCursor);
}

void View3D::setMarkers(const QString& key, const std::vector<Vec3d>& points,
                        const QColor& colour) {
  removeOverlay(key);
  if (points.empty()) return;
  std::vector<Vec3f> pts;
  std::vector<vtkIdType> verts;
  for (const auto& q : points) {
    verts.push_back(static_cast<vtkIdType>(pts.size()));
    pts.push_back(q.cast<float>());
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(toPoints(pts));
  poly->SetVerts(toCells(verts, 1));
  auto actor = actorFor(poly, false);
  setColour(actor, colour);
  actor->GetProperty()->SetPointSize(12);
  actor->GetProperty()->SetRenderPointsAsSpheres(true);
  actor->GetProperty()->LightingOff();
  impl_->renderer->AddActor(actor);
  impl_->overlays[key] = actor;
  render();
}

int View3D::layerOfActor(const void* actor) const {
  if (!actor) return 0;
  for (const auto& [id, a] : impl_->layers)
    if (a.GetPointer() == actor) return id;
  return 0;
}

void View3D::clearMeasurementOn(int layer) {
  if (std::find(measure_layers_.begin(), measure_layers_.end(), layer) != measure_layers_.end())
    clearMeasurement();
}

void View3D::addMeasurePoint(const Vec3d& p, int layer) {
  if (measure_points_.size() >= 2) {
    measure_points_.clear();
    measure_layers_.clear();
  }
  measure_points_.push_back(p);
  measure_layers_.push_back(layer);
  emit pointPicked(p);
  if (impl_->measure_actor) impl_->front->RemoveActor(impl_->measure_actor);
  std::vector<Vec3f> pts;
  std::vector<vtkIdType> verts, line;
  for (const auto& q : measure_points_) {
    verts.push_back(static_cast<vtkIdType>(pts.size()));
    pts.push_back(q.cast<float>());
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(toPoints(pts));
  poly->SetVerts(toCells(verts, 1));
  if (pts.size() == 2) poly->SetLines(toCells({0, 1}, 2));
  impl_->measure_actor = actorFor(poly, false);
  setColour(impl_->measure_actor, QColor(255, 210, 40));
  impl_->measure_actor->GetProperty()->SetPointSize(10);
  impl_->measure_actor->GetProperty()->SetRenderPointsAsSpheres(true);
  impl_->measure_actor->GetProperty()->SetLineWidth(3);
  impl_->measure_actor->GetProperty()->LightingOff();
  impl_->front->AddActor(impl_->measure_actor);
  updateMeasureLabel();
  if (auto d = measuredDistance()) emit measured(*d, measure_label_->text());
  emit measurementChanged();
  render();
}

void View3D::clearMeasurement() {
  const bool had = !measure_points_.empty();
  measure_points_.clear();
  measure_layers_.clear();
  if (impl_->measure_actor) impl_->front->RemoveActor(impl_->measure_actor);
  impl_->measure_actor = nullptr;
  updateMeasureLabel();
  if (had) emit measurementChanged();
  render();
}

QString View3D::distanceText(double d, const QString& units) {
  // Metres inside, millimetres for people (0.02 m shows as 20.0 mm).
  if (units == QLatin1String("m"))
    return tr("Distance: %1 mm").arg(QLocale().toString(d * 1000.0, 'f', 1));
  return tr("Distance: %1 %2").arg(QLocale().toString(d, 'g', 5), units);
}

QString View3D::measurementText() const {
  const auto d = measuredDistance();
  return d ? distanceText(*d, units_) : QString();
}

std::optional<double> View3D::measuredDistance() const {
  if (measure_points_.size() != 2) return std::nullopt;
  return (measure_points_[0] - measure_points_[1]).norm();
}

void View3D::updateMeasureLabel() {
  if (measure_points_.empty()) {
    measure_label_->setVisible(measuring_);
    measure_label_->setText(tr("Click two points on a surface"));
  } else if (measure_points_.size() == 1) {
    measure_label_->setText(tr("Click the second point"));
  } else {
    measure_label_->setText(measurementText());
  }
  measure_label_->adjustSize();
  if (measuring_ || !measure_points_.empty()) measure_label_->show();
}

std::optional<Vec3d> View3D::pick(int x, int y) {
  const double dpr = vtk_->devicePixelRatioF();
  const int px = static_cast<int>(x * dpr);
  const int py = static_cast<int>((vtk_->height() - 1 - y) * dpr);
  if (!impl_->picker->Pick(px, py, 0, impl_->renderer)) return std::nullopt;
  double p[3];
  impl_->picker->GetPickPosition(p);
  impl_->picker->forget();  // holds nothing it hit (see the click callback)
  return Vec3d(p[0], p[1], p[2]);
}

QImage View3D::grabImage() {
  if (render_pending_) renderNow();
  return vtk_->grabFramebuffer();
}

void View3D::render() {
  // One frame for all the changes of one event-loop turn (a layer added, the
  // camera fitted, a colour set): on Mesa a bust frame costs a tenth of a
  // second, and start-up used to draw the new bust twice.
  if (render_pending_) return;
  render_pending_ = true;
  QTimer::singleShot(0, this, [this] {
    if (render_pending_) renderNow();
  });
}

void View3D::renderNow() {
  render_pending_ = false;
  if (vtk_->isVisible()) impl_->window->Render();
  vtk_->update();
}

void View3D::waitForFrame() {
  impl_->window->WaitForCompletion();
}

int View3D::actorCount() const {
  return static_cast<int>(impl_->layers.size() + impl_->overlays.size());
}

}  // namespace headscan::studio
