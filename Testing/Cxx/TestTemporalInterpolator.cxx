// SPDX-License-Identifier: BSD-3-Clause
// vtkIsometricTemporalInterpolator on a series of keyframes: every keyframe
// reproduced exactly at its time; between keyframes the two-input filter's
// output on that pair, bit for bit; the time steps ResampleFactor and
// DiscreteTimeStepInterval ask for; one setup per segment when played
// forward, none when scrubbing inside cached segments; clamping and
// extrapolation outside the keyframes; a multiblock of a mesh, a skeleton
// and a point cloud (the first two morphed, the third blended, one
// warning); and clear errors for a static input and mismatched keyframes.
#include "MorphTestUtilities.h"
#include "vtkIsometricMorph.h"
#include "vtkIsometricTemporalInterpolator.h"

#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkInformationVector.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkMultiBlockDataSetAlgorithm.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyDataAlgorithm.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <map>
#include <vector>

namespace
{
// A temporal source of keyframes: reports their times and gives, for a
// requested time, the keyframe at that time (or the nearest).
template <class Base, class Data>
class Keyframes : public Base
{
public:
  static Keyframes* New()
  {
    auto* k = new Keyframes;
    k->InitializeObjectBase();
    return k;
  }
  std::map<double, vtkSmartPointer<Data>> Frames;
  bool ReportTimes = true;
  int Executions = 0;

protected:
  Keyframes() { this->SetNumberOfInputPorts(0); }
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector* out) override
  {
    std::vector<double> times;
    for (const auto& f : this->Frames)
    {
      times.push_back(f.first);
    }
    vtkInformation* info = out->GetInformationObject(0);
    if (this->ReportTimes)
    {
      info->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), times.data(), static_cast<int>(times.size()));
      const double range[2] = { times.front(), times.back() };
      info->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
    }
    return 1;
  }
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* out) override
  {
    ++this->Executions;
    vtkInformation* info = out->GetInformationObject(0);
    double t = this->Frames.begin()->first;
    if (info->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
    {
      t = info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
    }
    auto best = this->Frames.begin();
    for (auto f = this->Frames.begin(); f != this->Frames.end(); ++f)
    {
      if (std::abs(f->first - t) < std::abs(best->first - t))
      {
        best = f;
      }
    }
    vtkDataObject* output = vtkDataObject::GetData(info);
    output->ShallowCopy(best->second);
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), best->first);
    return 1;
  }
};
using PolyKeyframes = Keyframes<vtkPolyDataAlgorithm, vtkPolyData>;
using BlockKeyframes = Keyframes<vtkMultiBlockDataSetAlgorithm, vtkMultiBlockDataSet>;

// A far, turned copy of a pose.
vtkSmartPointer<vtkPolyData> Moved(vtkPolyData* pose)
{
  return RigidlyMoved(pose, { 0.8, -0.4, 0.2 }, 75.0, { 0.3, 1.0, 0.2 });
}

std::vector<double> TimeSteps(vtkAlgorithm* filter)
{
  filter->UpdateInformation();
  vtkInformation* info = filter->GetOutputInformation(0);
  std::vector<double> steps;
  if (info->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()))
  {
    const double* s = info->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    steps.assign(s, s + info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()));
  }
  return steps;
}

bool Near(const std::vector<double>& a, const std::vector<double>& b)
{
  if (a.size() != b.size())
  {
    return false;
  }
  for (size_t k = 0; k < a.size(); ++k)
  {
    if (std::abs(a[k] - b[k]) > 1e-12)
    {
      return false;
    }
  }
  return true;
}

std::string List(const std::vector<double>& v)
{
  std::string s;
  for (double x : v)
  {
    s += (s.empty() ? "" : " ") + test::Num(x);
  }
  return s;
}

vtkSmartPointer<vtkPolyData> At(vtkAlgorithm* filter, double time)
{
  filter->UpdateTimeStep(time);
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(vtkPolyData::SafeDownCast(filter->GetOutputDataObject(0)));
  return copy;
}

// The two-input filter on one pair at a local time.
vtkSmartPointer<vtkPolyData> PairMorph(vtkPolyData* a, vtkPolyData* b, double t, bool extrapolate = false)
{
  vtkNew<vtkIsometricMorph> morph;
  morph->SetInputData(0, a);
  morph->SetTargetData(b);
  morph->SetExtrapolate(extrapolate);
  morph->UpdateTimeStep(t);
  vtkSmartPointer<vtkPolyData> out = morph->GetOutput();
  return out;
}

