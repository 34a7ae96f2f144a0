// SPDX-License-Identifier: BSD-3-Clause
// The smallest outside user of the installed vtkIsometricMorph.
#include <vtkIsometricMorph.h>
#include <vtkNew.h>
#include <vtkPLYReader.h>
#include <vtkPolyData.h>

#include <iostream>

int main(int argc, char* argv[])
{
  if (argc != 3)
  {
    return 2;
  }
  vtkNew<vtkPLYReader> a, b;
  a->SetFileName(argv[1]);
  b->SetFileName(argv[2]);
  vtkNew<vtkIsometricMorph> morph;
  morph->SetInputConnection(a->GetOutputPort());
  morph->SetTargetConnection(b->GetOutputPort());
  morph->UpdateTimeStep(0.5);
  std::cout << "outside project morphed " << morph->GetOutput()->GetNumberOfPoints() << " points\n";
  return morph->GetOutput()->GetNumberOfPoints() > 0 ? 0 : 1;
}
