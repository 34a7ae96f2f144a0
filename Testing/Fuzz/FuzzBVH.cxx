// SPDX-License-Identifier: BSD-3-Clause
// A seeded random fuzzer of the BVH parser (imorph::BVHMotion): random
// clips (hierarchies, channel orders, frames, layouts: tabs, CRLF line
// ends, braces on the name's line), each valid, with one planted defect, or
// randomly mangled (bytes cut, words dropped or replaced, lines repeated).
// A valid clip must be read whole, its frames finite. A planted defect must
// be refused with an InputError naming a line and the defect. A mangled clip
// may be read (its frames then finite) or refused naming a line. Anything
// else is a failure and makes the exit code non-zero. Also built with the
// sanitizers (./run.sh sanitize).
//
//   FuzzBVH [cases=400] [seed=1]
#include "BVHMotion.h"
#include "FuzzTally.h"

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <random>
#include <sstream>

using namespace imorph;

namespace
{
int Uniform(std::mt19937& rng, int lo, int hi)
{
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}

std::string Number(std::mt19937& rng)
{
  std::ostringstream s;
  s.precision(Uniform(rng, 1, 9));
  s << std::uniform_real_distribution<double>(-200.0, 200.0)(rng);
  return s.str();
}

struct Clip
{
  std::vector<std::string> Lines;
  int Joints = 0, Roots = 0, Channels = 0, Frames = 0;
  std::vector<size_t> ChannelLines; // lines holding CHANNELS with at least one name
};

void Joint(std::mt19937& rng, Clip& clip, const std::string& keyword, int depth, const std::string& indent)
{
  const bool end = keyword == "End";
  const bool braceOnLine = Uniform(rng, 0, 3) == 0;
  const std::string name = end ? "Site" : "J" + std::to_string(clip.Joints);
  clip.Lines.push_back(indent + keyword + " " + name + (braceOnLine ? " {" : ""));
  if (!braceOnLine)
  {
    clip.Lines.push_back(indent + "{");
  }
  ++clip.Joints;
  const std::string inner = indent + (Uniform(rng, 0, 1) ? "\t" : "  ");
  clip.Lines.push_back(inner + "OFFSET " + Number(rng) + " " + Number(rng) + " " + Number(rng));
  if (!end)
  {
    // A root usually has 6 channels, a joint 3; any order, sometimes none.
    std::vector<std::string> names = { "Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation" };
    std::shuffle(names.begin(), names.end(), rng);
    const int n = Uniform(rng, 0, 9) == 0 ? Uniform(rng, 0, 6) : depth == 0 ? 6 : 3;
    if (depth > 0 && n == 3)
    {
      names = { "Zrotation", "Xrotation", "Yrotation" };
      std::shuffle(names.begin(), names.end(), rng);
    }
    std::string line = inner + "CHANNELS " + std::to_string(n);
    for (int k = 0; k < n; ++k)
    {
      line += " " + names[k];
    }
    if (n > 0)
    {
      clip.ChannelLines.push_back(clip.Lines.size());
    }
    clip.Lines.push_back(line);
    clip.Channels += n;
    const int children = depth >= 6 ? 0 : Uniform(rng, 0, 3);
    for (int c = 0; c < children; ++c)
    {
      Joint(rng, clip, "JOINT", depth + 1, inner);
    }
    if (children == 0 || Uniform(rng, 0, 3) == 0)
    {
      Joint(rng, clip, "End", depth + 1, inner);
    }
  }
  clip.Lines.push_back(indent + "}");
}

Clip RandomClip(std::mt19937& rng)
{
  Clip clip;
  clip.Lines.push_back("HIERARCHY");
  clip.Roots = Uniform(rng, 0, 9) == 0 ? 2 : 1;
  for (int r = 0; r < clip.Roots; ++r)
  {
    Joint(rng, clip, "ROOT", 0, "");
  }
  clip.Lines.push_back("MOTION");
  clip.Frames = Uniform(rng, 0, 5);
  clip.Lines.push_back(std::string("Frames:") + (Uniform(rng, 0, 3) ? " " : "") + std::to_string(clip.Frames));
  clip.Lines.push_back("Frame Time: " + std::to_string(0.001 + 0.1 * Uniform(rng, 0, 10)));
  for (int f = 0; f < clip.Frames && clip.Channels > 0; ++f)
  {
    std::string line;
    for (int c = 0; c < clip.Channels; ++c)
    {
      line += (c ? " " : "") + Number(rng);
    }
    clip.Lines.push_back(line + (Uniform(rng, 0, 3) ? "" : " "));
  }
  return clip;
}

std::string Text(const std::vector<std::string>& lines, bool crlf)
{
  std::string text;
  for (const std::string& line : lines)
  {
    text += line + (crlf ? "\r\n" : "\n");
  }
  return text;
}

// One planted defect, the words its refusal must contain and the line it
// must name; false if this clip has nothing to plant it in.
bool Plant(std::mt19937& rng, Clip& clip, std::string& defect, size_t& line)
{
  const size_t motion = clip.Lines.size() - (clip.Channels > 0 ? clip.Frames : 0) - 3;
  switch (Uniform(rng, 0, 6))
  {
    case 0: // a truncated MOTION block
      if (clip.Frames == 0 || clip.Channels == 0)
        return false;
      clip.Lines.pop_back();
      line = clip.Lines.size(); // the file ends there
      defect = "the MOTION block ends after";
      return true;
    case 1: // a frame with a value missing (not its only one: a blank line is no frame)
    {
      if (clip.Frames == 0 || clip.Channels < 2)
        return false;
      line = clip.Lines.size() - static_cast<size_t>(Uniform(rng, 0, clip.Frames - 1));
      std::string& text = clip.Lines[line - 1];
      while (!text.empty() && text.back() == ' ')
        text.pop_back();
      text = text.substr(0, text.find_last_of(' ') == std::string::npos ? 0 : text.find_last_of(' '));
      defect = "values, but the HIERARCHY has";
      return true;
    }
    case 2: // an unknown channel name
    {
      if (clip.ChannelLines.empty())
        return false;
      line = clip.ChannelLines[Uniform(rng, 0, static_cast<int>(clip.ChannelLines.size()) - 1)] + 1;
      std::string& text = clip.Lines[line - 1];
      text.replace(text.find("tion") + 1, 1, "x"); // Xrotation -> Xroxation
      defect = "unknown channel";
      return true;
    }
    case 3: // a CHANNELS line one name short
    {
      if (clip.ChannelLines.empty())
        return false;
      line = clip.ChannelLines[Uniform(rng, 0, static_cast<int>(clip.ChannelLines.size()) - 1)] + 1;
      std::string& text = clip.Lines[line - 1];
      text = text.substr(0, text.find_last_of(' '));
      defect = "channels";
      return true;
    }
    case 4: // a value that is not a number
    {
      if (clip.Frames == 0 || clip.Channels == 0)
        return false;
      line = clip.Lines.size() - static_cast<size_t>(Uniform(rng, 0, clip.Frames - 1));
      std::string& text = clip.Lines[line - 1];
      text = (Uniform(rng, 0, 1) ? "x" : "1.5.5") + text.substr(text.find(' ') == std::string::npos ? text.size() : text.find(' '));
      defect = "is not a number";
      return true;
    }
    case 5: // the last root's '}' missing
      clip.Lines.erase(clip.Lines.begin() + static_cast<std::ptrdiff_t>(motion) - 1);
      line = motion; // MOTION, one line up
      defect = "is never closed";
      return true;
    default: // one '}' too many
      clip.Lines.insert(clip.Lines.begin() + static_cast<std::ptrdiff_t>(motion), "}");
      line = motion + 1;
      defect = "without its '{'";
      return true;
  }
}

// Random damage: bytes cut, a word dropped or replaced, a line repeated or removed.
std::string Mangle(std::mt19937& rng, std::string text)
{
  const int edits = Uniform(rng, 1, 3);
  for (int e = 0; e < edits && !text.empty(); ++e)
  {
    const size_t at = static_cast<size_t>(Uniform(rng, 0, static_cast<int>(text.size()) - 1));
    switch (Uniform(rng, 0, 4))
    {
      case 0:
        text.resize(at);
        break;
      case 1:
        text.erase(at, static_cast<size_t>(Uniform(rng, 1, 12)));
        break;
      case 2:
      {
        const char* junk[] = { "{", "}", "nan", "1e999", "-", "JOINT", "End", "MOTION", "CHANNELS 7", "\0", "\x80\xff",
          "OFFSET", "Frames: 99999999999", "Frame Time: 0" };
        text.insert(at, std::string(" ") + junk[Uniform(rng, 0, 13)] + " ");
        break;
      }
      case 3:
        text[at] = static_cast<char>(Uniform(rng, 0, 255));
        break;
      default:
      {
        const size_t begin = text.rfind('\n', at) == std::string::npos ? 0 : text.rfind('\n', at) + 1;
        const size_t end = text.find('\n', at);
        const std::string line = text.substr(begin, end == std::string::npos ? std::string::npos : end - begin + 1);
        text.insert(begin, line);
        break;
      }
    }
  }
  return text;
}

bool FramesFinite(const BVHMotion& m)
{
  for (int f = 0; f < m.NumberOfFrames(); ++f)
  {
    if (!m.Pose(f, 1.0).allFinite())
      return false;
  }
  return m.ZeroPose(1.0).allFinite();
}

// A refusal of mangled text: an InputError naming "fuzz.bvh: line N" (N within the file) or the empty file.
bool NamesALine(const std::string& message, size_t lines)
{
  if (message == "fuzz.bvh: the file is empty (a BVH file starts with HIERARCHY)")
  {
    return true;
  }
  const std::string prefix = "fuzz.bvh: line ";
  if (message.compare(0, prefix.size(), prefix) != 0)
  {
    return false;
  }
  const long line = std::atol(message.c_str() + prefix.size());
  return line >= 1 && static_cast<size_t>(line) <= lines + 1;
}
}

