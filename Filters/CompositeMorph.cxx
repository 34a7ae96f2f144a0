// SPDX-License-Identifier: BSD-3-Clause
#include "CompositeMorph.h"

#include "vtkCellData.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataObjectTree.h"
#include "vtkDataObjectTreeIterator.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <sstream>

namespace imorph
{
namespace
{
// Whether a leaf is what the morph takes: polydata with triangles or lines.
bool IsMorphable(vtkDataObject* leaf)
{
  auto* pd = vtkPolyData::SafeDownCast(leaf);
  return pd && (pd->GetNumberOfPolys() > 0 || pd->GetNumberOfLines() > 0 || pd->GetNumberOfStrips() > 0);
}

void WriteKeyframe(vtkPolyData* pose, vtkPolyData* output)
{
  output->ShallowCopy(pose);
  auto zeros = [](const char* name, vtkIdType n) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->SetNumberOfValues(n);
    a->Fill(0.0);
    return a;
  };
  output->GetCellData()->AddArray(zeros(DeviationArrayName, pose->GetNumberOfCells()));
  output->GetPointData()->AddArray(zeros(SpreadArrayName, pose->GetNumberOfPoints()));
  if (!output->GetPointData()->GetScalars() && !output->GetCellData()->GetScalars())
  {
    output->GetCellData()->SetActiveScalars(DeviationArrayName);
  }
  vtkNew<vtkFieldData> fd;
  fd->ShallowCopy(pose->GetFieldData());
  output->SetFieldData(fd);
}

// One polydata pair through its kept morph; smooth, also its neighbours'.
void MorphPolyData(vtkPolyData* source, vtkPolyData* target, vtkPolyData* before, vtkPolyData* after,
  const MorphRequest& request, const std::string& block, unsigned int leaf, double share, double offset,
  MorphReport& report, vtkPolyData* output)
{
  auto progress = [&](double v) {
    return !request.Progress || request.Progress(offset + share * v);
  };
  const std::string of = block.empty() ? "" : block + " of ";
  auto prepare = [&](PolyDataMorph& morph, vtkPolyData* a, vtkPolyData* b, const std::string& na,
                   const std::string& nb, double from, double to) {
    const PoseNames& n = request.Names;
    const PoseNames names{ of + na, of + nb, n.SourceRole.empty() ? "" : of + n.SourceRole,
      n.TargetRole.empty() ? "" : of + n.TargetRole };
    const bool setUp = morph.Prepare(a, b, request.Options, names,
      [&](double v) { return progress(from + (to - from) * v); });
    if (setUp)
    {
      ++report.Setups;
      if (!morph.ArrayWarning().empty())
      {
        report.Warnings.push_back("arrays " + morph.ArrayWarning());
      }
    }
    return setUp;
  };
  PolyDataMorph& morph = request.MorphFor(leaf, 0);
  if (!request.Smooth)
  {
    const bool setUp = prepare(morph, source, target, request.Names.Source, request.Names.Target, 0.0, 0.5);
    morph.Write(request.T, source, target, request.Placement, output,
      [&](double v) { return progress(setUp ? 0.5 + 0.5 * v : v); });
    return;
  }
  prepare(morph, source, target, request.Names.Source, request.Names.Target, 0.0, 0.2);
  PolyDataMorph* first = before ? &request.MorphFor(leaf, -1) : nullptr;
  PolyDataMorph* last = after ? &request.MorphFor(leaf, +1) : nullptr;
  if (first)
  {
    prepare(*first, before, source, request.BeforeName, request.Names.Source, 0.2, 0.4);
  }
  if (last)
  {
    prepare(*last, target, after, request.Names.Target, request.AfterName, 0.4, 0.6);
  }
  SmoothState& state = request.SmoothFor(leaf);
  const long long serials[3] = { first ? first->SetupSerial() : 0, morph.SetupSerial(),
    last ? last->SetupSerial() : 0 };
  const SegmentDurations& d = request.Durations;
  if (!std::equal(serials, serials + 3, state.Serials) || d.Before != state.Durations.Before ||
    d.Here != state.Durations.Here || d.After != state.Durations.After)
  {
    state.Segment.Setup(
      first ? &first->Core() : nullptr, morph.Core(), last ? &last->Core() : nullptr, request.Durations);
    std::copy(serials, serials + 3, state.Serials);
    state.Durations = d;
  }
  const MorphFrame frame =
    state.Segment.Evaluate(request.T, [&](double v) { return progress(0.6 + 0.4 * v); });
  morph.WriteFrame(frame, request.T, source, target, request.Placement.Precision, output);
}

// The leaves of a tree, each with its name in errors and warnings.
template <typename Visit>
void ForEachLeaf(vtkDataObjectTree* tree, Visit&& visit)
{
  vtkSmartPointer<vtkDataObjectTreeIterator> it;
  it.TakeReference(tree->NewTreeIterator());
  it->VisitOnlyLeavesOn();
  it->SkipEmptyNodesOn();
  int count = 0;
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    ++count;
  }
  int done = 0;
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem(), ++done)
  {
    std::ostringstream block;
    block << "block " << it->GetCurrentFlatIndex();
    if (it->HasCurrentMetaData() && it->GetCurrentMetaData()->Has(vtkCompositeDataSet::NAME()))
    {
      block << " '" << it->GetCurrentMetaData()->Get(vtkCompositeDataSet::NAME()) << "'";
    }
    visit(it.Get(), block.str(), 1.0 / count, static_cast<double>(done) / count);
  }
}
}

