// VTK files re-read with VTK's own reader hold what the Frame held; renders made with DISPLAY
// unset (the renderer starts its own Xvfb) have the requested size, show the heap inside the
// frame, and a force network drawn at a fixed scale covers more pixels when its forces grow.
#include <gtest/gtest.h>

#include <unistd.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "temp_files.hpp"
#include "viz/renderer.hpp"
#include "viz/vtk_files.hpp"

using namespace sandpile;

namespace {

std::filesystem::path temp(const std::string& name) { return sandpile::testing::temp_path("viz-" + name); }

// A small two-sided heap on a plate at z = 0.2: rows of spheres, fewer in each layer.
Frame heap() {
  Frame f;
  f.time = 2.0;
  std::int64_t id = 0;
  for (int layer = 0; layer < 6; ++layer) {
    for (int k = -10 + layer; k <= 10 - layer; ++k) {
      f.id.push_back(id++);
      f.position.emplace_back(0.01 * k + 0.005 * (layer % 2), 0.02, 0.205 + 0.0087 * layer);
      f.velocity.emplace_back(0.001 * layer, 0, 0);
      f.angular_velocity.emplace_back(0, double(k), 0);
      f.radius.push_back(0.005);
    }
  }
  for (std::size_t i = 0; i + 1 < f.size(); ++i) {
    if (std::abs(f.position[i + 1].z() - f.position[i].z()) < 1e-9) {
      f.contacts.push_back({f.id[i], f.id[i + 1], false, Vec3(-0.01 * (i % 5 + 1), 0, 0), Vec3(0, 0, 0.001),
                            Vec3::Zero(), Vec3::Zero(), 1e-7, 1e-6, Vec3::Zero()});
    }
  }
  return f;
}

vtkSmartPointer<vtkPolyData> read_back(const std::filesystem::path& file) {
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  return reader->GetOutput();
}

struct PixelStats {
  int width = 0, height = 0;
  std::size_t drawn = 0;  // pixels that are not the white background
  int min_x = 1 << 30, max_x = -1, min_y = 1 << 30, max_y = -1;
};

// Counts non-white pixels, ignoring the right-hand 15% where the colour bar sits.
PixelStats stats_of(const std::filesystem::path& png) {
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(png.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  PixelStats s;
  s.width = dims[0];
  s.height = dims[1];
  const int components = image->GetNumberOfScalarComponents();
  for (int y = 0; y < dims[1]; ++y) {
    for (int x = 0; x < int(0.85 * dims[0]); ++x) {
      const auto* p = static_cast<unsigned char*>(image->GetScalarPointer(x, y, 0));
      bool background = true;
      for (int c = 0; c < std::min(components, 3); ++c) background = background && p[c] > 245;
      if (background) continue;
      ++s.drawn;
      s.min_x = std::min(s.min_x, x);
      s.max_x = std::max(s.max_x, x);
      s.min_y = std::min(s.min_y, y);
      s.max_y = std::max(s.max_y, y);
    }
  }
  return s;
}

}  // namespace

TEST(VtkFiles, ParticlesReadBackWithTheirFields) {
  const Frame f = heap();
  const auto file = temp("particles.vtp");
  write_particles_vtp(f, file);
  const auto data = read_back(file);
  ASSERT_EQ(data->GetNumberOfPoints(), vtkIdType(f.size()));
  vtkDataArray* radius = data->GetPointData()->GetArray("radius");
  vtkDataArray* speed = data->GetPointData()->GetArray("speed");
  vtkDataArray* spin = data->GetPointData()->GetArray("angular_velocity");
  vtkDataArray* contacts = data->GetPointData()->GetArray("contact_count");
  ASSERT_TRUE(radius && speed && spin && contacts && data->GetPointData()->GetArray("force"));
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i) {
    double x[3];
    data->GetPoint(i, x);
    EXPECT_DOUBLE_EQ(x[2], f.position[i].z());
    EXPECT_DOUBLE_EQ(radius->GetTuple1(i), 0.005);
    EXPECT_DOUBLE_EQ(speed->GetTuple1(i), f.velocity[i].norm());
    EXPECT_DOUBLE_EQ(spin->GetComponent(i, 1), f.angular_velocity[i].y());
  }
  EXPECT_EQ(contacts->GetTuple1(0), 1.0);  // the first sphere of a row has one neighbour
  EXPECT_EQ(contacts->GetTuple1(1), 2.0);
  std::filesystem::remove(file);
}

