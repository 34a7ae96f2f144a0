// SPDX-License-Identifier: BSD-3-Clause
// The settings both filters share (vtkIsometricMorph and
// vtkIsometricTemporalInterpolator declare the same Set/Get methods), read
// into the core's options and printed in one place.
#ifndef imorph_MorphSettings_h
#define imorph_MorphSettings_h

#include "MorphOptions.h"
#include "PolyDataMorph.h"
#include "vtkIsometricMorph.h"

#include "vtkIndent.h"

#include <ostream>

namespace imorph
{
// The filter's setting constants are the core's enumerators, by value.
static_assert(vtkIsometricMorph::SHAPE_SPACE == static_cast<int>(imorph::Method::ShapeSpace) &&
    vtkIsometricMorph::LINEAR == static_cast<int>(imorph::Method::Linear) &&
    vtkIsometricMorph::DEFORMATION_GRADIENT == static_cast<int>(imorph::Method::DeformationGradient) &&
    vtkIsometricMorph::REFINED == static_cast<int>(imorph::Method::Refined),
  "MethodType and imorph::Method differ");
static_assert(vtkIsometricMorph::LEAST_SQUARES == static_cast<int>(imorph::Reconstruction::LeastSquares) &&
    vtkIsometricMorph::PAPER == static_cast<int>(imorph::Reconstruction::Paper),
  "ReconstructionType and imorph::Reconstruction differ");
static_assert(vtkIsometricMorph::UNIFORM_WEIGHTS == static_cast<int>(imorph::PoissonWeights::Uniform) &&
    vtkIsometricMorph::AREA_WEIGHTS == static_cast<int>(imorph::PoissonWeights::Area) &&
    vtkIsometricMorph::COTANGENT_WEIGHTS == static_cast<int>(imorph::PoissonWeights::Cotangent),
  "StitchingWeightType and imorph::PoissonWeights differ");
static_assert(vtkIsometricMorph::DIHEDRAL_CHANGE == static_cast<int>(imorph::DualTree::ArcWeights::DihedralChange) &&
    vtkIsometricMorph::STABLE == static_cast<int>(imorph::DualTree::ArcWeights::Stable),
  "ArcWeightType and imorph::DualTree::ArcWeights differ");

inline const char* const MethodNames[] = { "ShapeSpace", "Linear", "DeformationGradient", "Refined" };
inline const char* const ReconstructionNames[] = { "LeastSquares", "Paper" };
inline const char* const StitchingWeightNames[] = { "Uniform", "Area", "Cotangent" };
inline const char* const ArcWeightNames[] = { "DihedralChange", "Stable" };
inline const char* const PrecisionNames[] = { "Single", "Double", "Default" };

/// The morph's settings as the core takes them; the filters' setting
/// constants are the core's enumerators (checked above).
template <class Filter>
MorphOptions MorphOptionsOf(Filter* filter)
{
  MorphOptions options;
  options.Align = filter->GetAlignment();
  options.MorphMethod = static_cast<Method>(filter->GetMethod());
  options.MorphReconstruction = static_cast<Reconstruction>(filter->GetReconstruction());
  options.ArcWeighting = static_cast<DualTree::ArcWeights>(filter->GetArcWeights());
  options.GradientWeighting = static_cast<PoissonWeights>(filter->GetStitchingWeights());
  options.CandidateBudget = static_cast<size_t>(filter->GetCandidateBudget());
  options.Refinement.Iterations = filter->GetRefinementIterations();
  options.Refinement.AccelerationHistory = filter->GetAccelerationHistory();
  options.Refinement.MiddleIterations = filter->GetMiddleFrameIterations();
  options.Refinement.NormalWeight = filter->GetNormalWeight();
  options.RootPoint = static_cast<long long>(filter->GetRootPoint());
  return options;
}

/// Where frames go: `inPlace` carries them along the rigid motion between the poses.
template <class Filter>
FramePlacement FramePlacementOf(Filter* filter, bool inPlace)
{
  FramePlacement placement;
  placement.InterpolateRigidMotion = inPlace;
  placement.Precision = filter->GetOutputPointsPrecision();
  return placement;
}

/// Every shared setting, by name, as PrintSelf shows it.
template <class Filter>
void PrintMorphSettings(Filter* filter, std::ostream& os, vtkIndent indent)
{
  auto name = [](const char* const* names, int count, int value) {
    return value >= 0 && value < count ? names[value] : "?";
  };
  auto onOff = [](bool on) { return on ? "On" : "Off"; };
  os << indent << "Alignment: " << onOff(filter->GetAlignment()) << "\n";
  os << indent << "Extrapolate: " << onOff(filter->GetExtrapolate()) << "\n";
  os << indent << "Method: " << name(MethodNames, 4, filter->GetMethod()) << "\n";
  os << indent << "RefinementIterations: " << filter->GetRefinementIterations() << "\n";
  os << indent << "AccelerationHistory: " << filter->GetAccelerationHistory() << "\n";
  os << indent << "MiddleFrameIterations: " << filter->GetMiddleFrameIterations() << "\n";
  os << indent << "NormalWeight: " << filter->GetNormalWeight() << "\n";
  os << indent << "StitchingWeights: " << name(StitchingWeightNames, 3, filter->GetStitchingWeights()) << "\n";
  os << indent << "Reconstruction: " << name(ReconstructionNames, 2, filter->GetReconstruction()) << "\n";
  os << indent << "ArcWeights: " << name(ArcWeightNames, 2, filter->GetArcWeights()) << "\n";
  os << indent << "CandidateBudget: " << filter->GetCandidateBudget() << "\n";
  os << indent << "RootPoint: " << filter->GetRootPoint() << "\n";
  os << indent << "OutputPointsPrecision: " << name(PrecisionNames, 3, filter->GetOutputPointsPrecision()) << "\n";
}
}

#endif
