// SPDX-License-Identifier: BSD-3-Clause
#include "vtkIsometricTemporalInterpolator.h"

#include "CompositeMorph.h"
#include "MorphSettings.h"
#include "ParallelPieces.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>
#include <list>
#include <set>
#include <sstream>

vtkStandardNewMacro(vtkIsometricTemporalInterpolator);

namespace
{
// What a requested time asks of the keyframes: one keyframe as it is, or
// the morph of segment k at its local time.
struct TimePlan
{
  int Keyframe = -1; // >= 0: output this keyframe exactly
  int Segment = -1;  // else the segment [tau_k, tau_k+1]
  double Local = 0.0;
};

TimePlan PlanFor(const std::vector<double>& taus, double time, bool extrapolate)
{
  TimePlan plan;
  const int n = static_cast<int>(taus.size());
  if (n == 0)
  {
    return plan;
  }
  // Times computed from the keyframes' (ResampleFactor's j = 0) hit them
  // exactly; allow only round-off from elsewhere.
  const double slack = 1e-12 * std::max(1.0, std::abs(taus.back() - taus.front()));
  for (int k = 0; k < n; ++k)
  {
    if (std::abs(time - taus[k]) <= slack)
    {
      plan.Keyframe = k;
      return plan;
    }
  }
  if (n == 1 || (!extrapolate && (time < taus.front() || time > taus.back())))
  {
    plan.Keyframe = time < taus.front() ? 0 : n - 1;
    return plan;
  }
  int k = static_cast<int>(std::upper_bound(taus.begin(), taus.end(), time) - taus.begin()) - 1;
  k = std::min(std::max(k, 0), n - 2); // before the first or after the last: its end segment
  plan.Segment = k;
  plan.Local = (time - taus[k]) / (taus[k + 1] - taus[k]);
  return plan;
}

// The keyframes a plan reads, in time order: the keyframe itself, the
// segment's two, or (smooth, inside the series) also the one before and the
// one after where they exist.
std::vector<int> KeyframesOf(const TimePlan& plan, int n, bool smooth)
{
  if (plan.Keyframe >= 0)
  {
    return { plan.Keyframe };
  }
  const int k = plan.Segment;
  const bool inside = plan.Local > 0.0 && plan.Local < 1.0;
  std::vector<int> keys;
  if (smooth && inside && k > 0)
  {
    keys.push_back(k - 1);
  }
  keys.push_back(k);
  keys.push_back(k + 1);
  if (smooth && inside && k + 2 < n)
  {
    keys.push_back(k + 2);
  }
  return keys;
}

std::string KeyframeName(int k, double tau)
{
  std::ostringstream name;
  name << "keyframe " << k << " (time " << tau << ")";
  return name.str();
}
}

// The cached segment setups, one per (segment, leaf), the most recently
// used segments first.
struct vtkIsometricTemporalInterpolator::Internals
{
  std::vector<double> Taus;
  struct Entry
  {
    int Segment;
    unsigned int Leaf;
    imorph::PolyDataMorph Morph;
    imorph::SmoothState Smooth;
  };
  std::list<Entry> Cache;
  std::vector<int> RecentSegments;
  int Setups = 0;
  // Warnings already given since the input or a setting last changed.
  std::set<std::string> Warned;

  Entry& MorphFor(int segment, unsigned int leaf, int keep)
  {
    this->RecentSegments.erase(
      std::remove(this->RecentSegments.begin(), this->RecentSegments.end(), segment), this->RecentSegments.end());
    this->RecentSegments.insert(this->RecentSegments.begin(), segment);
    if (static_cast<int>(this->RecentSegments.size()) > keep)
    {
      this->RecentSegments.resize(keep);
    }
    this->Cache.remove_if([&](const Entry& e) {
      return std::find(this->RecentSegments.begin(), this->RecentSegments.end(), e.Segment) ==
        this->RecentSegments.end();
    });
    for (Entry& e : this->Cache)
    {
      if (e.Segment == segment && e.Leaf == leaf)
      {
        return e;
      }
    }
    this->Cache.emplace_back();
    this->Cache.back().Segment = segment;
    this->Cache.back().Leaf = leaf;
    return this->Cache.back();
  }
};