int main(int argc, char* argv[])
{
  const int cases = argc > 1 ? std::atoi(argv[1]) : 400;
  const unsigned seed = argc > 2 ? static_cast<unsigned>(std::atoi(argv[2])) : 1u;
  std::mt19937 rng(seed);
  fuzz::Tally tally;
  int mangledRead = 0, mangledRefused = 0;
  for (int k = 0; k < cases; ++k)
  {
    Clip clip = RandomClip(rng);
    const int kind = Uniform(rng, 0, 2); // valid, planted defect, mangled
    std::string defect;
    size_t defectLine = 0;
    if (kind == 1 && !Plant(rng, clip, defect, defectLine))
    {
      continue;
    }
    std::string text = Text(clip.Lines, Uniform(rng, 0, 3) == 0);
    const std::string hazard = kind == 0 ? "valid" : kind == 1 ? "defect '" + defect + "'" : "mangled";
    if (kind == 2)
    {
      text = Mangle(rng, text);
    }
    // Lines as the parser counts them: ended by LF, CR LF or a lone CR.
    size_t lines = 1;
    for (size_t i = 0; i < text.size(); ++i)
    {
      lines += text[i] == '\n' || (text[i] == '\r' && (i + 1 == text.size() || text[i + 1] != '\n'));
    }
    try
    {
      std::istringstream in(text);
      const BVHMotion motion = BVHMotion::Read(in, "fuzz.bvh");
      if (kind == 1)
      {
        tally.Fail(k, hazard, "the defect was not refused");
      }
      else if (!FramesFinite(motion))
      {
        tally.Fail(k, hazard, "a frame that is not finite");
      }
      else if (kind == 0 && (static_cast<int>(motion.Joints().size()) != clip.Joints ||
                              motion.NumberOfFrames() != clip.Frames || motion.NumberOfChannels() != clip.Channels ||
                              static_cast<int>(motion.Bones().size()) != clip.Joints - clip.Roots))
      {
        tally.Fail(k, hazard, "read other joints, frames, channels or bones than written");
      }
      else
      {
        ++(kind == 2 ? mangledRead : tally.Morphed);
      }
    }
    catch (const InputError& e)
    {
      if (kind == 2)
      {
        NamesALine(e.what(), lines) ? void(++mangledRefused)
                                    : tally.Fail(k, hazard, std::string("refused without a line: ") + e.what());
      }
      else
      {
        const std::string where = "fuzz.bvh: line " + std::to_string(defectLine) + ": ";
        if (kind == 1 && std::string(e.what()).compare(0, where.size(), where) != 0)
        {
          tally.Fail(k, hazard, "refused naming another line than " + std::to_string(defectLine) + ": " + e.what());
        }
        else
        {
          tally.Refusal(k, hazard, defect, e.what());
        }
      }
    }
    catch (const std::exception& e)
    {
      tally.Fail(k, hazard, std::string("failed with an internal error: ") + e.what());
    }
  }
  std::cout << "FuzzBVH: " << tally.Morphed << " valid clips read, " << tally.Refused
            << " planted defects refused naming the defect and its line, " << mangledRead << " mangled clips read and "
            << mangledRefused << " refused naming a line, " << tally.Failures << " failures\n";
  tally.PrintFailures();
  return tally.Failures == 0 ? 0 : 1;
}
