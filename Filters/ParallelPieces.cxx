// SPDX-License-Identifier: BSD-3-Clause
#include "ParallelPieces.h"

#include "MeshTypes.h"
#include "PolyDataMorph.h"

#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkCharArray.h"
#include "vtkCommunicator.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkMultiProcessController.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

namespace imorph
{
bool OnSeveralRanks(vtkInformation* outInfo)
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  vtkInformationIntegerKey* pieces = vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES();
  return controller && controller->GetNumberOfProcesses() > 1 && outInfo && outInfo->Has(pieces) &&
    outInfo->Get(pieces) > 1;
}

int RanksHolding(vtkInformation* outInfo, bool holdsPoints)
{
  if (!OnSeveralRanks(outInfo))
  {
    return holdsPoints ? 1 : 0;
  }
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  int mine = holdsPoints ? 1 : 0, all = 0;
  controller->AllReduce(&mine, &all, 1, vtkCommunicator::SUM_OP);
  return all;
}

bool MustGather(vtkInformation* outInfo, const std::vector<bool>& holdsPoints)
{
  if (!OnSeveralRanks(outInfo))
  {
    return false;
  }
  bool split = false;
  for (bool holds : holdsPoints)
  {
    split = RanksHolding(outInfo, holds) > 1 || split; // every rank reduces every pose
  }
  const bool some = std::find(holdsPoints.begin(), holdsPoints.end(), true) != holdsPoints.end();
  const bool all = std::find(holdsPoints.begin(), holdsPoints.end(), false) == holdsPoints.end();
  int mixed = some && !all ? 1 : 0, anyMixed = 0;
  vtkMultiProcessController::GetGlobalController()->AllReduce(&mixed, &anyMixed, 1, vtkCommunicator::MAX_OP);
  return split || anyMixed;
}

