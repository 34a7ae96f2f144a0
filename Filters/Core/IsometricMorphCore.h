// SPDX-License-Identifier: BSD-3-Clause
// The whole morph without VTK. Setup validates the poses, leaves out
// triangles of zero area, aligns the target onto the source, chooses the
// method once from the options and sets it up; Evaluate gives any frame
// S(t): the method's positions, then every cell's deviation from the
// interpolated lengths, measured the same way for every method. The VTK
// filter is a thin adapter around this class.
#ifndef imorph_IsometricMorphCore_h
#define imorph_IsometricMorphCore_h

#include "MorphMethod.h"
#include "MorphOptions.h"
#include "RigidAlignment.h"

#include <memory>

namespace imorph
{
/// What the poses are made of: triangles (a surface) or bones (a skeleton).
struct MorphCells
{
  Triangles Faces;
  std::vector<Bone> Bones;
  /// Skeleton: the output's cells in order, each as its first bone and bone
  /// count (a polyline holds several, a vertex cell none). Empty: one cell per bone.
  std::vector<std::pair<int, int>> CellBones;

  bool IsSkeleton() const { return !this->Bones.empty() || !this->CellBones.empty(); }
};

/// The method the options ask for, set up by nobody yet.
std::unique_ptr<MorphMethod> MakeMorphMethod(const MorphOptions& options, bool skeleton);

class IsometricMorphCore
{
public:
  IsometricMorphCore() = default;
  // The method it holds points into its topology: it stays where it was made.
  IsometricMorphCore(const IsometricMorphCore&) = delete;
  IsometricMorphCore& operator=(const IsometricMorphCore&) = delete;

  /// Throws InputError naming the problem; the object is then empty.
  void Setup(const Points& source, const Points& target, const MorphCells& cells,
    const MorphOptions& options, const ProgressCallback& progress = {});
  /// A surface.
  void Setup(const Points& source, const Points& target, const Triangles& cells,
    const MorphOptions& options, const ProgressCallback& progress = {});

  /// S(t) on the aligned poses (in the source's place). t in [0, 1]
  /// interpolates; outside it extrapolates the segment (lengths linearly,
  /// kept positive; directions and rotations along their great circles).
  MorphFrame Evaluate(double t, const ProgressCallback& progress = {});

  /// The lengths the morph holds to, of any pose of this mesh: per edge of
  /// Topology() for a surface, per bone for a skeleton.
  Eigen::VectorXd LengthsOf(const Points& pose) const;
  /// x (a pose of this mesh, in any place) pulled toward `lengths` (as
  /// LengthsOf) by the method's reconstruction; unchanged where it has none.
  void PullToward(const Eigen::VectorXd& lengths, Points& x) const;
  /// frame.CellLengthDeviation of frame.Positions against `lengths` (as
  /// LengthsOf); triangles left out of the morph against their own lengths at t.
  void Measure(const Eigen::VectorXd& lengths, double t, MorphFrame& frame) const;

  bool IsReady() const { return this->Ready; }
  bool IsSkeleton() const { return this->Cells.IsSkeleton(); }
  /// The triangles that are morphed: the input's, without those of zero area
  /// in either pose (their points move with their other triangles, or with
  /// the linear blend if they have none). Empty for a skeleton.
  const MeshTopology& Topology() const { return this->Topo; }
  /// The bones of a skeleton (empty for a surface).
  const std::vector<Bone>& Bones() const { return this->Cells.Bones; }
  const Points& Source() const { return this->X0; }
  const Points& AlignedTarget() const { return this->X1; }
  const RigidMotion& Alignment() const { return this->Motion; }
  /// The rigid motion from the source's place to the target's, interpolated:
  /// Placement().Apply(t, frame.Positions) puts S(t) in its own place.
  const RigidPath& Placement() const { return this->Path; }
  const MorphOptions& Options() const { return this->Opts; }

private:
  void MeasureSurface(const Eigen::VectorXd& lengths, double t, MorphFrame& frame) const;
  void MeasureSkeleton(const Eigen::VectorXd& lengths, MorphFrame& frame) const;

  bool Ready = false;
  MorphOptions Opts;
  MorphCells Cells;
  MeshTopology Topo;
  /// Per input triangle its index in Topo, -1 if left out; empty when Topo
  /// holds every input triangle in order.
  std::vector<int> MorphedAs;
  Points X0, X1;
  RigidMotion Motion;
  RigidPath Path;
  /// Edge lengths of both poses (surfaces: per edge of Topo; skeletons: per bone).
  Eigen::VectorXd Lengths0, Lengths1;
  std::unique_ptr<MorphMethod> Method;
};
}

#endif
