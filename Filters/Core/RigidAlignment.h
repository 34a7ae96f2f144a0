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
}

#endif
