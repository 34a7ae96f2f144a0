// SPDX-License-Identifier: BSD-3-Clause
// The stitching's own back-substitution on CHOLMOD's supernodal factor
// against Eigen's SimplicialLDLT on the same system (the Laplacian of real
// meshes with one point anchored): the same solution to round-off, a small
// residual, and the two-thread solve bit-identical to the one-thread one.
#include "SupernodalSolve.h"
#include "TestHelpers.h"

#include <Eigen/SparseCholesky>

#include <random>

using namespace imorph;

namespace
{
// The stitching's matrix: every triangle edge once (an interior edge twice),
// point 0 anchored (its row and column removed).
Eigen::SparseMatrix<double> AnchoredLaplacian(const MeshTopology& topo)
{
  const int n = topo.NumberOfPoints - 1;
  std::vector<Eigen::Triplet<double>> entries;
  for (const Triangle& c : topo.Cells)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int i = c[k] - 1, j = c[(k + 1) % 3] - 1;
      for (const auto& [p, q] : { std::pair<int, int>(i, j), std::pair<int, int>(j, i) })
      {
        if (p < 0)
        {
          continue;
        }
        entries.emplace_back(p, p, 1.0);
        if (q >= 0)
        {
          entries.emplace_back(p, q, -1.0);
        }
      }
    }
  }
  Eigen::SparseMatrix<double> a(n, n);
  a.setFromTriplets(entries.begin(), entries.end());
  return a;
}

void CheckMesh(const std::string& file, bool expectTwoParts)
{
  const PlyMesh mesh = ReadPly(test::DataFile(file));
  const MeshTopology topo = MeshTopology::Build(static_cast<int>(mesh.X.cols()), mesh.Cells);
  const Eigen::SparseMatrix<double> a = AnchoredLaplacian(topo);
  const SupernodalCholesky factor(a);
  test::Check(factor.HasTwoParts() == expectTwoParts,
    file + ": the elimination forest is " + (factor.HasTwoParts() ? "" : "not ") + "split in two");

  std::mt19937 random(5);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Points b(3, a.rows());
  for (Eigen::Index i = 0; i < b.size(); ++i)
  {
    b.data()[i] = uniform(random);
  }
  Points x = b, serial = b;
  factor.Solve(x);
  factor.Solve(serial, false);
  test::Check(x == serial, file + ": two-thread and one-thread solves differ");

  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> reference(a);
  const Eigen::MatrixX3d expected = reference.solve(Eigen::MatrixX3d(b.transpose()));
  const double scale = expected.cwiseAbs().maxCoeff();
  test::CheckAtMost((x.transpose() - expected).cwiseAbs().maxCoeff() / scale, 1e-9,
    file + ": largest difference to SimplicialLDLT, relative");
  const Eigen::MatrixX3d residual = a * Eigen::MatrixX3d(x.transpose()) - Eigen::MatrixX3d(b.transpose());
  test::CheckAtMost(residual.norm() / b.norm(), 1e-12, file + ": relative residual");
}
}

int main()
{
  CheckMesh("horse-gallop-0001.ply", true);    // 8,431 points: the parts run one after the other
  CheckMesh("elephant-pose-reference.ply", true); // 42,321 points: on two threads
  return test::Finish("TestSupernodalSolve");
}
