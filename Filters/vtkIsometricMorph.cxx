// SPDX-License-Identifier: BSD-3-Clause
#include "vtkIsometricMorph.h"

#include "MorphSettings.h"
#include "PolyDataMorph.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkIsometricMorph);

namespace
{
const char* PortName(int port)
{
  return port == 0 ? "Input (port 0, source pose)" : "Target (port 1, target pose)";
}

}

// What survives between updates: the morph, set up for the inputs it saw.
struct vtkIsometricMorph::Internals
{
  imorph::PolyDataMorph Morph;
};

//------------------------------------------------------------------------------
vtkIsometricMorph::vtkIsometricMorph()
  : Internal(new Internals)
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(1);
}

//------------------------------------------------------------------------------
vtkIsometricMorph::~vtkIsometricMorph() = default;

//------------------------------------------------------------------------------
void vtkIsometricMorph::SetTargetConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

//------------------------------------------------------------------------------
void vtkIsometricMorph::SetTargetData(vtkDataObject* target)
{
  this->SetInputData(1, target);
}

//------------------------------------------------------------------------------
int vtkIsometricMorph::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    // Required in practice; optional for the executive so that a missing
    // target reaches RequestData and gets an error that says what to do.
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkIsometricMorph::RequestInformation(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** vtkNotUsed(inputVector), vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int n = this->NumberOfTimeSteps;
  std::vector<double> steps(n);
  for (int i = 0; i < n; ++i)
  {
    steps[i] = static_cast<double>(i) / (n - 1);
  }
  outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), steps.data(), n);
  const double range[2] = { 0.0, 1.0 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  return 1;
}

//------------------------------------------------------------------------------
int vtkIsometricMorph::RequestUpdateExtent(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* vtkNotUsed(outputVector))
{
  // The inputs are static poses: our time is the morph parameter, not theirs.
  for (int port = 0; port < 2; ++port)
  {
    if (vtkInformation* inInfo = inputVector[port]->GetInformationObject(0))
    {
      inInfo->Remove(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
    }
  }
  return 1;
}

namespace
{
// What makes a request impossible before the poses are read: a missing or
// empty pose, a time that is not finite; "" when there is nothing.
std::string RequestProblem(vtkPolyData* source, vtkPolyData* target, double t)
{
  std::ostringstream msg;
  if (!source || !target)
  {
    msg << PortName(source ? 1 : 0) << " is missing: connect both the source pose (Input) and the target "
        << "pose (Target)";
    return msg.str();
  }
  for (int port = 0; port < 2; ++port)
  {
    vtkPolyData* pose = port == 0 ? source : target;
    if (pose->GetNumberOfPoints() == 0 || pose->GetNumberOfCells() == 0)
    {
      msg << PortName(port) << " is empty (" << pose->GetNumberOfPoints() << " points, "
          << pose->GetNumberOfCells() << " cells)";
      return msg.str();
    }
  }
  if (!std::isfinite(t))
  {
    msg << "the requested time " << t << " is not finite; the morph parameter must be a number in [0, 1]";
  }
  return msg.str();
}
}

//------------------------------------------------------------------------------
int vtkIsometricMorph::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* source = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* target = vtkPolyData::GetData(inputVector[1], 0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outInfo);
  // Every error path below leaves the output empty, never half-made.
  output->Initialize();
  const double t = outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP())
    ? outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP())
    : this->MorphTime;
  const std::string problem = RequestProblem(source, target, t);
  if (!problem.empty())
  {
    vtkErrorMacro(<< problem);
    return 1;
  }

  auto progress = [this](double value) {
    this->UpdateProgress(value);
    return !this->GetAbortExecute();
  };
  try
  {
    imorph::PolyDataMorph& morph = this->Internal->Morph;
    const bool setUp = morph.Prepare(source, target, imorph::MorphOptionsOf(this), { PortName(0), PortName(1) },
      [&](double v) { return progress(0.5 * v); });
    if (setUp && !morph.ArrayWarning().empty())
    {
      vtkWarningMacro(<< "Arrays " << morph.ArrayWarning());
    }
    // Without extrapolation the morph holds its end poses outside [0, 1].
    const double s = this->Extrapolate ? t : std::min(1.0, std::max(0.0, t));
    morph.Write(s, source, target, imorph::FramePlacementOf(this), output,
      [&](double v) { return progress(setUp ? 0.5 + 0.5 * v : v); });
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), s);
  }
  catch (const imorph::InputError& e)
  {
    output->Initialize();
    vtkErrorMacro(<< e.what());
  }
  catch (const imorph::Aborted&)
  {
    output->Initialize();
  }
  catch (const std::exception& e)
  {
    output->Initialize();
    vtkErrorMacro(<< "morph failed: " << e.what());
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkIsometricMorph::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MorphTime: " << this->MorphTime << "\n";
  os << indent << "NumberOfTimeSteps: " << this->NumberOfTimeSteps << "\n";
  imorph::PrintMorphSettings(this, os, indent);
}
