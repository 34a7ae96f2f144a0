// SPDX-License-Identifier: BSD-3-Clause
#include "ParallelPieces.h"

#include "vtkCommunicator.h"
#include "vtkMultiProcessController.h"

namespace imorph
{
bool OnSeveralRanks()
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  return controller && controller->GetNumberOfProcesses() > 1;
}

int RanksHolding(bool holdsPoints)
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (!controller || controller->GetNumberOfProcesses() < 2)
  {
    return holdsPoints ? 1 : 0;
  }
  int mine = holdsPoints ? 1 : 0, all = 0;
  controller->AllReduce(&mine, &all, 1, vtkCommunicator::SUM_OP);
  return all;
}

std::string SplitPosesProblem(const std::vector<std::pair<std::string, bool>>& poses)
{
  if (!OnSeveralRanks())
  {
    return "";
  }
  // Every rank asks about every pose, in the same order, so that none waits.
  std::string problem;
  for (const auto& [name, holdsPoints] : poses)
  {
    const int ranks = RanksHolding(holdsPoints);
    if (ranks > 1 && problem.empty())
    {
      problem = name + " is split over " + std::to_string(ranks) +
        " ranks; the morph needs each pose whole on one rank (gathering pieces by global point id is not "
        "supported yet): read the poses with serial readers, without RedistributeDataSet or partitioned files";
    }
  }
  return problem;
}
}
