// SPDX-License-Identifier: BSD-3-Clause
// The classical rival (Xu et al. 2005, "Poisson shape interpolation"): per
// triangle the deformation gradient J = V1 V0^-1 (a virtual fourth vertex
// along the normal), split as J = R S with R a rotation (see Setup), R(t) by
// SLERP from the identity (the angle scaled along the axis), S(t) linearly,
// and the points by one sparse least-squares (Poisson) solve whose matrix
// depends only on the connectivity and S0: factorised once, one
// back-substitution per frame.
#ifndef imorph_DeformationGradient_h
#define imorph_DeformationGradient_h

#include "SparseLeastSquares.h"

#include <memory>

namespace imorph
{
class DeformationGradientMorph
{
public:
  /// Rotation angles above BranchAngle (90 degrees) may go the long way
  /// round pi, to agree with their neighbours; that way is blended in from
  /// LongWayFrom (140 degrees) and taken in full above UnwrapAngle (160).
  static constexpr double BranchAngle = 90.0 * M_PI / 180.0;
  static constexpr double LongWayFrom = 140.0 * M_PI / 180.0;
  static constexpr double UnwrapAngle = 160.0 * M_PI / 180.0;

  /// Each triangle's rotation R is the polar factor of its deformation
  /// gradient J pooled with `pooling` times each edge neighbour's, all
  /// weighted by their areas in S0; its stretch is then R^T J, so that
  /// R S = J still and the endpoints stay exact. A sliver's own J swings with
  /// the slightest noise across its short altitude, by up to a half turn
  /// when the noise folds it over; its neighbours hold its rotation, so that
  /// the frame stays continuous in the poses. The price: where a triangle's
  /// own rotation differs from the pooled one by an angle phi, S carries
  /// that rotation, and (1 - t) I + t S shrinks the triangle by cos(phi / 2)
  /// halfway, flat at phi = pi (slivers, whose frames the solve then
  /// outweighs). 0 is the classical per-triangle rotation, with a symmetric
  /// stretch. The DeformationGradient method pools with PoolingWeight (the
  /// benchmark report, "Continuity").
  static constexpr double PoolingWeight = 1.0;

  /// `unwrap` false keeps every rotation on its shortest arc (for comparison).
  void Setup(const MeshTopology& topo, const Points& x0, const Points& x1, PoissonWeights weights,
    double pooling, bool unwrap = true);

  /// S(t) into x. On entry x holds the linear blend (1 - t) S0 + t S1 (the
  /// caller has it already; the pinned points start there).
  void Evaluate(const MeshTopology& topo, double t, Points& x) const;
  /// The same with the frame's triangles in `edges` (storage the caller
  /// shares with what follows, such as the refinement's iterations).
  void Evaluate(const MeshTopology& topo, double t, Points& x, Points& edges) const;

  /// The frame's triangles before they are stitched, into `edges`: column
  /// 3g + k is edge k of triangle g, rotated by R(t).
  void FrameEdges(const MeshTopology& topo, double t, Points& edges) const;
  /// Adds to `edges` `weight` times `offsets` (per half-edge, as in the frame
  /// at t = `from`) turned on with their triangle's rotation from `from` to
  /// t: what a triangle of that frame differs by, carried along as it turns.
  void AddTurnedOffsets(double t, double from, double weight, const Points& offsets, Points& edges) const;
  /// The points whose edges best fit `edges` (x holds the linear blend on
  /// entry), each piece's centroid on its linear path at t.
  void StitchFrame(const MeshTopology& topo, double t, const Points& edges, Points& x) const;

  /// The factorised Poisson system, for further solves on the same mesh
  /// (the isometric refinement).
  const LeastSquaresStitching& Stitcher() const { return *this->Stitching; }

  /// Translates each connected piece so that its centroid lies on its
  /// linear path at t.
  void MoveCentroidsOntoLinearPath(double t, Points& x) const;
  /// The centroid of each connected piece of x.
  Points CentroidsOf(const Points& x) const;
  /// Translates each connected piece so that its centroid is `centroids`' column.
  void MoveCentroidsTo(const Points& centroids, Points& x) const;

private:
  /// A triangle's rotation by s times its angle (both ways round, blended).
  struct Turn
  {
    Vec3 Axis;
    double Cos, Sin, LongWeight, LongCos = 1.0, LongSin = 0.0;
    Vec3 Apply(const Vec3& v) const
    {
      const Vec3 across = this->Axis.cross(v), along = this->Axis.dot(v) * this->Axis;
      const Vec3 turned = this->Cos * v + this->Sin * across + (1.0 - this->Cos) * along;
      if (!(this->LongWeight > 0.0 && this->LongWeight < 1.0))
      {
        return turned;
      }
      const Vec3 longTurned = this->LongCos * v + this->LongSin * across + (1.0 - this->LongCos) * along;
      return (1.0 - this->LongWeight) * turned + this->LongWeight * longTurned;
    }
  };
  Turn TurnOf(int g, double s) const;

  Points Axis;                           // unit rotation axis per triangle
  Eigen::VectorXd Angle;                 // rotation angle per triangle, in [0, pi]
  Eigen::VectorXd LongWeight;            // per triangle: 0 the short way round, 1 the long way (theta - 2 pi)
  // Per half-edge (column 3g + k): edge k of triangle g in S0, and S times it,
  // so a frame is (1 - t) e + t S e rotated by R(t): no matrix per triangle.
  Points Edge0, StretchedEdge0;
  std::unique_ptr<LeastSquaresStitching> Stitching;
  std::vector<int> Piece;                // vertex-graph component of each point
  Points Centroid0, Centroid1;           // per piece
  Eigen::VectorXd PieceSize;
};
}

#endif
