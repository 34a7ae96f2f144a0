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

// One polydata pair through its kept morph.
void MorphPolyData(vtkPolyData* source, vtkPolyData* target, const MorphRequest& request, const PoseNames& names,
  unsigned int leaf, double share, double offset, MorphReport& report, vtkPolyData* output)
{
  auto progress = [&](double v) {
    return !request.Progress || request.Progress(offset + share * v);
  };
  PolyDataMorph& morph = request.MorphFor(leaf);
  const bool setUp =
    morph.Prepare(source, target, request.Options, names, [&](double v) { return progress(0.5 * v); });
  if (setUp)
  {
    ++report.Setups;
    if (!morph.ArrayWarning().empty())
    {
      report.Warnings.push_back("arrays " + morph.ArrayWarning());
    }
  }
  morph.Write(request.T, source, target, request.Placement, output,
    [&](double v) { return progress(setUp ? 0.5 + 0.5 * v : v); });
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
    MorphPolyData(a, b, request, request.Names, 0, 1.0, 0.0, report, vtkPolyData::SafeDownCast(output));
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
      const PoseNames names{ block + " of " + request.Names.Source, block + " of " + request.Names.Target };
      MorphPolyData(vtkPolyData::SafeDownCast(a), vtkPolyData::SafeDownCast(b), request, names,
        it->GetCurrentFlatIndex(), share, offset, report, vtkPolyData::SafeDownCast(out));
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
