// SPDX-License-Identifier: BSD-3-Clause
// Skeleton morphing through vtkIsometricMorph on the bundled walk: exact bone
// lengths, exact endpoints, continuity, point data passed through, and the
// refusals (a cycle, lines mixed with triangles, mismatched point counts).
#include "MorphTestUtilities.h"
#include "vtkIsometricMorph.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkPointData.h"
#include "vtkPoints.h"

#include <cmath>
#include <vector>

namespace
{
double Distance(vtkPolyData* pd, vtkIdType i, vtkIdType j)
{
  double p[3], q[3];
  pd->GetPoint(i, p);
  pd->GetPoint(j, q);
  return std::sqrt(vtkMath::Distance2BetweenPoints(p, q));
}

// Size of a skeleton: its bounding-box diagonal.
double Diagonal(vtkPolyData* pd)
{
  return pd->GetLength();
}

void ExpectRefused(const char* name, vtkPolyData* a, vtkPolyData* b, const std::string& expected,
  vtkIdType rootPoint = -1)
{
  vtkNew<vtkIsometricMorph> morph;
  morph->SetRootPoint(rootPoint);
  vtkNew<ErrorCapture> errors;
  morph->AddObserver(vtkCommand::ErrorEvent, errors);
  morph->SetInputData(0, a);
  morph->SetTargetData(b);
  morph->Update();
  test::Check(errors->Message.find(expected) != std::string::npos,
    std::string(name) + ": expected an error containing '" + expected + "', got '" + errors->Message + "'");
  test::Check(morph->GetOutput()->GetNumberOfPoints() == 0, std::string(name) + ": empty output");
}
}

