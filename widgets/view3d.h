#pragma once
// The 3D view: a VTK render window in a Qt widget (QVTKOpenGLNativeWidget)
// that shows a document's visible layers plus overlays a wizard adds (a cut
// plane, a build volume). Orbit with the left button, pan with the middle
// button or shift+left, zoom with the wheel (VTK's trackball camera). It
// converts engine meshes to VTK data for drawing; it computes nothing else.

#include <QColor>
#include <QImage>
#include <QPointer>
#include <QRectF>
#include <QWidget>
#include <cstddef>
#include <map>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "engine/core/mesh.h"

class QLabel;
class QVTKOpenGLNativeWidget;

namespace headscan::studio {

class Document;

/// Standard views in the subject frame (z up, the face looking along +y).
enum class StandardView { Front, Back, Left, Right, Top };

class View3D : public QWidget {
  Q_OBJECT
 public:
  explicit View3D(QWidget* parent = nullptr);
  ~View3D() override;

  /// Shows the document's visible layers and follows its changes (nullptr: none).
  void setDocument(Document* doc);

  /// An extra mesh drawn with `colour` and `opacity` (0..1), or its vertex
  /// colours; replaces any overlay with the same key.
  void setOverlayMesh(const QString& key, std::shared_ptr<const TriangleMesh> mesh,
                      const QColor& colour, double opacity = 1.0, bool vertex_colours = false);
  /// Line segments (e.g. a build volume's edges).
  void setOverlayLines(const QString& key, const std::vector<std::pair<Vec3d, Vec3d>>& segments,
                       const QColor& colour, double width_px = 2.0);
  void removeOverlay(const QString& key);
  void clearOverlays();

  /// Fits the camera to everything shown.
  void resetCamera();
  void setStandardView(StandardView view);
  /// Fits the camera to `box` (scene units) from its current direction, so
  /// one part (a crop's kept part) fills the view while larger overlays run
  /// out of it. An empty box does nothing.
  void frameBox(const AxisBox& box);
  /// The rectangle, in widget pixels, that the corners of `box` project to
  /// under the current camera (tests: is a part framed at a useful size).
  QRectF projectedBox(const AxisBox& box) const;

  /// Measurement: while on, two left clicks on surfaces give a distance.
  void setMeasuring(bool on);
  bool measuring() const { return measuring_; }
  /// Picking: while on, a left click on a surface emits pointPicked (point pairs).
  void setPicking(bool on);
  bool picking() const { return picking_; }
  /// Small markers at `points` (picked pairs), numbered by order.
  void setMarkers(const QString& key, const std::vector<Vec3d>& points, const QColor& colour);
  /// Adds a measurement point as a click would (tests, and picked points).
  /// `layer`: the document layer the point lies on (0: none); a measurement
  /// is cleared when a layer it lies on leaves the document (removed, undo
  /// of its addition, another document) or gets new geometry.
  void addMeasurePoint(const Vec3d& p, int layer = 0);
  void clearMeasurement();
  /// The last measured distance in the shown units, when two points are set.
  std::optional<double> measuredDistance() const;
  /// "Distance: 111.9 mm" in the present language (QLocale decimals), or
  /// an empty string without a measured distance.
  QString measurementText() const;
  /// The layers the present measurement's points lie on (tests).
  std::vector<int> measuredLayers() const { return measure_layers_; }
  /// The unit label of measurements ("m", "mm"); the view shows millimetres for "m".
  void setUnits(const QString& units) { units_ = units; }
  QString units() const { return units_; }
  /// A distance `d` in `units` as the view writes it: "Distance: 111.9 mm"
  /// for metres (one decimal), "Distance: 3.25 <units>" otherwise, in the
  /// present language and locale.
  static QString distanceText(double d, const QString& units);

  /// Picks the surface under widget pixel (x, y); nullopt when nothing is hit.
  std::optional<Vec3d> pick(int x, int y);

  /// The rendered image (OpenGL framebuffer), at device pixels.
  QImage grabImage();
  /// Asks for a frame: drawn when control returns to the event loop, once
  /// however many changes asked for it (grabImage() draws a pending one first).
  void render();
  /// Draws a frame now (benchmarks; grabImage() draws its own).
  void renderNow();
  /// Blocks until the GPU (or Mesa's rasteriser) has finished the frames
  /// asked for so far: frame timings are wall time to here.
  void waitForFrame();

  /// Number of VTK actors for layers and overlays (tests).
  int actorCount() const;

  /// Level of detail. A layer mesh above lodThreshold() triangles gets a
  /// proxy (VTK's quadric clustering, Lindstrom 2000, of about
  /// lodTargetTriangles() triangles) built on a worker; while the camera is
  /// being dragged the proxy is drawn, and the full mesh again once the mouse
  /// has been still for a moment. setInteracting() is what the mouse does;
  /// benchmarks and tests call it directly.
  void setInteracting(bool on);
  bool interacting() const { return interacting_; }
  static constexpr std::size_t lodThreshold() { return 300000; }
  static constexpr std::size_t lodTargetTriangles() { return 60000; }
  /// Triangles the next frame draws (visible layers and overlays).
  std::size_t drawnTriangles() const;
  /// Whether the view draws with a software rasteriser (known from the
  /// first frame); it then draws one sample a pixel with FXAA, not 8x MSAA.
  bool softwareRendering() const { return software_; }
  /// Whether layer `id` has its interaction proxy yet.
  bool hasProxy(int id) const;
  /// Turns the camera round the focal point by the given angles (degrees)
  /// and draws the frame now, as an orbit drag does.
  void orbit(double azimuth_deg, double elevation_deg = 0.0);

 signals:
  void measured(double distance, const QString& text);
  /// The measurement got a point or was cleared (measurementText() changed).
  void measurementChanged();
  void pointPicked(const Vec3d& p);
  /// After every frame VTK drew (paint, interaction or render()), with the
  /// time the render took; start-up timing and the frame-time bench use it.
  void frameRendered(double milliseconds);
  /// Layer `id`'s interaction proxy is ready (see setInteracting).
  void proxyReady(int id);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  struct Impl;
  void syncLayer(int id);
  void removeLayerActor(int id);
  void updateMeasureLabel();
  int layerOfActor(const void* actor) const;
  void clearMeasurementOn(int layer);
  void requestProxy(int id, std::shared_ptr<const TriangleMesh> mesh, bool vertex_colours);

  std::unique_ptr<Impl> impl_;
  QVTKOpenGLNativeWidget* vtk_ = nullptr;
  QLabel* measure_label_ = nullptr;
  QPointer<Document> doc_;
  bool measuring_ = false;
  bool software_ = false;
  bool picking_ = false;
  bool first_fit_done_ = false;
  bool interacting_ = false;
  bool render_pending_ = false;
  QString units_ = QStringLiteral("m");
  std::vector<Vec3d> measure_points_;
  std::vector<int> measure_layers_;  // the layer of each point (0: none)
};

}  // namespace headscan::studio
