// SPDX-License-Identifier: BSD-3-Clause
// The VTK side of one morph: two vtkPolyData poses turned into the core's
// points and cells (checked to be one mesh, errors naming the poses), the
// core set up once for them, and any frame written back as polydata with
// the poses' arrays interpolated. Both filters morph through it: the
// two-input filter holds one, the temporal interpolator one per cached
// segment.
#ifndef imorph_PolyDataMorph_h
#define imorph_PolyDataMorph_h

#include "IsometricMorphCore.h"

#include "vtkDataArray.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <string>
#include <vector>

#include "vtkPolyData.h"

class vtkDataSetAttributes;

namespace imorph
{
/// How errors and warnings name the two poses, e.g. "Input (port 0, source pose)".
struct PoseNames
{
  std::string Source;
  std::string Target;
};

/// Where and how a frame is written.
struct FramePlacement
{
  /// Carry S(t) along the interpolated rigid motion between the poses (each
  /// pose in its own place) rather than leaving it in the source's place.
  bool InterpolateRigidMotion = true;
  /// vtkAlgorithm::SINGLE_PRECISION, DOUBLE_PRECISION or DEFAULT_PRECISION (the source's).
  int Precision = 2;
};

/// The arrays every frame carries (an input array of the same name is
/// replaced): per cell the largest relative deviation of its edge or bone
/// lengths from the interpolated ones, per point the reconstruction spread.
extern const char* const DeviationArrayName;
extern const char* const SpreadArrayName;

class PolyDataMorph
{
public:
  /// Sets the morph up for these poses unless it already is (the same
  /// objects, unmodified, the same options). Returns whether it set up.
  /// Throws InputError naming the pose and the offending point or cell.
  bool Prepare(vtkPolyData* source, vtkPolyData* target, const MorphOptions& options, const PoseNames& names,
    const ProgressCallback& progress);

  /// S(t) into `output`: the source's cells, point order and arrays, its
  /// floating-point arrays interpolated linearly toward the target's (at t
  /// clamped to [0, 1]), the deviation and spread arrays, and field data
  /// "MorphTime" and the method's statistics.
  void Write(double t, const FramePlacement& placement, vtkPolyData* output, const ProgressCallback& progress);

  /// The arrays Prepare found that cannot be interpolated and come from the
  /// source instead, as one sentence ("" when there are none).
  const std::string& ArrayWarning() const { return this->Warning; }

  bool IsReady() const { return this->Ready; }
  const IsometricMorphCore& Core() const { return this->Morph; }

private:
  /// One array of the source and its partner in the target (null: copied).
  struct ArrayPair
  {
    int Association; // vtkDataObject::FIELD_ASSOCIATION_POINTS or _CELLS
    std::string Name;
    vtkSmartPointer<vtkDataArray> From, To;
  };
  void PairArrays(vtkDataSetAttributes* from, vtkDataSetAttributes* to, int association, const PoseNames& names,
    std::vector<std::string>& unpaired);

  IsometricMorphCore Morph;
  bool Ready = false;
  MorphOptions Options;
  vtkPolyData* Source = nullptr; // identity only, never dereferenced
  vtkPolyData* Target = nullptr;
  vtkMTimeType SourceTime = 0, TargetTime = 0;
  vtkSmartPointer<vtkPolyData> SourceData; // kept for the cells and arrays
  std::vector<ArrayPair> Pairs;
  std::string Warning;
};

/// The cells of a pose and its partner, checked to be one mesh (as many
/// points, the same cells in the same order); InputError naming the poses.
MorphCells PoseCells(vtkPolyData* source, vtkPolyData* target, const PoseNames& names);

/// The points of a vtkPolyData as the core's matrix.
Points PosePoints(vtkPolyData* pose);

/// Appends a one-value double array to field data.
void AddFieldValue(vtkPolyData* data, const char* name, double value);
}

#endif
