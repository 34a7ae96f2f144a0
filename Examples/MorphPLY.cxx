// SPDX-License-Identifier: BSD-3-Clause
// The C++ face of the product: morph two PLY poses with vtkIsometricMorph in
// a plain VTK pipeline and write the morph as a ParaView time series (a .pvd
// file listing one .vtp per frame).
//
//   MorphPLY source.ply target.ply out/morph [frames] [--paper] [--linear]
#include "vtkIsometricMorph.h"

#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPolyData.h"
#include "vtkXMLPolyDataWriter.h"

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>

int main(int argc, char* argv[])
{
  if (argc < 4)
  {
    std::cerr << "usage: " << argv[0]
              << " source.ply target.ply out/prefix [frames=21] [--paper] [--linear]\n";
    return 2;
  }
  int frames = 21;
  vtkNew<vtkIsometricMorph> morph;
  for (int i = 4; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--paper"))
    {
      morph->SetMethodToShapeSpace();
      morph->SetReconstructionToPaper();
    }
    else if (!std::strcmp(argv[i], "--linear"))
    {
      morph->SetMethodToLinear();
    }
    else
    {
      frames = std::max(2, std::atoi(argv[i]));
    }
  }

  vtkNew<vtkPLYReader> source;
  source->SetFileName(argv[1]);
  vtkNew<vtkPLYReader> target;
  target->SetFileName(argv[2]);
  morph->SetInputConnection(source->GetOutputPort());
  morph->SetTargetConnection(target->GetOutputPort());

  const std::string prefix = argv[3];
  const std::string base = prefix.substr(prefix.find_last_of('/') + 1);
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputConnection(morph->GetOutputPort());
  // Inline binary, not appended: with Debian 12's current expat (2.5.0-1+deb12u5)
  // ParaView 5.11 cannot read appended data back.
  writer->SetDataModeToBinary();
  writer->SetCompressorTypeToZLib();

  std::ostringstream pvd;
  pvd << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "  <Collection>\n";
  for (int f = 0; f < frames; ++f)
  {
    const double t = static_cast<double>(f) / (frames - 1);
    // Ask the pipeline for time t: the morph parameter.
    morph->UpdateTimeStep(t);
    vtkPolyData* out = morph->GetOutput();
    if (out->GetNumberOfPoints() == 0)
    {
      std::cerr << "morph failed at t = " << t << "\n";
      return 1;
    }
    std::ostringstream name;
    name << base << "_" << std::setw(3) << std::setfill('0') << f << ".vtp";
    writer->SetFileName((prefix + "_" + name.str().substr(base.size() + 1)).c_str());
    writer->Write();
    pvd << "    <DataSet timestep=\"" << t << "\" part=\"0\" file=\"" << name.str() << "\"/>\n";
  }
  pvd << "  </Collection>\n</VTKFile>\n";
  std::ofstream(prefix + ".pvd") << pvd.str();
  std::cout << "wrote " << frames << " frames to " << prefix << ".pvd\n";
  return 0;
}
