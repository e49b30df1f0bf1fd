// The four colour-mapped views of a report, rendered offscreen with VTK.
// This file is the module headscan_report_views.so (render_module.h says
// why): nothing here is linked into the executables.

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkLightKit.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkWindowToImageFilter.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "app/report/render_module.h"

namespace headscan::report {

namespace fs = std::filesystem;

namespace {

vtkNew<vtkPolyData> toPolyData(const TriangleMesh& mesh) {
  vtkNew<vtkPolyData> poly;
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.vertices.size()));
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    points->SetPoint(static_cast<vtkIdType>(i), mesh.vertices[i].x(), mesh.vertices[i].y(),
                     mesh.vertices[i].z());
  vtkNew<vtkCellArray> cells;
  for (const Vec3i& f : mesh.faces) {
    const vtkIdType ids[3] = {f[0], f[1], f[2]};
    cells->InsertNextCell(3, ids);
  }
  poly->SetPoints(points);
  poly->SetPolys(cells);
  vtkNew<vtkFloatArray> scalars;
  scalars->SetName("distance_mm");
  scalars->SetNumberOfTuples(static_cast<vtkIdType>(mesh.vertices.size()));
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    scalars->SetValue(static_cast<vtkIdType>(i), mesh.hasQuality() ? mesh.quality[i] : 0.0f);
  poly->GetPointData()->SetScalars(scalars);
  if (mesh.hasNormals()) {
    vtkNew<vtkFloatArray> normals;
    normals->SetName("Normals");
    normals->SetNumberOfComponents(3);
    normals->SetNumberOfTuples(static_cast<vtkIdType>(mesh.vertices.size()));
    for (std::size_t i = 0; i < mesh.normals.size(); ++i)
      normals->SetTuple3(static_cast<vtkIdType>(i), mesh.normals[i].x(), mesh.normals[i].y(),
                         mesh.normals[i].z());
    poly->GetPointData()->SetNormals(normals);
  }
  return poly;
}

vtkNew<vtkLookupTable> lookupTable(const RenderViewsRequest& request) {
  vtkNew<vtkLookupTable> lut;
  const int n = static_cast<int>(request.lut_rgb.size() / 3);
  lut->SetNumberOfTableValues(n);
  lut->SetTableRange(request.range_lo_mm, request.range_hi_mm);
  for (int i = 0; i < n; ++i) {
    const unsigned char* c = &request.lut_rgb[3 * static_cast<std::size_t>(i)];
    lut->SetTableValue(i, c[0] / 255.0, c[1] / 255.0, c[2] / 255.0, 1.0);
  }
  lut->SetNanColor(0.5, 0.5, 0.5, 1.0);
  return lut;
}

struct View {
  const char* name;
  const char* title;
  Eigen::Vector3d direction;  // from the centre towards the camera
};

