// SPDX-License-Identifier: BSD-3-Clause
// vtkIsometricMorph keeps each pose in its own place and carries the poses'
// arrays: with the target moved far away (a large rotation and translation)
// S(0) is the source and S(1) the moved target; a rigidly moved copy morphs
// as a pure rigid motion; with InterpolateRigidMotion off the morph ends on
// the target aligned onto the source; linear point and cell fields are
// interpolated exactly, and arrays that cannot be are copied from the
// source with one warning naming them; a multiblock of a mesh, a skeleton
// and a point cloud morphs the first two and blends the third, with one
// warning.
#include "MorphTestUtilities.h"
#include "vtkIsometricMorph.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCompositeDataSet.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkLandmarkTransform.h"
#include "vtkMatrix4x4.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPointData.h"
#include "vtkPoints.h"

#include <array>
#include <vector>

namespace
{
vtkSmartPointer<vtkPolyData> Frame(vtkIsometricMorph* morph, double t)
{
  morph->UpdateTimeStep(t);
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(morph->GetOutput());
  return copy;
}

// The largest relative change of an edge length between two poses of one mesh.
double MaxEdgeChange(vtkPolyData* a, vtkPolyData* b)
{
  double worst = 0.0;
  const vtkIdType* ids;
  vtkIdType n;
  vtkCellArray* polys = a->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
  {
    for (vtkIdType k = 0; k < n; ++k)
    {
      double p[3], q[3], r[3], s[3];
      a->GetPoint(ids[k], p);
      a->GetPoint(ids[(k + 1) % n], q);
      b->GetPoint(ids[k], r);
      b->GetPoint(ids[(k + 1) % n], s);
      const double la = std::sqrt(vtkMath::Distance2BetweenPoints(p, q));
      const double lb = std::sqrt(vtkMath::Distance2BetweenPoints(r, s));
      worst = std::max(worst, std::abs(la - lb) / la);
    }
  }
  return worst;
}

template <typename Array>
vtkSmartPointer<Array> Field(const char* name, vtkIdType n, int components, double offset, double slope)
{
  auto a = vtkSmartPointer<Array>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n * components; ++i)
  {
    a->SetValue(i, static_cast<typename Array::ValueType>(offset + slope * static_cast<double>(i % 1000)));
  }
  return a;
}
}