namespace
{
vtkDataArray* PointIds(vtkPolyData* pd)
{
  vtkDataArray* ids = pd->GetPointData()->GetGlobalIds();
  return ids ? ids : pd->GetPointData()->GetArray("GlobalPointIds");
}

vtkDataArray* CellIds(vtkPolyData* pd)
{
  vtkDataArray* ids = pd->GetCellData()->GetGlobalIds();
  return ids ? ids : pd->GetCellData()->GetArray("GlobalCellIds");
}

// vtkPolyData's own order of cell kinds: vertices, lines, polygons, strips.
int KindOf(int cellType)
{
  switch (cellType)
  {
    case VTK_VERTEX:
    case VTK_POLY_VERTEX:
      return 0;
    case VTK_LINE:
    case VTK_POLY_LINE:
      return 1;
    case VTK_TRIANGLE_STRIP:
      return 3;
    default:
      return 2;
  }
}

// A cell as gathered: its kind, its points' global ids, its global cell id
// (-1: none); Row, its place among the cells gathered (not compared).
struct CellRecord
{
  vtkIdType Global;
  int Kind;
  std::vector<vtkIdType> Points;
  vtkIdType Row = -1;
  bool operator<(const CellRecord& o) const
  {
    if (this->Global != o.Global)
    {
      return this->Global < o.Global;
    }
    return std::tie(this->Kind, this->Points) < std::tie(o.Kind, o.Points);
  }
};

// The float and double arrays that every piece holding points has, with the
// same type and components: name, type and components of each. Every rank
// must call it (empty pieces send nothing and take what the others agree on).
struct ArraySpec
{
  std::string Name;
  int Type, Components;
  bool operator<(const ArraySpec& o) const
  {
    return std::tie(this->Name, this->Type, this->Components) < std::tie(o.Name, o.Type, o.Components);
  }
};

std::vector<ArraySpec> SharedArrays(vtkMultiProcessController* controller, vtkDataSetAttributes* attributes, bool holds)
{
  std::set<ArraySpec> mine;
  for (int k = 0; holds && k < attributes->GetNumberOfArrays(); ++k)
  {
    vtkDataArray* a = attributes->GetArray(k);
    if (a && a->GetName() && (a->GetDataType() == VTK_FLOAT || a->GetDataType() == VTK_DOUBLE))
    {
      mine.insert({ a->GetName(), a->GetDataType(), a->GetNumberOfComponents() });
    }
  }
  // One line per array, "type components name"; a holding rank's list ends in
  // a NUL, so that one with no arrays still counts.
  std::string text;
  for (const ArraySpec& spec : mine)
  {
    text += std::to_string(spec.Type) + " " + std::to_string(spec.Components) + " " + spec.Name + "\n";
  }
  vtkNew<vtkCharArray> sent, all;
  if (holds)
  {
    for (char c : text)
    {
      sent->InsertNextValue(c);
    }
    sent->InsertNextValue('\0');
  }
  controller->AllGatherV(sent, all);
  std::map<ArraySpec, int> count;
  int holders = 0;
  std::string list;
  for (vtkIdType i = 0; i < all->GetNumberOfValues(); ++i)
  {
    if (all->GetValue(i) != '\0')
    {
      list += all->GetValue(i);
      continue;
    }
    ++holders;
    std::istringstream lines(list);
    std::string line;
    while (std::getline(lines, line))
    {
      std::istringstream fields(line);
      ArraySpec spec;
      fields >> spec.Type >> spec.Components;
      fields.get();
      std::getline(fields, spec.Name);
      ++count[spec];
    }
    list.clear();
  }
  std::vector<ArraySpec> shared;
  for (const auto& entry : count)
  {
    if (entry.second == holders)
    {
      shared.push_back(entry.first);
    }
  }
  return shared;
}

// Gathers one shared array: this rank's rows in local order, the whole
// array's row of gathered row r at place[r].
void GatherArray(vtkMultiProcessController* controller, vtkDataSetAttributes* local, const ArraySpec& spec,
  vtkIdType rows, const std::vector<vtkIdType>& place, vtkIdType wholeRows, vtkDataSetAttributes* whole)
{
  vtkDataArray* mine = rows > 0 ? local->GetArray(spec.Name.c_str()) : nullptr;
  vtkNew<vtkDoubleArray> sent, all;
  sent->SetNumberOfComponents(spec.Components);
  sent->SetNumberOfTuples(mine ? rows : 0);
  for (vtkIdType i = 0; mine && i < rows; ++i)
  {
    sent->SetTuple(i, mine->GetTuple(i));
  }
  all->SetNumberOfComponents(spec.Components);
  controller->AllGatherV(sent, all);
  vtkSmartPointer<vtkDataArray> array = vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(spec.Type));
  array->SetName(spec.Name.c_str());
  array->SetNumberOfComponents(spec.Components);
  array->SetNumberOfTuples(wholeRows);
  for (vtkIdType r = 0; r < all->GetNumberOfTuples(); ++r)
  {
    if (place[r] >= 0)
    {
      array->SetTuple(place[r], all->GetTuple(r));
    }
  }
  whole->AddArray(array);
}
}