std::vector<std::string> renderViews(const RenderViewsRequest& request) {
  const TriangleMesh& mesh = *request.mesh;
  const fs::path dir = request.dir;

  const AxisBox box = mesh.bounds();
  const Vec3d size = box.size();
  const char up_axis = request.up_axis ? request.up_axis : (size.z() >= size.y() ? 'z' : 'y');
  // Conventions: z up means the face looks along +y (the procedural bust, our
  // world after selection); y up means it looks along +z (OBJ/PLY scans).
  Eigen::Vector3d up, front;
  if (up_axis == 'z') {
    up = Eigen::Vector3d::UnitZ();
    front = Eigen::Vector3d::UnitY();
  } else {
    up = Eigen::Vector3d::UnitY();
    front = Eigen::Vector3d::UnitZ();
  }
  const Eigen::Vector3d subject_left = up.cross(front);  // the subject's left hand side
  const View views[] = {{"front", "front", front},
                        {"left", "left (subject's left)", subject_left},
                        {"right", "right (subject's right)", -subject_left},
                        {"back", "back", -front}};

  vtkNew<vtkPolyData> poly = toPolyData(mesh);
  vtkNew<vtkLookupTable> lut = lookupTable(request);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(poly);
  mapper->SetLookupTable(lut);
  mapper->SetScalarRange(request.range_lo_mm, request.range_hi_mm);
  mapper->SetScalarModeToUsePointData();
  mapper->ScalarVisibilityOn();
  mapper->InterpolateScalarsBeforeMappingOn();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetAmbient(0.2);
  actor->GetProperty()->SetDiffuse(0.8);
  actor->GetProperty()->SetSpecular(0.05);
  actor->GetProperty()->SetInterpolationToGouraud();

  const int h = request.image_size;
  const int w = h * 5 / 4;
  const double split = 0.8;  // left part: the model; right part: the colour bar
  // The top band holds the captions, so that they never run over the model.
  const double band = 0.14;
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(w, h);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderer> scene;
  scene->SetViewport(0.0, 0.0, split, 1.0 - band);
  scene->SetBackground(1.0, 1.0, 1.0);
  scene->AddActor(actor);
  vtkNew<vtkLightKit> lights;
  lights->AddLightsToRenderer(scene);
  vtkNew<vtkRenderer> side;
  side->SetViewport(split, 0.0, 1.0, 1.0);
  side->SetBackground(1.0, 1.0, 1.0);
  vtkNew<vtkRenderer> top;
  top->SetViewport(0.0, 1.0 - band, split, 1.0);
  top->SetBackground(1.0, 1.0, 1.0);
  top->InteractiveOff();
  window->AddRenderer(scene);
  window->AddRenderer(side);
  window->AddRenderer(top);

  vtkNew<vtkScalarBarActor> bar;
  bar->SetLookupTable(lut);
  bar->SetTitle("mm");
  bar->SetNumberOfLabels(6);
  // Enough decimals for the label step (a fifth of the range).
  const double step = (request.range_hi_mm - request.range_lo_mm) / 5.0;
  const int digits =
      step > 0.0 ? std::clamp(static_cast<int>(std::ceil(-std::log10(step) + 1e-9)), 0, 6) : 2;
  bar->SetLabelFormat(("%." + std::to_string(digits) + "f").c_str());
  bar->SetPosition(0.15, 0.1);
  bar->SetPosition2(0.7, 0.8);
  bar->SetMaximumWidthInPixels(w / 8);
  bar->SetBarRatio(0.35);
  bar->UnconstrainedFontSizeOn();
  for (vtkTextProperty* tp : {bar->GetTitleTextProperty(), bar->GetLabelTextProperty()}) {
    tp->SetColor(0.1, 0.1, 0.1);
    tp->SetFontSize(h / 40);
    tp->BoldOff();
    tp->ItalicOff();
    tp->ShadowOff();
  }
  bar->GetTitleTextProperty()->SetFontSize(h / 32);
  bar->GetTitleTextProperty()->BoldOn();
  side->AddActor2D(bar);

  vtkNew<vtkTextActor> caption;
  caption->GetTextProperty()->SetColor(0.1, 0.1, 0.1);
  caption->GetTextProperty()->SetFontSize(h / 32);
  caption->SetDisplayPosition(h / 40, h - h / 40 - h / 32);
  top->AddActor2D(caption);
  vtkNew<vtkTextActor> note;
  note->GetTextProperty()->SetColor(0.35, 0.35, 0.35);
  note->GetTextProperty()->SetFontSize(h / 50);
  note->SetDisplayPosition(h / 40, h - h / 40 - h / 32 - h / 50 - h / 60);
  note->SetInput(("distance of " + request.name_a + " to " + request.name_b).c_str());
  top->AddActor2D(note);
  // What the colours mean, under the names: a reader of a printed page has no HTML note.
  vtkNew<vtkTextActor> legend;
  legend->GetTextProperty()->SetColor(0.35, 0.35, 0.35);
  legend->GetTextProperty()->SetFontSize(h / 50);
  legend->SetDisplayPosition(h / 40, h - h / 40 - h / 32 - 2 * (h / 50 + h / 60));
  {
    char top_mm[32];
    std::snprintf(top_mm, sizeof top_mm, ("%." + std::to_string(digits) + "f").c_str(),
                  request.range_hi_mm);
    legend->SetInput(
        (std::string(request.range_lo_mm < 0.0 ? "blue inside, red outside; "
                                               : "blue close, red far; ") +
         "red from " + top_mm + " mm up (" +
         std::to_string(static_cast<int>(std::lround(100.0 * request.colour_percentile))) +
         "th percentile)")
            .c_str());
  }
  top->AddActor2D(legend);

  std::vector<std::string> written;
  const Eigen::Vector3d centre = box.center();
  for (const View& v : views) {
    caption->SetInput(v.title);
    vtkCamera* camera = scene->GetActiveCamera();
    const Eigen::Vector3d eye = centre + v.direction * (3.0 * box.diagonal());
    camera->SetFocalPoint(centre.x(), centre.y(), centre.z());
    camera->SetPosition(eye.x(), eye.y(), eye.z());
    camera->SetViewUp(up.x(), up.y(), up.z());
    camera->SetViewAngle(20.0);
    scene->ResetCamera();
    // ResetCamera fits the bounding sphere; a head is taller than wide, so
    // zoom until its projected height nearly fills the view.
    const double radius = 0.5 * box.diagonal();
    const Eigen::Vector3d across = up.cross(v.direction).cwiseAbs();
    const double extent =
        std::max(size.dot(up.cwiseAbs()), size.dot(across) * h * (1.0 - band) / (w * split));
    if (extent > 0.0) camera->Zoom(std::clamp(0.88 * 2.0 * radius / extent, 1.0, 3.0));
    scene->ResetCameraClippingRange();
    window->Render();
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    grab->SetInputBufferTypeToRGB();
    grab->ReadFrontBufferOff();
    grab->Update();
    const fs::path file = dir / (std::string("view_") + v.name + ".png");
    vtkNew<vtkPNGWriter> png;
    png->SetFileName(file.string().c_str());
    png->SetInputConnection(grab->GetOutputPort());
    png->Write();
    std::error_code ec;
    if (!fs::exists(file, ec) || fs::file_size(file, ec) == 0 || ec)
      throw std::runtime_error(file.string() + ": the PNG view could not be written");
    written.push_back(file.string());
  }
  return written;
}

}  // namespace
}  // namespace headscan::report

extern "C" int headscan_render_distance_views(const headscan::report::RenderViewsRequest* request,
                                              headscan::report::RenderViewsResult* result) {
  using headscan::report::kRenderViewsAbi;
  if (!request || !result) return 1;
  if (request->abi != kRenderViewsAbi) return 2;
  try {
    if (!request->mesh || request->lut_rgb.size() < 6 || request->lut_rgb.size() % 3 != 0)
      throw std::runtime_error("render request without a mesh or a colour table");
    result->files = headscan::report::renderViews(*request);
    return 0;
  } catch (const std::exception& e) {
    result->error = e.what();
  } catch (...) {
    result->error = "unknown error in the VTK renderer";
  }
  return 1;
}