//------------------------------------------------------------------------------
vtkIsometricTemporalInterpolator::vtkIsometricTemporalInterpolator()
  : Internal(new Internals)
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
  // Keep the keyframes a frame reads (4 for a smooth one) and one more:
  // playing forward then reads every keyframe once.
  this->CacheData = true;
  this->NumberOfCacheEntries = 5;
}

//------------------------------------------------------------------------------
vtkIsometricTemporalInterpolator::~vtkIsometricTemporalInterpolator() = default;

//------------------------------------------------------------------------------
int vtkIsometricTemporalInterpolator::GetNumberOfSegmentSetups() const
{
  return this->Internal->Setups;
}

//------------------------------------------------------------------------------
int vtkIsometricTemporalInterpolator::FillInputPortInformation(int, vtkInformation* info)
{
  // Polydata or a tree of blocks; a composite input is not split by the
  // executive, so that each leaf keeps its own cache here.
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObjectTree");
  return 1;
}

//------------------------------------------------------------------------------
int vtkIsometricTemporalInterpolator::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkDataObject");
  return 1;
}

//------------------------------------------------------------------------------
int vtkIsometricTemporalInterpolator::RequestDataObject(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // The output is of the input's type (polydata, multiblock, ...).
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  if (!input)
  {
    return 0;
  }
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkDataObject* output = vtkDataObject::GetData(outInfo);
  if (!output || !output->IsA(input->GetClassName()))
  {
    vtkSmartPointer<vtkDataObject> made = vtkSmartPointer<vtkDataObject>::Take(input->NewInstance());
    outInfo->Set(vtkDataObject::DATA_OBJECT(), made);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkIsometricTemporalInterpolator::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  std::vector<double>& taus = this->Internal->Taus;
  const std::vector<double> before = taus;
  taus.clear();
  this->Internal->Warned.clear();
  if (inInfo->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()))
  {
    const double* steps = inInfo->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    taus.assign(steps, steps + inInfo->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()));
  }
  // Other keyframes: the segments are others too. (Changed poses at the
  // same times are found by each segment's own check of its poses.)
  if (taus != before)
  {
    this->Internal->Cache.clear();
    this->Internal->RecentSegments.clear();
  }
  if (taus.empty())
  {
    // Reported in Execute, where the output can be left empty.
    outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
    return 1;
  }
  const double range[2] = { taus.front(), taus.back() };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  std::vector<double> steps;
  if (this->DiscreteTimeStepInterval > 0.0)
  {
    const double span = range[1] - range[0];
    const int count = static_cast<int>(std::floor(span / this->DiscreteTimeStepInterval * (1.0 + 1e-12)));
    for (int i = 0; i <= count; ++i)
    {
      steps.push_back(range[0] + i * this->DiscreteTimeStepInterval);
    }
  }
  else if (this->ResampleFactor > 0)
  {
    for (size_t k = 0; k + 1 < taus.size(); ++k)
    {
      for (int j = 0; j < this->ResampleFactor; ++j)
      {
        steps.push_back(j == 0 ? taus[k] : taus[k] + j * (taus[k + 1] - taus[k]) / this->ResampleFactor);
      }
    }
    steps.push_back(taus.back());
  }
  if (steps.empty())
  {
    outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS()); // continuous time
  }
  else
  {
    outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), steps.data(), static_cast<int>(steps.size()));
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkIsometricTemporalInterpolator::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  const std::vector<double>& taus = this->Internal->Taus;
  if (taus.empty())
  {
    // A static input: ask for it once, as it is.
    const double now = 0.0;
    inInfo->Set(vtkMultiTimeStepAlgorithm::UPDATE_TIME_STEPS(), &now, 1);
    return 1;
  }
  const double time = outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP())
    ? outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP())
    : taus.front();
  const TimePlan plan = PlanFor(taus, std::isfinite(time) ? time : taus.front(), this->Extrapolate);
  std::vector<double> times;
  for (int k : KeyframesOf(plan, static_cast<int>(taus.size()), this->Interpolation == SMOOTH))
  {
    times.push_back(taus[k]);
  }
  inInfo->Set(vtkMultiTimeStepAlgorithm::UPDATE_TIME_STEPS(), times.data(), static_cast<int>(times.size()));
  return 1;
}

