// SPDX-License-Identifier: BSD-3-Clause
#include "vtkIsometricMorph.h"

#include "IsometricMorphCore.h"
#include "SkeletonShapeSpace.h"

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
#include <chrono>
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

// What a pose is made of: triangles (a surface) or line segments (a skeleton).
struct PoseCells
{
  bool Skeleton = false;
  imorph::Triangles Triangles;
  std::vector<imorph::Bone> Bones;
  /// Skeleton: for each line cell, its first bone and bone count (polylines hold several).
  std::vector<std::pair<int, int>> LineBones;
  /// Skeleton: the cell id of the first line (vtkPolyData numbers vertex cells first).
  vtkIdType FirstLineCell = 0;
};

// The cells of a pose, or false with an error text naming the first offending cell.
bool ExtractCells(vtkPolyData* pd, int port, PoseCells& cells, std::string& error)
{
  std::ostringstream msg;
  const vtkIdType nl = pd->GetNumberOfLines(), np = pd->GetNumberOfPolys();
  if (nl > 0 && np > 0)
  {
    msg << PortName(port) << " mixes " << np << " polygons and " << nl
        << " lines; give either a triangle mesh or a skeleton of lines";
    error = msg.str();
    return false;
  }
  if (pd->GetNumberOfStrips() > 0)
  {
    msg << PortName(port) << " has " << pd->GetNumberOfStrips()
        << " triangle strips; apply Triangulate first";
    error = msg.str();
    return false;
  }
  vtkIdType npts;
  const vtkIdType* ids;
  vtkIdType c = 0;
  if (nl > 0)
  {
    // A skeleton: every segment of every line or polyline is a bone. Vertex
    // cells, if any, only mark joints and pass through.
    cells.Skeleton = true;
    cells.FirstLineCell = pd->GetNumberOfVerts();
    vtkCellArray* lines = pd->GetLines();
    for (lines->InitTraversal(); lines->GetNextCell(npts, ids); ++c)
    {
      if (npts < 2)
      {
        msg << PortName(port) << " line cell " << cells.FirstLineCell + c << " has " << npts
            << " point; a bone needs two";
        error = msg.str();
        return false;
      }
      cells.LineBones.emplace_back(static_cast<int>(cells.Bones.size()), static_cast<int>(npts - 1));
      for (vtkIdType k = 0; k + 1 < npts; ++k)
      {
        cells.Bones.push_back({ static_cast<int>(ids[k]), static_cast<int>(ids[k + 1]) });
      }
    }
    return true;
  }
  if (pd->GetNumberOfVerts() > 0)
  {
    msg << PortName(port) << " has " << pd->GetNumberOfVerts()
        << " vertex cells; only triangle meshes and line skeletons can be morphed";
    error = msg.str();
    return false;
  }
  vtkCellArray* polys = pd->GetPolys();
  cells.Triangles.reserve(polys->GetNumberOfCells());
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids); ++c)
  {
    if (npts != 3)
    {
      msg << PortName(port) << " cell " << c << " has " << npts
          << " points; only triangles can be morphed (apply Triangulate first)";
      error = msg.str();
      return false;
    }
    cells.Triangles.push_back(
      { static_cast<int>(ids[0]), static_cast<int>(ids[1]), static_cast<int>(ids[2]) });
  }
  if (cells.Triangles.empty())
  {
    error = std::string(PortName(port)) + " has no triangles and no lines";
    return false;
  }
  return true;
}

// Both poses must be one mesh: same kind, same cells in the same order.
bool SameCells(const PoseCells& a, const PoseCells& b, std::string& error)
{
  std::ostringstream msg;
  if (a.Skeleton != b.Skeleton)
  {
    msg << PortName(0) << " is a " << (a.Skeleton ? "skeleton" : "triangle mesh") << " but "
        << PortName(1) << " is a " << (b.Skeleton ? "skeleton" : "triangle mesh");
    error = msg.str();
    return false;
  }
  const char* what = a.Skeleton ? "bone" : "triangle";
  const size_t na = a.Skeleton ? a.Bones.size() : a.Triangles.size();
  const size_t nb = b.Skeleton ? b.Bones.size() : b.Triangles.size();
  if (na != nb)
  {
    msg << PortName(0) << " has " << na << " " << what << "s but " << PortName(1) << " has " << nb
        << "; both must be poses of the same mesh";
    error = msg.str();
    return false;
  }
  for (size_t c = 0; c < na; ++c)
  {
    const int* x = a.Skeleton ? a.Bones[c].data() : a.Triangles[c].data();
    const int* y = b.Skeleton ? b.Bones[c].data() : b.Triangles[c].data();
    const int k = a.Skeleton ? 2 : 3;
    if (!std::equal(x, x + k, y))
    {
      msg << what << " " << c << " differs: (";
      for (int i = 0; i < k; ++i)
      {
        msg << (i ? ", " : "") << x[i];
      }
      msg << ") in " << PortName(0) << ", (";
      for (int i = 0; i < k; ++i)
      {
        msg << (i ? ", " : "") << y[i];
      }
      msg << ") in " << PortName(1) << "; both poses must have the same " << what
          << "s in the same order";
      error = msg.str();
      return false;
    }
  }
  return true;
}

