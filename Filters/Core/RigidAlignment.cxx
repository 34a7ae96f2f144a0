// SPDX-License-Identifier: BSD-3-Clause
#include "RigidAlignment.h"

#include <Eigen/SVD>

namespace imorph
{
RigidMotion AlignRigidly(const Points& moving, const Points& fixed)
{
  RigidMotion motion;
  if (moving.cols() == 0 || moving.cols() != fixed.cols())
  {
    return motion;
  }
  const Vec3 cm = moving.rowwise().mean();
  const Vec3 cf = fixed.rowwise().mean();
  // Cross-covariance of the centred sets, accumulated in place to avoid two
  // full-size temporaries on large meshes.
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  for (Eigen::Index i = 0; i < moving.cols(); ++i)
  {
    h += (moving.col(i) - cm) * (fixed.col(i) - cf).transpose();
  }
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  // A reflection would fit a mirrored pose better but is not a motion.
  if ((svd.matrixV() * svd.matrixU().transpose()).determinant() < 0.0)
  {
    d(2, 2) = -1.0;
  }
  motion.Rotation = svd.matrixV() * d * svd.matrixU().transpose();
  motion.Translation = cf - motion.Rotation * cm;
  return motion;
}

RigidPath::RigidPath(const RigidMotion& alignment, const Vec3& pivot)
  : Pivot(pivot)
{
  // The alignment x -> R x + c takes the target's centroid onto the pivot,
  // so its inverse R^T (x - c) takes the pivot onto the target's centroid.
  const Eigen::Matrix3d back = alignment.Rotation.transpose();
  this->Shift = back * (pivot - alignment.Translation) - pivot;
  const Eigen::AngleAxisd turn(back);
  this->Angle = turn.angle();
  this->Axis = turn.axis();
}

RigidMotion RigidPath::At(double t) const
{
  RigidMotion motion;
  motion.Rotation = Eigen::AngleAxisd(t * this->Angle, this->Axis).toRotationMatrix();
  motion.Translation = this->Pivot + t * this->Shift - motion.Rotation * this->Pivot;
  return motion;
}

void RigidPath::Apply(double t, Points& x) const
{
  if (t == 0.0)
  {
    return;
  }
  const RigidMotion motion = this->At(t);
  x = motion.Apply(x);
}
}
