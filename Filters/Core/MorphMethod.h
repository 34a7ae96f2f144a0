// SPDX-License-Identifier: BSD-3-Clause
// What every morph method is to the rest of the product: set up once for a
// pair of poses, then asked for any frame S(t). Each method is one class
// holding only its own state; IsometricMorphCore chooses it once from the
// options, validates and aligns the poses before, and measures every frame
// after, so a new method is one new class.
#ifndef imorph_MorphMethod_h
#define imorph_MorphMethod_h

#include "MeshTopology.h"

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace imorph
{
/// Progress in [0, 1]; return false to abort (Setup and Evaluate then throw Aborted).
using ProgressCallback = std::function<bool(double)>;

/// Reports `value` to `progress`, if any; throws Aborted when it asks to stop.
void ReportProgress(const ProgressCallback& progress, double value);

/// One frame of a morph.
struct MorphFrame
{
  Points Positions;
  /// Per point: how far the copies or candidates a method averaged lie from
  /// the point's final position (RMS); 0 where a method averages nothing.
  Eigen::VectorXd PointSpread;
  /// Per output cell: the largest |l - lbar| / lbar over its edges or bones,
  /// lbar the interpolated length.
  Eigen::VectorXd CellLengthDeviation;
  /// What the method counted in this frame, by name (written as field data).
  std::vector<std::pair<std::string, double>> Statistics;

  /// The statistic `name`, or NaN when the frame has none.
  double Statistic(const std::string& name) const;
};

/// The poses a method morphs between: validated, the target aligned onto the
/// source, and either a surface (Topology) or a skeleton (Bones).
struct PosePair
{
  const Points& Source;
  const Points& Target;
  const MeshTopology* Topology = nullptr;
  const std::vector<Bone>* Bones = nullptr;
};

class MorphMethod
{
public:
  virtual ~MorphMethod() = default;
  /// Everything that depends only on the poses; the pair outlives the method's use.
  virtual void Setup(const PosePair& poses, const ProgressCallback& progress) = 0;
  /// S(t) into frame.Positions, which holds the linear blend of the poses on
  /// entry (points on no cell stay there); frame.PointSpread is zero on
  /// entry. Progress is reported within [0, 1] of the method's own share.
  virtual void Evaluate(double t, MorphFrame& frame, const ProgressCallback& progress) = 0;
  /// x, a pose of the mesh made elsewhere (a blend of neighbouring segments'
  /// frames), pulled toward per-edge `lengths` as far as the method's
  /// reconstruction can from there; the default leaves it as it is.
  virtual void PullToward(const Eigen::VectorXd& lengths, Points& x) const
  {
    (void)lengths;
    (void)x;
  }
};
}

#endif
