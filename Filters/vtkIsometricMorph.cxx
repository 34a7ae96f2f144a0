// SPDX-License-Identifier: BSD-3-Clause
#include "vtkIsometricMorph.h"

#include "IsometricMorphCore.h"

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
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkIsometricMorph);

namespace
{
const char* PortName(int port)
{
  return port == 0 ? "Input (port 0, source pose)" : "Target (port 1, target pose)";
}

imorph::Points ToPoints(vtkPoints* points)
{
  const vtkIdType n = points ? points->GetNumberOfPoints() : 0;
  imorph::Points x(3, n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    points->GetPoint(i, x.col(i).data());
  }
  return x;
}

// The triangles of a pose, or an error text naming the first offending cell.
bool ToTriangles(vtkPolyData* pd, int port, imorph::Triangles& cells, std::string& error)
{
  std::ostringstream msg;
  if (pd->GetNumberOfVerts() + pd->GetNumberOfLines() + pd->GetNumberOfStrips() > 0)
  {
    msg << PortName(port) << " has " << pd->GetNumberOfVerts() << " vertex, "
        << pd->GetNumberOfLines() << " line and " << pd->GetNumberOfStrips()
        << " strip cells; only triangles can be morphed (apply Triangulate first for strips)";
    error = msg.str();
    return false;
  }
  vtkCellArray* polys = pd->GetPolys();
  cells.clear();
  cells.reserve(polys->GetNumberOfCells());
  vtkIdType npts;
  const vtkIdType* ids;
  vtkIdType c = 0;
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids); ++c)
  {
    if (npts != 3)
    {
      msg << PortName(port) << " cell " << c << " has " << npts
          << " points; only triangles can be morphed (apply Triangulate first)";
      error = msg.str();
      return false;
    }
    cells.push_back({ static_cast<int>(ids[0]), static_cast<int>(ids[1]), static_cast<int>(ids[2]) });
  }
  if (cells.empty())
  {
    error = std::string(PortName(port)) + " has no triangles";
    return false;
  }
  return true;
}

bool SameOptions(const imorph::MorphOptions& a, const imorph::MorphOptions& b)
{
  return a.Align == b.Align && a.MorphMethod == b.MorphMethod &&
    a.MorphReconstruction == b.MorphReconstruction && a.Weights == b.Weights &&
    a.CandidateBudget == b.CandidateBudget;
}

void AddScalarField(vtkFieldData* fd, const char* name, double value)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}
}

// What survives between updates: the core, set up for the inputs it saw.
struct vtkIsometricMorph::Internals
{
  imorph::IsometricMorphCore Core;
  imorph::MorphOptions Options;
  vtkMTimeType SourceTime = 0;
  vtkMTimeType TargetTime = 0;
  vtkPolyData* Source = nullptr; // identity only, never dereferenced
  vtkPolyData* Target = nullptr;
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
  if (!source || !target)
  {
    vtkErrorMacro(<< PortName(source ? 1 : 0) << " is missing: connect both the source pose "
                  << "(Input) and the target pose (Target)");
    return 1;
  }

  double t = this->MorphTime;
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
  {
    t = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  }
  t = std::min(1.0, std::max(0.0, t));

  // Rebuild the per-input state only when an input or a setup setting changed.
  imorph::MorphOptions options;
  options.Align = this->Alignment;
  options.MorphMethod = this->Method == LINEAR ? imorph::Method::Linear : imorph::Method::ShapeSpace;
  options.MorphReconstruction = this->Reconstruction == PAPER ? imorph::Reconstruction::Paper
                                                              : imorph::Reconstruction::LeastSquares;
  options.Weights = this->ArcWeights == UNIFORM ? imorph::DualTree::ArcWeights::Uniform
                                                : imorph::DualTree::ArcWeights::DihedralChange;
  options.CandidateBudget = static_cast<size_t>(this->CandidateBudget);

