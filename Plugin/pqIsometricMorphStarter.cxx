// SPDX-License-Identifier: BSD-3-Clause
#include "pqIsometricMorphStarter.h"

#include "vtkSMSettings.h"

void pqIsometricMorphStarter::onStartup()
{
  // ParaView's per-array lookup-table defaults (".array_lookup_tables.<array>"),
  // read when the array's colour map is first made: white (exactly
  // isometric) to dark red over [0, 0.05], which stands out on ParaView's
  // dark background; AutomaticRescaleRangeMode -1 is "Never".
  const char* const settings = R"json({
    "array_lookup_tables": {
      "EdgeLengthDeviation": {
        "PVLookupTable": {
          "AutomaticRescaleRangeMode": -1,
          "RGBPoints": [0.0, 1.0, 1.0, 1.0,
                        0.025, 0.988, 0.573, 0.447,
                        0.05, 0.6, 0.0, 0.05]
        }
      }
    }
  })json";
  vtkSMSettings::GetInstance()->AddCollectionFromString(settings, 0.5);
}
