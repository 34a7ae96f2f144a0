// SPDX-License-Identifier: BSD-3-Clause
#include "pqIsometricMorphStarter.h"

#include "vtkSMSettings.h"

void pqIsometricMorphStarter::onStartup()
{
  // ParaView's per-array lookup-table defaults (".array_lookup_tables.<array>"),
  // read when the array's colour map is first made. Cool to Warm over
  // [0, 0.05]; AutomaticRescaleRangeMode -1 is "Never".
  const char* const settings = R"json({
    "array_lookup_tables": {
      "EdgeLengthDeviation": {
        "PVLookupTable": {
          "AutomaticRescaleRangeMode": -1,
          "RGBPoints": [0.0, 0.231373, 0.298039, 0.752941,
                        0.025, 0.865003, 0.865003, 0.865003,
                        0.05, 0.705882, 0.0156863, 0.14902]
        }
      }
    }
  })json";
  vtkSMSettings::GetInstance()->AddCollectionFromString(settings, 0.5);
}
