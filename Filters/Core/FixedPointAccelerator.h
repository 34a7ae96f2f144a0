// SPDX-License-Identifier: BSD-3-Clause
// An acceleration of the refinement's fixed-point iteration x <- G(x) (one
// local step and one global solve): from the iterates and their images it
// proposes the next iterate, which the refinement keeps unless it raises
// the energy (the safeguard, IsometricRefinement.cxx), falling back on the
// plain image. Chosen once per frame from RefinementOptions::Acceleration.
#ifndef imorph_FixedPointAccelerator_h
#define imorph_FixedPointAccelerator_h

#include "MeshTypes.h"

namespace imorph
{
class FixedPointAccelerator
{
public:
  virtual ~FixedPointAccelerator() = default;

  /// Given an iterate x and its image g = G(x), replaces g by the
  /// accelerated next iterate; returns whether it did. The first call (and
  /// the first after Restart) leaves g as it is.
  virtual bool Accelerate(const Points& x, Points& g) = 0;

  /// The image g given to the last Accelerate, as it was before the
  /// acceleration replaced it (the plain step to fall back on).
  virtual void LastImage(Points& into) const = 0;

  /// Forgets the history (after a rejected step).
  virtual void Restart() = 0;
};
}

#endif
