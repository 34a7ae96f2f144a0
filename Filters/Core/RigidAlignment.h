// SPDX-License-Identifier: BSD-3-Clause
// Step 1 of the pipeline: the rigid motion that best aligns the target pose
// onto the source (Kabsch/Procrustes). The determinant is forced to +1 so the
// alignment can never mirror the target.
#ifndef imorph_RigidAlignment_h
#define imorph_RigidAlignment_h

#include "MeshTypes.h"

#include <Eigen/Geometry>

namespace imorph
{
struct RigidMotion
{
  Eigen::Matrix3d Rotation = Eigen::Matrix3d::Identity();
  Vec3 Translation = Vec3::Zero();

  Points Apply(const Points& p) const
  {
    return (this->Rotation * p).colwise() + this->Translation;
  }
};

/// R, c minimising sum_i |R moving_i + c - fixed_i|^2 with det R = +1.
RigidMotion AlignRigidly(const Points& moving, const Points& fixed);

/// The rigid motion from the source's place to the target's, interpolated:
/// at t, a turn by t times the angle of the alignment's inverse rotation
/// about its axis through the source's centroid (the quaternion SLERP from
/// the identity), then the centroid moved linearly. A morph computed on the
/// aligned poses is carried by it from the source's place at t = 0 to the
/// target's at t = 1; for t outside [0, 1] it continues along the same
/// great circle and line.
class RigidPath
{
public:
  RigidPath() = default;
  /// `alignment` moves the target onto the source, whose centroid is `pivot`.
  RigidPath(const RigidMotion& alignment, const Vec3& pivot);

  /// The motion at t (the identity at t = 0, the inverse alignment at t = 1).
  RigidMotion At(double t) const;
  /// x moved by At(t); x itself, bit for bit, at t = 0.
  void Apply(double t, Points& x) const;

private:
  Vec3 Pivot = Vec3::Zero();
  Vec3 Shift = Vec3::Zero();
  Vec3 Axis = Vec3::UnitZ();
  double Angle = 0.0;
};
}

#endif
