// SPDX-License-Identifier: BSD-3-Clause
// A seeded random fuzzer of vtkIsometricMorph, the way a pipeline feeds it:
// the core fuzzer's random meshes and skeletons (RandomPoses.h) as
// vtkPolyData in float or double, with the filter's own hazards on top
// (strips, vertex cells, quads, lines among triangles, one-point lines,
// different cell counts or cells, a skeleton against a mesh, a missing or
// empty target, non-finite and out-of-range requested times) and random
// settings, some cases updated a second time after a setting changed.
// A valid case must give a complete, finite frame without an error; a
// defective one an error naming its defect and an empty output. Either way
// the inputs stay untouched. Any other outcome is a failure.
//
//   FuzzFilter [cases=400] [seed=1]
#include "FuzzTally.h"
#include "MorphTestUtilities.h"
#include "RandomPoses.h"
#include "vtkIsometricMorph.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <cstdlib>
#include <limits>
#include <sstream>

namespace fuzz = imorph::fuzz;

namespace
{
const std::string Source = "Input (port 0, source pose)";
const std::string Target = "Target (port 1, target pose)";

struct FilterCase
{
  vtkSmartPointer<vtkPolyData> Source, Target; // Target null: not connected
  double Time = 0.5;
  bool ThroughPipelineTime = true; // UpdateTimeStep(Time), else SetMorphTime(Time)
  vtkIdType RootPoint = -1;
  std::string Hazard, Defect;
};

vtkSmartPointer<vtkPoints> ToPoints(const imorph::Points& x, bool single)
{
  vtkNew<vtkPoints> points;
  points->SetDataType(single ? VTK_FLOAT : VTK_DOUBLE);
  points->SetNumberOfPoints(x.cols());
  for (Eigen::Index i = 0; i < x.cols(); ++i)
  {
    points->SetPoint(i, x.col(i).data());
  }
  return points;
}

vtkSmartPointer<vtkPolyData> Mesh(const imorph::Points& x, const imorph::Triangles& cells, bool single)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(ToPoints(x, single));
  vtkNew<vtkCellArray> polys;
  for (const auto& c : cells)
  {
    const vtkIdType ids[3] = { c[0], c[1], c[2] };
    polys->InsertNextCell(3, ids);
  }
  pd->SetPolys(polys);
  return pd;
}

vtkSmartPointer<vtkPolyData> Skeleton(const imorph::Points& x, const std::vector<imorph::Bone>& bones, bool single)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(ToPoints(x, single));
  vtkNew<vtkCellArray> lines;
  for (const auto& b : bones)
  {
    const vtkIdType ids[2] = { b[0], b[1] };
    lines->InsertNextCell(2, ids);
  }
  pd->SetLines(lines);
  return pd;
}

/// Appends one cell of `ids` to the cell array of `pd` that `get` and `set` reach.
void AppendCell(vtkPolyData* pd, vtkCellArray* (vtkPolyData::*get)(), void (vtkPolyData::*set)(vtkCellArray*),
  std::initializer_list<vtkIdType> ids)
{
  vtkNew<vtkCellArray> cells;
  if (vtkCellArray* old = (pd->*get)())
  {
    cells->DeepCopy(old);
  }
  const std::vector<vtkIdType> v(ids);
  cells->InsertNextCell(static_cast<vtkIdType>(v.size()), v.data());
  (pd->*set)(cells);
}

// The core's message for a point-count mismatch, as the filter words it.
std::string FilterDefect(const std::string& coreDefect, vtkIdType n0, vtkIdType n1)
{
  if (coreDefect.find("points but the target pose has") != std::string::npos)
  {
    return Source + " has " + std::to_string(n0) + " points but " + Target + " has " + std::to_string(n1) + ";";
  }
  return coreDefect;
}

