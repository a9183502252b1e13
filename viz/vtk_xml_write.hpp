#pragma once
// Writes a VTK data set with one of VTK's XML writers, binary and zlib-compressed, as every file of
// viz/ is written. Included only by viz/*.cpp: it brings VTK's headers.
#include <vtkNew.h>

#include <filesystem>
#include <stdexcept>

namespace sandpile {

template <class Writer, class Data>
void write_vtk_xml(Data* data, const std::filesystem::path& file) {
  vtkNew<Writer> writer;
  writer->SetFileName(file.c_str());
  writer->SetInputData(data);
  writer->SetDataModeToBinary();
  writer->SetCompressorTypeToZLib();
  // VTK reports some failures (a directory it cannot write in) by its error code alone.
  if (writer->Write() != 1 || writer->GetErrorCode() != 0) throw std::runtime_error(file.string() + ": VTK could not write the file");
}

}  // namespace sandpile