WholePose GatherPose(vtkPolyData* piece, const std::string& name)
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  const vtkIdType n = piece->GetNumberOfPoints();
  vtkDataArray* pointIds = PointIds(piece);
  vtkDataArray* cellIds = CellIds(piece);
  int missing[2] = { n > 0 && !pointIds ? 1 : 0, n > 0 ? 1 : 0 }, anyMissing[2] = { 0, 0 };
  controller->AllReduce(missing, anyMissing, 2, vtkCommunicator::SUM_OP);
  // A pose on one rank alone is whole there: its own order numbers it.
  const bool ownOrder = anyMissing[1] == 1 && anyMissing[0] == 1;
  if (anyMissing[0] && !ownOrder)
  {
    throw InputError(name + " is split over the ranks without GlobalPointIds, so its pieces cannot be put "
      "together: apply Generate Global Ids to the whole pose before it is split (or read it with a serial reader)");
  }
  // Points as (global id, x, y, z); cells as (global id, kind, count, point ids...).
  vtkNew<vtkDoubleArray> points, allPoints;
  points->SetNumberOfComponents(4);
  points->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    piece->GetPoint(i, p);
    const double row[4] = { static_cast<double>(ownOrder ? i : static_cast<vtkIdType>(pointIds->GetTuple1(i))),
      p[0], p[1], p[2] };
    points->SetTypedTuple(i, row);
  }
  vtkNew<vtkIdTypeArray> cells, allCells;
  std::vector<CellRecord> local;
  for (vtkIdType c = 0; c < piece->GetNumberOfCells(); ++c)
  {
    vtkIdType npts;
    const vtkIdType* ids;
    piece->GetCellPoints(c, npts, ids);
    const vtkIdType global = ownOrder ? c : cellIds ? static_cast<vtkIdType>(cellIds->GetTuple1(c)) : -1;
    CellRecord r{ global, KindOf(piece->GetCellType(c)), {} };
    cells->InsertNextValue(r.Global);
    cells->InsertNextValue(r.Kind);
    cells->InsertNextValue(npts);
    for (vtkIdType k = 0; k < npts; ++k)
    {
      r.Points.push_back(ownOrder ? ids[k] : static_cast<vtkIdType>(pointIds->GetTuple1(ids[k])));
      cells->InsertNextValue(r.Points.back());
    }
    local.push_back(std::move(r));
  }
  allPoints->SetNumberOfComponents(4);
  controller->AllGatherV(points, allPoints);
  controller->AllGatherV(cells, allCells);
  const std::vector<ArraySpec> pointArrays = SharedArrays(controller, piece->GetPointData(), n > 0);
  const std::vector<ArraySpec> cellArrays = SharedArrays(controller, piece->GetCellData(), n > 0);

  WholePose pose;
  vtkIdType total = 0;
  for (vtkIdType i = 0; i < allPoints->GetNumberOfTuples(); ++i)
  {
    total = std::max(total, static_cast<vtkIdType>(allPoints->GetComponent(i, 0)) + 1);
  }
  vtkNew<vtkPoints> wholePoints;
  wholePoints->SetDataTypeToDouble();
  wholePoints->SetNumberOfPoints(total);
  std::vector<char> seen(static_cast<size_t>(total), 0);
  for (vtkIdType i = 0; i < allPoints->GetNumberOfTuples(); ++i)
  {
    double row[4];
    allPoints->GetTypedTuple(i, row);
    const vtkIdType g = static_cast<vtkIdType>(row[0]);
    if (g < 0)
    {
      throw InputError(name + " has a negative global point id");
    }
    wholePoints->SetPoint(g, row + 1);
    seen[g] = 1;
  }
  const auto hole = std::find(seen.begin(), seen.end(), 0);
  if (hole != seen.end())
  {
    throw InputError(name + ": no piece holds global point id " + std::to_string(hole - seen.begin()) +
      "; the global point ids must number the whole pose's points 0 .. N - 1");
  }
  std::vector<CellRecord> records;
  for (vtkIdType k = 0; k < allCells->GetNumberOfValues();)
  {
    CellRecord r{ allCells->GetValue(k), static_cast<int>(allCells->GetValue(k + 1)), {},
      static_cast<vtkIdType>(records.size()) };
    const vtkIdType npts = allCells->GetValue(k + 2);
    r.Points.assign(allCells->GetPointer(k + 3), allCells->GetPointer(k + 3) + npts);
    k += 3 + npts;
    records.push_back(std::move(r));
  }
  const size_t gatheredCells = records.size();
  // Each cell once (pieces may share cells), in a rank-independent order.
  std::sort(records.begin(), records.end());
  records.erase(std::unique(records.begin(), records.end(),
                  [](const CellRecord& a, const CellRecord& b) { return !(a < b) && !(b < a); }),
    records.end());
  vtkNew<vtkCellArray> kinds[4];
  std::map<CellRecord, vtkIdType> index[4];
  for (const CellRecord& r : records)
  {
    index[r.Kind][r] = kinds[r.Kind]->GetNumberOfCells();
    kinds[r.Kind]->InsertNextCell(static_cast<vtkIdType>(r.Points.size()), r.Points.data());
  }
  pose.Whole = vtkSmartPointer<vtkPolyData>::New();
  pose.Whole->SetPoints(wholePoints);
  pose.Whole->SetVerts(kinds[0]);
  pose.Whole->SetLines(kinds[1]);
  pose.Whole->SetPolys(kinds[2]);
  pose.Whole->SetStrips(kinds[3]);
  vtkIdType offset[4] = { 0, kinds[0]->GetNumberOfCells(), 0, 0 };
  offset[2] = offset[1] + kinds[1]->GetNumberOfCells();
  offset[3] = offset[2] + kinds[2]->GetNumberOfCells();
  for (vtkIdType i = 0; i < n; ++i)
  {
    pose.PointOfLocal.push_back(ownOrder ? i : static_cast<vtkIdType>(pointIds->GetTuple1(i)));
  }
  for (const CellRecord& r : local)
  {
    pose.CellOfLocal.push_back(offset[r.Kind] + index[r.Kind][r]);
  }
  // The pieces' float and double arrays, whole, so that the morph blends them
  // as it would the whole pose's (a cell shared by pieces is taken once).
  std::vector<vtkIdType> pointPlace(static_cast<size_t>(allPoints->GetNumberOfTuples()));
  for (vtkIdType i = 0; i < allPoints->GetNumberOfTuples(); ++i)
  {
    pointPlace[i] = static_cast<vtkIdType>(allPoints->GetComponent(i, 0));
  }
  std::vector<vtkIdType> cellPlace(gatheredCells, -1);
  for (const CellRecord& r : records)
  {
    cellPlace[r.Row] = offset[r.Kind] + index[r.Kind][r];
  }
  for (const ArraySpec& spec : pointArrays)
  {
    GatherArray(controller, piece->GetPointData(), spec, n, pointPlace, total, pose.Whole->GetPointData());
  }
  for (const ArraySpec& spec : cellArrays)
  {
    GatherArray(controller, piece->GetCellData(), spec, piece->GetNumberOfCells(), cellPlace,
      pose.Whole->GetNumberOfCells(), pose.Whole->GetCellData());
  }
  return pose;
}