bool SameOptions(const imorph::MorphOptions& a, const imorph::MorphOptions& b)
{
  return a.Align == b.Align && a.MorphMethod == b.MorphMethod &&
    a.MorphReconstruction == b.MorphReconstruction && a.Weights == b.Weights &&
    a.CandidateBudget == b.CandidateBudget && a.Weighting == b.Weighting &&
    a.Refinement.Iterations == b.Refinement.Iterations &&
    a.Refinement.NormalWeight == b.Refinement.NormalWeight;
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
  imorph::SkeletonMorph Skeleton;
  PoseCells Cells;
  bool Ready = false;
  imorph::MorphOptions Options;
  int RootPoint = -1;
  vtkMTimeType SourceTime = 0;
  vtkMTimeType TargetTime = 0;
  vtkPolyData* Source = nullptr; // identity only, never dereferenced
  vtkPolyData* Target = nullptr;
  double SetupSeconds = 0.0; // wall time of the last setup, reported as field data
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
  for (int port = 0; port < 2; ++port)
  {
    vtkPolyData* pose = port == 0 ? source : target;
    if (pose->GetNumberOfPoints() == 0 || pose->GetNumberOfCells() == 0)
    {
      vtkErrorMacro(<< PortName(port) << " is empty (" << pose->GetNumberOfPoints() << " points, "
                    << pose->GetNumberOfCells() << " cells)");
      return 1;
    }
  }

  double t = this->MorphTime;
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
  {
    t = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  }
  if (!std::isfinite(t))
  {
    vtkErrorMacro(<< "the requested time " << t << " is not finite; the morph parameter must be a"
                  << " number in [0, 1]");
    return 1;
  }
  // No extrapolation: outside [0, 1] the morph holds its end poses.
  t = std::min(1.0, std::max(0.0, t));

  // Rebuild the per-input state only when an input or a setup setting changed.
  imorph::MorphOptions options;
  options.Align = this->Alignment;
  options.MorphMethod = this->Method == LINEAR ? imorph::Method::Linear
    : this->Method == DEFORMATION_GRADIENT    ? imorph::Method::DeformationGradient
    : this->Method == REFINED                 ? imorph::Method::Refined
                                              : imorph::Method::ShapeSpace;
  options.Refinement.Iterations = this->RefinementIterations;
  options.Refinement.NormalWeight = this->NormalWeight;
  options.Weighting = this->StitchingWeights == UNIFORM_WEIGHTS ? imorph::StitchWeights::Uniform
    : this->StitchingWeights == AREA_WEIGHTS                    ? imorph::StitchWeights::Area
                                                                : imorph::StitchWeights::Cotangent;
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
  const bool stale = !in.Ready || in.Source != source || in.Target != target ||
    in.SourceTime != source->GetMTime() || in.TargetTime != target->GetMTime() ||
    !SameOptions(in.Options, options) || in.RootPoint != this->RootPoint;
  try
  {
    if (stale)
    {
      in.Ready = false;
      const auto setupStart = std::chrono::steady_clock::now();
      if (source->GetNumberOfPoints() != target->GetNumberOfPoints())
      {
        vtkErrorMacro(<< PortName(0) << " has " << source->GetNumberOfPoints() << " points but "
                      << PortName(1) << " has " << target->GetNumberOfPoints()
                      << "; both must be poses of the same mesh");
        return 1;
      }
      PoseCells cells, targetCells;
      std::string error;
      if (!ExtractCells(source, 0, cells, error) || !ExtractCells(target, 1, targetCells, error) ||
        !SameCells(cells, targetCells, error))
      {
        vtkErrorMacro(<< error);
        return 1;
      }
      if (cells.Skeleton)
      {
        in.Skeleton.Setup(ToPoints(source->GetPoints()), ToPoints(target->GetPoints()), cells.Bones,
          options.Align,
          static_cast<long long>(this->RootPoint));
      }
      else
      {
        in.Core.Setup(ToPoints(source->GetPoints()), ToPoints(target->GetPoints()), cells.Triangles,
          options, [&](double v) { return progress(0.5 * v); });
      }
      in.Cells = std::move(cells);
      in.Options = options;
      in.RootPoint = this->RootPoint;
      in.Source = source;
      in.Target = target;
      in.SourceTime = source->GetMTime();
      in.TargetTime = target->GetMTime();
      in.SetupSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - setupStart).count();
      in.Ready = true;
    }

    imorph::MorphFrame frame;
    if (in.Cells.Skeleton)
    {
      // Skeletons are exact in shape space, whatever surface method is set;
      // only the Linear baseline blends.
      frame.Positions = options.MorphMethod != imorph::Method::Linear
        ? in.Skeleton.Evaluate(t)
        : imorph::Points((1.0 - t) * in.Skeleton.Source() + t * in.Skeleton.AlignedTarget());
      frame.PointSpread.setZero(frame.Positions.cols());
      // Per line cell, the largest relative deviation of its bones' lengths;
      // 0 for the vertex cells, which come first.
      const vtkIdType first = in.Cells.FirstLineCell;
      frame.CellLengthDeviation.setZero(first + static_cast<Eigen::Index>(in.Cells.LineBones.size()));
      for (size_t c = 0; c < in.Cells.LineBones.size(); ++c)
      {
        for (int b = in.Cells.LineBones[c].first;
             b < in.Cells.LineBones[c].first + in.Cells.LineBones[c].second; ++b)
        {
          const double target = in.Skeleton.InterpolatedLength(b, t);
          const auto& bone = in.Cells.Bones[b];
          const double l = (frame.Positions.col(bone[1]) - frame.Positions.col(bone[0])).norm();
          const double dev = target > 0.0 ? std::abs(l - target) / target : std::abs(l - target);
          frame.CellLengthDeviation[first + c] = std::max(frame.CellLengthDeviation[first + c], dev);
        }
      }
      this->UpdateProgress(1.0);
    }
    else
    {
      frame = in.Core.Evaluate(t, [&](double v) { return progress(stale ? 0.5 + 0.5 * v : v); });
    }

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
    // Eigen's 3 x n column-major matrix is VTK's interleaved xyz layout.
    if (auto* d = vtkDoubleArray::SafeDownCast(points->GetData()))
    {
      std::copy(frame.Positions.data(), frame.Positions.data() + 3 * n, d->GetPointer(0));
    }
    else
    {
      for (vtkIdType i = 0; i < n; ++i)
      {
        points->SetPoint(i, frame.Positions.col(i).data());
      }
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
    if (!in.Cells.Skeleton && options.MorphMethod == imorph::Method::ShapeSpace &&
      options.MorphReconstruction == imorph::Reconstruction::Paper)
    {
      AddScalarField(fd, "MaxCandidatesPerPoint", frame.Candidates.MaxCandidatesPerPoint);
      AddScalarField(fd, "TotalCandidates", frame.Candidates.TotalCandidates);
      AddScalarField(fd, "StoredCandidates", frame.Candidates.StoredRepresentatives);
    }
    AddScalarField(fd, "ClampedPlacements", frame.ClampedPlacements);
    AddScalarField(fd, "SetupTime", in.SetupSeconds);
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
  os << indent << "Method: "
     << (this->Method == LINEAR ? "Linear"
           : this->Method == DEFORMATION_GRADIENT ? "DeformationGradient"
           : this->Method == REFINED              ? "Refined"
                                                  : "ShapeSpace")
     << "\n";
  os << indent << "RefinementIterations: " << this->RefinementIterations << "\n";
  os << indent << "NormalWeight: " << this->NormalWeight << "\n";
  os << indent << "StitchingWeights: " << this->StitchingWeights << "\n";
  os << indent << "Reconstruction: " << (this->Reconstruction == PAPER ? "Paper" : "LeastSquares")
     << "\n";
  os << indent << "ArcWeights: " << (this->ArcWeights == UNIFORM ? "Uniform" : "DihedralChange")
     << "\n";
  os << indent << "CandidateBudget: " << this->CandidateBudget << "\n";
  os << indent << "RootPoint: " << this->RootPoint << "\n";
  os << indent << "OutputPointsPrecision: " << this->OutputPointsPrecision << "\n";
}