FilterCase RandomMeshCase(std::mt19937& rng)
{
  const fuzz::MeshCase m = fuzz::RandomMesh(rng);
  const bool single = !m.NeedsDoublePrecision && fuzz::Uniform(rng, 0, 1) != 0;
  FilterCase c;
  c.Source = Mesh(m.X0, m.Cells, single);
  c.Target = Mesh(m.X1, m.Cells, !m.NeedsDoublePrecision && fuzz::Uniform(rng, 0, 3) == 0 ? !single : single);
  c.Hazard = m.Hazard;
  c.Defect = FilterDefect(m.Defect, m.X0.cols(), m.X1.cols());
  const vtkIdType nt = static_cast<vtkIdType>(m.Cells.size());
  if (nt == 0)
  {
    c.Defect = Source + " is empty (" + std::to_string(m.X0.cols()) + " points, 0 cells)";
    return c;
  }
  if (!c.Defect.empty())
  {
    return c;
  }
  // The filter's own hazards, on meshes the core would take.
  const vtkIdType n = m.X0.cols();
  const vtkIdType g = fuzz::Uniform(rng, 0, static_cast<int>(nt) - 1);
  switch (fuzz::Uniform(rng, 0, 20))
  {
    case 0:
      c.Hazard = "a triangle strip";
      AppendCell(c.Source, &vtkPolyData::GetStrips, &vtkPolyData::SetStrips, { 0, 1, 2, 3 % n });
      AppendCell(c.Target, &vtkPolyData::GetStrips, &vtkPolyData::SetStrips, { 0, 1, 2, 3 % n });
      c.Defect = Source + " has 1 triangle strips";
      break;
    case 1:
      c.Hazard = "vertex cells beside the triangles";
      AppendCell(c.Source, &vtkPolyData::GetVerts, &vtkPolyData::SetVerts, { 0 });
      AppendCell(c.Target, &vtkPolyData::GetVerts, &vtkPolyData::SetVerts, { 0 });
      c.Defect = Source + " has 1 vertex cells";
      break;
    case 2:
      c.Hazard = "a quad among the triangles";
      AppendCell(c.Source, &vtkPolyData::GetPolys, &vtkPolyData::SetPolys, { 0, 1, 2, 3 % n });
      AppendCell(c.Target, &vtkPolyData::GetPolys, &vtkPolyData::SetPolys, { 0, 1, 2, 3 % n });
      c.Defect = Source + " cell " + std::to_string(nt) + " has 4 points";
      break;
    case 3:
      c.Hazard = "a line among the triangles of the target";
      AppendCell(c.Target, &vtkPolyData::GetLines, &vtkPolyData::SetLines, { 0, 1 });
      c.Defect = Target + " mixes " + std::to_string(nt) + " polygons and 1 lines";
      break;
    case 4:
    {
      c.Hazard = "a triangle fewer in the target";
      imorph::Triangles fewer = m.Cells;
      fewer.pop_back();
      if (fewer.empty())
      {
        c.Defect = Target + " is empty";
      }
      else
      {
        c.Defect = Source + " has " + std::to_string(nt) + " triangles but " + Target + " has " +
          std::to_string(nt - 1);
      }
      c.Target = Mesh(m.X1, fewer, single);
      break;
    }
    case 5:
    {
      c.Hazard = "one triangle of the target with its points in another order";
      imorph::Triangles other = m.Cells;
      std::swap(other[g][0], other[g][1]);
      c.Target = Mesh(m.X1, other, single);
      c.Defect = "triangle " + std::to_string(g) + " differs";
      break;
    }
    case 6:
    {
      c.Hazard = "a skeleton as the target";
      c.Target = Skeleton(m.X1, { { 0, 1 } }, single);
      c.Defect = Source + " is a triangle mesh but " + Target + " is a skeleton";
      break;
    }
    case 7:
      c.Hazard = "no target";
      c.Target = nullptr;
      c.Defect = Target + " is missing";
      break;
    case 8:
      c.Hazard = "an empty target";
      c.Target = vtkSmartPointer<vtkPolyData>::New();
      c.Defect = Target + " is empty (0 points, 0 cells)";
      break;
    default:
      break;
  }
  return c;
}

