// SPDX-License-Identifier: BSD-3-Clause
#include "vtkIsometricMorph.h"

#include "CompositeMorph.h"
#include "MorphSettings.h"
#include "ParallelPieces.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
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
  /// One morph per leaf (flat index; 0 for plain polydata), kept between updates.
  std::map<unsigned int, imorph::PolyDataMorph> Morphs;
  /// Warnings already given since the inputs or a setting last changed.
  std::set<std::string> Warned;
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
  // Polydata, or a tree of blocks morphed leaf by leaf (not split by the
  // executive, so that each leaf keeps its own set-up here).
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObjectTree");
  if (port == 1)
  {
    // Required in practice; optional for the executive so that a missing
    // target reaches RequestData and gets an error that says what to do.
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkIsometricMorph::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkDataObject");
  return 1;
}

//------------------------------------------------------------------------------
vtkTypeBool vtkIsometricMorph::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // vtkPolyDataAlgorithm makes polydata; the output takes the source's type.
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA_OBJECT()))
  {
    return this->RequestDataObject(request, inputVector, outputVector);
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

//------------------------------------------------------------------------------
int vtkIsometricMorph::RequestDataObject(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkDataObject* output = vtkDataObject::GetData(outInfo);
  const char* type = input && imorph::IsPoseData(input) ? input->GetClassName() : "vtkPolyData";
  if (!output || !output->IsA(type))
  {
    vtkSmartPointer<vtkDataObject> made = input && imorph::IsPoseData(input)
      ? vtkSmartPointer<vtkDataObject>::Take(input->NewInstance())
      : vtkSmartPointer<vtkDataObject>(vtkSmartPointer<vtkPolyData>::New());
    outInfo->Set(vtkDataObject::DATA_OBJECT(), made);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkIsometricMorph::RequestInformation(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** vtkNotUsed(inputVector), vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  this->Internal->Warned.clear();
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
std::string RequestProblem(vtkDataObject* source, vtkDataObject* target, double t)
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
    vtkDataObject* pose = port == 0 ? source : target;
    const vtkIdType points = pose->GetNumberOfElements(vtkDataObject::POINT);
    const vtkIdType cells = pose->GetNumberOfElements(vtkDataObject::CELL);
    if (points == 0 || cells == 0)
    {
      msg << PortName(port) << " is empty (" << points << " points, " << cells << " cells)";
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
  vtkDataObject* source = vtkDataObject::GetData(inputVector[0], 0);
  vtkDataObject* target = vtkDataObject::GetData(inputVector[1], 0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkDataObject* output = vtkDataObject::GetData(outInfo);
  // Every error path below leaves the output empty, never half-made.
  output->Initialize();
  const double t = outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP())
    ? outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP())
    : this->MorphTime;
  // On several ranks: poses split over the ranks are gathered whole (every
  // rank takes part); an empty piece of both whole poses is a rank with
  // nothing to do.
  const bool holdsSource = source && source->GetNumberOfElements(vtkDataObject::POINT) > 0;
  const bool holdsTarget = target && target->GetNumberOfElements(vtkDataObject::POINT) > 0;
  const bool gather = imorph::MustGather(outInfo, { holdsSource, holdsTarget });
  if (!gather && source && target && !holdsSource && !holdsTarget && imorph::OnSeveralRanks(outInfo))
  {
    return 1;
  }
  const std::string problem = gather ? "" : RequestProblem(source, target, t);
  if (!problem.empty())
  {
    vtkErrorMacro(<< problem);
    return 1;
  }

  Internals& in = *this->Internal;
  imorph::MorphRequest ask;
  // Without extrapolation the morph holds its end poses outside [0, 1].
  ask.T = this->Extrapolate ? t : std::min(1.0, std::max(0.0, t));
  ask.Options = imorph::MorphOptionsOf(this);
  ask.Placement = imorph::FramePlacementOf(this, this->InterpolateRigidMotion);
  ask.Names = { PortName(0), PortName(1) };
  ask.MorphFor = [&](unsigned int leaf, int) -> imorph::PolyDataMorph& { return in.Morphs[leaf]; };
  ask.Progress = [this](double value) {
    this->UpdateProgress(value);
    return !this->GetAbortExecute();
  };
  try
  {
    imorph::MorphReport report;
    if (gather)
    {
      auto* sourcePiece = vtkPolyData::SafeDownCast(source);
      auto* targetPiece = vtkPolyData::SafeDownCast(target);
      if (!sourcePiece || !targetPiece)
      {
        throw imorph::InputError("the poses are split over the ranks as blocks; only polydata pieces are gathered");
      }
      const imorph::WholePose wholeSource = imorph::GatherPose(sourcePiece, PortName(0));
      const imorph::WholePose wholeTarget = imorph::GatherPose(targetPiece, PortName(1));
      vtkNew<vtkPolyData> whole;
      report = imorph::MorphDataObjects(wholeSource.Whole, wholeTarget.Whole, ask, whole);
      imorph::ScatterFrame(whole, sourcePiece, wholeSource, ask.Placement.Precision, vtkPolyData::SafeDownCast(output));
    }
    else
    {
      report = imorph::MorphDataObjects(source, target, ask, output);
    }
    const std::string fresh = imorph::NewWarnings(report.Warnings, in.Warned);
    if (!fresh.empty())
    {
      vtkWarningMacro(<< fresh);
    }
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), ask.T);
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
  os << indent << "InterpolateRigidMotion: " << (this->InterpolateRigidMotion ? "On" : "Off") << "\n";
  imorph::PrintMorphSettings(this, os, indent);
}
