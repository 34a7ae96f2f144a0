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

class vtkDataSet;
class vtkDataSetAttributes;
class vtkPointSet;

namespace imorph
{
/// How errors and warnings name the two poses, e.g. "Input (port 0, source pose)".
struct PoseNames
{
  std::string Source;
  std::string Target;
  /// How warnings about arrays name the poses, the same for every pair of a
  /// series so that one warning covers them all (empty: Source and Target).
  std::string SourceRole, TargetRole;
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
  /// Sets the morph up for these poses unless it already is: the same
  /// options, and poses whose points and cells are the same arrays,
  /// unmodified, or arrays of the same values (a pipeline that hands over a
  /// shallow copy or re-reads a file keeps the set-up). Returns whether it
  /// set up. Throws InputError naming the pose and the offending point or cell.
  bool Prepare(vtkPolyData* source, vtkPolyData* target, const MorphOptions& options, const PoseNames& names,
    const ProgressCallback& progress);

  /// S(t) into `output`: the source's cells, point order and arrays, its
  /// floating-point arrays interpolated linearly toward the target's (at t
  /// clamped to [0, 1]), the deviation and spread arrays, and field data
  /// "MorphTime" and the method's statistics. `source` and `target` are the
  /// poses Prepare was last given (or poses it found the same).
  void Write(double t, vtkPolyData* source, vtkPolyData* target, const FramePlacement& placement,
    vtkPolyData* output, const ProgressCallback& progress) const;
  /// A frame made elsewhere (a smooth frame through keyframes), already in
  /// place, written as Write writes its own.
  void WriteFrame(const MorphFrame& frame, double t, vtkPolyData* source, vtkPolyData* target, int precision,
    vtkPolyData* output) const;

  /// The arrays Prepare found that cannot be interpolated and come from the
  /// source instead, as one sentence ("" when there are none).
  const std::string& ArrayWarning() const { return this->Warning; }

  const IsometricMorphCore& Core() const { return this->Morph; }
  IsometricMorphCore& Core() { return this->Morph; }

  /// Unique among all setups of all morphs: says whether this is still the
  /// set-up something computed from.
  long long SetupSerial() const { return this->Serial; }

private:
  /// An array the morph was set up from, and its modification time then.
  struct Stamp
  {
    vtkSmartPointer<vtkDataArray> Array;
    vtkMTimeType Time = 0;
  };
  static std::vector<Stamp> StampsOf(vtkPolyData* pose);
  static bool Matches(const std::vector<Stamp>& stamps, vtkPolyData* pose);

  // The morph is logically const once set up; a frame reuses its storage.
  mutable IsometricMorphCore Morph;
  bool Ready = false;
  long long Serial = 0;
  MorphOptions Options;
  std::vector<Stamp> SourceStamps, TargetStamps;
  std::string Warning;
};

/// The cells of a pose and its partner, checked to be one mesh (as many
/// points, the same cells in the same order); InputError naming the poses.
MorphCells PoseCells(vtkPolyData* source, vtkPolyData* target, const PoseNames& names);

/// The points of a vtkPolyData as the core's matrix.
Points PosePoints(vtkPolyData* pose);

/// Every float or double point and cell array of `source` with a partner of
/// the same name, type and shape in `target`, blended at t into `output`
/// (which shares the source's arrays; attributes stay attributes).
void BlendArrays(vtkDataSet* source, vtkDataSet* target, double t, vtkDataSet* output);

/// The arrays BlendArrays leaves as the source's, as one sentence ("" if none).
std::string UnpairedArrays(vtkDataSet* source, vtkDataSet* target, const PoseNames& names);

/// The linear blend of two point sets with the same points (points and
/// arrays, t clamped to [0, 1]): what a block that cannot be morphed gets.
void BlendPointSets(vtkPointSet* source, vtkPointSet* target, double t, vtkPointSet* output);

/// Appends a one-value double array to the field data (made if there is none).
void AddFieldValue(vtkDataObject* data, const char* name, double value);
}

#endif
