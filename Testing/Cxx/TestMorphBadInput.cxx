// SPDX-License-Identifier: BSD-3-Clause
// Bad input never crashes and never corrupts: each case gives an error that
// names the problem, an empty output, and leaves the inputs untouched.
#include "MorphTestUtilities.h"
#include "vtkIsometricMorph.h"

#include "vtkCellArray.h"
#include "vtkIdList.h"
#include "vtkPoints.h"

#include <cmath>
#include <cstring>

namespace
{
vtkSmartPointer<vtkPolyData> Copy(vtkPolyData* pd)
{
  return DeepCopyOf(pd);
}

bool SamePoints(vtkPolyData* a, vtkPolyData* b)
{
  return SamePointsBitwise(a, b) && a->GetNumberOfCells() == b->GetNumberOfCells();
}

// Runs the morph on (source, target) and checks the error text and the empty output.
void ExpectError(const char* name, vtkPolyData* source, vtkPolyData* target, const std::string& expected)
{
  auto sourceBefore = Copy(source);
  auto targetBefore = target ? Copy(target) : nullptr;
  vtkNew<vtkIsometricMorph> morph;
  vtkNew<ErrorCapture> errors;
  morph->AddObserver(vtkCommand::ErrorEvent, errors);
  morph->SetInputData(0, source);
  if (target)
  {
    morph->SetTargetData(target);
  }
  morph->Update();
  std::cout << name << ": " << errors.Get()->Message << "\n";
  test::Check(errors.Get()->Message.find(expected) != std::string::npos,
    std::string(name) + ": expected an error containing '" + expected + "', got '" +
      errors.Get()->Message + "'");
  test::Check(morph->GetOutput()->GetNumberOfPoints() == 0 && morph->GetOutput()->GetNumberOfCells() == 0,
    std::string(name) + ": expected an empty output");
  test::Check(SamePoints(source, sourceBefore), std::string(name) + ": source untouched");
  test::Check(!target || SamePoints(target, targetBefore), std::string(name) + ": target untouched");
}
}

int main()
{
  auto horse0 = ReadPose("horse-gallop-0001.ply");
  auto horse1 = ReadPose("horse-gallop-0020.ply");
  auto hand = ReadPose("hand-0.ply");

  ExpectError("different point counts", horse0, hand, "8431 points but Target (port 1, target pose) has 1515");

  // Same points, one triangle's order changed.
  auto shuffled = Copy(horse1);
  vtkNew<vtkIdList> ids;
  shuffled->GetCellPoints(17, ids);
  const vtkIdType swapped[3] = { ids->GetId(1), ids->GetId(0), ids->GetId(2) };
  shuffled->GetPolys()->ReplaceCellAtId(17, 3, swapped);
  ExpectError("different triangles", horse0, shuffled, "triangle 17 differs");

  ExpectError("missing target", horse0, nullptr, "Target (port 1, target pose) is missing");

  // A quad among the triangles.
  auto quad = Copy(horse0);
  vtkNew<vtkCellArray> polys;
  polys->DeepCopy(quad->GetPolys());
  const vtkIdType q[4] = { 0, 1, 2, 3 };
  polys->InsertNextCell(4, q);
  quad->SetPolys(polys);
  auto quad1 = Copy(horse1);
  quad1->SetPolys(polys);
  ExpectError("non-triangle cell", quad, quad1, "cell 16843 has 4 points");

  // A non-finite coordinate.
  auto nan = Copy(horse1);
  nan->GetPoints()->SetPoint(42, std::nan(""), 0.0, 0.0);
  ExpectError("non-finite point", horse0, nan, "target pose point 42 has a non-finite coordinate");

  // An infinite coordinate in the source.
  auto inf = Copy(horse0);
  inf->GetPoints()->SetPoint(7, 0.0, INFINITY, 0.0);
  ExpectError("infinite point", inf, horse1, "source pose point 7 has a non-finite coordinate");

  // Empty inputs.
  vtkNew<vtkPolyData> empty;
  ExpectError("empty source", empty, horse1, "Input (port 0, source pose) is empty (0 points, 0 cells)");
  ExpectError("empty target", horse0, empty, "Target (port 1, target pose) is empty (0 points, 0 cells)");

  // A requested time that is not finite.
  {
    vtkNew<vtkIsometricMorph> morph;
    vtkNew<ErrorCapture> errors;
    morph->AddObserver(vtkCommand::ErrorEvent, errors);
    morph->SetInputData(0, horse0);
    morph->SetTargetData(horse1);
    morph->UpdateTimeStep(std::nan(""));
    test::Check(errors->Message.find("the requested time nan is not finite") != std::string::npos,
      "non-finite time: expected an error naming it, got '" + errors->Message + "'");
    test::Check(morph->GetOutput()->GetNumberOfPoints() == 0, "non-finite time: empty output");
  }

  // After errors, good input works again with the same filter object.
  vtkNew<vtkIsometricMorph> morph;
  morph->SetInputData(0, horse0);
  morph->SetTargetData(hand);
  vtkNew<ErrorCapture> errors;
  morph->AddObserver(vtkCommand::ErrorEvent, errors);
  morph->Update();
  morph->SetTargetData(horse1);
  morph->Update();
  test::Check(morph->GetOutput()->GetNumberOfPoints() == 8431, "the filter recovers once the input is fixed");
  return test::Finish("TestMorphBadInput");
}
