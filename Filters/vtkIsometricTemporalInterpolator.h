// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkIsometricTemporalInterpolator
 * @brief   play a series of keyframe poses of one mesh or skeleton with isometric in-betweens
 *
 * vtkIsometricTemporalInterpolator is vtkTemporalInterpolator for poses: it
 * takes one temporal input whose time steps tau_0 < ... < tau_K are poses
 * of one triangle mesh or skeleton (a .pvd, a file series of keyframes,
 * simulation output, motion-capture frames) and, at a requested time
 * between two keyframes, outputs the morph of vtkIsometricMorph between
 * them, in their real places (the rigid motion between them interpolated,
 * as vtkIsometricMorph's InterpolateRigidMotion does; always here, so that
 * the in-betweens meet the keyframes where they are). At a keyframe's time
 * it outputs exactly that keyframe. The segment [tau_k, tau_k+1] is morphed with the local time
 * (t - tau_k) / (tau_k+1 - tau_k); field data "Segment" (k) and
 * "MorphTime" (the local time) say which.
 *
 * Output time steps follow vtkTemporalInterpolator's settings:
 * DiscreteTimeStepInterval > 0 gives steps tau_0 + i * interval up to
 * tau_K (never past it; vtkTemporalInterpolator rounds the count up); otherwise ResampleFactor > 0 splits every segment into that many
 * steps, and the last keyframe is included (vtkTemporalInterpolator stops
 * one step short of it); both 0 give continuous time (TIME_RANGE only).
 * Outside [tau_0, tau_K] the output holds the first or last keyframe, or
 * continues the first or last segment when Extrapolate is on.
 *
 * Interpolation: PIECEWISE morphs each segment on its own, so the velocity
 * jumps at every keyframe. SMOOTH gives each interior keyframe one velocity,
 * the mean of its two segments' (Catmull-Rom's tangent), through Hermite
 * terms added to the segment's morph, and pulls the result toward the
 * Catmull-Rom spline of the keyframes' edge lengths with the refinement
 * (Refined; the other surface methods keep the corrected frame). Skeletons
 * follow Catmull-Rom in their shape space (Barry and Goldman's pyramid of
 * the segments' morphs: root and lengths linearly, directions by SLERP), so
 * every bone has exactly its spline length. The frames are in the
 * keyframes' places (the rigid motions interpolated) and the deviations are
 * measured against the spline's lengths. Extrapolation continues the end
 * segment as PIECEWISE does.
 *
 * Arrays: every float or double point and cell array with the same name,
 * type and number of components in both keyframes is interpolated
 * linearly; integer and mismatched arrays come from the earlier keyframe,
 * with one warning naming them.
 *
 * Composite input (multiblock, partitioned dataset collections): each leaf
 * is morphed on its own, with its own cache. A leaf that is neither a
 * triangle surface nor a skeleton (a point cloud, a volume mesh) is
 * interpolated linearly, with one warning naming the block, so a mixed
 * scene still plays.
 *
 * Caching: the setup of a segment (alignment, encoding, tree,
 * factorisation: the whole per-pair cost) is kept for the
 * NumberOfCachedSegments most recently used segments (default 2, at least 3
 * with SMOOTH), so that playing forward costs one setup per segment and one
 * frame per step, and scrubbing inside a segment costs no setup. The last 5
 * keyframes read are kept too; played forward, PIECEWISE reads each keyframe
 * once, SMOOTH up to three times (its frames read 4 keyframes, and VTK's
 * vtkMultiTimeStepAlgorithm reads them all again when one is missing). Memory: each cached
 * segment holds, per block, what vtkIsometricMorph holds for one pair, at
 * most about 1.5 KB per triangle (the benchmark's peak), plus for SMOOTH
 * two velocity fields (48 bytes per point); the kept keyframes add their
 * own size. Other keyframe times drop the cache; a keyframe whose points or
 * cells change (or any setting but the time ones) sets its segments up again.
 *
 * Parallel: as vtkIsometricMorph (empty pieces, keyframes split over the
 * ranks gathered by global id), with its cache on every rank.
 *
 * The same methods and settings as vtkIsometricMorph; see there.
 *
 * @sa vtkIsometricMorph vtkTemporalInterpolator
 */

#ifndef vtkIsometricTemporalInterpolator_h
#define vtkIsometricTemporalInterpolator_h

#include "IsometricMorphFiltersModule.h" // For export macro
#include "vtkIsometricMorph.h"           // For the setting constants
#include "vtkMultiTimeStepAlgorithm.h"

#include <memory> // For std::unique_ptr

class ISOMETRICMORPHFILTERS_EXPORT vtkIsometricTemporalInterpolator : public vtkMultiTimeStepAlgorithm
{
public:
  static vtkIsometricTemporalInterpolator* New();
  vtkTypeMacro(vtkIsometricTemporalInterpolator, vtkMultiTimeStepAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * If > 0, the output time steps are tau_0 + i * DiscreteTimeStepInterval
   * up to the last keyframe, and ResampleFactor is ignored. Default 0.
   */
  vtkSetClampMacro(DiscreteTimeStepInterval, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(DiscreteTimeStepInterval, double);
  ///@}

  ///@{
  /**
   * Output time steps per segment (when DiscreteTimeStepInterval is 0),
   * the last keyframe included; 0 with DiscreteTimeStepInterval 0 gives
   * continuous time. Default 10.
   */
  vtkSetClampMacro(ResampleFactor, int, 0, 100000);
  vtkGetMacro(ResampleFactor, int);
  ///@}

  /// How the in-betweens join at the keyframes.
  enum InterpolationType
  {
    PIECEWISE = 0, ///< each segment its own morph: exactly vtkIsometricMorph on the pair
    SMOOTH = 1     ///< a C1 curve through the keyframes (see the class description)
  };

  ///@{
  /**
   * PIECEWISE (default) or SMOOTH.
   */
  vtkSetClampMacro(Interpolation, int, PIECEWISE, SMOOTH);
  vtkGetMacro(Interpolation, int);
  void SetInterpolationToPiecewise() { this->SetInterpolation(PIECEWISE); }
  void SetInterpolationToSmooth() { this->SetInterpolation(SMOOTH); }
  ///@}

  ///@{
  /**
   * How many of the most recently used segments keep their setup (at least
   * 3 with SMOOTH, whose frames read three segments). Default 2.
   */
  vtkSetClampMacro(NumberOfCachedSegments, int, 2, 1000);
  vtkGetMacro(NumberOfCachedSegments, int);
  ///@}

  /**
   * Segment setups run so far (for every leaf of a composite input): what
   * playing and scrubbing cost beyond one frame per step.
   */
  int GetNumberOfSegmentSetups() const;

  ///@{
  /// As in vtkIsometricMorph.
  vtkSetMacro(Alignment, bool);
  vtkGetMacro(Alignment, bool);
  vtkBooleanMacro(Alignment, bool);
  vtkSetMacro(Extrapolate, bool);
  vtkGetMacro(Extrapolate, bool);
  vtkBooleanMacro(Extrapolate, bool);
  vtkSetClampMacro(Method, int, vtkIsometricMorph::SHAPE_SPACE, vtkIsometricMorph::REFINED);
  vtkGetMacro(Method, int);
  vtkSetClampMacro(RefinementIterations, int, 0, 1000);
  vtkGetMacro(RefinementIterations, int);
  vtkSetClampMacro(AccelerationHistory, int, 0, 20);
  vtkGetMacro(AccelerationHistory, int);
  vtkSetClampMacro(MiddleFrameIterations, int, 0, 1000);
  vtkGetMacro(MiddleFrameIterations, int);
  vtkSetClampMacro(NormalWeight, double, 0.0, 10.0);
  vtkGetMacro(NormalWeight, double);
  vtkSetClampMacro(
    StitchingWeights, int, vtkIsometricMorph::UNIFORM_WEIGHTS, vtkIsometricMorph::COTANGENT_WEIGHTS);
  vtkGetMacro(StitchingWeights, int);
  vtkSetClampMacro(Reconstruction, int, vtkIsometricMorph::LEAST_SQUARES, vtkIsometricMorph::PAPER);
  vtkGetMacro(Reconstruction, int);
  vtkSetClampMacro(ArcWeights, int, vtkIsometricMorph::DIHEDRAL_CHANGE, vtkIsometricMorph::STABLE);
  vtkGetMacro(ArcWeights, int);
  vtkSetClampMacro(CandidateBudget, vtkIdType, 1024, VTK_ID_MAX);
  vtkGetMacro(CandidateBudget, vtkIdType);
  vtkSetClampMacro(RootPoint, vtkIdType, -1, VTK_ID_MAX);
  vtkGetMacro(RootPoint, vtkIdType);
  vtkSetClampMacro(OutputPointsPrecision, int, SINGLE_PRECISION, DEFAULT_PRECISION);
  vtkGetMacro(OutputPointsPrecision, int);
  ///@}

protected:
  vtkIsometricTemporalInterpolator();
  ~vtkIsometricTemporalInterpolator() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestDataObject(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int Execute(vtkInformation* request, const std::vector<vtkSmartPointer<vtkDataObject>>& inputs,
    vtkInformationVector* outputVector) override;

  double DiscreteTimeStepInterval = 0.0;
  int ResampleFactor = 10;
  int NumberOfCachedSegments = 2;
  int Interpolation = PIECEWISE;
  bool Alignment = true;
  bool Extrapolate = false;
  int Method = vtkIsometricMorph::REFINED;
  int RefinementIterations = 10;
  int AccelerationHistory = 5;
  int MiddleFrameIterations = 0;
  double NormalWeight = 0.0;
  int Reconstruction = vtkIsometricMorph::LEAST_SQUARES;
  int ArcWeights = vtkIsometricMorph::DIHEDRAL_CHANGE;
  vtkIdType CandidateBudget = vtkIdType(1) << 22;
  vtkIdType RootPoint = -1;
  int StitchingWeights = vtkIsometricMorph::COTANGENT_WEIGHTS;
  int OutputPointsPrecision = DEFAULT_PRECISION;

private:
  vtkIsometricTemporalInterpolator(const vtkIsometricTemporalInterpolator&) = delete;
  void operator=(const vtkIsometricTemporalInterpolator&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
