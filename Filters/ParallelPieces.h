// SPDX-License-Identifier: BSD-3-Clause
// Under MPI (pvbatch, pvserver) every rank runs the filter on its own piece
// of the data, and a piece can be empty: a serial reader gives rank 0
// everything and the other ranks nothing. That is the normal state of a
// rank, not an error. A pose split over several ranks (a partitioned file,
// RedistributeDataSet) is gathered whole by global point id, morphed on
// every rank, and each rank gets its own piece back.
#ifndef imorph_ParallelPieces_h
#define imorph_ParallelPieces_h

#include "vtkInformation.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <string>
#include <utility>
#include <vector>

namespace imorph
{
/// Whether the request `outInfo` is one rank's share of a pipeline run on
/// several ranks together: the global controller has several ranks and the
/// request asks for one piece of several. A rank that asks for the whole data
/// (piece 0 of 1, as a plain VTK pipeline does, or a script computing its own
/// frames) runs alone, and never waits for the others.
bool OnSeveralRanks(vtkInformation* outInfo);

/// On how many ranks the piece has points: every rank must call it for the
/// same request (the filters run on every rank together). 1 when serial.
int RanksHolding(vtkInformation* outInfo, bool holdsPoints);

/// Whether the poses (each given by whether this rank's piece has points)
/// must be gathered: one of them is split over several ranks, or they lie
/// on different ranks (a rank holds one but not another). Every rank must
/// ask about the same poses in the same order.
bool MustGather(vtkInformation* outInfo, const std::vector<bool>& holdsPoints);

/// A pose gathered whole, on every rank, from every rank's piece: points in
/// global point id order, cells in global cell id order (without
/// GlobalCellIds, in the order of their global point ids), each only once.
struct WholePose
{
  vtkSmartPointer<vtkPolyData> Whole;
  /// This rank's points and cells: their index in Whole.
  std::vector<vtkIdType> PointOfLocal, CellOfLocal;
};

/// Gathers a pose by its pieces' GlobalPointIds and GlobalCellIds, with the
/// float and double point and cell arrays that every piece holding points
/// has (the ones the morph blends). A pose on one rank alone needs no ids:
/// its own order is kept. Without GlobalCellIds the cells are ordered by
/// their points' global ids, which is the serial morph up to round-off, not
/// bit for bit. Every rank must call it for the same pose. Throws
/// InputError, on every rank, naming the pose when a split pose has no
/// global point ids or they do not number the points 0 .. N - 1.
WholePose GatherPose(vtkPolyData* piece, const std::string& name);

/// `output` is this rank's piece of the pose with the points, the arrays
/// (blended and the morph's own) and the field data of the whole morphed
/// frame `whole`; its points are of the precision asked (a
/// vtkAlgorithm precision: DEFAULT_PRECISION keeps the piece's type).
void ScatterFrame(
  vtkPolyData* whole, vtkPolyData* piece, const WholePose& map, int precision, vtkPolyData* output);
}

#endif