int main()
{
  auto s0 = ReadSkeleton("skeleton-walk-0000.vtp");
  auto s1 = ReadSkeleton("skeleton-walk-0240.vtp");
  test::Check(s0->GetNumberOfPoints() == 30 && s0->GetNumberOfLines() == 29, "the walk has 30 joints, 29 bones");
  // Joint ids as point data, to see them pass through.
  vtkNew<vtkIntArray> ids;
  ids->SetName("JointId");
  for (int i = 0; i < 30; ++i)
  {
    ids->InsertNextValue(100 + i);
  }
  s0->GetPointData()->AddArray(ids);

  vtkNew<vtkIsometricMorph> morph;
  morph->SetInputData(0, s0);
  morph->SetTargetData(s1);
  // The reference: S(1), the target in its own place (only its shape is
  // compared below, by distances between joints).
  morph->UpdateTimeStep(1.0);
  vtkNew<vtkPolyData> end;
  end->DeepCopy(morph->GetOutput());

  std::vector<std::pair<vtkIdType, vtkIdType>> bones;
  vtkNew<vtkIdList> cell;
  for (vtkIdType c = 0; c < s0->GetNumberOfCells(); ++c)
  {
    s0->GetCellPoints(c, cell);
    bones.emplace_back(cell->GetId(0), cell->GetId(1));
  }
  const double size = Diagonal(s0);
  double worstLength = 0.0;
  for (int k = 0; k <= 10; ++k)
  {
    const double t = k / 10.0;
    morph->UpdateTimeStep(t);
    vtkPolyData* out = morph->GetOutput();
    for (const auto& [i, j] : bones)
    {
      const double target = (1.0 - t) * Distance(s0, i, j) + t * Distance(end, i, j);
      const double l = Distance(out, i, j);
      const double rel = target > 0.0 ? std::abs(l - target) / target : std::abs(l) / size;
      worstLength = std::max(worstLength, rel);
    }
  }
  std::cout << "worst relative bone-length error over 11 frames: " << worstLength << "\n";
  test::Check(worstLength <= 1e-9, "every bone has its interpolated length to 1e-9");

  morph->UpdateTimeStep(0.0);
  const double startError = MaxPointDistance(morph->GetOutput(), s0);
  test::Check(startError <= 1e-9 * size, "S(0) reproduces frame 0");
  vtkDataArray* passed = morph->GetOutput()->GetPointData()->GetArray("JointId");
  test::Check(passed && passed->GetNumberOfTuples() == 30 && passed->GetTuple1(7) == 107,
    "point data of the source passes through");

  // S(1) is the target: same shape as frame 240 (distances between all joints).
  double shapeError = 0.0;
  for (vtkIdType i = 0; i < 30; ++i)
  {
    for (vtkIdType j = i + 1; j < 30; ++j)
    {
      shapeError = std::max(shapeError, std::abs(Distance(end, i, j) - Distance(s1, i, j)));
    }
  }
  test::Check(shapeError <= 1e-9 * size, "S(1) is frame 240 rigidly moved");

  // Continuity over 101 frames.
  std::vector<double> steps;
  vtkNew<vtkPolyData> previous;
  for (int k = 0; k <= 100; ++k)
  {
    morph->UpdateTimeStep(k / 100.0);
    if (k > 0)
    {
      steps.push_back(MaxPointDistance(morph->GetOutput(), previous));
    }
    previous->DeepCopy(morph->GetOutput());
  }
  double mean = 0.0, largest = 0.0;
  for (double d : steps)
  {
    mean += d / steps.size();
    largest = std::max(largest, d);
  }
  std::cout << "largest joint step " << largest << ", mean " << mean << "\n";
  test::Check(largest <= 3.0 * mean, "largest step at most 3 x the mean step");
  test::Check(mean > 0.0, "the skeleton moves");

  // Refusals. A cycle: one more bone closing a loop.
  vtkNew<vtkPolyData> cyclic0, cyclic1;
  cyclic0->DeepCopy(s0);
  cyclic1->DeepCopy(s1);
  for (vtkPolyData* pd : { cyclic0.Get(), cyclic1.Get() })
  {
    const vtkIdType extra[2] = { 3, 5 };
    pd->GetLines()->InsertNextCell(2, extra);
  }
  ExpectRefused("cycle", cyclic0, cyclic1, "bone 29 (joints 3, 5) closes a cycle");

  vtkNew<vtkPolyData> mixed;
  mixed->DeepCopy(s0);
  vtkNew<vtkCellArray> tris;
  const vtkIdType tri[3] = { 0, 1, 2 };
  tris->InsertNextCell(3, tri);
  mixed->SetPolys(tris);
  ExpectRefused("lines and triangles", mixed, mixed, "mixes 1 polygons and 29 lines");

  auto hand = ReadPose("hand-0.ply");
  ExpectRefused("point counts", s0, hand, "30 points but Target (port 1, target pose) has 1515");
  vtkNew<vtkPolyData> shorter;
  shorter->DeepCopy(s1);
  shorter->GetPoints()->SetNumberOfPoints(29);
  vtkNew<vtkCellArray> fewerBones;
  for (vtkIdType c = 0; c < 28; ++c)
  {
    vtkNew<vtkIdList> ids;
    s1->GetCellPoints(c, ids);
    fewerBones->InsertNextCell(ids);
  }
  shorter->SetLines(fewerBones);
  ExpectRefused("joint counts", s0, shorter, "30 points but Target (port 1, target pose) has 29");

  // A line of one point among the bones.
  vtkNew<vtkPolyData> stub0, stub1;
  stub0->DeepCopy(s0);
  stub1->DeepCopy(s1);
  for (vtkPolyData* pd : { stub0.Get(), stub1.Get() })
  {
    const vtkIdType one[1] = { 4 };
    pd->GetLines()->InsertNextCell(1, one);
  }
  ExpectRefused("one-point line", stub0, stub1, "Input (port 0, source pose) line cell 29 has 1 point");

  // A skeleton against a triangle mesh of as many points.
  vtkNew<vtkPolyData> surface;
  surface->SetPoints(s1->GetPoints());
  surface->SetPolys(tris);
  ExpectRefused("skeleton against a mesh", s0, surface,
    "Input (port 0, source pose) is a skeleton but Target (port 1, target pose) is a triangle mesh");

  // A root that is not a joint: out of range, also beyond what an int holds.
  ExpectRefused("RootPoint out of range", s0, s1, "RootPoint 30 is outside the skeleton's joints 0..29", 30);
  ExpectRefused("RootPoint far out of range", s0, s1, "RootPoint 4294967296 is outside the skeleton's joints 0..29",
    vtkIdType(1) << 32);
  // A root on a joint of no bone: a joint added without a line.
  vtkNew<vtkPolyData> lone0, lone1;
  lone0->DeepCopy(s0);
  lone1->DeepCopy(s1);
  for (vtkPolyData* pd : { lone0.Get(), lone1.Get() })
  {
    pd->GetPoints()->InsertNextPoint(0.0, 0.0, 0.0);
  }
  ExpectRefused("RootPoint on no bone", lone0, lone1, "RootPoint 30 is a joint on no bone", 30);

  // Vertex cells beside the bones: vtkPolyData numbers them first, so the
  // bones' deviations follow them in the cell array.
  {
    vtkNew<vtkPolyData> marked0, marked1;
    marked0->DeepCopy(s0);
    marked1->DeepCopy(s1);
    for (vtkPolyData* pd : { marked0.Get(), marked1.Get() })
    {
      vtkNew<vtkCellArray> verts;
      for (vtkIdType v : { 0, 7 })
      {
        verts->InsertNextCell(1, &v);
      }
      pd->SetVerts(verts);
    }
    auto deviations = [](vtkPolyData* a, vtkPolyData* b) {
      vtkNew<vtkIsometricMorph> morph;
      morph->SetMethodToLinear(); // the linear blend's bones deviate, so the values are telling
      morph->SetInputData(0, a);
      morph->SetTargetData(b);
      morph->UpdateTimeStep(0.5);
      vtkNew<vtkPolyData> out;
      out->DeepCopy(morph->GetOutput());
      return vtkSmartPointer<vtkPolyData>(out.Get());
    };
    auto plain = deviations(s0, s1), marked = deviations(marked0, marked1);
    vtkDataArray* a = plain->GetCellData()->GetArray("EdgeLengthDeviation");
    vtkDataArray* b = marked->GetCellData()->GetArray("EdgeLengthDeviation");
    test::Check(a && b && b->GetNumberOfTuples() == marked->GetNumberOfCells() && b->GetNumberOfTuples() == 31,
      "vertex cells and bones: one deviation per cell");
    bool same = a && b && b->GetTuple1(0) == 0.0 && b->GetTuple1(1) == 0.0;
    for (vtkIdType c = 0; same && c < 29; ++c)
    {
      same = a->GetTuple1(c) == b->GetTuple1(c + 2);
    }
    test::Check(same, "vertex cells and bones: 0 for the vertex cells, each bone's deviation on its own line");
  }
  return test::Finish("TestSkeletonMorph");
}
