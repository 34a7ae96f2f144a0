// SPDX-License-Identifier: BSD-3-Clause
#include "BVHMotion.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <climits>
#include <cmath>
#include <sstream>

namespace imorph
{
namespace
{
// Deeper nesting is no skeleton, and would exhaust the stack.
constexpr int MaxDepth = 1000;

// Words of the file, one line at a time, each knowing its line number.
class Words
{
public:
  Words(std::istream& in, const std::string& source)
    : In(in)
    , Source(source)
  {
  }

  [[noreturn]] void Fail(int line, const std::string& what) const
  {
    throw InputError(this->Source + ": line " + std::to_string(line) + ": " + what);
  }

  /// The next word, reading on past line ends; false at the end of the file.
  bool Next(std::string& word)
  {
    while (this->Index >= this->Line.size())
    {
      if (!this->ReadLine())
      {
        return false;
      }
    }
    word = this->Line[this->Index++];
    return true;
  }

  /// The next word, or an error saying what the file ended without.
  std::string Expect(const std::string& what)
  {
    std::string word;
    if (!this->Next(word))
    {
      this->Fail(this->LineNumber, "the file ends where " + what + " was expected");
    }
    return word;
  }

  /// The words left on the current line.
  std::vector<std::string> RestOfLine()
  {
    std::vector<std::string> rest(this->Line.begin() + static_cast<std::ptrdiff_t>(this->Index), this->Line.end());
    this->Index = this->Line.size();
    return rest;
  }

  /// The next line with any words on it (all of them); false at the end.
  bool NextLine(std::vector<std::string>& words)
  {
    do
    {
      if (!this->ReadLine())
      {
        return false;
      }
    } while (this->Line.empty());
    words.swap(this->Line); // the frame's words are read once, not copied
    this->Line.clear();
    this->Index = 0;
    return true;
  }

  /// The line of the word Next() or Expect() gave last.
  int Current() const { return this->LineNumber; }

  /// A finite number, or an error naming the word and what it should be.
  double Number(const std::string& word, const std::string& what) const
  {
    double value = 0.0;
    if (!ParseNumber(word, value))
    {
      this->NotANumber(word, what);
    }
    return value;
  }

  [[noreturn]] void NotANumber(const std::string& word, const std::string& what) const
  {
    this->Fail(this->LineNumber, "'" + word + "' is not a number (" + what + ")");
  }

  /// Whether `word` is a finite number, into `value` (no locale: '.' always).
  static bool ParseNumber(const std::string& word, double& value)
  {
    const bool plus = word.size() > 1 && word[0] == '+' && (std::isdigit(static_cast<unsigned char>(word[1])) || word[1] == '.');
    const char* begin = word.data() + (plus ? 1 : 0);
    const char* end = word.data() + word.size();
    const auto [stop, error] = std::from_chars(begin, end, value);
    return error == std::errc() && stop == end && std::isfinite(value) && begin != end;
  }

private:
  bool ReadLine()
  {
    // A line ends at LF, CR LF or a lone CR (old Mac files).
    if (this->Pending.empty())
    {
      std::string text;
      if (!std::getline(this->In, text))
      {
        return false;
      }
      if (this->LineNumber == 0 && text.compare(0, 3, "\xEF\xBB\xBF") == 0)
      {
        text.erase(0, 3); // a UTF-8 byte-order mark
      }
      if (!text.empty() && text.back() == '\r')
      {
        text.pop_back();
      }
      for (size_t end; (end = text.rfind('\r')) != std::string::npos; text.erase(end))
      {
        this->Pending.push_back(text.substr(end + 1));
      }
      this->Pending.push_back(text);
    }
    const std::string text = std::move(this->Pending.back());
    this->Pending.pop_back();
    ++this->LineNumber;
    this->Line.clear();
    this->Index = 0;
    std::istringstream split(text);
    std::string word;
    while (split >> word)
    {
      this->Line.push_back(word);
    }
    return true;
  }

