// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBVHReader.h"

#include "BVHMotion.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkFieldData.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkBVHReader);

// The clip as last read, and what it was read from.
struct vtkBVHReader::Internals
{
  std::unique_ptr<imorph::BVHMotion> Motion;
  std::string ReadFrom;
  std::filesystem::file_time_type WrittenAt; // the file's modification time then
};

namespace
{
// Time steps of the motion: frames 0, stride, 2 stride, ... (none for a rest pose).
int NumberOfSteps(const imorph::BVHMotion& motion, int stride, int restPose)
{
  const int frames = motion.NumberOfFrames();
  return restPose != vtkBVHReader::NO_REST_POSE || frames == 0 ? 0 : (frames - 1) / stride + 1;
}
}

//------------------------------------------------------------------------------
vtkBVHReader::vtkBVHReader()
  : Internal(new Internals)
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkBVHReader::~vtkBVHReader()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
int vtkBVHReader::GetNumberOfFrames() const
{
  return this->Internal->Motion ? this->Internal->Motion->NumberOfFrames() : 0;
}

//------------------------------------------------------------------------------
double vtkBVHReader::GetFrameTime() const
{
  return this->Internal->Motion ? this->Internal->Motion->FrameTime() : 0.0;
}

//------------------------------------------------------------------------------
bool vtkBVHReader::ReadMotion()
{
  // Read again only for another file or a file written since: the
  // settings apply to the clip as read.
  Internals& in = *this->Internal;
  const std::string name = this->FileName ? this->FileName : "";
  std::error_code error;
  const auto written = std::filesystem::last_write_time(name, error);
  if (in.Motion && in.ReadFrom == name && !error && written == in.WrittenAt)
  {
    return true;
  }
  in.Motion.reset();
  in.ReadFrom = name;
  in.WrittenAt = written;
  if (name.empty())
  {
    vtkErrorMacro(<< "No FileName: give the .bvh file to read.");
    return false;
  }
  std::ifstream file(name, std::ios::binary);
  if (!file)
  {
    vtkErrorMacro(<< name << ": cannot open the file.");
    return false;
  }
  try
  {
    in.Motion = std::make_unique<imorph::BVHMotion>(imorph::BVHMotion::Read(file, name));
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
int vtkBVHReader::RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  // Every piece but 0 is empty: the skeleton is small, and one rank holding
  // it whole is what the morphs' parallel paths expect.
  outInfo->Set(vtkAlgorithm::CAN_HANDLE_PIECE_REQUEST(), 1);
  if (!this->ReadMotion())
  {
    return 0;
  }
  const imorph::BVHMotion& motion = *this->Internal->Motion;
  const int steps = NumberOfSteps(motion, this->FrameStride, this->RestPose);
  if (steps == 0)
  {
    return 1;
  }
  std::vector<double> times(static_cast<size_t>(steps));
  for (int k = 0; k < steps; ++k)
  {
    times[k] = static_cast<double>(k) * this->FrameStride * motion.FrameTime();
  }
  outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), times.data(), static_cast<int>(times.size()));
  const double range[2] = { times.front(), times.back() };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  return 1;
}

//------------------------------------------------------------------------------
int vtkBVHReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outInfo);
  output->Initialize();
  Internals& in = *this->Internal;
  if (!in.Motion)
  {
    return 0; // RequestInformation gave the error
  }
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) &&
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) > 0)
  {
    return 1;
  }
  const imorph::BVHMotion& motion = *in.Motion;

  // The frame: the time step at or before the requested time.
  int frame = this->RestPose == FIRST_FRAME && motion.NumberOfFrames() > 0 ? 0 : -1;
  const int steps = NumberOfSteps(motion, this->FrameStride, this->RestPose);
  if (steps > 0)
  {
    int step = 0;
    if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
    {
      const double t = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
      const double last = steps - 1;
      // A tolerance of a millionth of a frame, so that a time computed as
      // f * FrameTime elsewhere lands on frame f.
      const double spacing = this->FrameStride * motion.FrameTime();
      const double k = std::floor(t / spacing + 1e-6);
      step = !(k > 0.0) ? 0 : static_cast<int>(std::min(k, last)); // NaN: the first frame
    }
    frame = step * this->FrameStride;
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), frame * motion.FrameTime());
  }
  const imorph::Points x = frame >= 0 ? motion.Pose(frame, this->Scale) : motion.ZeroPose(this->Scale);

  const std::vector<imorph::BVHJoint>& joints = motion.Joints();
  const vtkIdType n = static_cast<vtkIdType>(joints.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  vtkNew<vtkStringArray> names;
  names->SetName("JointName");
  names->SetNumberOfValues(n);
  vtkNew<vtkIntArray> depth;
  depth->SetName("Depth");
  depth->SetNumberOfValues(n);
  vtkNew<vtkIntArray> parent;
  parent->SetName("Parent");
  parent->SetNumberOfValues(n);
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName("JointId");
  ids->SetNumberOfValues(n);
  vtkNew<vtkCellArray> lines;
  for (const imorph::Bone& bone : motion.Bones())
  {
    const vtkIdType ends[2] = { bone[0], bone[1] };
    lines->InsertNextCell(2, ends);
  }
  for (vtkIdType j = 0; j < n; ++j)
  {
    points->SetPoint(j, x(0, j), x(1, j), x(2, j));
    names->SetValue(j, joints[j].Name);
    depth->SetValue(j, joints[j].Depth);
    parent->SetValue(j, joints[j].Parent);
    ids->SetValue(j, j);
  }
  output->SetPoints(points);
  output->SetLines(lines);
  output->GetPointData()->AddArray(names);
  output->GetPointData()->AddArray(depth);
  output->GetPointData()->AddArray(parent);
  output->GetPointData()->SetGlobalIds(ids);
  vtkNew<vtkDoubleArray> frameTime;
  frameTime->SetName("FrameTime");
  frameTime->InsertNextValue(motion.FrameTime());
  output->GetFieldData()->AddArray(frameTime);
  vtkNew<vtkIntArray> shown;
  shown->SetName("Frame");
  shown->InsertNextValue(frame);
  output->GetFieldData()->AddArray(shown);
  return 1;
}

//------------------------------------------------------------------------------
void vtkBVHReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "Scale: " << this->Scale << "\n";
  os << indent << "FrameStride: " << this->FrameStride << "\n";
  os << indent << "RestPose: "
     << (this->RestPose == FIRST_FRAME ? "frame 0" : this->RestPose == ZERO_POSE ? "zero pose" : "none (the motion)")
     << "\n";
}
