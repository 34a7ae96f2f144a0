// SPDX-License-Identifier: BSD-3-Clause
// Valid but hard inputs get well-defined results (documented in
// vtkIsometricMorph.h): a real non-manifold mesh with duplicate faces (the
// camel), several components, degenerate triangles and duplicate points,
// duplicate triangles, identical poses, a mirrored target (normals turning by
// nearly 180 degrees), extrapolation; the inputs are never modified and the
// same inputs give bit-identical output.
#include "MorphTestUtilities.h"
#include "vtkIsometricMorph.h"

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkMath.h"
#include "vtkPoints.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"

#include <cmath>
#include <cstring>
#include <vector>

namespace
{
vtkSmartPointer<vtkPolyData> Copy(vtkPolyData* pd)
{
  return DeepCopyOf(pd);
}

vtkSmartPointer<vtkPolyData> Morph(vtkPolyData* a, vtkPolyData* b, double t)
{
  vtkNew<vtkIsometricMorph> morph;
  morph->SetInputData(0, a);
  morph->SetTargetData(b);
  morph->UpdateTimeStep(t);
  return Copy(morph->GetOutput());
}

// A copy of a triangle mesh with a copy of point 0 and a zero-area triangle
// on it (point 0, the second point of triangle 0, the copy) as cell `at`.
vtkSmartPointer<vtkPolyData> WithDegenerateTriangle(vtkPolyData* mesh, vtkIdType at)
{
  auto pd = Copy(mesh);
  double p[3];
  pd->GetPoint(0, p);
  const vtkIdType dup = pd->GetPoints()->InsertNextPoint(p);
  vtkNew<vtkIdList> ids;
  pd->GetCellPoints(0, ids);
  const vtkIdType degenerate[3] = { 0, ids->GetId(1), dup };
  vtkNew<vtkCellArray> polys;
  for (vtkIdType c = 0; c <= mesh->GetNumberOfCells(); ++c)
  {
    if (c == at)
    {
      polys->InsertNextCell(3, degenerate);
    }
    if (c < mesh->GetNumberOfCells())
    {
      mesh->GetCellPoints(c, ids);
      polys->InsertNextCell(ids);
    }
  }
  pd->SetPolys(polys);
  return pd;
}

bool Finite(vtkPolyData* pd)
{
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
  {
    double p[3];
    pd->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      return false;
    }
  }
  return pd->GetNumberOfPoints() > 0;
}

// Relative RMS error of the edges of cells [first, last) of `x` against the
// linear blend of the lengths in `a` and `b` at t (cell edges counted once
// per cell, which weighs interior edges twice, the same way for every mesh).
double RmsError(vtkPolyData* x, vtkPolyData* a, vtkPolyData* b, double t, vtkIdType first = 0,
  vtkIdType last = -1)
{
  last = last < 0 ? x->GetNumberOfCells() : last;
  double num = 0.0, den = 0.0;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = first; c < last; ++c)
  {
    x->GetCellPoints(c, ids);
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType i = ids->GetId(k), j = ids->GetId((k + 1) % 3);
      double p[3], q[3];
      auto len = [&](vtkPolyData* pd) {
        pd->GetPoint(i, p);
        pd->GetPoint(j, q);
        return std::sqrt(vtkMath::Distance2BetweenPoints(p, q));
      };
      const double target = (1.0 - t) * len(a) + t * len(b);
      const double l = len(x);
      num += (l - target) * (l - target);
      den += target * target;
    }
  }
  return std::sqrt(num / den);
}

bool SameBits(vtkPolyData* a, vtkPolyData* b)
{
  return SamePointsBitwise(a, b);
}

vtkSmartPointer<vtkPolyData> Moved(vtkPolyData* pd, double dx)
{
  vtkNew<vtkTransform> shift;
  shift->Translate(dx, 0.0, 0.0);
  vtkNew<vtkTransformPolyDataFilter> f;
  f->SetInputData(pd);
  f->SetTransform(shift);
  f->Update();
  return Copy(f->GetOutput());
}
}

