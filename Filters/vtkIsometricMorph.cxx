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

// The cells of a pose, or false with an error text naming the first offending cell.
bool ExtractCells(vtkPolyData* pd, int port, imorph::MorphCells& cells, std::string& error)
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
    // cells, if any, only mark joints and pass through; vtkPolyData numbers
    // them first.
    cells.CellBones.assign(pd->GetNumberOfVerts(), { 0, 0 });
    vtkCellArray* lines = pd->GetLines();
    for (lines->InitTraversal(); lines->GetNextCell(npts, ids); ++c)
    {
      if (npts < 2)
      {
        msg << PortName(port) << " line cell " << pd->GetNumberOfVerts() + c << " has " << npts
            << " point; a bone needs two";
        error = msg.str();
        return false;
      }
      cells.CellBones.emplace_back(static_cast<int>(cells.Bones.size()), static_cast<int>(npts - 1));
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
  cells.Faces.reserve(polys->GetNumberOfCells());
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids); ++c)
  {
    if (npts != 3)
    {
      msg << PortName(port) << " cell " << c << " has " << npts
          << " points; only triangles can be morphed (apply Triangulate first)";
      error = msg.str();
      return false;
    }
    cells.Faces.push_back({ static_cast<int>(ids[0]), static_cast<int>(ids[1]), static_cast<int>(ids[2]) });
  }
  if (cells.Faces.empty())
  {
    error = std::string(PortName(port)) + " has no triangles and no lines";
    return false;
  }
  return true;
}

// Both poses must be one mesh: same kind, same cells in the same order.
bool SameCells(const imorph::MorphCells& a, const imorph::MorphCells& b, std::string& error)
{
  std::ostringstream msg;
  const bool skeleton = a.IsSkeleton();
  if (skeleton != b.IsSkeleton())
  {
    msg << PortName(0) << " is a " << (skeleton ? "skeleton" : "triangle mesh") << " but " << PortName(1)
        << " is a " << (b.IsSkeleton() ? "skeleton" : "triangle mesh");
    error = msg.str();
    return false;
  }
  const char* what = skeleton ? "bone" : "triangle";
  const size_t na = skeleton ? a.Bones.size() : a.Faces.size();
  const size_t nb = skeleton ? b.Bones.size() : b.Faces.size();
  if (na != nb)
  {
    msg << PortName(0) << " has " << na << " " << what << "s but " << PortName(1) << " has " << nb
        << "; both must be poses of the same mesh";
    error = msg.str();
    return false;
  }
  for (size_t c = 0; c < na; ++c)
  {
    const int* x = skeleton ? a.Bones[c].data() : a.Faces[c].data();
    const int* y = skeleton ? b.Bones[c].data() : b.Faces[c].data();
    const int k = skeleton ? 2 : 3;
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

void AddScalarField(vtkFieldData* fd, const char* name, double value)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}

// The filter's setting constants are the core's enumerators, by value.
static_assert(vtkIsometricMorph::SHAPE_SPACE == static_cast<int>(imorph::Method::ShapeSpace) &&
    vtkIsometricMorph::LINEAR == static_cast<int>(imorph::Method::Linear) &&
    vtkIsometricMorph::DEFORMATION_GRADIENT == static_cast<int>(imorph::Method::DeformationGradient) &&
    vtkIsometricMorph::REFINED == static_cast<int>(imorph::Method::Refined),
  "MethodType and imorph::Method differ");
static_assert(vtkIsometricMorph::LEAST_SQUARES == static_cast<int>(imorph::Reconstruction::LeastSquares) &&
    vtkIsometricMorph::PAPER == static_cast<int>(imorph::Reconstruction::Paper),
  "ReconstructionType and imorph::Reconstruction differ");
static_assert(vtkIsometricMorph::UNIFORM_WEIGHTS == static_cast<int>(imorph::PoissonWeights::Uniform) &&
    vtkIsometricMorph::AREA_WEIGHTS == static_cast<int>(imorph::PoissonWeights::Area) &&
    vtkIsometricMorph::COTANGENT_WEIGHTS == static_cast<int>(imorph::PoissonWeights::Cotangent),
  "StitchingWeightType and imorph::PoissonWeights differ");
static_assert(vtkIsometricMorph::DIHEDRAL_CHANGE == static_cast<int>(imorph::DualTree::ArcWeights::DihedralChange) &&
    vtkIsometricMorph::UNIFORM == static_cast<int>(imorph::DualTree::ArcWeights::Uniform),
  "ArcWeightType and imorph::DualTree::ArcWeights differ");

const char* const MethodNames[] = { "ShapeSpace", "Linear", "DeformationGradient", "Refined" };
const char* const ReconstructionNames[] = { "LeastSquares", "Paper" };
const char* const StitchingWeightNames[] = { "Uniform", "Area", "Cotangent" };
const char* const ArcWeightNames[] = { "DihedralChange", "Uniform" };
const char* const PrecisionNames[] = { "Single", "Double", "Default" };
}