  std::istream& In;
  const std::string& Source;
  std::vector<std::string> Line;
  std::vector<std::string> Pending; // the rest of a line split at lone CRs, last first
  size_t Index = 0;
  int LineNumber = 0;
};

// The format's words, in any case (exporters differ).
bool Is(const std::string& word, const char* keyword)
{
  size_t k = 0;
  for (; keyword[k] && k < word.size(); ++k)
  {
    if (std::tolower(static_cast<unsigned char>(word[k])) != std::tolower(static_cast<unsigned char>(keyword[k])))
    {
      return false;
    }
  }
  return !keyword[k] && k == word.size();
}

bool IsKeyword(const std::string& w)
{
  return Is(w, "ROOT") || Is(w, "JOINT") || Is(w, "End") || Is(w, "OFFSET") || Is(w, "CHANNELS") || w == "{" ||
    w == "}" || Is(w, "MOTION");
}

bool ParseChannel(const std::string& word, BVHChannel& channel)
{
  if (word.size() != 9)
  {
    return false;
  }
  std::string kind = word.substr(1);
  std::transform(kind.begin(), kind.end(), kind.begin(), [](unsigned char c) { return std::tolower(c); });
  const char axis = static_cast<char>(std::toupper(static_cast<unsigned char>(word[0])));
  if ((kind != "position" && kind != "rotation") || axis < 'X' || axis > 'Z')
  {
    return false;
  }
  channel.Rotation = kind == "rotation";
  channel.Axis = axis - 'X';
  return true;
}

// The parser of the HIERARCHY block: one joint (or end site) and, within
// its braces, its children.
class Hierarchy
{
public:
  Hierarchy(Words& words, std::vector<BVHJoint>& joints)
    : In(words)
    , Joints(joints)
  {
  }

  /// After ROOT, JOINT or "End": reads the joint's name, its block and its children.
  void Joint(const std::string& keyword, int parent, int depth)
  {
    const int line = this->In.Current();
    BVHJoint joint;
    joint.Parent = parent;
    joint.Depth = depth;
    joint.EndSite = Is(keyword, "End");
    if (depth > MaxDepth)
    {
      this->In.Fail(line, "joints nested deeper than " + std::to_string(MaxDepth));
    }
    // The name: the rest of the line up to an opening brace.
    std::vector<std::string> rest = this->In.RestOfLine();
    bool braceOnLine = false;
    std::string name;
    for (size_t k = 0; k < rest.size(); ++k)
    {
      if (rest[k] == "{")
      {
        if (k + 1 < rest.size())
        {
          this->In.Fail(line, "'" + rest[k + 1] + "' after the '{' of " + keyword + " (one item per line)");
        }
        braceOnLine = true;
        break;
      }
      name += (name.empty() ? "" : " ") + rest[k];
    }
    if (joint.EndSite)
    {
      // "End Site", sometimes followed by a name, which is not used.
      if (!Is(name.substr(0, name.find(' ')), "Site"))
      {
        this->In.Fail(line, "'End' must be followed by 'Site'");
      }
      joint.Name = this->Joints[parent].Name + " End Site";
    }
    else if (name.empty())
    {
      this->In.Fail(line, keyword + " without a name");
    }
    else
    {
      joint.Name = name;
    }
    const std::string what = (joint.EndSite ? std::string("the End Site of ") + this->Joints[parent].Name
                                            : (Is(keyword, "ROOT") ? "ROOT " : "JOINT ") + joint.Name);
    if (!braceOnLine)
    {
      const std::string brace = this->In.Expect("the '{' of " + what);
      if (brace != "{")
      {
        this->In.Fail(this->In.Current(), "'" + brace + "' where the '{' of " + what + " was expected");
      }
    }
    const int open = this->In.Current();
    const int index = static_cast<int>(this->Joints.size());
    joint.FirstChannel = this->Channels;
    this->Joints.push_back(joint);
    bool haveOffset = false, haveChannels = false;
    for (;;)
    {
      std::string word;
      if (!this->In.Next(word) || Is(word, "MOTION"))
      {
        this->In.Fail(this->In.Current(),
          "the '{' of line " + std::to_string(open) + " (" + what + ") is never closed");
      }
      if (word == "}")
      {
        break;
      }
      if (Is(word, "OFFSET"))
      {
        if (haveOffset)
        {
          this->In.Fail(this->In.Current(), what + " has a second OFFSET");
        }
        Vec3 offset;
        for (int k = 0; k < 3; ++k)
        {
          offset[k] = this->In.Number(this->In.Expect("the OFFSET of " + what), "the OFFSET of " + what);
        }
        this->Joints[index].Offset = offset;
        haveOffset = true;
      }
      else if (Is(word, "CHANNELS") && !joint.EndSite)
      {
        if (haveChannels)
        {
          this->In.Fail(this->In.Current(), what + " has a second CHANNELS line");
        }
        this->ChannelList(what, index);
        haveChannels = true;
      }
      else if ((Is(word, "JOINT") || Is(word, "End")) && !joint.EndSite)
      {
        this->Joint(word, index, depth + 1);
      }
      else
      {
        this->In.Fail(this->In.Current(), "unexpected '" + word + "' in " + what);
      }
    }
    if (!haveOffset)
    {
      this->In.Fail(this->In.Current(), what + " has no OFFSET");
    }
  }