FilterCase RandomSkeletonCase(std::mt19937& rng)
{
  const fuzz::SkeletonCase s = fuzz::RandomSkeleton(rng);
  const bool single = fuzz::Uniform(rng, 0, 1) != 0;
  FilterCase c;
  c.Source = Skeleton(s.X0, s.Bones, single);
  c.Target = Skeleton(s.X1, s.Bones, single);
  c.RootPoint = s.RootPoint;
  c.Hazard = "skeleton: " + s.Hazard;
  c.Defect = s.Defect;
  if (!c.Defect.empty())
  {
    return c;
  }
  const vtkIdType nb = static_cast<vtkIdType>(s.Bones.size());
  switch (fuzz::Uniform(rng, 0, 5))
  {
    case 0:
      c.Hazard = "skeleton: a line of one point";
      AppendCell(c.Source, &vtkPolyData::GetLines, &vtkPolyData::SetLines, { 0 });
      AppendCell(c.Target, &vtkPolyData::GetLines, &vtkPolyData::SetLines, { 0 });
      c.Defect = Source + " line cell " + std::to_string(nb) + " has 1 point";
      break;
    case 1:
      c.Hazard = "skeleton: vertex cells marking joints";
      AppendCell(c.Source, &vtkPolyData::GetVerts, &vtkPolyData::SetVerts, { 0 });
      AppendCell(c.Target, &vtkPolyData::GetVerts, &vtkPolyData::SetVerts, { 0 });
      break;
    case 2:
      if (s.X0.cols() >= 3)
      {
        c.Hazard = "skeleton: a triangle mesh as the target";
        c.Target = Mesh(s.X1, { { 0, 1, 2 } }, single);
        c.Defect = Source + " is a skeleton but " + Target + " is a triangle mesh";
      }
      break;
    case 3:
    {
      c.Hazard = "skeleton: only vertex cells in the target";
      auto verts = vtkSmartPointer<vtkPolyData>::New();
      verts->SetPoints(ToPoints(s.X1, single));
      AppendCell(verts, &vtkPolyData::GetVerts, &vtkPolyData::SetVerts, { 0 });
      c.Target = verts;
      c.Defect = Target + " has 1 vertex cells";
      break;
    }
    default:
      break;
  }
  return c;
}

void RandomSettings(std::mt19937& rng, vtkIsometricMorph* morph)
{
  morph->SetMethod(fuzz::Uniform(rng, 0, 3));
  morph->SetReconstruction(fuzz::Uniform(rng, 0, 1));
  morph->SetAlignment(fuzz::Uniform(rng, 0, 3) != 0);
  morph->SetInterpolateRigidMotion(fuzz::Uniform(rng, 0, 3) != 0);
  morph->SetExtrapolate(fuzz::Uniform(rng, 0, 3) == 0);
  morph->SetArcWeights(fuzz::Uniform(rng, 0, 1));
  morph->SetStitchingWeights(fuzz::Uniform(rng, 0, 2));
  morph->SetRefinementIterations(fuzz::Uniform(rng, 0, 3));
  morph->SetAccelerationHistory(fuzz::Uniform(rng, 0, 5));
  morph->SetMiddleFrameIterations(fuzz::Uniform(rng, 0, 3));
  const int pull = fuzz::Uniform(rng, 0, 2);
  morph->SetNormalWeight(pull == 0 ? 0.0 : pull == 1 ? 0.2 : 10.0);
  morph->SetCandidateBudget(1024 * fuzz::Uniform(rng, 1, 4));
  morph->SetOutputPointsPrecision(fuzz::Uniform(rng, 0, 2));
  morph->SetNumberOfTimeSteps(fuzz::Uniform(rng, 2, 30));
}