// What survives between updates: the core, set up for the inputs it saw.
struct vtkIsometricMorph::Internals
{
  imorph::IsometricMorphCore Core;
  bool Ready = false;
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

namespace
{
// The morph's settings as the core takes them; the filter's setting
// constants are the core's enumerators (checked above).
imorph::MorphOptions OptionsOf(vtkIsometricMorph* filter)
{
  imorph::MorphOptions options;
  options.Align = filter->GetAlignment();
  options.MorphMethod = static_cast<imorph::Method>(filter->GetMethod());
  options.MorphReconstruction = static_cast<imorph::Reconstruction>(filter->GetReconstruction());
  options.ArcWeighting = static_cast<imorph::DualTree::ArcWeights>(filter->GetArcWeights());
  options.GradientWeighting = static_cast<imorph::PoissonWeights>(filter->GetStitchingWeights());
  options.CandidateBudget = static_cast<size_t>(filter->GetCandidateBudget());
  options.Refinement.Iterations = filter->GetRefinementIterations();
  options.Refinement.NormalWeight = filter->GetNormalWeight();
  options.RootPoint = static_cast<long long>(filter->GetRootPoint());
  return options;
}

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

// The two poses' cells, checked to be one mesh (as many points, the same
// cells); InputError naming the ports otherwise.
imorph::MorphCells PoseCells(vtkPolyData* source, vtkPolyData* target)
{
  if (source->GetNumberOfPoints() != target->GetNumberOfPoints())
  {
    std::ostringstream msg;
    msg << PortName(0) << " has " << source->GetNumberOfPoints() << " points but " << PortName(1) << " has "
        << target->GetNumberOfPoints() << "; both must be poses of the same mesh";
    throw imorph::InputError(msg.str());
  }
  imorph::MorphCells cells, targetCells;
  std::string error;
  if (!ExtractCells(source, 0, cells, error) || !ExtractCells(target, 1, targetCells, error) ||
    !SameCells(cells, targetCells, error))
  {
    throw imorph::InputError(error);
  }
  return cells;
}

// The output: the source with the frame's points, its deviation and spread
// arrays, and its statistics as field data.
void WriteFrame(vtkPolyData* source, const imorph::MorphFrame& frame, double t, int precision,
  vtkPolyData* output)
{
  output->ShallowCopy(source);
  vtkNew<vtkPoints> points;
  points->SetDataType(precision == vtkAlgorithm::DEFAULT_PRECISION ? source->GetPoints()->GetDataType()
      : precision == vtkAlgorithm::SINGLE_PRECISION                ? VTK_FLOAT
                                                                   : VTK_DOUBLE);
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

  auto addArray = [](vtkDataSetAttributes* to, const char* name, const Eigen::VectorXd& values) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->SetNumberOfValues(values.size());
    std::copy(values.data(), values.data() + values.size(), a->GetPointer(0));
    to->AddArray(a);
  };
  addArray(output->GetCellData(), "EdgeLengthDeviation", frame.CellLengthDeviation);
  addArray(output->GetPointData(), "ReconstructionSpread", frame.PointSpread);

  vtkNew<vtkFieldData> fd;
  fd->ShallowCopy(source->GetFieldData());
  AddScalarField(fd, "MorphTime", t);
  for (const auto& [name, value] : frame.Statistics)
  {
    AddScalarField(fd, name.c_str(), value);
  }
  output->SetFieldData(fd);
  output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), t);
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
  Internals& in = *this->Internal;
  const imorph::MorphOptions options = OptionsOf(this);
  // Rebuild the morph only when an input or a setting that shapes it changed.
  const bool stale = !in.Ready || in.Source != source || in.Target != target ||
    in.SourceTime != source->GetMTime() || in.TargetTime != target->GetMTime() || in.Options != options;
  try
  {
    if (stale)
    {
      in.Ready = false;
      in.Core.Setup(ToPoints(source->GetPoints()), ToPoints(target->GetPoints()), PoseCells(source, target),
        options, [&](double v) { return progress(0.5 * v); });
      in.Options = options;
      in.Source = source;
      in.Target = target;
      in.SourceTime = source->GetMTime();
      in.TargetTime = target->GetMTime();
      in.Ready = true;
    }
    // No extrapolation: outside [0, 1] the morph holds its end poses.
    const double clamped = std::min(1.0, std::max(0.0, t));
    const imorph::MorphFrame frame =
      in.Core.Evaluate(clamped, [&](double v) { return progress(stale ? 0.5 + 0.5 * v : v); });
    WriteFrame(source, frame, clamped, this->OutputPointsPrecision, output);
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
  auto name = [](const char* const* names, int count, int value) {
    return value >= 0 && value < count ? names[value] : "?";
  };
  os << indent << "MorphTime: " << this->MorphTime << "\n";
  os << indent << "NumberOfTimeSteps: " << this->NumberOfTimeSteps << "\n";
  os << indent << "Alignment: " << (this->Alignment ? "On" : "Off") << "\n";
  os << indent << "Method: " << name(MethodNames, 4, this->Method) << "\n";
  os << indent << "RefinementIterations: " << this->RefinementIterations << "\n";
  os << indent << "NormalWeight: " << this->NormalWeight << "\n";
  os << indent << "StitchingWeights: " << name(StitchingWeightNames, 3, this->StitchingWeights) << "\n";
  os << indent << "Reconstruction: " << name(ReconstructionNames, 2, this->Reconstruction) << "\n";
  os << indent << "ArcWeights: " << name(ArcWeightNames, 2, this->ArcWeights) << "\n";
  os << indent << "CandidateBudget: " << this->CandidateBudget << "\n";
  os << indent << "RootPoint: " << this->RootPoint << "\n";
  os << indent << "OutputPointsPrecision: " << name(PrecisionNames, 3, this->OutputPointsPrecision) << "\n";
}
