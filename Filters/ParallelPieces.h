// SPDX-License-Identifier: BSD-3-Clause
// Under MPI (pvbatch, pvserver) every rank runs the filter on its own piece
// of the data, and a piece can be empty: a serial reader gives rank 0
// everything and the other ranks nothing. That is the normal state of a
// rank, not an error.
#ifndef imorph_ParallelPieces_h
#define imorph_ParallelPieces_h

namespace imorph
{
/// Whether the pipeline runs on several ranks (the global controller's).
bool OnSeveralRanks();
}

#endif
