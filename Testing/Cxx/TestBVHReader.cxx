// SPDX-License-Identifier: BSD-3-Clause
// vtkBVHReader on the bundled walk clip: forward kinematics of frames 0,
// 120, 240 and 480 against the reference frames made by an independent
// implementation (PyMO, Data/skeleton-walk-*.vtp) to 1e-6 of the skeleton's
// height; time steps (count and Frame Time); joint names, depths and
// parents; FrameStride, RestPose and Scale. Then bad files: each refused
// with an error naming its line, and an empty output.
//   TestBVHReader walk.bvh
#include "MorphTestUtilities.h"

#include "vtkBVHReader.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTransform.h"

#include <fstream>
#include <vector>

namespace
{
constexpr double FrameTime = 0.008333;

std::vector<double> TimeSteps(vtkBVHReader* reader)
{
  reader->UpdateInformation();
  vtkInformation* info = reader->GetOutputInformation(0);
  auto* key = vtkStreamingDemandDrivenPipeline::TIME_STEPS();
  if (!info->Has(key))
  {
    return {};
  }
  const double* t = info->Get(key);
  return std::vector<double>(t, t + info->Length(key));
}

vtkPolyData* At(vtkBVHReader* reader, double t)
{
  reader->UpdateTimeStep(t);
  return reader->GetOutput();
}

double Height(vtkPolyData* pose)
{
  double b[6];
  pose->GetBounds(b);
  return b[3] - b[2];
}

// Same points (to tol), same bones.
void CheckSkeleton(vtkPolyData* out, vtkPolyData* reference, double tol, const std::string& what)
{
  if (!test::Check(out->GetNumberOfPoints() == reference->GetNumberOfPoints() &&
        out->GetNumberOfLines() == reference->GetNumberOfLines(),
        what + ": " + std::to_string(reference->GetNumberOfPoints()) + " joints and " +
          std::to_string(reference->GetNumberOfLines()) + " bones, got " + std::to_string(out->GetNumberOfPoints()) +
          " and " + std::to_string(out->GetNumberOfLines())))
  {
    return;
  }
  test::CheckAtMost(MaxPointDistance(out, reference), tol, what + ": largest joint distance");
  bool same = true;
  for (vtkIdType c = 0; c < reference->GetNumberOfCells(); ++c)
  {
    vtkIdType n1, n2;
    const vtkIdType *a, *b;
    out->GetCellPoints(c, n1, a);
    reference->GetCellPoints(c, n2, b);
    same = same && n1 == 2 && n2 == 2 && a[0] == b[0] && a[1] == b[1];
  }
  test::Check(same, what + ": the bones of the reference, in its order");
}

// A small clip: a root with position and rotation channels, one joint and
// an end site; two frames.
const char* const Small = "HIERARCHY\n"                                      // 1
                          "ROOT Hips\n"                                      // 2
                          "{\n"                                              // 3
                          "  OFFSET 0 0 0\n"                                 // 4
                          "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n" // 5
                          "  JOINT Spine\n"                                  // 6
                          "  {\n"                                            // 7
                          "    OFFSET 0 2 0\n"                               // 8
                          "    CHANNELS 3 Zrotation Xrotation Yrotation\n"   // 9
                          "    End Site\n"                                   // 10
                          "    {\n"                                          // 11
                          "      OFFSET 0 1 0\n"                             // 12
                          "    }\n"                                          // 13
                          "  }\n"                                            // 14
                          "}\n"                                              // 15
                          "MOTION\n"                                         // 16
                          "Frames: 2\n"                                      // 17
                          "Frame Time: 0.5\n"                                // 18
                          "1 2 3 90 0 0 0 0 0\n"                             // 19
                          "1 2 3 0 0 0 90 0 0\n";                            // 20

// Channel orders other than XYZ with several angles at once, position
// channels on a joint that is not the root, a joint with two channels; one
// frame.
const char* const Mixed = "HIERARCHY\n"
                          "ROOT Hips\n"
                          "{\n"
                          "  OFFSET 1 2 3\n"
                          "  CHANNELS 6 Zposition Xposition Yposition Yrotation Xrotation Zrotation\n"
                          "  JOINT Chest\n"
                          "  {\n"
                          "    OFFSET 0 2 0\n"
                          "    CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n"
                          "    JOINT Neck\n"
                          "    {\n"
                          "      OFFSET 0.5 1 -0.25\n"
                          "      CHANNELS 3 Xrotation Zrotation Yrotation\n"
                          "      End Site\n"
                          "      {\n"
                          "        OFFSET 0 1.5 0.5\n"
                          "      }\n"
                          "    }\n"
                          "  }\n"
                          "  JOINT Leg\n"
                          "  {\n"
                          "    OFFSET 1 -1 0\n"
                          "    CHANNELS 2 Zrotation Xrotation\n"
                          "    End Site\n"
                          "    {\n"
                          "      OFFSET 0 -2 0.3\n"
                          "    }\n"
                          "  }\n"
                          "}\n"
                          "MOTION\n"
                          "Frames: 1\n"
                          "Frame Time: 0.04\n"
                          "0.3 0.1 0.2 30 -20 45 0.25 2.5 -0.5 15 25 -35 40 -60 20 -30 50\n";

// The Mixed clip's joints by VTK's own transforms: each joint's transform
// is its parent's, then the translation, then the rotations in the listed
// order (vtkTransform's pre-multiplication), applied to the origin.
std::vector<std::array<double, 3>> MixedByTransforms()
{
  vtkNew<vtkTransform> hips, chest, neck, leg;
  hips->Translate(0.1, 0.2, 0.3); // the position channels replace the OFFSET
  hips->RotateY(30);
  hips->RotateX(-20);
  hips->RotateZ(45);
  chest->Concatenate(hips);
  chest->Translate(0.25, 2.5, -0.5);
  chest->RotateZ(15);
  chest->RotateY(25);
  chest->RotateX(-35);
  neck->Concatenate(chest);
  neck->Translate(0.5, 1, -0.25);
  neck->RotateX(40);
  neck->RotateZ(-60);
  neck->RotateY(20);
  leg->Concatenate(hips);
  leg->Translate(1, -1, 0);
  leg->RotateZ(-30);
  leg->RotateX(50);
  std::vector<std::array<double, 3>> joints(6);
  const double origin[3] = { 0, 0, 0 }, neckEnd[3] = { 0, 1.5, 0.5 }, legEnd[3] = { 0, -2, 0.3 };
  hips->TransformPoint(origin, joints[0].data());
  chest->TransformPoint(origin, joints[1].data());
  neck->TransformPoint(origin, joints[2].data());
  neck->TransformPoint(neckEnd, joints[3].data());
  leg->TransformPoint(origin, joints[4].data());
  leg->TransformPoint(legEnd, joints[5].data());
  return joints;
}

double MaxDistanceTo(vtkPolyData* out, const std::vector<std::array<double, 3>>& expected)
{
  if (out->GetNumberOfPoints() != static_cast<vtkIdType>(expected.size()))
  {
    return 1e300;
  }
  double worst = 0.0;
  for (vtkIdType j = 0; j < out->GetNumberOfPoints(); ++j)
  {
    double p[3];
    out->GetPoint(j, p);
    worst = std::max(worst, std::sqrt(vtkMath::Distance2BetweenPoints(p, expected[j].data())));
  }
  return worst;
}

vtkSmartPointer<vtkPolyData> ReadText(const std::string& text, const std::string& file)
{
  std::ofstream(file, std::ios::binary) << text;
  vtkNew<vtkBVHReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(reader->GetOutput());
  return copy;
}

std::string Replace(std::string text, const std::string& from, const std::string& to)
{
  const size_t at = text.find(from);
  if (at == std::string::npos)
  {
    std::cerr << "test bug: '" << from << "' not in the small clip\n";
    std::exit(2);
  }
  return text.replace(at, from.size(), to);
}

// Reads `text` from a file; the error given (empty if none) and the output.
std::string ErrorOf(const std::string& text, vtkIdType& points)
{
  const std::string file = "TestBVHReader-bad.bvh";
  std::ofstream(file, std::ios::binary) << text;
  vtkNew<vtkBVHReader> reader;
  vtkNew<ErrorCapture> errors;
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->SetFileName(file.c_str());
  reader->Update();
  points = reader->GetOutput()->GetNumberOfPoints();
  return errors->Count ? errors->Message : "";
}

void CheckRefused(const std::string& text, const std::string& expected, const std::string& what)
{
  vtkIdType points = -1;
  const std::string error = ErrorOf(text, points);
  test::Check(error.find(expected) != std::string::npos,
    what + ": expected an error with '" + expected + "', got '" + error + "'");
  test::Check(points == 0, what + ": expected an empty output, got " + std::to_string(points) + " points");
}
}

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::cerr << "usage: TestBVHReader walk.bvh\n";
    return 2;
  }
  vtkNew<vtkBVHReader> reader;
  reader->SetFileName(argv[1]);

  // Time: one step per frame at the file's Frame Time.
  const std::vector<double> steps = TimeSteps(reader);
  test::Check(steps.size() == 1064, "1064 time steps, got " + std::to_string(steps.size()));
  test::Check(reader->GetNumberOfFrames() == 1064 && reader->GetFrameTime() == FrameTime,
    "1064 frames of 0.008333 s, got " + std::to_string(reader->GetNumberOfFrames()) + " of " +
      test::Num(reader->GetFrameTime()));
  bool spaced = true;
  for (size_t i = 0; i < steps.size(); ++i)
  {
    spaced = spaced && std::abs(steps[i] - i * FrameTime) <= 1e-12;
  }
  test::Check(spaced, "time steps at i * 0.008333");

  // Forward kinematics against the reference frames.
  double height = 0.0;
  for (int frame : { 0, 120, 240, 480 })
  {
    char name[64];
    std::snprintf(name, sizeof(name), "skeleton-walk-%04d.vtp", frame);
    vtkSmartPointer<vtkPolyData> reference = ReadSkeleton(name);
    height = frame == 0 ? Height(reference) : height;
    vtkPolyData* out = At(reader, frame * FrameTime);
    CheckSkeleton(out, reference, 1e-6 * height, "frame " + std::to_string(frame));
    std::cout << "frame " << frame << ": largest joint distance to PyMO's " << MaxPointDistance(out, reference)
              << " (the skeleton is " << height << " tall)\n";
    auto* shown = vtkIntArray::SafeDownCast(out->GetFieldData()->GetArray("Frame"));
    test::Check(shown && shown->GetValue(0) == frame, "field data Frame " + std::to_string(frame));
    test::Check(out->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()) == frame * FrameTime,
      "DATA_TIME_STEP of frame " + std::to_string(frame));
  }
  // A time between frames gives the frame before it.
  vtkSmartPointer<vtkPolyData> frame120 = ReadSkeleton("skeleton-walk-0120.vtp");
  CheckSkeleton(At(reader, 120.7 * FrameTime), frame120, 1e-6 * height, "time 120.7 frames");

  // Names, depths and parents, in the HIERARCHY's order.
  vtkPolyData* out = At(reader, 0.0);
  const char* const expected[] = { "Hips", "Spine", "Head", "Head End Site", "LeftShoulder", "LeftArm",
    "LeftForeArm", "LeftHand", "LeftHandThumb1", "LeftHandThumb1 End Site", "LeftHand_End",
    "LeftHand_End End Site", "RightShoulder", "RightArm", "RightForeArm", "RightHand", "RightHandThumb1",
    "RightHandThumb1 End Site", "RightHand_End", "RightHand_End End Site", "LeftUpLeg", "LeftLeg", "LeftFoot",
    "LeftToeBase", "LeftToeBase End Site", "RightUpLeg", "RightLeg", "RightFoot", "RightToeBase",
    "RightToeBase End Site" };
  auto* names = vtkStringArray::SafeDownCast(out->GetPointData()->GetAbstractArray("JointName"));
  auto* depth = vtkIntArray::SafeDownCast(out->GetPointData()->GetArray("Depth"));
  auto* parent = vtkIntArray::SafeDownCast(out->GetPointData()->GetArray("Parent"));
  if (test::Check(names && depth && parent && names->GetNumberOfValues() == 30,
        "point arrays JointName, Depth and Parent for 30 joints"))
  {
    for (vtkIdType j = 0; j < 30; ++j)
    {
      test::Check(names->GetValue(j) == expected[j],
        "joint " + std::to_string(j) + " is " + expected[j] + ", got " + names->GetValue(j));
    }
    bool tree = parent->GetValue(0) == -1 && depth->GetValue(0) == 0;
    for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
    {
      vtkIdType n;
      const vtkIdType* bone;
      out->GetCellPoints(c, n, bone);
      tree = tree && parent->GetValue(bone[1]) == bone[0] && depth->GetValue(bone[1]) == depth->GetValue(bone[0]) + 1;
    }
    test::Check(tree, "Parent and Depth agree with the bones");
    test::Check(depth->GetValue(24) == 5, "LeftToeBase End Site at depth 5");
  }
  test::Check(out->GetPointData()->GetGlobalIds() != nullptr, "JointId flagged as global ids");
  auto* frameTime = vtkDoubleArray::SafeDownCast(out->GetFieldData()->GetArray("FrameTime"));
  test::Check(frameTime && frameTime->GetValue(0) == FrameTime, "field data FrameTime 0.008333");

  // Every 120th frame: steps at the frames' own times.
  reader->SetFrameStride(120);
  const std::vector<double> strided = TimeSteps(reader);
  test::Check(strided.size() == 9 && strided[2] == 240 * FrameTime,
    "FrameStride 120: 9 steps, the third at frame 240's time");
  CheckSkeleton(At(reader, 2 * 120 * FrameTime), ReadSkeleton("skeleton-walk-0240.vtp"), 1e-6 * height,
    "FrameStride 120, step 2");
  reader->SetFrameStride(1);

  // Scale.
  reader->SetScale(0.01);
  vtkPolyData* scaled = At(reader, 120 * FrameTime);
  double worst = 0.0;
  for (vtkIdType j = 0; j < scaled->GetNumberOfPoints(); ++j)
  {
    double p[3], q[3];
    scaled->GetPoint(j, p);
    frame120->GetPoint(j, q);
    for (int k = 0; k < 3; ++k)
    {
      worst = std::max(worst, std::abs(p[k] - 0.01 * q[k]));
    }
  }
  test::CheckAtMost(worst, 1e-8 * height, "Scale 0.01 at frame 120");
  reader->SetScale(1.0);

  // Rest poses: one pose, no time steps.
  reader->SetRestPose(vtkBVHReader::FIRST_FRAME);
  test::Check(TimeSteps(reader).empty(), "RestPose frame 0: no time steps");
  CheckSkeleton(At(reader, 3.0), ReadSkeleton("skeleton-walk-0000.vtp"), 1e-6 * height, "RestPose frame 0");
  reader->SetRestPose(vtkBVHReader::ZERO_POSE);
  test::Check(TimeSteps(reader).empty(), "RestPose zero pose: no time steps");
  vtkPolyData* zero = At(reader, 3.0);
  double p0[3], p1[3];
  zero->GetPoint(0, p0);
  zero->GetPoint(1, p1);
  test::Check(p0[0] == 11.2666 && p0[1] == 35.419 && p0[2] == -54.3259 && p1[0] == 11.2666 &&
      p1[1] == 35.419 + 8.473 && p1[2] == -54.3259,
    "zero pose: the root at its OFFSET 11.2666 35.4190 -54.3259, Spine 8.473 above it");

  // The small clip, exact: frame 0 turns the root 90 degrees about z, frame
  // 1 the spine; the root's channels place it at (1, 2, 3).
  {
    const std::string file = "TestBVHReader-small.bvh";
    std::ofstream(file, std::ios::binary) << Small;
    vtkNew<vtkBVHReader> small;
    small->SetFileName(file.c_str());
    test::Check(TimeSteps(small) == std::vector<double>{ 0.0, 0.5 }, "small clip: steps 0 and 0.5");
    vtkPolyData* f0 = At(small, 0.0);
    double a[3], b[3], c[3];
    f0->GetPoint(0, a);
    f0->GetPoint(1, b);
    f0->GetPoint(2, c);
    const double e0 = std::abs(a[0] - 1) + std::abs(a[1] - 2) + std::abs(a[2] - 3) + std::abs(b[0] + 1) +
      std::abs(b[1] - 2) + std::abs(b[2] - 3) + std::abs(c[0] + 2) + std::abs(c[1] - 2) + std::abs(c[2] - 3);
    test::CheckAtMost(e0, 1e-14, "small clip frame 0: root turned 90 degrees about z");
    vtkPolyData* f1 = At(small, 0.5);
    f1->GetPoint(1, b);
    f1->GetPoint(2, c);
    const double e1 = std::abs(b[0] - 1) + std::abs(b[1] - 4) + std::abs(b[2] - 3) + std::abs(c[0] + 0) +
      std::abs(c[1] - 4) + std::abs(c[2] - 3);
    test::CheckAtMost(e1, 1e-14, "small clip frame 1: spine turned 90 degrees about z");
  }

  // Orders, non-root positions: against VTK's transforms.
  {
    vtkSmartPointer<vtkPolyData> mixed = ReadText(Mixed, "TestBVHReader-mixed.bvh");
    test::CheckAtMost(MaxDistanceTo(mixed, MixedByTransforms()), 1e-13,
      "mixed channel orders and non-root positions against vtkTransform");
    // The zero pose: every joint at its OFFSET, the root too.
    vtkNew<vtkBVHReader> zeroPose;
    zeroPose->SetFileName("TestBVHReader-mixed.bvh");
    zeroPose->SetRestPose(vtkBVHReader::ZERO_POSE);
    zeroPose->Update();
    const std::vector<std::array<double, 3>> offsets = { { { 1, 2, 3 } }, { { 1, 4, 3 } }, { { 1.5, 5, 2.75 } },
      { { 1.5, 6.5, 3.25 } }, { { 2, 1, 3 } }, { { 2, -1, 3.3 } } };
    test::CheckAtMost(MaxDistanceTo(zeroPose->GetOutput(), offsets), 1e-15, "zero pose: the offsets alone");
    // The same clip written as other exporters write it: lower-case
    // keywords, CR or CR LF line ends, a byte-order mark, a named End Site.
    std::string lower = Replace(Replace(Replace(Mixed, "HIERARCHY", "hierarchy"), "JOINT Chest", "joint Chest"),
      "End Site\n    {\n      OFFSET 0 -2", "End Site LegTip\n    {\n      OFFSET 0 -2");
    std::string cr = Mixed, crlf;
    std::replace(cr.begin(), cr.end(), '\n', '\r');
    for (char c : std::string(Mixed))
    {
      crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
    }
    int variant = 0;
    for (const std::string& text : { lower, cr, crlf, "\xEF\xBB\xBF" + std::string(Mixed) })
    {
      test::CheckAtMost(MaxDistanceTo(ReadText(text, "TestBVHReader-variant.bvh"), MixedByTransforms()), 1e-13,
        "the mixed clip written another way (" + std::to_string(variant++) + ")");
    }
  }

  // Bad files: the error names the line; the output is empty.
  CheckRefused(Replace(Small, "1 2 3 0 0 0 90 0 0\n", ""), "line 19: the MOTION block ends after 1 of the 2 frames",
    "a truncated MOTION block");
  CheckRefused(Replace(Small, "1 2 3 0 0 0 90 0 0", "1 2 3 0 0 0 90 0"),
    "line 20: frame 1 has 8 values, but the HIERARCHY has 9 channels", "a frame with a value missing");
  CheckRefused(Replace(Small, "CHANNELS 3 Zrotation Xrotation Yrotation", "CHANNELS 3 Zrotation Xrotation"),
    "line 9: CHANNELS 3 of JOINT Spine lists 2 channels", "a CHANNELS line one name short");
  CheckRefused(Replace(Small, "CHANNELS 3 Zrotation", "CHANNELS 3 Zrotatoin"), "line 9: unknown channel 'Zrotatoin'",
    "an unknown channel name");
  CheckRefused(Replace(Small, "1 2 3 0 0 0 90", "1 2 3 0 zero 0 90"),
    "line 20: 'zero' is not a number (frame 1, channel 5)", "a word among the values");
  CheckRefused(Replace(Small, "OFFSET 0 2 0", "OFFSET 0 2,5 0"), "line 8: '2,5' is not a number (the OFFSET of JOINT Spine)",
    "a decimal comma in an OFFSET");
  CheckRefused(Replace(Small, "      OFFSET 0 1 0\n", "      OFFSET 0 1 0\n      CHANNELS 1 Xrotation\n"),
    "line 13: unexpected 'CHANNELS' in the End Site of Spine", "an End Site with channels");
  CheckRefused(Replace(Small, "  }\n}\n", "  }\n"), "line 15: the '{' of line 3 (ROOT Hips) is never closed",
    "a ROOT without its '}'");
  CheckRefused(Replace(Small, "}\nMOTION", "}\n}\nMOTION"), "line 16: '}' where ROOT or MOTION was expected (a '}' without its '{')",
    "one '}' too many");
  CheckRefused("", "the file is empty", "an empty file");
  CheckRefused(Replace(Small, "Frames: 2", "Frames: two"), "line 17: Frames: needs a whole number of frames, not 'two'",
    "a frame count that is not a number");
  CheckRefused(Replace(Small, "Frame Time: 0.5", "Frame Time: -0.5"), "line 18: Frame Time: must be positive",
    "a negative frame time");
  CheckRefused(Replace(Small, "1 2 3 90", "1 2 3 nan"), "line 19: 'nan' is not a number", "a NaN value");
  CheckRefused(Replace(Small, "OFFSET 0 2 0\n", "OFFSET 0 2 0\n    OFFSET 0 3 0\n"),
    "line 9: JOINT Spine has a second OFFSET", "two OFFSET lines");
  CheckRefused(Replace(Small, "  }\n}\n", "  }\n}\n}\n  JOINT Arm\n  {\n    OFFSET 1 0 0\n  }\n}\n"),
    "line 16: '}' where ROOT or MOTION was expected", "a '}' too many inside the hierarchy");
  CheckRefused(std::string(Small) + "1 2 3 0 0 0 0 0 0\n", "line 21: values after the 2 frames that line 17 announces",
    "more frames than announced");
  {
    vtkNew<vtkBVHReader> missing;
    vtkNew<ErrorCapture> errors;
    missing->AddObserver(vtkCommand::ErrorEvent, errors);
    missing->SetFileName("no-such-file.bvh");
    missing->Update();
    test::Check(errors->Message.find("no-such-file.bvh: cannot open the file") != std::string::npos,
      "a missing file is named, got '" + errors->Message + "'");
  }
  return test::Finish("TestBVHReader");
}