TEST(VtkFiles, NetworkLinesCarryForcesAsCellData) {
  const Frame f = heap();
  const ForceNetwork network = force_network(f, std::nullopt, std::nullopt);
  const auto file = temp("network.vtp");
  write_network_vtp(network, file);
  const auto data = read_back(file);
  ASSERT_EQ(data->GetNumberOfLines(), vtkIdType(f.contacts.size()));
  vtkDataArray* normal = data->GetCellData()->GetArray("normal_force");
  ASSERT_NE(normal, nullptr);
  for (vtkIdType k = 0; k < data->GetNumberOfLines(); ++k) {
    EXPECT_DOUBLE_EQ(normal->GetTuple1(k), f.contacts[k].normal_force.norm());
  }
  std::filesystem::remove(file);
}

TEST(VtkFiles, RemovedWallIsAbsentAfterItsTime) {
  std::vector<Wall> walls{Wall::plane("floor", Vec3::Zero(), Vec3::UnitZ()),
                          Wall::rectangle("gate", Vec3(0, 0, 0.2), Vec3(0.05, 0, 0), Vec3(0, 0.04, 0))};
  walls[1].removed_at = 1.0;
  const auto file = temp("walls.vtp");
  write_walls_vtp(walls, 0.5, Vec3(0, 0.02, 0.2), 0.5, file);
  EXPECT_EQ(read_back(file)->GetNumberOfPolys(), 2);
  write_walls_vtp(walls, 1.5, Vec3(0, 0.02, 0.2), 0.5, file);
  EXPECT_EQ(read_back(file)->GetNumberOfPolys(), 1);
  std::filesystem::remove(file);
  const auto pvd = temp("series.pvd");
  write_pvd({{0.0, "a.vtp"}, {0.5, "b.vtp"}}, pvd);
  std::ifstream in(pvd);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("timestep=\"0.5\" part=\"0\" file=\"b.vtp\""), std::string::npos);
  std::filesystem::remove(pvd);
}

TEST(Render, HeapWithoutDisplayIsTheRequestedSizeAndInsideTheFrame) {
  unsetenv("DISPLAY");  // the renderer must bring its own X server
  const auto png = temp("heap.png");
  RenderOptions o;
  o.width = 640;
  o.height = 400;
  const std::vector<Wall> plate{Wall::rectangle("plate", Vec3(-0.15, 0, 0.2), Vec3(0.3, 0, 0), Vec3(0, 0.04, 0))};
  render_heap(heap(), plate, o, png);
  const PixelStats s = stats_of(png);
  EXPECT_EQ(s.width, 640);
  EXPECT_EQ(s.height, 400);
  EXPECT_GT(s.drawn, std::size_t(0.03 * 640 * 400)) << "the image is (nearly) blank";
  // The heap is inside the frame: its bounding box touches no edge.
  EXPECT_GT(s.min_x, 0);
  EXPECT_LT(s.max_x, int(0.85 * 640) - 1);
  EXPECT_GT(s.min_y, 0);
  EXPECT_LT(s.max_y, 399);
  EXPECT_EQ(std::getenv("DISPLAY"), nullptr) << "the Xvfb it started is stopped and forgotten";
  std::filesystem::remove(png);
}

TEST(Render, NetworkDrawsMoreWhenForcesGrow) {
  unsetenv("DISPLAY");
  Frame weak = heap(), strong = heap();
  for (FrameContact& c : strong.contacts) c.normal_force *= 3.0;
  RenderOptions o;
  o.width = 640;
  o.height = 400;
  o.color_bar = false;
  o.tube_radius_per_newton = 0.02;  // fixed: 0.5 mm per 0.025 N
  const auto a = temp("weak.png"), b = temp("strong.png");
  render_network(force_network(weak, std::nullopt, std::nullopt), o, a);
  render_network(force_network(strong, std::nullopt, std::nullopt), o, b);
  const std::size_t weak_area = stats_of(a).drawn, strong_area = stats_of(b).drawn;
  EXPECT_GT(weak_area, 0u);
  EXPECT_GT(strong_area, 1.3 * weak_area);
  std::filesystem::remove(a);
  std::filesystem::remove(b);
}
