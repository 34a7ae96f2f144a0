// SPDX-License-Identifier: BSD-3-Clause
// Regression images of the morph: renders one scene with a fixed camera and
// image size and compares it with its baseline (vtkRegressionTestImageThreshold).
//
//   TestMorphImage <scene> [--expect-mismatch] [--deviation-scale s]
//                  -D <data dir> -V <baseline.png> -T <output dir>
//
// Scenes: polygon-t0, polygon-t0.5, polygon-t1 (the sine strip), horse-t0.5
// (coloured by EdgeLengthDeviation on 0 to 0.02, the range of the default
// method's own deviations), skeleton-t0.5. With --expect-mismatch the test
// passes only if the comparison reports a mismatch: it proves that a changed
// picture is caught. --deviation-scale multiplies the horse's deviations
// before they are coloured, as a regression of the morph's quality would.
#include "SyntheticMeshes.h"
#include "vtkIsometricMorph.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTubeFilter.h"
#include "vtkXMLPolyDataReader.h"

#include <vtksys/SystemTools.hxx>

#include <cstring>
#include <iostream>
#include <string>
#include <vector>

namespace
{
vtkSmartPointer<vtkPolyData> ToPolyData(const imorph::Points& x, const imorph::Triangles& cells)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (Eigen::Index i = 0; i < x.cols(); ++i)
  {
    points->InsertNextPoint(x.col(i).data());
  }
  vtkNew<vtkCellArray> polys;
  for (const imorph::Triangle& c : cells)
  {
    const vtkIdType ids[3] = { c[0], c[1], c[2] };
    polys->InsertNextCell(3, ids);
  }
  pd->SetPoints(points);
  pd->SetPolys(polys);
  return pd;
}

