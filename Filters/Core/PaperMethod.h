// SPDX-License-Identifier: BSD-3-Clause
// The paper's shape space with the paper's own reconstruction (Section 5):
// candidates of every point placed along the dual tree and averaged. Slow
// by nature; here to reproduce the paper.
#ifndef imorph_PaperMethod_h
#define imorph_PaperMethod_h

#include "MorphMethod.h"
#include "PaperReconstruction.h"
#include "ShapeSpaceEncoding.h"

namespace imorph
{
class PaperMethod : public MorphMethod
{
public:
  PaperMethod(DualTree::ArcWeights weights, size_t candidateBudget)
    : Weights(weights)
    , Paper(candidateBudget)
  {
  }
  void Setup(const PosePair& poses, const ProgressCallback& progress) override;
  /// Statistics: the literal candidate counts of the paper's rule
  /// (MaxCandidatesPerPoint, TotalCandidates), what was stored
  /// (StoredCandidates), whether the budget forced merging (CandidatesMerged,
  /// 0 or 1) and ClampedPlacements.
  void Evaluate(double t, MorphFrame& frame, const ProgressCallback& progress) override;

private:
  DualTree::ArcWeights Weights;
  const MeshTopology* Topology = nullptr;
  EncodedPoses Encoded;
  std::vector<int> ThirdPoints;
  PaperReconstruction Paper;
};
}

#endif