std::string NewWarnings(const std::vector<std::string>& warnings, std::set<std::string>& given)
{
  std::string fresh;
  for (const std::string& w : warnings)
  {
    if (given.insert(w).second)
    {
      fresh += (fresh.empty() ? "" : "; ") + w;
    }
  }
  return fresh;
}

bool IsPoseData(vtkDataObject* pose)
{
  return vtkPolyData::SafeDownCast(pose) || vtkDataObjectTree::SafeDownCast(pose);
}

MorphReport MorphDataObjects(vtkDataObject* source, vtkDataObject* target, const MorphRequest& request,
  vtkDataObject* output)
{
  MorphReport report;
  auto* treeA = vtkDataObjectTree::SafeDownCast(source);
  if (!treeA)
  {
    auto* a = vtkPolyData::SafeDownCast(source);
    auto* b = vtkPolyData::SafeDownCast(target);
    if (!a || !b)
    {
      throw InputError((a ? request.Names.Target : request.Names.Source) + " is a " +
        (a ? target : source)->GetClassName() + "; give polydata or blocks of polydata");
    }
    MorphPolyData(a, b, vtkPolyData::SafeDownCast(request.Before), vtkPolyData::SafeDownCast(request.After), request,
      "", 0, 1.0, 0.0, report, vtkPolyData::SafeDownCast(output));
    return report;
  }
  auto* treeB = vtkDataObjectTree::SafeDownCast(target);
  if (!treeB)
  {
    throw InputError(request.Names.Target + " is a " + target->GetClassName() + " but " + request.Names.Source +
      " is a " + source->GetClassName() + "; both must have the same blocks");
  }
  auto* outTree = vtkDataObjectTree::SafeDownCast(output);
  outTree->CopyStructure(treeA);
  ForEachLeaf(treeA, [&](vtkDataObjectTreeIterator* it, const std::string& block, double share, double offset) {
    vtkDataObject* a = it->GetCurrentDataObject();
    vtkDataObject* b = treeB->GetDataSet(it);
    if (!b)
    {
      throw InputError(block + " is missing in " + request.Names.Target + "; both must have the same blocks");
    }
    vtkSmartPointer<vtkDataObject> out = vtkSmartPointer<vtkDataObject>::Take(a->NewInstance());
    auto* pa = vtkPointSet::SafeDownCast(a);
    auto* pb = vtkPointSet::SafeDownCast(b);
    if (pa && pb && pa->GetNumberOfPoints() == 0 && pb->GetNumberOfPoints() == 0)
    {
      out->ShallowCopy(a); // an empty block stays empty
    }
    else if (IsMorphable(a) && vtkPolyData::SafeDownCast(b))
    {
      auto neighbour = [&](vtkDataObject* pose) -> vtkPolyData* {
        auto* tree = vtkDataObjectTree::SafeDownCast(pose);
        vtkPolyData* leaf = tree ? vtkPolyData::SafeDownCast(tree->GetDataSet(it)) : nullptr;
        if (pose && (!leaf || leaf->GetNumberOfPoints() != pa->GetNumberOfPoints()))
        {
          throw InputError(block + " differs between the keyframes; every keyframe must have the same blocks");
        }
        return leaf;
      };
      try
      {
        MorphPolyData(vtkPolyData::SafeDownCast(a), vtkPolyData::SafeDownCast(b),
          request.Smooth ? neighbour(request.Before) : nullptr, request.Smooth ? neighbour(request.After) : nullptr,
          request, block, it->GetCurrentFlatIndex(), share, offset, report, vtkPolyData::SafeDownCast(out));
      }
      catch (const InputError& e)
      {
        // One block that cannot be morphed (quads, a mesh that differs
        // between the poses) must not stop the rest of the scene.
        out = vtkSmartPointer<vtkDataObject>::Take(a->NewInstance());
        if (pa->GetNumberOfPoints() == pb->GetNumberOfPoints())
        {
          report.Warnings.push_back(block + " cannot be morphed (" + e.what() + "); it is interpolated linearly");
          BlendPointSets(pa, pb, request.T, vtkPointSet::SafeDownCast(out));
        }
        else
        {
          report.Warnings.push_back(block + " cannot be morphed (" + e.what() + "); it holds " +
            request.Names.Source + "'s");
          out->ShallowCopy(a);
        }
      }
    }
    else if (pa && pb && pa->GetNumberOfPoints() == pb->GetNumberOfPoints())
    {
      report.Warnings.push_back(block + " (a " + a->GetClassName() + " without triangles or lines) is " +
        "interpolated linearly");
      BlendPointSets(pa, pb, request.T, vtkPointSet::SafeDownCast(out));
    }
    else
    {
      report.Warnings.push_back(block + " (a " + a->GetClassName() + ") is not interpolated; it holds " +
        request.Names.Source + "'s");
      out->ShallowCopy(a);
    }
    outTree->SetDataSet(it, out);
  });
  return report;
}

void WriteKeyframes(vtkDataObject* pose, vtkDataObject* output)
{
  if (auto* tree = vtkDataObjectTree::SafeDownCast(pose))
  {
    auto* outTree = vtkDataObjectTree::SafeDownCast(output);
    outTree->CopyStructure(tree);
    ForEachLeaf(tree, [&](vtkDataObjectTreeIterator* it, const std::string&, double, double) {
      vtkDataObject* leaf = it->GetCurrentDataObject();
      vtkSmartPointer<vtkDataObject> out = vtkSmartPointer<vtkDataObject>::Take(leaf->NewInstance());
      if (IsMorphable(leaf))
      {
        WriteKeyframe(vtkPolyData::SafeDownCast(leaf), vtkPolyData::SafeDownCast(out));
      }
      else
      {
        out->ShallowCopy(leaf);
      }
      outTree->SetDataSet(it, out);
    });
    return;
  }
  if (auto* pd = vtkPolyData::SafeDownCast(pose))
  {
    WriteKeyframe(pd, vtkPolyData::SafeDownCast(output));
    return;
  }
  output->ShallowCopy(pose);
}
}
