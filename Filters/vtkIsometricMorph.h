// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkIsometricMorph
 * @brief   morph between two poses of one triangle mesh as isometrically as possible
 *
 * vtkIsometricMorph takes two poses of the same triangle mesh (same number of
 * points, same triangles in the same order; point i of one corresponds to
 * point i of the other) and produces the in-between pose S(t) for a morph
 * parameter t in [0, 1], moving as isometrically as possible, after Wuhrer,
 * Bose, Shu, O'Rourke and Brunton, "Morphing of Triangular Meshes in Shape
 * Space". The target is first aligned rigidly onto the source (optional),
 * the morph is computed on the aligned poses, and the rigid motion between
 * them is interpolated too, so that each pose stays in its own place
 * (InterpolateRigidMotion).
 *
 * Methods (Method):
 * - REFINED (default): the deformation-gradient frame (below), refined by
 *   RefinementIterations as-rigid-as-possible local/global iterations toward
 *   the triangles whose edge lengths are the linearly interpolated ones (the
 *   shape space's lengths), optionally pulling each triangle's plane toward
 *   the SLERP of its normals (NormalWeight). Its solves weigh every edge
 *   alike. Where the dual graph is a tree (a triangulated polygon) it starts
 *   from the exact shape-space morph instead.
 * - SHAPE_SPACE: the paper's morph. Both poses are encoded in shape space
 *   (a root point, a root edge direction, every edge length and every
 *   triangle normal), interpolated there (lengths linearly, directions by
 *   SLERP), and a mesh is rebuilt along the minimum spanning tree of the
 *   dual graph weighted by the change of dihedral angle, by least-squares
 *   stitching of every triangle's placement or by the paper's candidate
 *   averaging (Reconstruction). That tree jumps with noise on a pose;
 *   ArcWeights STABLE takes it from the connectivity alone instead.
 * - DEFORMATION_GRADIENT: Xu et al. 2005, each triangle's rotation
 *   interpolated from the identity and its stretch linearly, the points by
 *   one Poisson solve (StitchingWeights); each rotation is that of the
 *   triangle's deformation gradient pooled with its neighbours', so that
 *   slivers do not make the morph jump under noise.
 * - LINEAR: the linear blend of the aligned poses (the Temporal
 *   Interpolator's), for comparison.
 *
 * Skeletons (Section 4 of the paper) are morphed too: polydata whose cells
 * are lines or polylines forming a tree or a forest of joints. Each tree's
 * root is RootPoint when it lies in that tree, else the tree's
 * lowest-numbered point; the root moves linearly, every bone keeps its
 * linearly interpolated length and its direction away from the root turns
 * by SLERP, so the result is exact (LINEAR blends instead). Vertex cells may
 * accompany the lines.
 *
 * Input port 0 ("Input") is the source pose, input port 1 ("Target") the
 * target pose. The output has the source's cells, point order, point and cell
 * data, with the points at S(t) (the source's normals dropped). Every float
 * or double point and cell array with the same name, type and number of
 * components in both poses is interpolated linearly, as
 * vtkTemporalInterpolator does; other arrays come from the source, with one
 * warning naming them (integer arrays equal in both poses silently). And:
 * - cell array "EdgeLengthDeviation": the largest relative deviation of the
 *   cell's edge (or bone) lengths from the interpolated lengths (0 where the
 *   morph is exactly isometric to the interpolation, and for vertex cells);
 * - point array "ReconstructionSpread": how far the point's candidates
 *   (Paper) or its triangle copies (LeastSquares) lie, as an RMS distance,
 *   from the point's final position (0 for the other methods);
 * - field data "MorphTime" (t), and what the method counted in the frame:
 *   "ClampedPlacements" (triangles placed along the dual tree whose height
 *   had to be clamped to 0; SHAPE_SPACE, and REFINED on polygons) and, for
 *   the Paper reconstruction, "MaxCandidatesPerPoint" and "TotalCandidates"
 *   (the literal counts of the paper's rule), "StoredCandidates" and
 *   "CandidatesMerged" (1 when CandidateBudget forced merging).
 *
 * Composite input (multiblock, partitioned dataset collections, the same
 * blocks in both poses): each leaf is morphed on its own, with its own
 * set-up; a leaf that is neither a triangle surface nor a skeleton (a point
 * cloud, a volume mesh) is interpolated linearly, with one warning naming
 * the block. The output is of the source's type.
 *
 * Parallel (MPI, vtkMultiProcessController's global controller): a rank
 * whose pieces of both poses are empty outputs an empty piece without an
 * error. Poses split over the ranks are gathered whole by GlobalPointIds
 * (cells ordered by GlobalCellIds), morphed on every rank, and each rank
 * gets its own piece back (its points in its order, its arrays, the morph's
 * arrays); without global ids they are refused on every rank. Every rank
 * then holds the whole mesh and its set-up.
 *
 * Time: the filter reports TIME_STEPS (NumberOfTimeSteps values evenly spaced
 * on [0, 1]) and TIME_RANGE [0, 1], so ParaView's animation plays the morph.
 * The requested time (UPDATE_TIME_STEP) is the morph parameter t; without a
 * requested time, MorphTime is used. t is clamped to [0, 1] unless
 * Extrapolate is on; a requested time that is not finite is an error. The inputs are
 * treated as static: the filter does not forward its requested time to them
 * (a temporal input delivers whatever it delivers without a time request).
 *
 * Everything that depends only on the inputs (alignment, encoding, dual
 * tree, factorisation) is computed once per change of the inputs or of a
 * setting other than MorphTime and NumberOfTimeSteps; each further time
 * costs only interpolation and reconstruction. A frame's per-triangle loops
 * and its back-substitution run on every core (plain threads, independent
 * of vtkSMPTools); the result does not depend on the number of cores.
 *
 * @warning The inputs must be triangle meshes (polygons with three points;
 * strips and other polygons are rejected) or line skeletons without cycles,
 * with identical connectivity; a mix of triangles and lines is rejected.
 * Bad input gives an error naming the input and the offending point or cell,
 * and an empty output: a missing or empty input, different point counts,
 * different cells or cell order, polygons other than triangles, strips,
 * vertex cells without lines, lines with one point, a skeleton against a
 * mesh, point indices out of range or repeated within a triangle, NaN or
 * infinite coordinates, a RootPoint that is not a joint of a bone, a
 * requested time that is not finite.
 *
 * Valid but hard meshes have defined results. Boundaries need nothing
 * special. Edges with three or more triangles give no dual arcs, so the
 * dual graph may fall into several components: each is rooted at a fixed
 * triangle (the paper's tree: its lowest-numbered one) and placed on its
 * own; a point shared by several components gets rows (or candidates) from
 * each. Separate connected pieces
 * are each anchored (or their centroid moved) onto their linear path, none
 * lost. Triangles of (numerically) zero area in either pose have no normal
 * and carry no shape: they are left out of the morph, their points move
 * with their other triangles (or linearly if they have none), and their
 * EdgeLengthDeviation is measured like any other's. Duplicate points and
 * duplicate triangles are morphed like any other. Normals turning by nearly 180 degrees interpolate
 * about one of the triangle's edges. Two identical poses give a constant
 * morph. The inputs are never modified, and the same inputs always give
 * bit-identical output (no state carries over between frames).
 *
 * @sa vtkTemporalInterpolator (the linear blend this filter improves on)
 */

#ifndef vtkIsometricMorph_h
#define vtkIsometricMorph_h

#include "IsometricMorphFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <memory> // For std::unique_ptr

class ISOMETRICMORPHFILTERS_EXPORT vtkIsometricMorph : public vtkPolyDataAlgorithm
{
public:
  static vtkIsometricMorph* New();
  vtkTypeMacro(vtkIsometricMorph, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// How the in-between poses are made.
  enum MethodType
  {
    SHAPE_SPACE = 0,         ///< the paper's shape space (see Reconstruction)
    LINEAR = 1,              ///< linear blend of the aligned point coordinates (baseline)
    DEFORMATION_GRADIENT = 2, ///< Xu et al. 2005, per-triangle rotation and stretch, Poisson solve
    REFINED = 3               ///< the deformation gradient refined toward the shape-space lengths (default)
  };

  /// Weights of the Poisson stitching of DEFORMATION_GRADIENT.
  enum StitchingWeightType
  {
    UNIFORM_WEIGHTS = 0,  ///< every triangle edge alike
    AREA_WEIGHTS = 1,     ///< each triangle's edges by its area in the source pose
    COTANGENT_WEIGHTS = 2 ///< cotangent of the opposite angle (the Poisson energy)
  };

  /// How a mesh is rebuilt from an interpolated shape-space point.
  enum ReconstructionType
  {
    LEAST_SQUARES = 0, ///< each triangle along its own tree path, stitched by least squares
    PAPER = 1          ///< the paper's candidate rule and averaging
  };

  /// Which spanning forest of the dual graph the shape space rebuilds along.
  enum ArcWeightType
  {
    DIHEDRAL_CHANGE = 0, ///< the minimum spanning tree by dihedral-angle change (the paper)
    STABLE = 1           ///< breadth-first patches from the connectivity alone (continuous)
  };

  /**
   * Convenience for connecting the target pose (input port 1).
   */
  void SetTargetConnection(vtkAlgorithmOutput* output);
  void SetTargetData(vtkDataObject* target);

  ///@{
  /**
   * The morph parameter used when the request carries no time. Default 0.5.
   */
  vtkSetClampMacro(MorphTime, double, 0.0, 1.0);
  vtkGetMacro(MorphTime, double);
  ///@}

  ///@{
  /**
   * Number of time steps reported (evenly spaced on [0, 1]). Default 21.
   */
  vtkSetClampMacro(NumberOfTimeSteps, int, 2, 100000);
  vtkGetMacro(NumberOfTimeSteps, int);
  ///@}

  ///@{
  /**
   * Align the target rigidly onto the source first (Kabsch, never a
   * reflection). Default on: without it even a rigid motion is morphed
   * non-isometrically, since SLERP of normals is not a rigid rotation.
   */
  vtkSetMacro(Alignment, bool);
  vtkGetMacro(Alignment, bool);
  vtkBooleanMacro(Alignment, bool);
  ///@}

  ///@{
  /**
   * Carry the morph along the rigid motion between the poses, interpolated
   * (rotation by quaternion SLERP about the source's centroid, the centroid
   * moved linearly), so that t = 0 is the source and t = 1 the target, each
   * in its own place. Default on. Off: the morph stays in the source's
   * place and ends at the target aligned onto the source. No effect without
   * Alignment.
   */
  vtkSetMacro(InterpolateRigidMotion, bool);
  vtkGetMacro(InterpolateRigidMotion, bool);
  vtkBooleanMacro(InterpolateRigidMotion, bool);
  ///@}

  ///@{
  /**
   * Continue the morph past its poses for a requested time outside [0, 1]:
   * lengths linearly (kept above a thousandth of the shorter pose's),
   * normals, bone directions and the rigid motion along their great
   * circles; point and cell arrays hold their end values. Default off: the
   * morph holds its end poses.
   */
  vtkSetMacro(Extrapolate, bool);
  vtkGetMacro(Extrapolate, bool);
  vtkBooleanMacro(Extrapolate, bool);
  ///@}

  ///@{
  /**
   * Morph method. Default REFINED: the deformation-gradient frame followed by
   * RefinementIterations as-rigid-as-possible iterations toward the triangles
   * with the shape space's interpolated edge lengths, the most isometric of
   * the methods on every measured pair (see the benchmark report).
   */
  vtkSetClampMacro(Method, int, SHAPE_SPACE, REFINED);
  vtkGetMacro(Method, int);
  void SetMethodToShapeSpace() { this->SetMethod(SHAPE_SPACE); }
  void SetMethodToLinear() { this->SetMethod(LINEAR); }
  void SetMethodToDeformationGradient() { this->SetMethod(DEFORMATION_GRADIENT); }
  void SetMethodToRefined() { this->SetMethod(REFINED); }
  ///@}

  ///@{
  /**
   * REFINED only: the number of refinement iterations (each one closed-form
   * rotation fit per triangle and one back-substitution). Default 10, chosen
   * from the benchmark's quality/time curve: with the acceleration, as
   * accurate as 30 plain iterations, at about twice the cost of 5.
   */
  vtkSetClampMacro(RefinementIterations, int, 0, 1000);
  vtkGetMacro(RefinementIterations, int);
  ///@}

  ///@{
  /**
   * REFINED only: how many past iterations the Anderson acceleration of the
   * refinement combines. Default 5; 0 runs the plain local/global
   * iterations, which need several times more iterations for the same
   * accuracy (see the benchmark report). Each accelerated step is
   * over-relaxed: it goes 1.8 times as far as the combination's own step.
   * An accelerated step that raises the energy is replaced by the plain
   * one, so the energy never rises.
   */
  vtkSetClampMacro(AccelerationHistory, int, 0, 20);
  vtkGetMacro(AccelerationHistory, int);
  ///@}

  ///@{
  /**
   * REFINED only: iterations of the middle frame (t = 1/2), refined once when
   * the poses are set up, for every frame to start from: each triangle of the
   * deformation-gradient frame is moved by what the middle frame's differs
   * by, carried along with its rotation and weighted 4 t (1 - t). Default 0
   * (frames start from the deformation-gradient frame). 12, with 4
   * RefinementIterations, is more accurate than the default at t = 0.25 and
   * 0.5, at under three quarters of its time a frame, for a longer set-up; but
   * the morph is then less continuous in the poses: noise on a pose moves it
   * further (see the benchmark report). No effect on triangulated polygons
   * and skeletons, whose morphs are exact.
   */
  vtkSetClampMacro(MiddleFrameIterations, int, 0, 1000);
  vtkGetMacro(MiddleFrameIterations, int);
  ///@}

  ///@{
  /**
   * REFINED only: weight of the pull of each triangle's plane toward the
   * SLERP of its two normals, relative to the starting frame's residual
   * against the interpolated edge lengths (so one weight does the same on
   * poses near and far from isometric). 0 (default) fits lengths best; 0.2
   * with 30 iterations keeps normals closer to their interpolation than
   * plain iterations at the same length error, for about a third more
   * time a frame (the benchmark report).
   */
  vtkSetClampMacro(NormalWeight, double, 0.0, 10.0);
  vtkGetMacro(NormalWeight, double);
  ///@}

  ///@{
  /**
   * DEFORMATION_GRADIENT only: weights of the least-squares (Poisson) solve.
   * Default COTANGENT_WEIGHTS.
   */
  vtkSetClampMacro(StitchingWeights, int, UNIFORM_WEIGHTS, COTANGENT_WEIGHTS);
  vtkGetMacro(StitchingWeights, int);
  ///@}

  ///@{
  /**
   * Shape-space reconstruction. Default LEAST_SQUARES, several times more
   * isometric than PAPER on real meshes.
   */
  vtkSetClampMacro(Reconstruction, int, LEAST_SQUARES, PAPER);
  vtkGetMacro(Reconstruction, int);
  void SetReconstructionToLeastSquares() { this->SetReconstruction(LEAST_SQUARES); }
  void SetReconstructionToPaper() { this->SetReconstruction(PAPER); }
  ///@}

  ///@{
  /**
   * The spanning tree of the dual graph the shape space is rebuilt along:
   * DIHEDRAL_CHANGE (default, the paper's) or STABLE (from the connectivity
   * alone, so no pose changes it).
   */
  vtkSetClampMacro(ArcWeights, int, DIHEDRAL_CHANGE, STABLE);
  vtkGetMacro(ArcWeights, int);
  ///@}

  ///@{
  /**
   * PAPER only: the number of weighted candidate representatives (32 bytes
   * each) stored in all before nearby candidates are merged. Default 2^22
   * (128 MiB), enough to keep meshes like the hand exact.
   */
  vtkSetClampMacro(CandidateBudget, vtkIdType, 1024, VTK_ID_MAX);
  vtkGetMacro(CandidateBudget, vtkIdType);
  ///@}

  ///@{
  /**
   * Skeletons: the joint to root its tree at; -1 (default) roots every tree
   * at its lowest-numbered point. Other trees keep the default.
   */
  vtkSetClampMacro(RootPoint, vtkIdType, -1, VTK_ID_MAX);
  vtkGetMacro(RootPoint, vtkIdType);
  ///@}

  ///@{
  /**
   * Precision of the output points: vtkAlgorithm::DEFAULT_PRECISION (as the
   * source's points), SINGLE_PRECISION or DOUBLE_PRECISION.
   */
  vtkSetClampMacro(OutputPointsPrecision, int, SINGLE_PRECISION, DEFAULT_PRECISION);
  vtkGetMacro(OutputPointsPrecision, int);
  ///@}

protected:
  vtkIsometricMorph();
  ~vtkIsometricMorph() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  vtkTypeBool ProcessRequest(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  virtual int RequestDataObject(vtkInformation*, vtkInformationVector**, vtkInformationVector*);
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double MorphTime = 0.5;
  int NumberOfTimeSteps = 21;
  bool Alignment = true;
  bool InterpolateRigidMotion = true;
  bool Extrapolate = false;
  int Method = REFINED;
  int RefinementIterations = 10;
  int AccelerationHistory = 5;
  int MiddleFrameIterations = 0;
  double NormalWeight = 0.0;
  int Reconstruction = LEAST_SQUARES;
  int ArcWeights = DIHEDRAL_CHANGE;
  vtkIdType CandidateBudget = vtkIdType(1) << 22;
  vtkIdType RootPoint = -1;
  int StitchingWeights = COTANGENT_WEIGHTS;
  int OutputPointsPrecision = DEFAULT_PRECISION;

private:
  vtkIsometricMorph(const vtkIsometricMorph&) = delete;
  void operator=(const vtkIsometricMorph&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
