// SPDX-License-Identifier: BSD-3-Clause
// The measures by which a morph is judged (Documentation/metrics.md): length fidelity
// against the interpolated lengths, Q/Q* over a sampled morph, normal
// fidelity against the SLERP of the normals, area and volume drift,
// endpoint error and progress.
#ifndef imorph_MorphMetrics_h
#define imorph_MorphMetrics_h

#include "ShapeSpaceEncoding.h"

#include <vector>

namespace imorph
{
struct FrameMetrics
{
  double RelativeRmsLengthError = 0.0; ///< sqrt(sum (l - lbar)^2 / sum lbar^2)
  double MaxRelativeLengthError = 0.0; ///< max |l - lbar| / lbar
  double P99RelativeLengthError = 0.0; ///< 99th percentile of |l - lbar| / lbar
  double MeanNormalAngle = 0.0;        ///< degrees, against the SLERP of the normals
  double MaxNormalAngle = 0.0;         ///< degrees
  double AreaDrift = 0.0;              ///< |A - Abar| / Abar
  double VolumeDrift = 0.0;            ///< |V - Vbar| / |Vbar|
  double Progress = 0.0;               ///< d0 / (d0 + d1)
};

/// The 99th percentile of `values` (the value of rank floor(0.99 n) from the
/// smallest); `values` must not be empty.
double Percentile99(std::vector<double> values);

/// Metrics of one frame x at parameter t of the morph between x0 and the aligned x1.
FrameMetrics MeasureFrame(
  const MeshTopology& topo, const Points& x0, const Points& x1, const Points& x, double t);

/// Per edge over frames sampled at increasing t from 0 to 1: Path, the sum
/// of its length's changes from frame to frame, and Direct, its change from
/// the first frame to the last. Q and Q* are their sums; Path - Direct is
/// what the edge adds to Q - Q*.
struct EdgeLengthPaths
{
  Eigen::VectorXd Path, Direct;
};
EdgeLengthPaths LengthPaths(const MeshTopology& topo, const std::vector<Points>& frames);

/// Q / Q* over frames sampled at increasing t from 0 to 1 (Documentation/metrics.md).
double IsometryRatio(const MeshTopology& topo, const std::vector<Points>& frames);
/// The same from the frames' paths.
double IsometryRatio(const EdgeLengthPaths& paths);

/// Max distance of x to reference over the bounding-box diagonal of reference.
double RelativeMaxDistance(const Points& x, const Points& reference);

double TotalArea(const MeshTopology& topo, const Points& x);
/// Signed enclosed volume (divergence theorem; meaningful for closed meshes).
double EnclosedVolume(const MeshTopology& topo, const Points& x);
double BoundingBoxDiagonal(const Points& x);
}

#endif
