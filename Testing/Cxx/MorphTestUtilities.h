// SPDX-License-Identifier: BSD-3-Clause
// Helpers for the VTK-level tests: an error observer that keeps the text of
// the last error, readers for the bundled poses, rigid motions, point
// clouds and the distance from a linear blend, and the shared assertions
// (TestChecks.h) as test::Check and test::Finish.
#ifndef MorphTestUtilities_h
#define MorphTestUtilities_h

#include "TestChecks.h"

#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"
#include "vtkXMLPolyDataReader.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <iostream>
#include <limits>
#include <string>

namespace test = imorph::test;

/// Keeps the message of the last ErrorEvent it observed.
class ErrorCapture : public vtkCommand
{
public:
  static ErrorCapture* New() { return new ErrorCapture; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    this->Message = data ? static_cast<const char*>(data) : "";
    ++this->Count;
  }
  std::string Message;
  int Count = 0;
};

/// A deep copy, to compare an input before and after.
inline vtkSmartPointer<vtkPolyData> DeepCopyOf(vtkPolyData* pd)
{
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(pd);
  return copy;
}

/// Same point count and bitwise-equal coordinates (so a NaN planted on
/// purpose compares equal to itself).
inline bool SamePointsBitwise(vtkPolyData* a, vtkPolyData* b)
{
  if (a->GetNumberOfPoints() != b->GetNumberOfPoints())
  {
    return false;
  }
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    if (std::memcmp(p, q, sizeof(p)) != 0)
    {
      return false;
    }
  }
  return true;
}

/// The largest distance between point i of a and point i of b.
inline double MaxPointDistance(vtkPolyData* a, vtkPolyData* b)
{
  double worst = 0.0;
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    worst = std::max(worst, std::sqrt(vtkMath::Distance2BetweenPoints(p, q)));
  }
  return worst;
}

/// A bundled skeleton pose (.vtp).
inline vtkSmartPointer<vtkPolyData> ReadSkeleton(const std::string& file)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName((std::string(ISOMETRICMORPH_DATA_DIR) + "/" + file).c_str());
  reader->Update();
  vtkSmartPointer<vtkPolyData> pose = reader->GetOutput();
  return pose;
}

/// The pose translated by `shift`, then turned by `angle` degrees about `axis`.
inline vtkSmartPointer<vtkPolyData> RigidlyMoved(vtkPolyData* pose, const std::array<double, 3>& shift,
  double angle, const std::array<double, 3>& axis)
{
  vtkNew<vtkTransform> motion;
  motion->Translate(shift.data());
  motion->RotateWXYZ(angle, axis.data());
  vtkNew<vtkTransformPolyDataFilter> move;
  move->SetTransform(motion);
  move->SetInputData(pose);
  move->Update();
  vtkSmartPointer<vtkPolyData> moved = move->GetOutput();
  return moved;
}

/// The pose's points as a point cloud: one vertex cell per point.
inline vtkSmartPointer<vtkPolyData> PointCloudOf(vtkPolyData* pose)
{
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(pose->GetPoints());
  vtkNew<vtkCellArray> verts;
  for (vtkIdType i = 0; i < pose->GetNumberOfPoints(); ++i)
  {
    verts->InsertNextCell(1, &i);
  }
  cloud->SetVerts(verts);
  return cloud;
}

/// The largest coordinate difference between `out` and the linear blend
/// (1 - t) a + t b, point by point; infinite when there is no `out`.
inline double MaxDistanceFromBlend(vtkPolyData* out, vtkPolyData* a, vtkPolyData* b, double t)
{
  if (!out)
  {
    return std::numeric_limits<double>::infinity();
  }
  double worst = 0.0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3], r[3];
    out->GetPoint(i, p);
    a->GetPoint(i, q);
    b->GetPoint(i, r);
    for (int c = 0; c < 3; ++c)
    {
      worst = std::max(worst, std::abs(p[c] - ((1 - t) * q[c] + t * r[c])));
    }
  }
  return worst;
}

inline vtkSmartPointer<vtkPolyData> ReadPose(const std::string& file)
{
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName((std::string(ISOMETRICMORPH_DATA_DIR) + "/" + file).c_str());
  reader->Update();
  vtkSmartPointer<vtkPolyData> pose = reader->GetOutput();
  return pose;
}

#endif