  auto progress = [this](double value) {
    this->UpdateProgress(value);
    return !this->GetAbortExecute();
  };
  Internals& in = *this->Internal;
  const bool stale = !in.Core.IsReady() || in.Source != source || in.Target != target ||
    in.SourceTime != source->GetMTime() || in.TargetTime != target->GetMTime() ||
    !SameOptions(in.Options, options);
  try
  {
    if (stale)
    {
      in.Source = nullptr;
      if (source->GetNumberOfPoints() != target->GetNumberOfPoints())
      {
        vtkErrorMacro(<< PortName(0) << " has " << source->GetNumberOfPoints() << " points but "
                      << PortName(1) << " has " << target->GetNumberOfPoints()
                      << "; both must be poses of the same mesh");
        return 1;
      }
      imorph::Triangles cells, targetCells;
      std::string error;
      if (!ToTriangles(source, 0, cells, error) || !ToTriangles(target, 1, targetCells, error))
      {
        vtkErrorMacro(<< error);
        return 1;
      }
      if (cells.size() != targetCells.size())
      {
        vtkErrorMacro(<< PortName(0) << " has " << cells.size() << " triangles but " << PortName(1)
                      << " has " << targetCells.size() << "; both must be poses of the same mesh");
        return 1;
      }
      const auto diff = std::mismatch(cells.begin(), cells.end(), targetCells.begin());
      if (diff.first != cells.end())
      {
        const auto c = diff.first - cells.begin();
        vtkErrorMacro(<< "triangle " << c << " differs: (" << (*diff.first)[0] << ", "
                      << (*diff.first)[1] << ", " << (*diff.first)[2] << ") in " << PortName(0)
                      << ", (" << (*diff.second)[0] << ", " << (*diff.second)[1] << ", "
                      << (*diff.second)[2] << ") in " << PortName(1)
                      << "; both poses must have the same triangles in the same order");
        return 1;
      }
      in.Core.Setup(ToPoints(source->GetPoints()), ToPoints(target->GetPoints()), cells, options,
        [&](double v) { return progress(0.5 * v); });
      in.Options = options;
      in.Source = source;
      in.Target = target;
      in.SourceTime = source->GetMTime();
      in.TargetTime = target->GetMTime();
    }

    const imorph::MorphFrame frame =
      in.Core.Evaluate(t, [&](double v) { return progress(stale ? 0.5 + 0.5 * v : v); });

    output->ShallowCopy(source);
    vtkNew<vtkPoints> points;
    if (this->OutputPointsPrecision == DEFAULT_PRECISION)
    {
      points->SetDataType(source->GetPoints()->GetDataType());
    }
    else
    {
      points->SetDataType(this->OutputPointsPrecision == SINGLE_PRECISION ? VTK_FLOAT : VTK_DOUBLE);
    }
    const vtkIdType n = frame.Positions.cols();
    points->SetNumberOfPoints(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      points->SetPoint(i, frame.Positions.col(i).data());
    }
    output->SetPoints(points);
    // Normals of the source pose are wrong for S(t): drop them.
    output->GetPointData()->SetNormals(nullptr);
    output->GetCellData()->SetNormals(nullptr);

    vtkNew<vtkDoubleArray> deviation;
    deviation->SetName("EdgeLengthDeviation");
    deviation->SetNumberOfValues(frame.CellLengthDeviation.size());
    std::copy(frame.CellLengthDeviation.data(),
      frame.CellLengthDeviation.data() + frame.CellLengthDeviation.size(), deviation->GetPointer(0));
    output->GetCellData()->AddArray(deviation);
    vtkNew<vtkDoubleArray> spread;
    spread->SetName("ReconstructionSpread");
    spread->SetNumberOfValues(frame.PointSpread.size());
    std::copy(frame.PointSpread.data(), frame.PointSpread.data() + frame.PointSpread.size(),
      spread->GetPointer(0));
    output->GetPointData()->AddArray(spread);

    vtkNew<vtkFieldData> fd;
    fd->ShallowCopy(source->GetFieldData());
    AddScalarField(fd, "MorphTime", t);
    if (options.MorphMethod == imorph::Method::ShapeSpace &&
      options.MorphReconstruction == imorph::Reconstruction::Paper)
    {
      AddScalarField(fd, "MaxCandidatesPerPoint", frame.Candidates.MaxCandidatesPerPoint);
      AddScalarField(fd, "TotalCandidates", frame.Candidates.TotalCandidates);
      AddScalarField(fd, "StoredCandidates", frame.Candidates.StoredRepresentatives);
    }
    AddScalarField(fd, "ClampedPlacements", frame.ClampedPlacements);
    output->SetFieldData(fd);
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), t);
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
  os << indent << "Alignment: " << (this->Alignment ? "On" : "Off") << "\n";
  os << indent << "Method: " << (this->Method == LINEAR ? "Linear" : "ShapeSpace") << "\n";
  os << indent << "Reconstruction: " << (this->Reconstruction == PAPER ? "Paper" : "LeastSquares")
     << "\n";
  os << indent << "ArcWeights: " << (this->ArcWeights == UNIFORM ? "Uniform" : "DihedralChange")
     << "\n";
  os << indent << "CandidateBudget: " << this->CandidateBudget << "\n";
  os << indent << "OutputPointsPrecision: " << this->OutputPointsPrecision << "\n";
}