void RandomTime(std::mt19937& rng, FilterCase& c)
{
  c.ThroughPipelineTime = fuzz::Uniform(rng, 0, 3) != 0;
  switch (fuzz::Uniform(rng, 0, 15))
  {
    case 0:
      c.Time = 1.5 * fuzz::Unit(rng) - 0.25 + (fuzz::Uniform(rng, 0, 1) ? 1.0 : -1.0); // outside [0, 1]
      break;
    case 1:
      if (c.Defect.empty() && c.ThroughPipelineTime)
      {
        const int kind = fuzz::Uniform(rng, 0, 2);
        c.Time = kind == 0 ? std::numeric_limits<double>::quiet_NaN()
          : kind == 1      ? std::numeric_limits<double>::infinity()
                           : -std::numeric_limits<double>::infinity();
        std::ostringstream text;
        text << "the requested time " << c.Time << " is not finite";
        c.Hazard += ", requested time " + std::to_string(c.Time);
        c.Defect = text.str();
        return;
      }
      break;
    default:
      c.Time = fuzz::RandomTime(rng);
  }
}

// What the pipeline holds of an input: its points and cells, bit for bit.
std::string Fingerprint(vtkPolyData* pd)
{
  if (!pd)
  {
    return "";
  }
  std::ostringstream s;
  s << pd->GetNumberOfPoints() << " " << pd->GetNumberOfCells() << ":";
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
  {
    double p[3];
    pd->GetPoint(i, p);
    s.write(reinterpret_cast<const char*>(p), sizeof(p));
  }
  for (vtkCellArray* cells : { pd->GetVerts(), pd->GetLines(), pd->GetPolys(), pd->GetStrips() })
  {
    vtkIdType npts;
    const vtkIdType* ids;
    for (cells->InitTraversal(); cells->GetNextCell(npts, ids);)
    {
      s << "|";
      for (vtkIdType k = 0; k < npts; ++k)
      {
        s << ids[k] << ",";
      }
    }
  }
  return s.str();
}

