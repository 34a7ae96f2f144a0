// SPDX-License-Identifier: BSD-3-Clause
// A keyframe series played with isometric in-betweens in a plain VTK
// pipeline: read a .pvd of keyframe poses (one mesh or skeleton), resample
// it with vtkIsometricTemporalInterpolator and write every output time step
// as a ParaView time series (a .pvd listing one .vtp per step).
//
//   MorphSequence keyframes.pvd out/prefix [steps per segment=10] [--linear]
#include "vtkIsometricTemporalInterpolator.h"

#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPVDReader.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkXMLPolyDataWriter.h"
#include "vtksys/SystemTools.hxx"

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>

int main(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::cerr << "usage: " << argv[0] << " keyframes.pvd out/prefix [steps per segment=10] [--linear]\n";
    return 2;
  }
  vtkNew<vtkPVDReader> reader;
  reader->SetFileName(argv[1]);
  vtkNew<vtkIsometricTemporalInterpolator> interpolator;
  interpolator->SetInputConnection(reader->GetOutputPort());
  for (int i = 3; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--linear"))
    {
      interpolator->SetMethod(vtkIsometricMorph::LINEAR);
    }
    else
    {
      interpolator->SetResampleFactor(std::atoi(argv[i]));
    }
  }
  interpolator->UpdateInformation();
  vtkInformation* info = interpolator->GetOutputInformation(0);
  if (!info->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()))
  {
    std::cerr << "error: " << argv[1] << " gives no time steps to resample\n";
    return 1;
  }
  const int n = info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  const double* times = info->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());

  const std::string prefix = argv[2];
  const std::string folder = vtksys::SystemTools::GetFilenamePath(prefix);
  if (!folder.empty())
  {
    vtksys::SystemTools::MakeDirectory(folder);
  }
  const std::string base = prefix.substr(prefix.find_last_of('/') + 1);
  std::ostringstream pvd;
  pvd << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputConnection(interpolator->GetOutputPort());
  // Inline binary, not appended: with Debian 12's current expat (2.5.0-1+deb12u5)
  // ParaView 5.11 cannot read appended data back.
  writer->SetDataModeToBinary();
  for (int i = 0; i < n; ++i)
  {
    interpolator->UpdateTimeStep(times[i]);
    auto* frame = vtkPolyData::SafeDownCast(interpolator->GetOutputDataObject(0));
    if (!frame || frame->GetNumberOfPoints() == 0)
    {
      std::cerr << "error: no output at time " << times[i] << " (see the error above)\n";
      return 1;
    }
    std::ostringstream name;
    name << base << "_" << std::setw(4) << std::setfill('0') << i << ".vtp";
    writer->SetFileName((prefix + "_" + name.str().substr(base.size() + 1)).c_str());
    writer->Write();
    pvd << "    <DataSet timestep=\"" << std::setprecision(17) << times[i] << "\" part=\"0\" file=\""
        << name.str() << "\"/>\n";
  }
  pvd << "  </Collection>\n</VTKFile>\n";
  std::ofstream(prefix + ".pvd") << pvd.str();
  std::cout << "wrote " << n << " frames (" << interpolator->GetNumberOfSegmentSetups() << " segment setups) to "
            << prefix << ".pvd\n";
  return 0;
}