  int NumberOfChannels() const { return this->Channels; }

private:
  // After CHANNELS: the count, then that many channel names.
  void ChannelList(const std::string& what, int index)
  {
    const int line = this->In.Current();
    const std::string countWord = this->In.Expect("the channel count of " + what);
    int count = -1;
    const auto [stop, error] = std::from_chars(countWord.data(), countWord.data() + countWord.size(), count);
    if (error != std::errc() || stop != countWord.data() + countWord.size() || count < 0 || count > 6)
    {
      this->In.Fail(this->In.Current(), "CHANNELS needs a count from 0 to 6, not '" + countWord + "' (" + what + ")");
    }
    std::vector<BVHChannel>& channels = this->Joints[index].Channels;
    for (int k = 0; k < count; ++k)
    {
      const std::string word = this->In.Expect("channel " + std::to_string(k + 1) + " of " + what);
      BVHChannel channel;
      if (IsKeyword(word))
      {
        this->In.Fail(line,
          "CHANNELS " + std::to_string(count) + " of " + what + " lists " + std::to_string(k) + " channels");
      }
      if (!ParseChannel(word, channel))
      {
        this->In.Fail(this->In.Current(), "unknown channel '" + word + "' in " + what +
            " (Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation)");
      }
      for (const BVHChannel& c : channels)
      {
        if (c.Rotation == channel.Rotation && c.Axis == channel.Axis)
        {
          this->In.Fail(this->In.Current(), "channel '" + word + "' listed twice in " + what);
        }
      }
      channels.push_back(channel);
    }
    this->Channels += count;
  }