int main()
{
  auto horse0 = ReadPose("horse-gallop-0001.ply"), horse1 = ReadPose("horse-gallop-0020.ply");
  auto hand0 = ReadPose("hand-0.ply"), hand1 = ReadPose("hand-20.ply");
  auto camel0 = ReadPose("camel-01.ply"), camel1 = ReadPose("camel-02.ply");

  // The camel: 26 non-manifold edges, 14 duplicate faces, 5 boundary edges. It
  // morphs, no worse than the horse. The error is measured against S(1),
  // the target in its own place: edge lengths do not see where it is.
  auto camelEnd = Morph(camel0, camel1, 1.0);
  auto camelMid = Morph(camel0, camel1, 0.5);
  auto horseEnd = Morph(horse0, horse1, 1.0);
  auto horseMid = Morph(horse0, horse1, 0.5);
  const double camelRms = RmsError(camelMid, camel0, camelEnd, 0.5);
  const double horseRms = RmsError(horseMid, horse0, horseEnd, 0.5);
  std::cout << "camel RMS edge error " << camelRms << ", horse " << horseRms << "\n";
  test::Check(Finite(camelMid), "camel: finite points");
  test::Check(camelRms <= horseRms, "camel morphs no worse than the horse");

  // Several components: the hand and, beside it, the horse, in one input.
  const double handRms = RmsError(Morph(hand0, hand1, 0.5), hand0, Morph(hand0, hand1, 1.0), 0.5);
  vtkNew<vtkAppendPolyData> both0, both1;
  both0->AddInputData(hand0);
  both0->AddInputData(Moved(horse0, 5.0));
  both1->AddInputData(hand1);
  both1->AddInputData(Moved(horse1, 5.0));
  both0->Update();
  both1->Update();
  auto bothMid = Morph(both0->GetOutput(), both1->GetOutput(), 0.5);
  auto bothEnd = Morph(both0->GetOutput(), both1->GetOutput(), 1.0);
  test::Check(Finite(bothMid), "two components: finite points");
  const vtkIdType handCells = hand0->GetNumberOfCells();
  const double handPart = RmsError(bothMid, both0->GetOutput(), bothEnd, 0.5, 0, handCells);
  const double horsePart = RmsError(bothMid, both0->GetOutput(), bothEnd, 0.5, handCells);
  std::cout << "components: hand " << handPart << " (alone " << handRms << "), horse " << horsePart
            << " (alone " << horseRms << ")\n";
  test::Check(handPart <= 1.5 * handRms + 1e-12 && horsePart <= 1.5 * horseRms + 1e-12,
    "each component within the error bound of the clean mesh");

  // A non-manifold vertex: a second copy of the hand that shares only its
  // point 0 with the first (a bow-tie through that point).
  auto bowtie0 = vtkSmartPointer<vtkPolyData>::New(), bowtie1 = vtkSmartPointer<vtkPolyData>::New();
  for (auto [out, in] : { std::make_pair(bowtie0.Get(), hand0.Get()), std::make_pair(bowtie1.Get(), hand1.Get()) })
  {
    const vtkIdType n = in->GetNumberOfPoints();
    vtkNew<vtkPoints> points;
    points->DeepCopy(in->GetPoints());
    for (vtkIdType i = 0; i < n; ++i)
    {
      points->InsertNextPoint(in->GetPoint(i));
    }
    vtkNew<vtkCellArray> polys;
    vtkNew<vtkIdList> ids;
    for (int copy = 0; copy < 2; ++copy)
    {
      for (vtkIdType c = 0; c < in->GetNumberOfCells(); ++c)
      {
        in->GetCellPoints(c, ids);
        vtkIdType tri[3];
        for (int k = 0; k < 3; ++k)
        {
          const vtkIdType v = ids->GetId(k);
          tri[k] = copy == 0 || v == 0 ? v : v + n;
        }
        polys->InsertNextCell(3, tri);
      }
    }
    out->SetPoints(points);
    out->SetPolys(polys);
  }
  auto bowtieMid = Morph(bowtie0, bowtie1, 0.5);
  const double bowtieRms = RmsError(bowtieMid, bowtie0, Morph(bowtie0, bowtie1, 1.0), 0.5);
  std::cout << "non-manifold vertex: " << bowtieRms << " (clean " << handRms << ")\n";
  test::Check(Finite(bowtieMid), "non-manifold vertex: finite points");
  test::Check(bowtieRms <= 1.5 * handRms, "non-manifold vertex: clean error bound");

  // Degenerate triangles and duplicate points: a copy of point 0 and a
  // zero-area triangle on it, and a duplicate of triangle 5.
  auto dirty0 = WithDegenerateTriangle(hand0, hand0->GetNumberOfCells());
  auto dirty1 = WithDegenerateTriangle(hand1, hand1->GetNumberOfCells());
  for (vtkPolyData* pd : { dirty0.Get(), dirty1.Get() })
  {
    vtkNew<vtkIdList> ids;
    pd->GetCellPoints(5, ids);
    pd->GetPolys()->InsertNextCell(ids);
  }
  auto dirtyMid = Morph(dirty0, dirty1, 0.5);
  const double dirtyRms =
    RmsError(dirtyMid, dirty0, Morph(dirty0, dirty1, 1.0), 0.5, 0, handCells);
  std::cout << "degenerate + duplicate: " << dirtyRms << " (clean " << handRms << ")\n";
  test::Check(Finite(dirtyMid), "degenerate triangle, duplicate point and triangle: finite points");
  test::Check(dirtyRms <= 1.5 * handRms, "degenerate triangle, duplicate point and triangle: clean error bound");

  // A degenerate triangle in the middle of the cell list: every triangle's
  // deviation stays in its own slot. The linear blend without alignment puts
  // every point where it would be without the degenerate triangle, so the
  // others' values match the clean mesh's bit for bit; the degenerate one
  // is measured against the blend of its own edge lengths.
  {
    const vtkIdType at = 5;
    auto middle0 = WithDegenerateTriangle(hand0, at), middle1 = WithDegenerateTriangle(hand1, at);
    auto deviations = [](vtkPolyData* a, vtkPolyData* b) {
      vtkNew<vtkIsometricMorph> morph;
      morph->SetMethodToLinear();
      morph->SetAlignment(false);
      morph->SetInputData(0, a);
      morph->SetTargetData(b);
      morph->UpdateTimeStep(0.5);
      return Copy(morph->GetOutput());
    };
    auto clean = deviations(hand0, hand1), dirty = deviations(middle0, middle1);
    vtkDataArray* d0 = clean->GetCellData()->GetArray("EdgeLengthDeviation");
    vtkDataArray* d1 = dirty->GetCellData()->GetArray("EdgeLengthDeviation");
    bool inPlace = d0 && d1 && d1->GetNumberOfTuples() == d0->GetNumberOfTuples() + 1;
    for (vtkIdType c = 0; inPlace && c < d0->GetNumberOfTuples(); ++c)
    {
      inPlace = d1->GetTuple1(c < at ? c : c + 1) == d0->GetTuple1(c);
    }
    test::Check(inPlace, "degenerate triangle in the middle: every other triangle's deviation in its own slot");
    // Its own deviation: its edges at t = 0.5 against the blend of their lengths.
    double own = 0.0;
    if (d1)
    {
      vtkNew<vtkIdList> ids;
      dirty->GetCellPoints(at, ids);
      for (int k = 0; k < 3; ++k)
      {
        const vtkIdType i = ids->GetId(k), j = ids->GetId((k + 1) % 3);
        double p[3], q[3], a[3], b[3], x[3], y[3];
        middle0->GetPoint(i, p);
        middle0->GetPoint(j, q);
        middle1->GetPoint(i, a);
        middle1->GetPoint(j, b);
        dirty->GetPoint(i, x);
        dirty->GetPoint(j, y);
        const double target = 0.5 * std::sqrt(vtkMath::Distance2BetweenPoints(p, q)) +
          0.5 * std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
        const double dev = std::abs(std::sqrt(vtkMath::Distance2BetweenPoints(x, y)) - target);
        own = std::max(own, target > 0.0 ? dev / target : dev);
      }
      test::Check(std::abs(d1->GetTuple1(at) - own) <= 1e-12 * (1.0 + own),
        "degenerate triangle in the middle: its own deviation " + std::to_string(d1->GetTuple1(at)) +
          ", expected " + std::to_string(own));
    }
  }

  // Identical poses: the morph is constant.
  for (double t : { 0.3, 0.8 })
  {
    auto same = Morph(hand0, hand0, t);
    const double worst = MaxPointDistance(same, hand0);
    test::Check(worst < 1e-6 * hand0->GetLength(), "identical poses: constant morph at t = " + std::to_string(t));
  }

  // A mirrored target: alignment cannot reflect, so normals turn by nearly
  // 180 degrees. Finite, and still a mesh of the right size.
  vtkNew<vtkTransform> mirror;
  mirror->Scale(1.0, 1.0, -1.0);
  vtkNew<vtkTransformPolyDataFilter> mirrored;
  mirrored->SetInputData(hand1);
  mirrored->SetTransform(mirror);
  mirrored->Update();
  auto flipped = Morph(hand0, mirrored->GetOutput(), 0.5);
  test::Check(Finite(flipped) && flipped->GetNumberOfPoints() == hand0->GetNumberOfPoints(),
    "mirrored target: finite points");

  // Extrapolation is clamped: t = 1.7 holds S(1), t = -0.4 holds S(0).
  test::Check(SameBits(Morph(hand0, hand1, 1.7), Morph(hand0, hand1, 1.0)), "t = 1.7 gives S(1)");
  test::Check(SameBits(Morph(hand0, hand1, -0.4), Morph(hand0, hand1, 0.0)), "t = -0.4 gives S(0)");

  // The inputs are untouched, and the same inputs give bit-identical output.
  auto before0 = Copy(horse0), before1 = Copy(horse1);
  auto first = Morph(horse0, horse1, 0.35);
  auto second = Morph(horse0, horse1, 0.35);
  test::Check(SameBits(horse0, before0) && SameBits(horse1, before1), "inputs untouched");
  test::Check(SameBits(first, second), "bit-identical output for the same inputs");
  return test::Finish("TestHardCases");
}
