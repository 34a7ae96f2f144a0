// SPDX-License-Identifier: BSD-3-Clause
// The assertions every C++ test uses, core and filter tests alike: a failed
// check prints what was expected and what came and is counted; Finish turns
// the count into the test's exit code. No VTK, no core headers.
#ifndef imorph_TestChecks_h
#define imorph_TestChecks_h

#include <cstdio>
#include <iostream>
#include <string>

namespace imorph
{
namespace test
{
inline int& Failures()
{
  static int failures = 0;
  return failures;
}

/// Records a failure with a message unless `ok`.
inline bool Check(bool ok, const std::string& what)
{
  if (!ok)
  {
    std::cerr << "FAILED: " << what << "\n";
    ++Failures();
  }
  return ok;
}

inline std::string Num(double v)
{
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.6g", v);
  return buf;
}

/// `value <= bound`, reporting both.
inline bool CheckAtMost(double value, double bound, const std::string& what)
{
  return Check(value <= bound, what + ": expected at most " + Num(bound) + ", got " + Num(value));
}

inline int Finish(const char* name)
{
  if (Failures() == 0)
  {
    std::cout << name << ": all checks passed\n";
    return 0;
  }
  std::cerr << name << ": " << Failures() << " check(s) failed\n";
  return 1;
}
}
}

#endif
