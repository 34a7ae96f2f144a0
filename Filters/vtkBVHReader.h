// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkBVHReader
 * @brief   read a BVH motion-capture clip as a skeleton, one time step per frame
 *
 * vtkBVHReader reads the Biovision Hierarchy (.bvh) files that CMU, Mixamo,
 * Bandai-Namco and most motion-capture tools export. The output is
 * polydata with one point per joint and end site, in the order the
 * HIERARCHY lists them, and one line cell per (parent, child) pair: a
 * skeleton that vtkIsometricMorph and vtkIsometricTemporalInterpolator
 * morph with exact bone lengths.
 *
 * Point data: "JointName" (strings; an end site is "<joint> End Site"),
 * "Depth" (0 for a root) and "Parent" (the parent's point index, -1 for a
 * root), and "JointId" (the point index, flagged as global ids, so that
 * redistributing filters keep joints apart that happen to coincide). Field
 * data: "FrameTime" (the file's seconds per frame) and "Frame" (the frame
 * shown; -1 for the zero pose).
 *
 * Time: one time step per frame read, frame f at f * FrameTime (every
 * FrameStride-th frame from frame 0). A requested time gives the frame at
 * or before it (the first frame before the clip, the last after it), by
 * forward kinematics: the HIERARCHY's offsets and the frame's channels,
 * Euler rotations in the order the channels list them (degrees), position
 * channels replacing the offset's coordinates (imorph::BVHMotion).
 *
 * RestPose other than NO_REST_POSE outputs that one pose without time
 * steps: frame 0 (many clips start in their calibration pose) or the zero
 * pose (the HIERARCHY's own: no rotation, every joint at its OFFSET, root
 * included; usually a T-pose). A clip without frames gives the zero pose.
 *
 * Bad files are refused with an error naming the file and the line (a
 * truncated MOTION block, a frame with the wrong number of values, an
 * unknown channel, a value that is not a number, unbalanced braces), and an
 * empty output. In parallel the whole skeleton is on piece 0.
 *
 * @sa vtkIsometricTemporalInterpolator vtkIsometricMorph
 */

#ifndef vtkBVHReader_h
#define vtkBVHReader_h

#include "IsometricMorphFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <memory> // For std::unique_ptr

class ISOMETRICMORPHFILTERS_EXPORT vtkBVHReader : public vtkPolyDataAlgorithm
{
public:
  static vtkBVHReader* New();
  vtkTypeMacro(vtkBVHReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The .bvh file.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /**
   * Factor on every position (a clip in centimetres read in metres: 0.01).
   * Default 1.
   */
  vtkSetClampMacro(Scale, double, 1e-6, 1e6);
  vtkGetMacro(Scale, double);
  ///@}

  ///@{
  /**
   * Every FrameStride-th frame becomes a time step, from frame 0 (times
   * stay the frames' own). Default 1: every frame.
   */
  vtkSetClampMacro(FrameStride, int, 1, 1000000);
  vtkGetMacro(FrameStride, int);
  ///@}

  enum RestPoseType
  {
    NO_REST_POSE = 0, ///< the motion, one time step per frame
    FIRST_FRAME = 1,  ///< frame 0 alone
    ZERO_POSE = 2     ///< no rotation, every joint at its OFFSET
  };

  ///@{
  /// NO_REST_POSE (default), FIRST_FRAME or ZERO_POSE.
  vtkSetClampMacro(RestPose, int, NO_REST_POSE, ZERO_POSE);
  vtkGetMacro(RestPose, int);
  ///@}

  ///@{
  /// The clip's frames and seconds per frame (after UpdateInformation; 0 if unread).
  int GetNumberOfFrames() const;
  double GetFrameTime() const;
  ///@}

protected:
  vtkBVHReader();
  ~vtkBVHReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  double Scale = 1.0;
  int FrameStride = 1;
  int RestPose = NO_REST_POSE;

private:
  vtkBVHReader(const vtkBVHReader&) = delete;
  void operator=(const vtkBVHReader&) = delete;

  /// Reads the file unless it was read already and not written since; false
  /// (with an error given) for a bad or missing file.
  bool ReadMotion();

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
