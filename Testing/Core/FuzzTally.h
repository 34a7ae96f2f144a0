// SPDX-License-Identifier: BSD-3-Clause
// The fuzzers' count of outcomes: cases morphed, defects refused by name,
// and failures, tallied by hazard and by the kind of failure so that a long
// run says what broke without printing every case.
#ifndef imorph_FuzzTally_h
#define imorph_FuzzTally_h

#include <iostream>
#include <map>
#include <string>

namespace imorph
{
namespace fuzz
{
struct Tally
{
  int Morphed = 0, Refused = 0, Failures = 0;
  std::map<std::string, int> FailuresByHazard;

  /// Counts a failure of case k; the first 20 are printed whole.
  void Fail(int k, const std::string& hazard, const std::string& what)
  {
    if (++this->Failures <= 20)
    {
      std::cerr << "case " << k << " (" << hazard << "): " << what << "\n";
    }
    // The kind of failure: the message's first words.
    ++this->FailuresByHazard[hazard + ": " + what.substr(0, what.find_first_of(":'0123456789"))];
  }

  /// A refusal with `message`: right only if the case has a defect and the message names it.
  void Refusal(int k, const std::string& hazard, const std::string& defect, const std::string& message)
  {
    if (defect.empty())
    {
      this->Fail(k, hazard, "a valid input was refused: " + message);
    }
    else if (message.find(defect) == std::string::npos)
    {
      this->Fail(k, hazard, "refused with '" + message + "', which does not name '" + defect + "'");
    }
    else
    {
      ++this->Refused;
    }
  }

  /// One line per hazard and kind of failure.
  void PrintFailures() const
  {
    for (const auto& [hazard, count] : this->FailuresByHazard)
    {
      std::cout << "  " << count << " failures with: " << hazard << "\n";
    }
  }
};
}
}

#endif