void ScatterFrame(
  vtkPolyData* whole, vtkPolyData* piece, const WholePose& map, int precision, vtkPolyData* output)
{
  output->ShallowCopy(piece);
  vtkNew<vtkPoints> points;
  points->SetDataType(precision == vtkAlgorithm::SINGLE_PRECISION ? VTK_FLOAT
      : precision == vtkAlgorithm::DOUBLE_PRECISION || !piece->GetPoints() ? VTK_DOUBLE
                                                                            : piece->GetPoints()->GetDataType());
  points->SetNumberOfPoints(piece->GetNumberOfPoints());
  for (vtkIdType i = 0; i < piece->GetNumberOfPoints(); ++i)
  {
    points->SetPoint(i, whole->GetPoint(map.PointOfLocal[i]));
  }
  output->SetPoints(points);
  output->GetPointData()->SetNormals(nullptr);
  output->GetCellData()->SetNormals(nullptr);
  // The whole frame's own arrays (deviations, spread, anything the morph
  // wrote), taken for this piece's points and cells.
  auto take = [](vtkDataSetAttributes* from, vtkDataSetAttributes* to, const std::vector<vtkIdType>& rows) {
    for (int k = 0; k < from->GetNumberOfArrays(); ++k)
    {
      vtkDataArray* a = from->GetArray(k);
      if (!a || !a->GetName())
      {
        continue;
      }
      vtkSmartPointer<vtkDataArray> b = vtkSmartPointer<vtkDataArray>::Take(a->NewInstance());
      b->SetName(a->GetName());
      b->SetNumberOfComponents(a->GetNumberOfComponents());
      b->SetNumberOfTuples(static_cast<vtkIdType>(rows.size()));
      for (size_t r = 0; r < rows.size(); ++r)
      {
        b->SetTuple(static_cast<vtkIdType>(r), rows[r], a);
      }
      to->AddArray(b);
    }
  };
  take(whole->GetPointData(), output->GetPointData(), map.PointOfLocal);
  take(whole->GetCellData(), output->GetCellData(), map.CellOfLocal);
  if (!piece->GetPointData()->GetScalars() && !piece->GetCellData()->GetScalars() &&
    output->GetCellData()->GetArray(DeviationArrayName))
  {
    output->GetCellData()->SetActiveScalars(DeviationArrayName);
  }
  vtkNew<vtkFieldData> fd;
  fd->ShallowCopy(whole->GetFieldData());
  output->SetFieldData(fd);
}
}
