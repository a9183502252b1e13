#include "viz/field_files.hpp"

#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkXMLImageDataWriter.h>

#include <functional>

#include "analysis/network/love_weber_stress.hpp"
#include "viz/vtk_xml_write.hpp"

namespace sandpile {
namespace {

void add_array(vtkImageData* image, const char* name, int components, std::size_t size,
               const std::function<void(std::size_t, double*)>& fill) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(vtkIdType(size));
  std::vector<double> tuple(std::size_t(components), 0.0);
  for (std::size_t n = 0; n < size; ++n) {
    fill(n, tuple.data());
    a->SetTuple(vtkIdType(n), tuple.data());
  }
  image->GetPointData()->AddArray(a);
}

void vector_tuple(const Vec3& v, double* out) {
  for (int a = 0; a < 3; ++a) out[a] = v[a];
}

void tensor_tuple(const Mat3& t, double* out) {  // row by row: VTK's xx xy xz yx ... order
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) out[3 * a + b] = t(a, b);
  }
}

}  // namespace

void write_fields_vti(const CoarseGrainedFields& fields, const MomentumBalance& balance, const std::filesystem::path& file) {
  const FieldGrid& g = fields.grid;
  vtkNew<vtkImageData> image;
  image->SetDimensions(g.points[0], g.points[1], g.points[2]);
  image->SetOrigin(g.origin.x(), g.origin.y(), g.origin.z());
  image->SetSpacing(g.spacing, g.spacing, g.spacing);
  const std::size_t size = g.size();
  add_array(image, "density", 1, size, [&](std::size_t n, double* out) { out[0] = fields.density[n]; });
  add_array(image, "velocity", 3, size, [&](std::size_t n, double* out) { vector_tuple(fields.velocity(n), out); });
  add_array(image, "stress", 9, size, [&](std::size_t n, double* out) { tensor_tuple(fields.stress(n), out); });
  add_array(image, "contact_stress", 9, size, [&](std::size_t n, double* out) { tensor_tuple(fields.contact_stress[n], out); });
  add_array(image, "wall_stress", 9, size, [&](std::size_t n, double* out) { tensor_tuple(fields.wall_stress[n], out); });
  add_array(image, "kinetic_stress", 9, size, [&](std::size_t n, double* out) { tensor_tuple(fields.kinetic_stress[n], out); });
  add_array(image, "pressure", 1, size, [&](std::size_t n, double* out) { out[0] = mean_stress(fields.stress(n)); });
  add_array(image, "deviatoric_stress", 1, size, [&](std::size_t n, double* out) { out[0] = deviatoric_stress(fields.stress(n)); });
  add_array(image, "wall_force_density", 3, size,
            [&](std::size_t n, double* out) { vector_tuple(fields.wall_force_density[n], out); });
  add_array(image, "balance_residual", 3, size, [&](std::size_t n, double* out) { vector_tuple(balance.residual[n], out); });
  image->GetPointData()->SetActiveScalars("pressure");

  write_vtk_xml<vtkXMLImageDataWriter>(image.GetPointer(), file);
}

}  // namespace sandpile
