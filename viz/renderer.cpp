#include "viz/renderer.hpp"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkGlyph3DMapper.h>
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
#include <vtkSphereSource.h>
#include <vtkTextProperty.h>
#include <vtkTubeFilter.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <stdexcept>
#include <unordered_map>

#include "viz/virtual_display.hpp"
#include "viz/wall_polygons.hpp"

namespace sandpile {
namespace {

// A lookup table sampled from a few anchor colours of the named map.
vtkNew<vtkLookupTable> colormap(const std::string& name, double lo, double hi) {
  std::vector<std::array<double, 3>> anchors;
  if (name == "viridis") anchors = {{0.267, 0.005, 0.329}, {0.229, 0.322, 0.546}, {0.128, 0.567, 0.551}, {0.369, 0.789, 0.383}, {0.993, 0.906, 0.144}};
  else if (name == "coolwarm") anchors = {{0.230, 0.299, 0.754}, {0.865, 0.865, 0.865}, {0.706, 0.016, 0.150}};
  else if (name == "grey") anchors = {{0.15, 0.15, 0.15}, {0.85, 0.85, 0.85}};
  else throw std::runtime_error("unknown colormap \"" + name + "\" (viridis, coolwarm, grey)");
  vtkNew<vtkLookupTable> table;
  const int n = 256;
  table->SetNumberOfTableValues(n);
  for (int k = 0; k < n; ++k) {
    const double t = double(k) / (n - 1) * double(anchors.size() - 1);
    const std::size_t i = std::min<std::size_t>(std::size_t(t), anchors.size() - 2);
    const double f = t - double(i);
    table->SetTableValue(k, anchors[i][0] + f * (anchors[i + 1][0] - anchors[i][0]),
                         anchors[i][1] + f * (anchors[i + 1][1] - anchors[i][1]),
                         anchors[i][2] + f * (anchors[i + 1][2] - anchors[i][2]), 1.0);
  }
  table->SetRange(lo, hi > lo ? hi : lo + 1e-12);
  table->Build();
  return table;
}

void place_camera(vtkRenderer* renderer, const std::string& view) {
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0);
  if (view == "front") camera->SetPosition(0, -1, 0), camera->SetViewUp(0, 0, 1);
  else if (view == "side") camera->SetPosition(1, 0, 0), camera->SetViewUp(0, 0, 1);
  else if (view == "top") camera->SetPosition(0, 0, 1), camera->SetViewUp(0, 1, 0);
  else if (view == "iso") camera->SetPosition(0.6, -1, 0.5), camera->SetViewUp(0, 0, 1);
  else throw std::runtime_error("unknown view \"" + view + "\" (front, side, top, iso)");
  camera->SetParallelProjection(view != "iso");
  renderer->ResetCamera();
  camera->Zoom(0.95);  // a margin, so tall slabs are not cut at the frame
}

void add_color_bar(vtkRenderer* renderer, vtkLookupTable* table, const std::string& title) {
  vtkNew<vtkScalarBarActor> bar;
  bar->SetLookupTable(table);
  bar->SetTitle(title.c_str());
  bar->SetNumberOfLabels(5);
  bar->SetWidth(0.08);
  bar->SetHeight(0.6);
  bar->SetPosition(0.9, 0.2);
  bar->GetTitleTextProperty()->SetColor(0.1, 0.1, 0.1);
  bar->GetLabelTextProperty()->SetColor(0.1, 0.1, 0.1);
  renderer->AddActor2D(bar);
}

void render_to_png(vtkRenderer* renderer, const RenderOptions& o, const std::filesystem::path& png) {
  renderer->SetBackground(1.0, 1.0, 1.0);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->AddRenderer(renderer);
  window->SetSize(o.width, o.height);
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(png.c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  if (!std::filesystem::exists(png)) throw std::runtime_error(png.string() + ": rendering produced no file");
}

}  // namespace

void render_heap(const Frame& frame, const std::vector<Wall>& walls, const RenderOptions& o,
                 const std::filesystem::path& png) {
  VirtualDisplay display(o.width, o.height);
  vtkNew<vtkPoints> points;
  vtkNew<vtkDoubleArray> diameter, field;
  diameter->SetName("diameter");
  field->SetName(o.color_by.c_str());
  std::unordered_map<std::int64_t, int> contacts;
  for (const FrameContact& c : frame.contacts) {
    ++contacts[c.a];
    if (!c.with_wall) ++contacts[c.b];
  }
  for (std::size_t i = 0; i < frame.size(); ++i) {
    points->InsertNextPoint(frame.position[i].data());
    diameter->InsertNextValue(2.0 * frame.radius[i]);
    double value;
    if (o.color_by == "speed") value = frame.velocity[i].norm();
    else if (o.color_by == "height") value = frame.position[i].z();
    else if (o.color_by == "id") value = double(frame.id[i]);
    else if (o.color_by == "contact_count") value = contacts[frame.id[i]];
    else throw std::runtime_error("unknown field \"" + o.color_by + "\" (speed, height, id, contact_count)");
    field->InsertNextValue(value);
  }
  vtkNew<vtkPolyData> centres;
  centres->SetPoints(points);
  centres->GetPointData()->AddArray(diameter);
  centres->GetPointData()->AddArray(field);
  double range[2] = {0.0, 1.0};
  if (frame.size()) field->GetRange(range);
  auto table = colormap(o.colormap, range[0], range[1]);

  vtkNew<vtkSphereSource> sphere;  // unit diameter, scaled per particle
  sphere->SetRadius(0.5);
  sphere->SetThetaResolution(20);
  sphere->SetPhiResolution(14);
  vtkNew<vtkGlyph3DMapper> glyphs;
  glyphs->SetInputData(centres);
  glyphs->SetSourceConnection(sphere->GetOutputPort());
  glyphs->SetScaleArray("diameter");
  glyphs->SetScaleModeToScaleByMagnitude();
  glyphs->SetScalarModeToUsePointFieldData();
  glyphs->SelectColorArray(o.color_by.c_str());
  glyphs->SetLookupTable(table);
  glyphs->SetScalarRange(table->GetRange());
  glyphs->ScalarVisibilityOn();
  vtkNew<vtkActor> spheres;
  spheres->SetMapper(glyphs);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(spheres);

  // Plates, closed gates, discs and cylinders present at the frame's time, where their motion has
  // them then, as wireframes; planes would hide the view.
  vtkNew<vtkPoints> corners;
  vtkNew<vtkCellArray> quads;
  for (const WallPolygon& polygon : wall_polygons(walls, frame.time, Vec3::Zero(), 0.0, 24)) {
    if (walls[polygon.wall].shape == WallShape::plane) continue;
    std::vector<vtkIdType> ids;
    for (const Vec3& corner : polygon.corners) ids.push_back(corners->InsertNextPoint(corner.data()));
    quads->InsertNextCell(vtkIdType(ids.size()), ids.data());
  }
  if (quads->GetNumberOfCells() > 0) {
    vtkNew<vtkPolyData> plates;
    plates->SetPoints(corners);
    plates->SetPolys(quads);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(plates);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(0.45, 0.45, 0.45);
    actor->GetProperty()->SetLineWidth(3);
    actor->GetProperty()->SetRepresentationToWireframe();
    renderer->AddActor(actor);
  }
  if (o.color_bar) add_color_bar(renderer, table, o.color_by);
  place_camera(renderer, o.view);
  render_to_png(renderer, o, png);
}

void render_network(const ForceNetwork& network, const RenderOptions& o, const std::filesystem::path& png) {
  VirtualDisplay display(o.width, o.height);
  const double scale = o.tube_radius_per_newton > 0.0 ? o.tube_radius_per_newton
                       : network.max_normal_force > 0.0 ? 0.2 * o.diameter / network.max_normal_force
                                                        : 0.0;
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkDoubleArray> radius, force;
  radius->SetName("tube_radius");
  force->SetName("normal_force");
  for (const ForceStick& s : network.sticks) {
    if (s.normal_force <= 0.0) continue;
    const vtkIdType ends[2] = {points->InsertNextPoint(s.from.data()), points->InsertNextPoint(s.to.data())};
    lines->InsertNextCell(2, ends);
    for (int k = 0; k < 2; ++k) {
      radius->InsertNextValue(scale * s.normal_force);  // tube radius proportional to |F_n|
      force->InsertNextValue(s.normal_force);
    }
  }
  vtkNew<vtkPolyData> sticks;
  sticks->SetPoints(points);
  sticks->SetLines(lines);
  sticks->GetPointData()->AddArray(force);
  sticks->GetPointData()->AddArray(radius);
  sticks->GetPointData()->SetActiveScalars("tube_radius");
  vtkNew<vtkTubeFilter> tubes;
  tubes->SetInputData(sticks);
  tubes->SetVaryRadiusToVaryRadiusByAbsoluteScalar();
  tubes->SetNumberOfSides(10);
  tubes->CappingOn();
  auto table = colormap(o.colormap == "viridis" ? "coolwarm" : o.colormap, 0.0, network.max_normal_force);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(tubes->GetOutputPort());
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray("normal_force");
  mapper->SetLookupTable(table);
  mapper->SetScalarRange(table->GetRange());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  if (o.color_bar) add_color_bar(renderer, table, "|F_n| (N)");
  place_camera(renderer, o.view);
  render_to_png(renderer, o, png);
}

}  // namespace sandpile
