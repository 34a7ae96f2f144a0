// SPDX-License-Identifier: BSD-3-Clause
#include "ParallelPieces.h"

#include "vtkMultiProcessController.h"

namespace imorph
{
bool OnSeveralRanks()
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  return controller && controller->GetNumberOfProcesses() > 1;
}
}