//------------------------------------------------------------------------------
int vtkIsometricTemporalInterpolator::Execute(vtkInformation*,
  const std::vector<vtkSmartPointer<vtkDataObject>>& inputs, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkDataObject* output = vtkDataObject::GetData(outInfo);
  Internals& in = *this->Internal;
  output->Initialize();
  if (in.Taus.empty())
  {
    vtkErrorMacro(<< "Input has no time steps: give a series of poses of one mesh or skeleton (a .pvd, a file "
                  << "series, a reader with time steps); for two static poses use Isometric Morph");
    return 1;
  }
  const double time = outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP())
    ? outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP())
    : in.Taus.front();
  if (!std::isfinite(time))
  {
    vtkErrorMacro(<< "the requested time " << time << " is not finite");
    return 1;
  }
  const TimePlan plan = PlanFor(in.Taus, time, this->Extrapolate);
  const std::vector<int> keys = KeyframesOf(plan, static_cast<int>(in.Taus.size()), this->Interpolation == SMOOTH);
  const size_t wanted = plan.Keyframe >= 0 ? 1 : 2;
  if (inputs.size() != keys.size() || std::find(inputs.begin(), inputs.end(), nullptr) != inputs.end())
  {
    vtkErrorMacro(<< "the input delivered " << inputs.size() << " keyframes where " << keys.size() << " were asked");
    return 1;
  }
  // The segment's own two keyframes among those read.
  const size_t at = plan.Keyframe >= 0 ? 0 : static_cast<size_t>(std::find(keys.begin(), keys.end(), plan.Segment) - keys.begin());
  const int first = plan.Keyframe >= 0 ? plan.Keyframe : plan.Segment;
  const imorph::PoseNames names{ KeyframeName(first, in.Taus[first]),
    wanted == 2 ? KeyframeName(first + 1, in.Taus[first + 1]) : std::string(), "the earlier keyframe",
    "the later keyframe" };
  const imorph::MorphOptions options = imorph::MorphOptionsOf(this);
  // Always in place: the keyframes are output where they are, and the
  // in-betweens must meet them there.
  const imorph::FramePlacement placement = imorph::FramePlacementOf(this, true);
  std::vector<std::string> warnings;
  // On several ranks: keyframes split over the ranks are gathered whole
  // (every rank takes part); empty pieces of every keyframe read are a rank
  // with nothing to do.
  std::vector<bool> held;
  for (const auto& input : inputs)
  {
    held.push_back(input->GetNumberOfElements(vtkDataObject::POINT) > 0);
  }
  const bool gather = imorph::MustGather(outInfo, held);
  if (!gather && imorph::OnSeveralRanks(outInfo) && std::find(held.begin(), held.end(), true) == held.end())
  {
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), time);
    return 1;
  }
  std::vector<imorph::WholePose> wholes;
  std::vector<vtkSmartPointer<vtkDataObject>> poses = inputs;
  try
  {
    if (gather)
    {
      for (size_t i = 0; i < inputs.size(); ++i)
      {
        auto* piece = vtkPolyData::SafeDownCast(inputs[i]);
        if (!piece)
        {
          throw imorph::InputError("the keyframes are split over the ranks as blocks; only polydata pieces are gathered");
        }
        wholes.push_back(imorph::GatherPose(piece, KeyframeName(keys[i], in.Taus[keys[i]])));
        poses[i] = wholes.back().Whole;
      }
    }
    if (wanted == 1)
    {
      imorph::WriteKeyframes(inputs[0], output);
    }
    else
    {
      imorph::MorphRequest ask;
      ask.T = plan.Local;
      ask.Options = options;
      ask.Placement = placement;
      ask.Names = names;
      // A smooth frame reads three segments: keep at least those.
      const int keep = this->Interpolation == SMOOTH ? std::max(3, this->NumberOfCachedSegments)
                                                      : this->NumberOfCachedSegments;
      ask.MorphFor = [&](unsigned int leaf, int offset) -> imorph::PolyDataMorph& {
        return in.MorphFor(plan.Segment + offset, leaf, keep).Morph;
      };
      ask.Smooth = keys.size() > 2;
      if (ask.Smooth)
      {
        ask.Before = at > 0 ? poses[at - 1].Get() : nullptr;
        ask.After = at + 2 < poses.size() ? poses[at + 2].Get() : nullptr;
        ask.BeforeName = at > 0 ? KeyframeName(plan.Segment - 1, in.Taus[plan.Segment - 1]) : "";
        ask.AfterName = ask.After ? KeyframeName(plan.Segment + 2, in.Taus[plan.Segment + 2]) : "";
        const std::vector<double>& tau = in.Taus;
        const int k = plan.Segment;
        ask.Durations.Here = tau[k + 1] - tau[k];
        ask.Durations.Before = k > 0 ? tau[k] - tau[k - 1] : ask.Durations.Here;
        ask.Durations.After = k + 2 < static_cast<int>(tau.size()) ? tau[k + 2] - tau[k + 1] : ask.Durations.Here;
        ask.SmoothFor = [&](unsigned int leaf) -> imorph::SmoothState& {
          return in.MorphFor(plan.Segment, leaf, keep).Smooth;
        };
      }
      ask.Progress = [this](double v) {
        this->UpdateProgress(v);
        return !this->GetAbortExecute();
      };
      vtkNew<vtkPolyData> whole;
      const imorph::MorphReport report =
        imorph::MorphDataObjects(poses[at], poses[at + 1], ask, gather ? whole.Get() : output);
      if (gather)
      {
        imorph::ScatterFrame(whole, vtkPolyData::SafeDownCast(inputs[at]), wholes[at], placement.Precision,
          vtkPolyData::SafeDownCast(output));
      }
      in.Setups += report.Setups;
      warnings = report.Warnings;
    }
  }
  catch (const imorph::InputError& e)
  {
    output->Initialize();
    vtkErrorMacro(<< e.what());
    return 1;
  }
  catch (const imorph::Aborted&)
  {
    output->Initialize();
    return 1;
  }
  catch (const std::exception& e)
  {
    output->Initialize();
    vtkErrorMacro(<< "morph failed: " << e.what());
    return 1;
  }

  // Say which segment and where in it; warn once for what cannot be morphed.
  const int segment = plan.Keyframe >= 0 ? std::min(plan.Keyframe, static_cast<int>(in.Taus.size()) - 2) : plan.Segment;
  const double local =
    plan.Keyframe >= 0 ? (segment >= 0 && plan.Keyframe > segment ? 1.0 : 0.0) : plan.Local;
  imorph::AddFieldValue(output, "Segment", std::max(segment, 0));
  imorph::AddFieldValue(output, "MorphTime", local);
  output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), time);
  const std::string fresh = imorph::NewWarnings(warnings, in.Warned);
  if (!fresh.empty())
  {
    vtkWarningMacro(<< fresh);
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkIsometricTemporalInterpolator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DiscreteTimeStepInterval: " << this->DiscreteTimeStepInterval << "\n";
  os << indent << "ResampleFactor: " << this->ResampleFactor << "\n";
  os << indent << "NumberOfCachedSegments: " << this->NumberOfCachedSegments << "\n";
  os << indent << "Interpolation: " << (this->Interpolation == SMOOTH ? "Smooth" : "Piecewise") << "\n";
  imorph::PrintMorphSettings(this, os, indent);
}
