// SPDX-License-Identifier: BSD-3-Clause
#include "MorphMethod.h"

#include <limits>

namespace imorph
{
void ReportProgress(const ProgressCallback& progress, double value)
{
  if (progress && !progress(value))
  {
    throw Aborted();
  }
}

double MorphFrame::Statistic(const std::string& name) const
{
  for (const auto& [key, value] : this->Statistics)
  {
    if (key == name)
    {
      return value;
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}
}
