// SPDX-License-Identifier: BSD-3-Clause
// Under MPI (pvbatch, pvserver) every rank runs the filter on its own piece
// of the data, and a piece can be empty: a serial reader gives rank 0
// everything and the other ranks nothing. That is the normal state of a
// rank, not an error.
#ifndef imorph_ParallelPieces_h
#define imorph_ParallelPieces_h

#include <string>
#include <utility>
#include <vector>

namespace imorph
{
/// Whether the pipeline runs on several ranks (the global controller's).
bool OnSeveralRanks();

/// On how many ranks the piece has points: every rank must call it for the
/// same request (the filters run on every rank together). 1 when serial.
int RanksHolding(bool holdsPoints);

/// The error for poses split over several ranks ("" when each lies whole on
/// one rank): the morph needs every pose whole, and gathering the pieces by
/// global point id is not built yet.
std::string SplitPosesProblem(const std::vector<std::pair<std::string, bool>>& poses);
}

#endif