int main()
{
  vtkSmartPointer<vtkPolyData> source = ReadPose("horse-gallop-0001.ply");
  vtkSmartPointer<vtkPolyData> target = ReadPose("horse-gallop-0020.ply");
  const double diagonal = source->GetLength();

  // The target far away: the Transform, and a larger one about a skew axis.
  const std::vector<std::pair<std::string, vtkSmartPointer<vtkPolyData>>> placed = {
    { "translated and turned 60 degrees about z", RigidlyMoved(target, { 1.0, 0.3, 0.0 }, 60.0, { 0, 0, 1 }) },
    { "turned 170 degrees about a skew axis", RigidlyMoved(target, { 5.0, -3.0, 2.0 }, 170.0, { 1, 1, 0.3 }) },
  };
  for (const auto& [name, moved] : placed)
  {
    vtkNew<vtkIsometricMorph> morph;
    morph->SetInputData(0, source);
    morph->SetTargetData(moved);
    test::CheckAtMost(MaxPointDistance(Frame(morph, 0.0), source) / diagonal, 1e-9, name + ": S(0) is the source");
    test::CheckAtMost(MaxPointDistance(Frame(morph, 1.0), moved) / diagonal, 1e-9,
      name + ": S(1) is the target in its own place");
    // Mid-morph the pose lies between the two places, not at either.
    vtkSmartPointer<vtkPolyData> half = Frame(morph, 0.5);
    test::Check(MaxPointDistance(half, source) > 0.1 * diagonal && MaxPointDistance(half, moved) > 0.1 * diagonal,
      name + ": S(0.5) has left the source's place and not reached the target's");
    // Today's behaviour on request: the morph stays in the source's place.
    morph->InterpolateRigidMotionOff();
    test::Check(MaxPointDistance(Frame(morph, 1.0), moved) > 0.1 * diagonal,
      name + ": with InterpolateRigidMotion off, S(1) is the target aligned onto the source");
    test::CheckAtMost(MaxPointDistance(Frame(morph, 0.0), source) / diagonal, 1e-12,
      name + ": with InterpolateRigidMotion off, S(0) is the source");
  }

  // A rigidly moved copy morphs as a pure rigid motion (in double
  // precision: float points would round the copy off its rigid motion).
  vtkSmartPointer<vtkPolyData> exact = DeepCopyOf(source);
  {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->DeepCopy(source->GetPoints());
    exact->SetPoints(points);
  }
  vtkSmartPointer<vtkPolyData> copy = RigidlyMoved(exact, { 2.0, -1.0, 0.5 }, 135.0, { 0.2, 1, 0.4 });
  {
    vtkNew<vtkIsometricMorph> morph;
    morph->SetInputData(0, exact);
    morph->SetTargetData(copy);
    for (double t : { 0.25, 0.5, 0.75 })
    {
      vtkSmartPointer<vtkPolyData> frame = Frame(morph, t);
      test::CheckAtMost(MaxEdgeChange(exact, frame), 1e-9,
        "a rigidly moved copy keeps every edge length at t = " + test::Num(t));
      test::Check(MaxPointDistance(frame, source) > 0.1 * diagonal, "and moves at t = " + test::Num(t));
    }
    // The path itself: the centroid moves linearly, and the pose turns by
    // t times the motion's angle about one fixed axis (quaternion SLERP).
    auto centroid = [](vtkPolyData* pd) {
      double c[3] = { 0, 0, 0 };
      for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
      {
        double p[3];
        pd->GetPoint(i, p);
        for (int k = 0; k < 3; ++k)
        {
          c[k] += p[k] / pd->GetNumberOfPoints();
        }
      }
      return std::array<double, 3>{ c[0], c[1], c[2] };
    };
    auto turn = [&](vtkPolyData* pd, double axis[3]) {
      vtkNew<vtkLandmarkTransform> fit;
      fit->SetModeToRigidBody();
      fit->SetSourceLandmarks(exact->GetPoints());
      fit->SetTargetLandmarks(pd->GetPoints());
      fit->Update();
      double m[3][3];
      for (int i = 0; i < 3; ++i)
      {
        for (int j = 0; j < 3; ++j)
        {
          m[i][j] = fit->GetMatrix()->GetElement(i, j);
        }
      }
      double w[4];
      vtkMath::Matrix3x3ToQuaternion(m, w);
      const double angle = 2.0 * std::acos(std::min(1.0, std::abs(w[0])));
      const double sign = w[0] < 0 ? -1.0 : 1.0;
      const double n = std::sqrt(w[1] * w[1] + w[2] * w[2] + w[3] * w[3]);
      for (int k = 0; k < 3; ++k)
      {
        axis[k] = n > 0 ? sign * w[k + 1] / n : 0.0;
      }
      return angle;
    };
    const std::array<double, 3> c0 = centroid(exact), c1 = centroid(copy);
    double axis1[3];
    const double full = turn(copy, axis1);
    for (double t : { 0.2, 0.5, 0.9 })
    {
      vtkSmartPointer<vtkPolyData> frame = Frame(morph, t);
      const std::array<double, 3> c = centroid(frame);
      double off = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        off = std::max(off, std::abs(c[k] - ((1 - t) * c0[k] + t * c1[k])));
      }
      test::CheckAtMost(off / diagonal, 1e-9, "the centroid moves linearly, at t = " + test::Num(t));
      double axis[3];
      const double angle = turn(frame, axis);
      test::CheckAtMost(std::abs(angle - t * full), 1e-9, "the pose has turned by t times the angle at t = " + test::Num(t));
      test::CheckAtMost(std::abs(vtkMath::Dot(axis, axis1) - 1.0), 1e-9, "about the motion's own axis at t = " + test::Num(t));
    }
    test::CheckAtMost(std::abs(full - vtkMath::RadiansFromDegrees(135.0)), 1e-9, "the copy is turned by 135 degrees");

    // Extrapolated, the copy keeps moving rigidly along the same motion.
    morph->ExtrapolateOn();
    vtkSmartPointer<vtkPolyData> past = Frame(morph, 1.5);
    test::CheckAtMost(MaxEdgeChange(exact, past), 1e-9, "extrapolated to t = 1.5, still rigid");
    test::Check(MaxPointDistance(past, copy) > 0.1 * diagonal, "extrapolated to t = 1.5, past the target");
    morph->ExtrapolateOff();
    test::CheckAtMost(MaxPointDistance(Frame(morph, 1.5), copy) / diagonal, 1e-9,
      "without Extrapolate, t = 1.5 holds the target");
  }

  // Arrays: linear fields interpolate exactly; the rest come from the source.
  vtkSmartPointer<vtkPolyData> a = DeepCopyOf(source);
  vtkSmartPointer<vtkPolyData> b = DeepCopyOf(target);
  const vtkIdType np = a->GetNumberOfPoints(), nc = a->GetNumberOfCells();
  a->GetPointData()->AddArray(Field<vtkDoubleArray>("Temperature", np, 1, 0.0, 2.0));
  b->GetPointData()->AddArray(Field<vtkDoubleArray>("Temperature", np, 1, 5.0, 1.0));
  a->GetPointData()->SetVectors(Field<vtkFloatArray>("Velocity", np, 3, 1.0, 0.5));
  b->GetPointData()->SetVectors(Field<vtkFloatArray>("Velocity", np, 3, -3.0, 0.25));
  a->GetCellData()->AddArray(Field<vtkFloatArray>("Pressure", nc, 1, 1.0, 4.0));
  b->GetCellData()->AddArray(Field<vtkFloatArray>("Pressure", nc, 1, 9.0, -4.0));
  a->GetPointData()->AddArray(Field<vtkIntArray>("Region", np, 1, 0.0, 1.0));
  b->GetPointData()->AddArray(Field<vtkIntArray>("Region", np, 1, 3.0, 1.0));
  a->GetPointData()->AddArray(Field<vtkIntArray>("Label", np, 1, 7.0, 0.0));
  b->GetPointData()->AddArray(Field<vtkIntArray>("Label", np, 1, 7.0, 0.0));
  a->GetCellData()->AddArray(Field<vtkDoubleArray>("Stress", nc, 3, 0.0, 1.0));
  b->GetCellData()->AddArray(Field<vtkDoubleArray>("Stress", nc, 1, 0.0, 1.0));
  a->GetPointData()->AddArray(Field<vtkDoubleArray>("OnlyInSource", np, 1, 0.0, 1.0));
  const vtkSmartPointer<vtkPolyData> aBefore = DeepCopyOf(a), bBefore = DeepCopyOf(b);
  {
    vtkNew<vtkIsometricMorph> morph;
    vtkNew<ErrorCapture> warnings;
    morph->AddObserver(vtkCommand::WarningEvent, warnings);
    morph->SetInputData(0, a);
    morph->SetTargetData(b);
    for (double t : { 0.25, 0.5, 0.75 })
    {
      vtkSmartPointer<vtkPolyData> frame = Frame(morph, t);
      auto expect = [&](vtkDataArray* out, vtkDataArray* from, vtkDataArray* to, double tolerance,
                      const std::string& what) {
        test::Check(out != nullptr, what + " is in the output");
        if (!out)
        {
          return;
        }
        double worst = 0.0;
        for (vtkIdType i = 0; i < out->GetNumberOfValues(); ++i)
        {
          const int c = out->GetNumberOfComponents();
          const double want = (1 - t) * from->GetComponent(i / c, i % c) + t * to->GetComponent(i / c, i % c);
          worst = std::max(worst, std::abs(out->GetComponent(i / c, i % c) - want));
        }
        test::CheckAtMost(worst, tolerance, what + " interpolated at t = " + test::Num(t));
      };
      expect(frame->GetPointData()->GetArray("Temperature"), a->GetPointData()->GetArray("Temperature"),
        b->GetPointData()->GetArray("Temperature"), 1e-12, "point array Temperature (double)");
      expect(frame->GetPointData()->GetArray("Velocity"), a->GetPointData()->GetArray("Velocity"),
        b->GetPointData()->GetArray("Velocity"), 1e-3, "point vectors Velocity (float)");
      expect(frame->GetCellData()->GetArray("Pressure"), a->GetCellData()->GetArray("Pressure"),
        b->GetCellData()->GetArray("Pressure"), 1e-3, "cell array Pressure (float)");
      test::Check(frame->GetPointData()->GetVectors() &&
          !std::strcmp(frame->GetPointData()->GetVectors()->GetName(), "Velocity"),
        "the interpolated Velocity stays the active vectors");
      for (const char* name : { "Region", "Label", "OnlyInSource" })
      {
        expect(frame->GetPointData()->GetArray(name), a->GetPointData()->GetArray(name),
          a->GetPointData()->GetArray(name), 0.0, std::string("point array ") + name + ", from the source,");
      }
      expect(frame->GetCellData()->GetArray("Stress"), a->GetCellData()->GetArray("Stress"),
        a->GetCellData()->GetArray("Stress"), 0.0, "cell array Stress (3 against 1 components), from the source,");
    }
    test::Check(warnings->Count == 1, "one warning over three frames, got " + std::to_string(warnings->Count));
    for (const char* name : { "'Region'", "'Stress'", "'OnlyInSource'" })
    {
      test::Check(warnings->Message.find(name) != std::string::npos,
        std::string("the warning names ") + name + ": " + warnings->Message);
    }
    test::Check(warnings->Message.find("'Label'") == std::string::npos,
      "an integer array equal in both poses is copied without a warning: " + warnings->Message);
  }
  test::Check(SamePointsBitwise(a, aBefore) && SamePointsBitwise(b, bBefore) &&
      a->GetPointData()->GetNumberOfArrays() == aBefore->GetPointData()->GetNumberOfArrays(),
    "the inputs are untouched");
  // Multiblock: a mesh, a skeleton and a point cloud in each pose.
  {
    vtkSmartPointer<vtkPolyData> walk0 = ReadSkeleton("skeleton-walk-0000.vtp");
    vtkSmartPointer<vtkPolyData> walk1 = ReadSkeleton("skeleton-walk-0240.vtp");
    vtkNew<vtkMultiBlockDataSet> from, to;
    from->SetBlock(0, source);
    from->SetBlock(1, walk0);
    from->SetBlock(2, PointCloudOf(source));
    from->GetMetaData(2u)->Set(vtkCompositeDataSet::NAME(), "markers");
    to->SetBlock(0, target);
    to->SetBlock(1, walk1);
    to->SetBlock(2, PointCloudOf(target));
    vtkNew<vtkIsometricMorph> blocks;
    vtkNew<ErrorCapture> warnings;
    blocks->AddObserver(vtkCommand::WarningEvent, warnings);
    blocks->SetInputData(0, from);
    blocks->SetTargetData(to);
    for (double t : { 0.25, 0.5, 0.75 })
    {
      blocks->UpdateTimeStep(t);
      auto* out = vtkMultiBlockDataSet::SafeDownCast(blocks->GetOutputDataObject(0));
      test::Check(out && out->GetNumberOfBlocks() == 3, "a multiblock in, a multiblock of 3 blocks out");
      if (!out || out->GetNumberOfBlocks() != 3)
      {
        break;
      }
      vtkNew<vtkIsometricMorph> single;
      single->SetInputData(0, source);
      single->SetTargetData(target);
      test::Check(SamePointsBitwise(vtkPolyData::SafeDownCast(out->GetBlock(0)), Frame(single, t)),
        "the mesh block is the morph of the meshes at t = " + test::Num(t));
      single->SetInputData(0, walk0);
      single->SetTargetData(walk1);
      test::Check(SamePointsBitwise(vtkPolyData::SafeDownCast(out->GetBlock(1)), Frame(single, t)),
        "the skeleton block is the skeleton morph at t = " + test::Num(t));
      const double worst =
        MaxDistanceFromBlend(vtkPolyData::SafeDownCast(out->GetBlock(2)), source, target, t);
      test::CheckAtMost(worst, 1e-6, "the point cloud is blended linearly at t = " + test::Num(t));
    }
    test::Check(warnings->Count == 1 && warnings->Message.find("'markers'") != std::string::npos,
      "one warning over three frames, naming the point cloud: " + std::to_string(warnings->Count) + " " +
        warnings->Message);
  }
  // A partitioned dataset collection: one partition, the horse.
  {
    auto collect = [](vtkPolyData* pose) {
      vtkNew<vtkPartitionedDataSet> parts;
      parts->SetPartition(0, pose);
      auto c = vtkSmartPointer<vtkPartitionedDataSetCollection>::New();
      c->SetPartitionedDataSet(0, parts);
      return c;
    };
    vtkNew<vtkIsometricMorph> collection;
    collection->SetInputData(0, collect(source));
    collection->SetTargetData(collect(target));
    collection->UpdateTimeStep(0.5);
    auto* out = vtkPartitionedDataSetCollection::SafeDownCast(collection->GetOutputDataObject(0));
    vtkNew<vtkIsometricMorph> single;
    single->SetInputData(0, source);
    single->SetTargetData(target);
    test::Check(out && out->GetPartitionedDataSet(0) &&
        SamePointsBitwise(vtkPolyData::SafeDownCast(out->GetPartition(0, 0)), Frame(single, 0.5)),
      "a partitioned dataset collection: its partition is the morph of the meshes");
  }
  return test::Finish("TestPosesInPlace");
}