std::string Arg(int argc, char* argv[], const char* flag)
{
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (!std::strcmp(argv[i], flag))
    {
      return argv[i + 1];
    }
  }
  return "";
}
}

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::cerr << "usage: TestMorphImage <scene> [--expect-mismatch] -D data -V baseline -T dir\n";
    return 2;
  }
  const std::string scene = argv[1];
  const std::string data = Arg(argc, argv, "-D");
  const std::string baseline = Arg(argc, argv, "-V");
  // Where the produced and difference images go on a mismatch.
  vtksys::SystemTools::MakeDirectory(Arg(argc, argv, "-T"));
  bool expectMismatch = false;
  for (int i = 1; i < argc; ++i)
  {
    expectMismatch = expectMismatch || !std::strcmp(argv[i], "--expect-mismatch");
  }
  const std::string scale = Arg(argc, argv, "--deviation-scale");
  const double deviationScale = scale.empty() ? 1.0 : std::stod(scale);

  vtkNew<vtkIsometricMorph> morph;
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.82, 0.85, 0.9);
  vtkNew<vtkActor> actor;
  vtkNew<vtkPolyDataMapper> mapper;
  actor->SetMapper(mapper);
  renderer->AddActor(actor);
  vtkCamera* camera = renderer->GetActiveCamera();
  double t = 0.5;
  // Objects the pipeline needs alive until rendering.
  vtkSmartPointer<vtkPolyData> source, target;
  vtkNew<vtkPLYReader> plySource, plyTarget;
  vtkNew<vtkXMLPolyDataReader> xmlSource, xmlTarget;
  vtkNew<vtkTubeFilter> tubes;

  if (scene.rfind("polygon-t", 0) == 0)
  {
    t = std::stod(scene.substr(9));
    const imorph::test::PosePair strip = imorph::test::SineStrip();
    source = ToPolyData(strip.Source, strip.Cells);
    target = ToPolyData(strip.Target, strip.Cells);
    morph->SetInputData(0, source);
    morph->SetTargetData(target);
    mapper->SetInputConnection(morph->GetOutputPort());
    mapper->ScalarVisibilityOff();
    actor->GetProperty()->SetColor(0.85, 0.55, 0.25);
    actor->GetProperty()->EdgeVisibilityOn();
    camera->SetFocalPoint(4.9, 0.0, 1.1);
    camera->SetPosition(4.9, -9.0, 9.0);
    camera->SetViewUp(0.0, 0.0, 1.0);
    camera->SetViewAngle(40.0);
  }
  else if (scene == "horse-t0.5")
  {
    plySource->SetFileName((data + "/horse-gallop-0001.ply").c_str());
    plyTarget->SetFileName((data + "/horse-gallop-0020.ply").c_str());
    morph->SetInputConnection(0, plySource->GetOutputPort());
    morph->SetTargetConnection(plyTarget->GetOutputPort());
    mapper->SetInputConnection(morph->GetOutputPort());
    mapper->SetScalarModeToUseCellFieldData();
    mapper->SelectColorArray("EdgeLengthDeviation");
    mapper->SetScalarRange(0.0, 0.02);
    vtkNew<vtkLookupTable> lut;
    lut->SetHueRange(0.0, 0.0);
    lut->SetSaturationRange(0.0, 1.0);
    lut->SetValueRange(0.95, 0.6);
    lut->Build();
    mapper->SetLookupTable(lut);
    camera->SetFocalPoint(0.0, 0.7, -0.3);
    camera->SetPosition(4.2, 0.9, -0.3);
    camera->SetViewUp(0.0, 1.0, 0.0);
    camera->SetViewAngle(30.0);
  }
  else if (scene == "skeleton-t0.5")
  {
    xmlSource->SetFileName((data + "/skeleton-walk-0000.vtp").c_str());
    xmlTarget->SetFileName((data + "/skeleton-walk-0240.vtp").c_str());
    morph->SetInputConnection(0, xmlSource->GetOutputPort());
    morph->SetTargetConnection(xmlTarget->GetOutputPort());
    tubes->SetInputConnection(morph->GetOutputPort());
    tubes->SetRadius(0.8);
    tubes->SetNumberOfSides(10);
    mapper->SetInputConnection(tubes->GetOutputPort());
    mapper->ScalarVisibilityOff();
    actor->GetProperty()->SetColor(0.2, 0.45, 0.7);
    camera->SetFocalPoint(-11.0, 32.0, -161.0);
    camera->SetPosition(-11.0, 32.0, 40.0);
    camera->SetViewUp(0.0, 1.0, 0.0);
    camera->SetViewAngle(24.0);
  }
  else
  {
    std::cerr << "unknown scene " << scene << "\n";
    return 2;
  }

  morph->UpdateTimeStep(t);
  if (morph->GetOutput()->GetNumberOfPoints() == 0)
  {
    std::cerr << scene << ": the morph produced no output\n";
    return 1;
  }
  vtkNew<vtkPolyData> scaled;
  if (deviationScale != 1.0)
  {
    // The same frame with its deviations scaled, rendered in its place.
    scaled->ShallowCopy(morph->GetOutput());
    vtkNew<vtkDoubleArray> deviation;
    deviation->DeepCopy(scaled->GetCellData()->GetArray("EdgeLengthDeviation"));
    for (vtkIdType c = 0; c < deviation->GetNumberOfValues(); ++c)
    {
      deviation->SetValue(c, deviationScale * deviation->GetValue(c));
    }
    scaled->GetCellData()->AddArray(deviation);
    mapper->SetInputData(scaled);
  }
  vtkNew<vtkRenderWindow> window;
  window->SetSize(400, 300);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  // Render the morph at t: the mapper's update must request the same time.
  mapper->UpdateTimeStep(t);
  renderer->ResetCameraClippingRange();
  window->Render();

  // Threshold: vtkTesting's summed colour distance; Mesa's software renderer
  // reproduces exactly, so this leaves room only for minor rasterisation noise.
  const int result = vtkRegressionTestImageThreshold(window, 0.05);
  if (expectMismatch)
  {
    // A missing baseline also reads as FAILED: that must not count as a caught mismatch.
    if (!vtksys::SystemTools::FileExists(baseline))
    {
      std::cerr << "the baseline " << baseline << " does not exist\n";
      return 1;
    }
    const bool caught = result == vtkTesting::FAILED;
    std::cout << scene << (caught ? ": mismatch reported, as expected\n"
                                  : ": the comparison did not report the expected mismatch\n");
    return caught ? 0 : 1;
  }
  return result == vtkTesting::FAILED ? 1 : 0;
}