double FieldValue(vtkDataObject* d, const char* name)
{
  vtkDataArray* a = d->GetFieldData() ? d->GetFieldData()->GetArray(name) : nullptr;
  return a ? a->GetTuple1(0) : std::nan("");
}

}

int main()
{
  // Keyframes at uneven times: the horse at 0, gallop frame 20 at 2, and
  // frame 1 moved far away at 3 (a segment that is mostly rigid motion).
  vtkSmartPointer<vtkPolyData> k0 = ReadPose("horse-gallop-0001.ply");
  vtkSmartPointer<vtkPolyData> k1 = ReadPose("horse-gallop-0020.ply");
  vtkSmartPointer<vtkPolyData> k2 = Moved(k0);
  const std::vector<vtkSmartPointer<vtkPolyData>> keys = { k0, k1, k2 };
  const std::vector<double> taus = { 0.0, 2.0, 3.0 };
  vtkNew<PolyKeyframes> series;
  for (size_t k = 0; k < keys.size(); ++k)
  {
    series->Frames[taus[k]] = keys[k];
  }

  vtkNew<vtkIsometricTemporalInterpolator> interp;
  interp->SetInputConnection(series->GetOutputPort());

  // Time steps.
  interp->SetResampleFactor(4);
  const std::vector<double> resampled = TimeSteps(interp);
  test::Check(Near(resampled, { 0, 0.5, 1, 1.5, 2, 2.25, 2.5, 2.75, 3 }),
    "ResampleFactor 4: 4 steps per segment and the last keyframe, got " + List(resampled));
  interp->SetDiscreteTimeStepInterval(0.7);
  const std::vector<double> discrete = TimeSteps(interp);
  test::Check(Near(discrete, { 0, 0.7, 1.4, 2.1, 2.8 }),
    "DiscreteTimeStepInterval 0.7 wins over ResampleFactor, got " + List(discrete));
  interp->SetDiscreteTimeStepInterval(0.0);
  interp->SetResampleFactor(0);
  test::Check(TimeSteps(interp).empty(), "both 0: continuous time, no time steps");
  const double* range = interp->GetOutputInformation(0)->Get(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  test::Check(range && range[0] == 0.0 && range[1] == 3.0, "the time range is the keyframes'");
  interp->SetResampleFactor(4);

  // Keyframes exactly; in between, the two-input filter on the pair.
  for (size_t k = 0; k < keys.size(); ++k)
  {
    vtkSmartPointer<vtkPolyData> out = At(interp, taus[k]);
    test::Check(SamePointsBitwise(out, keys[k]), "keyframe " + std::to_string(k) + " is reproduced exactly");
  }
  const int before = interp->GetNumberOfSegmentSetups();
  for (double time : { 0.5, 1.0, 1.5, 2.25, 2.5, 2.75 })
  {
    const int s = time < 2.0 ? 0 : 1;
    const double local = (time - taus[s]) / (taus[s + 1] - taus[s]);
    vtkSmartPointer<vtkPolyData> out = At(interp, time);
    test::Check(SamePointsBitwise(out, PairMorph(keys[s], keys[s + 1], local)),
      "at time " + test::Num(time) + " the morph of segment " + std::to_string(s) + " at " + test::Num(local) +
        ", bit for bit");
    test::Check(FieldValue(out, "Segment") == s && std::abs(FieldValue(out, "MorphTime") - local) < 1e-15,
      "field data names segment " + std::to_string(s) + " at time " + test::Num(time));
  }
  test::Check(interp->GetNumberOfSegmentSetups() - before == 2,
    "played forward: one setup per segment, got " + std::to_string(interp->GetNumberOfSegmentSetups() - before));
  // Scrubbing within the two cached segments costs no setup.
  for (double time : { 2.6, 0.3, 1.9, 2.1, 0.01 })
  {
    At(interp, time);
  }
  test::Check(interp->GetNumberOfSegmentSetups() - before == 2, "scrubbing in cached segments: no setup");

  // A whole play-through of the steps, on a fresh filter: one setup per segment.
  {
    vtkNew<vtkIsometricTemporalInterpolator> play;
    play->SetInputConnection(series->GetOutputPort());
    play->SetResampleFactor(10);
    for (double time : TimeSteps(play))
    {
      play->UpdateTimeStep(time);
    }
    test::Check(play->GetNumberOfSegmentSetups() == 2,
      "21 steps over 2 segments: 2 setups, got " + std::to_string(play->GetNumberOfSegmentSetups()));
  }

  // Outside the keyframes: clamped, or the end segments continued.
  test::Check(SamePointsBitwise(At(interp, -1.0), k0), "before the first keyframe: the first keyframe");
  test::Check(SamePointsBitwise(At(interp, 4.0), k2), "after the last keyframe: the last keyframe");
  interp->ExtrapolateOn();
  test::Check(SamePointsBitwise(At(interp, 3.5), PairMorph(k1, k2, 1.5, true)),
    "extrapolated to 3.5: segment 1 continued to 1.5");
  test::Check(SamePointsBitwise(At(interp, -0.5), PairMorph(k0, k1, -0.25, true)),
    "extrapolated to -0.5: segment 0 continued to -0.25");
  interp->ExtrapolateOff();

  // Smooth: keyframes still exact, the velocity continuous at the interior
  // keyframe (uneven segments: 2 and 1 time units), one setup per segment.
  {
    vtkNew<vtkIsometricTemporalInterpolator> smooth;
    smooth->SetInputConnection(series->GetOutputPort());
    smooth->SetInterpolationToSmooth();
    smooth->SetResampleFactor(10);
    for (double time : TimeSteps(smooth))
    {
      smooth->UpdateTimeStep(time);
    }
    test::Check(smooth->GetNumberOfSegmentSetups() == 2,
      "smooth, played forward: one setup per segment, got " + std::to_string(smooth->GetNumberOfSegmentSetups()));
    for (size_t k = 0; k < keys.size(); ++k)
    {
      test::Check(SamePointsBitwise(At(smooth, taus[k]), keys[k]), "smooth: keyframe " + std::to_string(k) + " exactly");
    }
    auto jump = [&](vtkAlgorithm* f) {
      const double h = 1e-3;
      vtkSmartPointer<vtkPolyData> a = At(f, 2.0 - h), b = At(f, 2.0 - 2 * h), c = At(f, 2.0 + h),
                                   d = At(f, 2.0 + 2 * h);
      // One-sided second-order differences, so the keyframe's own exact
      // output does not enter.
      double sum = 0.0, speed = 0.0;
      for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
      {
        double pa[3], pb[3], pc[3], pd[3], key[3];
        a->GetPoint(i, pa);
        b->GetPoint(i, pb);
        c->GetPoint(i, pc);
        d->GetPoint(i, pd);
        k1->GetPoint(i, key);
        for (int x = 0; x < 3; ++x)
        {
          const double left = (3 * key[x] - 4 * pa[x] + pb[x]) / (2 * h);
          const double right = (-3 * key[x] + 4 * pc[x] - pd[x]) / (2 * h);
          sum += (right - left) * (right - left);
          speed += 0.25 * (right + left) * (right + left);
        }
      }
      return std::sqrt(sum / speed);
    };
    const double smoothJump = jump(smooth);
    const double piecewiseJump = jump(interp);
    std::cout << "velocity jump at time 2: " << smoothJump << " smooth, " << piecewiseJump << " piecewise\n";
    test::CheckAtMost(smoothJump, 0.25 * piecewiseJump, "smooth: the velocity jump at time 2 against a quarter of piecewise's");
    test::Check(smooth->GetNumberOfSegmentSetups() == 2, "smooth: scrubbing around a keyframe costs no setup");
  }

  // The gallop's five keyframes: each read once when played forward (also
  // smooth, whose frames read four), segments evicted and set up again when
  // scrubbed back past the cache, arrays interpolated with one warning for
  // the whole series, and a changed keyframe set up again.
  {
    vtkNew<PolyKeyframes> gallop;
    int f = 0;
    for (const char* file : { "horse-gallop-0001.ply", "horse-gallop-0010.ply", "horse-gallop-0020.ply",
           "horse-gallop-0030.ply", "horse-gallop-0040.ply" })
    {
      vtkSmartPointer<vtkPolyData> pose = DeepCopyOf(ReadPose(file));
      vtkNew<vtkDoubleArray> heat;
      heat->SetName("Heat");
      heat->SetNumberOfTuples(pose->GetNumberOfPoints());
      for (vtkIdType i = 0; i < pose->GetNumberOfPoints(); ++i)
      {
        heat->SetValue(i, f * 10.0 + 0.001 * i);
      }
      pose->GetPointData()->AddArray(heat);
      vtkNew<vtkIntArray> label;
      label->SetName("Label");
      label->SetNumberOfTuples(pose->GetNumberOfPoints());
      label->Fill(f);
      pose->GetPointData()->AddArray(label);
      gallop->Frames[f++] = pose;
    }
    for (int mode : { vtkIsometricTemporalInterpolator::PIECEWISE, vtkIsometricTemporalInterpolator::SMOOTH })
    {
      const std::string name = mode == vtkIsometricTemporalInterpolator::SMOOTH ? "smooth" : "piecewise";
      gallop->Executions = 0;
      gallop->Modified();
      vtkNew<vtkIsometricTemporalInterpolator> play;
      vtkNew<ErrorCapture> warnings;
      play->AddObserver(vtkCommand::WarningEvent, warnings);
      play->SetInputConnection(gallop->GetOutputPort());
      play->SetInterpolation(mode);
      play->SetResampleFactor(4);
      for (double time : TimeSteps(play))
      {
        play->UpdateTimeStep(time);
      }
      // VTK 9.2's vtkMultiTimeStepAlgorithm reads every keyframe of a request
      // again when one is not in its cache: a smooth frame's four keyframes
      // share three with the previous segment's, so they are read up to 3 times.
      const bool smooth = mode == vtkIsometricTemporalInterpolator::SMOOTH;
      test::Check(smooth ? gallop->Executions <= 15 : gallop->Executions == 5,
        name + ": played forward, keyframes read " + std::to_string(gallop->Executions) + " times");
      test::Check(play->GetNumberOfSegmentSetups() == 4,
        name + ": played forward, 4 setups, got " + std::to_string(play->GetNumberOfSegmentSetups()));
      test::Check(warnings->Count == 1 && warnings->Message.find("'Label'") != std::string::npos,
        name + ": one warning for the integer array over the series, got " + std::to_string(warnings->Count) + ": " +
          warnings->Message);
      vtkSmartPointer<vtkPolyData> out = At(play, 2.25);
      vtkDataArray* heat = out->GetPointData()->GetArray("Heat");
      vtkDataArray* label = out->GetPointData()->GetArray("Label");
      test::Check(heat && std::abs(heat->GetTuple1(7) - (20.0 + 0.25 * 10.0 + 0.007)) < 1e-9 && label &&
          label->GetTuple1(7) == 2,
        name + ": at 2.25 Heat is interpolated, Label is the earlier keyframe's");
      // Back to the first segment, evicted by now: set up again, once.
      const int played = play->GetNumberOfSegmentSetups();
      At(play, 0.5);
      At(play, 0.75);
      const int evictions = play->GetNumberOfSegmentSetups() - played;
      test::Check(smooth ? evictions == 2 : evictions == 1,
        name + ": scrubbed back to segment 0: set up again (and, smooth, its neighbour), got " +
          std::to_string(evictions));
    }
    {
      vtkNew<vtkIsometricTemporalInterpolator> play;
      play->SetInputConnection(gallop->GetOutputPort());
      At(play, 0.5);
      const int before = play->GetNumberOfSegmentSetups();
      At(play, 0.6);
      test::Check(play->GetNumberOfSegmentSetups() == before, "another time in the segment: no setup");
      gallop->Frames[1] = DeepCopyOf(Moved(gallop->Frames[1]));
      gallop->Modified();
      vtkSmartPointer<vtkPolyData> moved = At(play, 0.6);
      test::Check(play->GetNumberOfSegmentSetups() == before + 1, "a changed keyframe: its segment set up again");
      test::Check(SamePointsBitwise(At(play, 1.0), gallop->Frames[1]), "and the changed keyframe is output");
    }
  }

  // Multiblock: a mesh, a skeleton and a point cloud.
  vtkSmartPointer<vtkPolyData> walk0 = ReadSkeleton("skeleton-walk-0000.vtp");
  vtkSmartPointer<vtkPolyData> walk1 = ReadSkeleton("skeleton-walk-0240.vtp");
  vtkNew<BlockKeyframes> scene;
  for (int k = 0; k < 2; ++k)
  {
    auto blocks = vtkSmartPointer<vtkMultiBlockDataSet>::New();
    blocks->SetBlock(0, keys[k]);
    blocks->SetBlock(1, k == 0 ? walk0 : walk1);
    blocks->SetBlock(2, PointCloudOf(keys[k]));
    blocks->GetMetaData(2u)->Set(vtkCompositeDataSet::NAME(), "markers");
    scene->Frames[taus[k]] = blocks;
  }
  {
    vtkNew<vtkIsometricTemporalInterpolator> mixed;
    vtkNew<ErrorCapture> warnings, errors;
    mixed->AddObserver(vtkCommand::WarningEvent, warnings);
    mixed->AddObserver(vtkCommand::ErrorEvent, errors);
    mixed->SetInputConnection(scene->GetOutputPort());
    for (double time : { 0.5, 1.0, 1.5 })
    {
      mixed->UpdateTimeStep(time);
      auto* out = vtkMultiBlockDataSet::SafeDownCast(mixed->GetOutputDataObject(0));
      test::Check(out && out->GetNumberOfBlocks() == 3, "the multiblock keeps its 3 blocks");
      if (!out || out->GetNumberOfBlocks() != 3)
      {
        break;
      }
      const double t = time / 2.0;
      test::Check(SamePointsBitwise(vtkPolyData::SafeDownCast(out->GetBlock(0)), PairMorph(k0, k1, t)),
        "the mesh block is the isometric morph at time " + test::Num(time));
      test::Check(SamePointsBitwise(vtkPolyData::SafeDownCast(out->GetBlock(1)), PairMorph(walk0, walk1, t)),
        "the skeleton block is the exact skeleton morph at time " + test::Num(time));
      auto* markers = vtkPolyData::SafeDownCast(out->GetBlock(2));
      test::Check(markers != nullptr, "the point cloud block is there");
      const double worst = MaxDistanceFromBlend(markers, k0, k1, t);
      test::CheckAtMost(worst, 1e-6, "the point cloud is blended linearly at time " + test::Num(time));
    }
    test::Check(warnings->Count == 1, "one warning over three frames, got " + std::to_string(warnings->Count));
    test::Check(warnings->Message.find("block") != std::string::npos &&
        warnings->Message.find("markers") != std::string::npos &&
        warnings->Message.find("linearly") != std::string::npos,
      "the warning names the point cloud block: " + warnings->Message);
    test::Check(errors->Count == 0, "no error: " + errors->Message);
  }

  // Refusals: a static input, keyframes that are not one mesh.
  {
    vtkNew<PolyKeyframes> still;
    still->Frames[0.0] = k0;
    still->ReportTimes = false;
    vtkNew<vtkIsometricTemporalInterpolator> f;
    vtkNew<ErrorCapture> errors;
    f->AddObserver(vtkCommand::ErrorEvent, errors);
    f->SetInputConnection(still->GetOutputPort());
    f->Update();
    test::Check(errors->Message.find("has no time steps") != std::string::npos,
      "a static input is refused: " + errors->Message);
  }
  {
    vtkNew<PolyKeyframes> wrong;
    wrong->Frames[0.0] = k0;
    wrong->Frames[1.0] = ReadPose("hand-0.ply");
    vtkNew<vtkIsometricTemporalInterpolator> f;
    vtkNew<ErrorCapture> errors;
    f->AddObserver(vtkCommand::ErrorEvent, errors);
    f->SetInputConnection(wrong->GetOutputPort());
    f->UpdateTimeStep(0.5);
    test::Check(errors->Message.find("keyframe 1 (time 1)") != std::string::npos &&
        errors->Message.find("points") != std::string::npos,
      "keyframes of different meshes are refused, naming the keyframe: " + errors->Message);
    test::Check(vtkPolyData::SafeDownCast(f->GetOutputDataObject(0))->GetNumberOfPoints() == 0, "and the output is empty");
  }
  return test::Finish("TestTemporalInterpolator");
}
