// SPDX-License-Identifier: BSD-3-Clause
// A BVH motion-capture clip (the Biovision Hierarchy format that CMU,
// Mixamo, Bandai-Namco and most mocap tools export): the HIERARCHY's joints
// and end sites, the MOTION's frames of channel values, and the forward
// kinematics that turn one frame into joint positions.
//
// Forward kinematics, per joint j with parent p: the local rotation is the
// product of the joint's rotation channels in the order they are listed
// (for "Zrotation Xrotation Yrotation", Rz Rx Ry, degrees, acting on column
// vectors); the local translation is the OFFSET, each position channel
// replacing its own coordinate (a root's "Xposition Yposition Zposition"
// place it, as Blender's importer and PyMO do; on other joints too, as
// Blender does), the others keeping the offset's; then G_j = G_p R_j and
// P_j = P_p + G_p t_j.
//
// Keywords are read in any case; line ends may be LF, CR LF or CR; a frame
// is one line. More frames than "Frames:" announces are refused, as are
// fewer (most readers take what is there; a wrong count more often means a
// damaged file).
#ifndef imorph_BVHMotion_h
#define imorph_BVHMotion_h

#include "MeshTypes.h"

#include <istream>
#include <string>
#include <vector>

namespace imorph
{
/// A channel of a joint: a translation or a rotation about one axis.
struct BVHChannel
{
  bool Rotation = false;
  int Axis = 0; // 0, 1, 2: X, Y, Z
};

struct BVHJoint
{
  /// The HIERARCHY's name; an end site is named after its joint ("Head End Site").
  std::string Name;
  int Parent = -1;
  int Depth = 0;
  bool EndSite = false;
  Vec3 Offset = Vec3::Zero();
  std::vector<BVHChannel> Channels;
  /// Where the joint's channels start in a frame's values.
  int FirstChannel = 0;
};

class BVHMotion
{
public:
  /// Reads a clip; `source` names it in errors. Bad input throws InputError
  /// "<source>: line N: what is wrong".
  static BVHMotion Read(std::istream& in, const std::string& source);

  /// Joints and end sites in the order the HIERARCHY lists them.
  const std::vector<BVHJoint>& Joints() const { return this->JointList; }
  /// One bone per (parent, child) pair, in the child's order.
  std::vector<Bone> Bones() const;
  int NumberOfFrames() const { return this->Frames; }
  int NumberOfChannels() const { return this->Channels; }
  /// Seconds between frames (the file's "Frame Time").
  double FrameTime() const { return this->Time; }

  /// Joint positions at frame 0 <= frame < NumberOfFrames(), times `scale`.
  Points Pose(int frame, double scale) const;
  /// The HIERARCHY's own pose: no rotation, every joint at its OFFSET (the
  /// root too: position channels are ignored), times `scale`.
  Points ZeroPose(double scale) const;

private:
  /// Forward kinematics of one frame's channel values (none: the zero pose).
  Points PoseWith(const double* values, double scale) const;

  std::vector<BVHJoint> JointList;
  int Frames = 0;
  int Channels = 0;
  double Time = 0.0;
  std::vector<double> Values; // frame-major, Channels per frame
};
}

#endif