// Updates the filter for the case; returns what was wrong, or "" if nothing.
std::string Run(vtkIsometricMorph* morph, const FilterCase& c)
{
  const std::string source = Fingerprint(c.Source), target = Fingerprint(c.Target);
  vtkNew<ErrorCapture> errors;
  const unsigned long tag = morph->AddObserver(vtkCommand::ErrorEvent, errors);
  morph->SetInputData(0, c.Source);
  if (c.Target)
  {
    morph->SetTargetData(c.Target);
  }
  else
  {
    morph->SetInputConnection(1, nullptr);
  }
  morph->SetRootPoint(c.RootPoint);
  if (c.ThroughPipelineTime)
  {
    morph->UpdateTimeStep(c.Time);
  }
  else
  {
    // As in a pipeline that never asked for a time: a time requested by an
    // earlier UpdateTimeStep would stay in the output information and win.
    morph->GetOutputInformation(0)->Remove(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
    morph->SetMorphTime(c.Time);
    morph->Update();
  }
  morph->RemoveObserver(tag);
  vtkPolyData* out = morph->GetOutput();
  std::string wrong;
  if (Fingerprint(c.Source) != source || Fingerprint(c.Target) != target)
  {
    wrong += "an input was changed; ";
  }
  if (!c.Defect.empty())
  {
    if (errors->Count == 0)
    {
      wrong += "the defect was not refused: expected an error naming '" + c.Defect + "'; ";
    }
    else if (errors->Message.find(c.Defect) == std::string::npos)
    {
      wrong += "refused with '" + errors->Message + "', which does not name '" + c.Defect + "'; ";
    }
    if (out->GetNumberOfPoints() != 0 || out->GetNumberOfCells() != 0)
    {
      wrong += "the output of a refused input is not empty; ";
    }
    return wrong;
  }
  if (errors->Count != 0)
  {
    return wrong + "a valid input was refused: " + errors->Message;
  }
  const vtkIdType n = c.Source->GetNumberOfPoints(), m = c.Source->GetNumberOfCells();
  vtkDataArray* deviation = out->GetCellData()->GetArray("EdgeLengthDeviation");
  vtkDataArray* spread = out->GetPointData()->GetArray("ReconstructionSpread");
  vtkDataArray* time = out->GetFieldData()->GetArray("MorphTime");
  if (out->GetNumberOfPoints() != n || out->GetNumberOfCells() != m || !deviation || !spread || !time ||
    deviation->GetNumberOfTuples() != m || spread->GetNumberOfTuples() != n)
  {
    return wrong + "incomplete output: " + std::to_string(out->GetNumberOfPoints()) + " points, " +
      std::to_string(out->GetNumberOfCells()) + " cells";
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    out->GetPoint(i, p);
    if (!std::isfinite(p[0] + p[1] + p[2]) || !std::isfinite(spread->GetTuple1(i)))
    {
      return wrong + "non-finite output at point " + std::to_string(i);
    }
  }
  for (vtkIdType i = 0; i < m; ++i)
  {
    if (!std::isfinite(deviation->GetTuple1(i)))
    {
      return wrong + "non-finite deviation at cell " + std::to_string(i);
    }
  }
  // MorphTime itself is clamped by its setter; a requested time only without Extrapolate.
  const double expected =
    morph->GetExtrapolate() && c.ThroughPipelineTime ? c.Time : std::min(1.0, std::max(0.0, c.Time));
  if (time->GetTuple1(0) != expected)
  {
    wrong += "MorphTime " + std::to_string(time->GetTuple1(0)) + ", expected " + std::to_string(expected);
  }
  if (expected == 0.0)
  {
    // S(0) is the source, to the rounding of the output's precision.
    const double scale = c.Source->GetLength() + c.Source->GetPoints()->GetData()->GetMaxNorm();
    const double tolerance = (out->GetPoints()->GetDataType() == VTK_FLOAT ? 1e-6 : 1e-9) * scale;
    if (MaxPointDistance(out, c.Source) > tolerance)
    {
      wrong += "S(0) is " + std::to_string(MaxPointDistance(out, c.Source)) + " from the source";
    }
  }
  return wrong;
}
}

int main(int argc, char* argv[])
{
  const int cases = argc > 1 ? std::atoi(argv[1]) : 400;
  const unsigned seed = argc > 2 ? static_cast<unsigned>(std::atoi(argv[2])) : 1u;
  std::mt19937 rng(seed);
  fuzz::Tally tally;
  vtkSmartPointer<vtkIsometricMorph> morph;
  for (int k = 0; k < cases; ++k)
  {
    // One filter serves several cases: refused inputs must not spoil it.
    if (!morph || fuzz::Uniform(rng, 0, 7) == 0)
    {
      morph = vtkSmartPointer<vtkIsometricMorph>::New();
    }
    FilterCase c = fuzz::Uniform(rng, 0, 4) == 0 ? RandomSkeletonCase(rng) : RandomMeshCase(rng);
    RandomSettings(rng, morph);
    RandomTime(rng, c);
    std::string wrong = Run(morph, c);
    if (wrong.empty() && c.Defect.empty() && fuzz::Uniform(rng, 0, 2) == 0)
    {
      // The same inputs again after a setting changed, at another time.
      RandomSettings(rng, morph);
      c.Time = fuzz::RandomTime(rng);
      c.Hazard += ", updated again with other settings";
      wrong = Run(morph, c);
    }
    if (!wrong.empty())
    {
      tally.Fail(k, c.Hazard, wrong);
    }
    else
    {
      ++(c.Defect.empty() ? tally.Morphed : tally.Refused);
    }
  }
  std::cout << "fuzz filter: " << cases << " cases (seed " << seed << "): " << tally.Morphed << " morphed, "
            << tally.Refused << " defects refused naming the defect, " << tally.Failures << " failures\n";
  tally.PrintFailures();
  return tally.Failures == 0 ? 0 : 1;
}