  Words& In;
  std::vector<BVHJoint>& Joints;
  int Channels = 0;
};

// "Frames: 12" or "Frames:12" (key "Frames:"); the text after the key.
std::string AfterKey(Words& in, const std::string& first, const std::string& key, const std::string& what)
{
  if (!Is(first.substr(0, key.size()), key.c_str()))
  {
    in.Fail(in.Current(), "'" + first + "' where '" + key + "' was expected");
  }
  return first.size() > key.size() ? first.substr(key.size()) : in.Expect(what);
}

Eigen::Matrix3d AxisRotation(int axis, double degrees)
{
  return Eigen::AngleAxisd(degrees * (3.14159265358979323846 / 180.0), Vec3::Unit(axis)).toRotationMatrix();
}
}

BVHMotion BVHMotion::Read(std::istream& in, const std::string& source)
{
  Words words(in, source);
  BVHMotion motion;
  std::string word;
  if (!words.Next(word))
  {
    throw InputError(source + ": the file is empty (a BVH file starts with HIERARCHY)");
  }
  if (!Is(word, "HIERARCHY"))
  {
    words.Fail(words.Current(), "a BVH file starts with HIERARCHY, not '" + word + "'");
  }
  Hierarchy hierarchy(words, motion.JointList);
  for (;;)
  {
    word = words.Expect("ROOT or MOTION");
    if (Is(word, "MOTION"))
    {
      break;
    }
    if (!Is(word, "ROOT"))
    {
      words.Fail(words.Current(), "'" + word + "' where ROOT or MOTION was expected" +
          (word == "}" ? " (a '}' without its '{')"
            : IsKeyword(word) ? " (a '}' too many before it closed the ROOT early?)" : ""));
    }
    hierarchy.Joint(word, -1, 0);
  }
  const int motionLine = words.Current();
  if (motion.JointList.empty())
  {
    words.Fail(motionLine, "MOTION before any ROOT");
  }
  motion.Channels = hierarchy.NumberOfChannels();

  const std::string frames = AfterKey(words, words.Expect("'Frames:'"), "Frames:", "the number of frames");
  const int framesLine = words.Current();
  long long count = -1;
  const auto [stop, error] = std::from_chars(frames.data(), frames.data() + frames.size(), count);
  if (error != std::errc() || stop != frames.data() + frames.size() || count < 0 || count > INT_MAX)
  {
    words.Fail(framesLine, "Frames: needs a whole number of frames, not '" + frames + "'");
  }
  motion.Frames = static_cast<int>(count);
  const std::string frame = words.Expect("'Frame Time:'");
  if (!Is(frame, "Frame"))
  {
    words.Fail(words.Current(), "'" + frame + "' where 'Frame Time:' was expected");
  }
  const std::string time =
    AfterKey(words, words.Expect("'Frame Time:'"), "Time:", "the frame time");
  motion.Time = words.Number(time, "the frame time");
  if (!(motion.Time > 0.0))
  {
    words.Fail(words.Current(), "Frame Time: must be positive, not " + time);
  }
  if (!words.RestOfLine().empty())
  {
    words.Fail(words.Current(), "values on the Frame Time: line");
  }

  // The frames, one per line. Memory grows with the lines read (a first
  // reservation of at most 8 MB), so a wrong Frames: count costs no more
  // than the file.
  const size_t c = static_cast<size_t>(motion.Channels);
  motion.Values.reserve(std::min(c * static_cast<size_t>(motion.Frames), size_t(1) << 20));
  std::vector<std::string> values;
  for (int f = 0; f < motion.Frames && c > 0; ++f)
  {
    if (!words.NextLine(values))
    {
      words.Fail(words.Current(), "the MOTION block ends after " + std::to_string(f) + " of the " +
          std::to_string(motion.Frames) + " frames that line " + std::to_string(framesLine) + " announces");
    }
    if (values.size() != c)
    {
      words.Fail(words.Current(), "frame " + std::to_string(f) + " has " + std::to_string(values.size()) +
          " values, but the HIERARCHY has " + std::to_string(c) + " channels");
    }
    for (size_t k = 0; k < c; ++k)
    {
      // The message is made only for a bad value: this loop reads every value of the clip.
      double value = 0.0;
      if (!Words::ParseNumber(values[k], value))
      {
        words.NotANumber(values[k], "frame " + std::to_string(f) + ", channel " + std::to_string(k + 1));
      }
      motion.Values.push_back(value);
    }
  }
  if (words.NextLine(values))
  {
    words.Fail(words.Current(), "values after the " + std::to_string(motion.Frames) + " frames that line " +
        std::to_string(framesLine) + " announces");
  }
  return motion;
}

std::vector<Bone> BVHMotion::Bones() const
{
  std::vector<Bone> bones;
  for (size_t j = 0; j < this->JointList.size(); ++j)
  {
    if (this->JointList[j].Parent >= 0)
    {
      bones.push_back({ this->JointList[j].Parent, static_cast<int>(j) });
    }
  }
  return bones;
}

Points BVHMotion::Pose(int frame, double scale) const
{
  if (frame < 0 || frame >= this->Frames)
  {
    throw InputError("BVH frame " + std::to_string(frame) + " is outside the clip's " +
      std::to_string(this->Frames) + " frames");
  }
  return this->PoseWith(this->Values.data() + static_cast<size_t>(frame) * this->Channels, scale);
}

Points BVHMotion::ZeroPose(double scale) const
{
  return this->PoseWith(nullptr, scale);
}

Points BVHMotion::PoseWith(const double* values, double scale) const
{
  const int n = static_cast<int>(this->JointList.size());
  Points positions(3, n);
  std::vector<Eigen::Matrix3d> frames(static_cast<size_t>(n));
  for (int j = 0; j < n; ++j)
  {
    const BVHJoint& joint = this->JointList[j];
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    Vec3 translation = joint.Offset;
    for (size_t k = 0; values && k < joint.Channels.size(); ++k)
    {
      const double v = values[joint.FirstChannel + static_cast<int>(k)];
      if (joint.Channels[k].Rotation)
      {
        rotation = rotation * AxisRotation(joint.Channels[k].Axis, v);
      }
      else
      {
        translation[joint.Channels[k].Axis] = v;
      }
    }
    if (joint.Parent < 0)
    {
      frames[j] = rotation;
      positions.col(j) = translation;
    }
    else
    {
      frames[j] = frames[joint.Parent] * rotation;
      positions.col(j) = positions.col(joint.Parent) + frames[joint.Parent] * translation;
    }
  }
  return scale * positions;
}
}
