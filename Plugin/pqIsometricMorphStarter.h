// SPDX-License-Identifier: BSD-3-Clause
// Runs when the ParaView client loads the plugin: gives the morph's
// deviation array a colour map that suits it. ParaView's automatic range
// would be taken from the first frame shown, and at a keyframe (t = 0) the
// deviations are round-off, about 1e-12, so every later frame would be
// saturated. Relative edge-length deviations of a good morph lie within a
// few percent: the map spans [0, 0.05], white to red, and is not rescaled automatically
// (Rescale to Data Range still does, on request). Given at a priority below
// user and site settings, so that either overrides it.
#ifndef pqIsometricMorphStarter_h
#define pqIsometricMorphStarter_h

#include <QObject>

class pqIsometricMorphStarter : public QObject
{
  Q_OBJECT

public:
  explicit pqIsometricMorphStarter(QObject* parent = nullptr)
    : QObject(parent)
  {
  }
  void onStartup();
  void onShutdown() {}
};

#endif
