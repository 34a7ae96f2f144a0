// SPDX-License-Identifier: BSD-3-Clause
#include "SupernodalSolve.h"

#include "ParallelBlocks.h"

#include <dlfcn.h>

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

namespace imorph
{
namespace
{
// Below this many columns a second thread costs more than it saves.
constexpr int ParallelColumns = 20000;

// OpenBLAS, the fast BLAS that CHOLMOD's supernodal factorisation calls on
// Debian, splits its products differently with each thread count: the
// factor's last bits, and with them every frame, would depend on the cores
// and on how MPI binds its ranks. While one of these lives, OpenBLAS (when
// it is the BLAS loaded) runs on one thread. It is looked up at run time,
// as CHOLMOD runs on any BLAS, and by its own name, since a plugin's
// libraries are not in the global scope.
class OneBlasThread
{
public:
  OneBlasThread()
  {
    void* openblas = dlopen("libopenblas.so.0", RTLD_LAZY | RTLD_NOLOAD);
    void* from = openblas ? openblas : RTLD_DEFAULT;
    this->Get = reinterpret_cast<int (*)()>(dlsym(from, "openblas_get_num_threads"));
    this->Set = reinterpret_cast<void (*)(int)>(dlsym(from, "openblas_set_num_threads"));
    if (this->Get && this->Set)
    {
      this->Saved = this->Get();
      this->Set(1);
    }
    if (openblas)
    {
      dlclose(openblas); // drops the reference taken above; the library stays
    }
  }
  ~OneBlasThread()
  {
    if (this->Get && this->Set)
    {
      this->Set(this->Saved);
    }
  }
  OneBlasThread(const OneBlasThread&) = delete;
  OneBlasThread& operator=(const OneBlasThread&) = delete;

private:
  int (*Get)() = nullptr;
  void (*Set)(int) = nullptr;
  int Saved = 1;
};
}

SupernodalCholesky::SupernodalCholesky(const Eigen::SparseMatrix<double>& a)
  : Size(static_cast<int>(a.rows()))
{
  cholmod_start(&this->Common);
  this->Common.supernodal = CHOLMOD_SUPERNODAL;
  this->Common.final_asis = 1;
  // A view of the lower triangle; CHOLMOD only reads it.
  cholmod_sparse view{};
  view.nrow = view.ncol = static_cast<size_t>(a.rows());
  view.nzmax = static_cast<size_t>(a.nonZeros());
  view.p = const_cast<int*>(a.outerIndexPtr());
  view.i = const_cast<int*>(a.innerIndexPtr());
  view.x = const_cast<double*>(a.valuePtr());
  view.nz = nullptr;
  view.stype = -1;
  view.itype = CHOLMOD_INT;
  view.xtype = CHOLMOD_REAL;
  view.dtype = CHOLMOD_DOUBLE;
  view.sorted = 1;
  view.packed = 1;
  if (!a.isCompressed())
  {
    throw std::runtime_error("SupernodalCholesky: the matrix must be compressed");
  }
  const OneBlasThread deterministic;
  this->Factor = cholmod_analyze(&view, &this->Common);
  if (!this->Factor || !cholmod_factorize(&view, this->Factor, &this->Common) ||
    this->Common.status != CHOLMOD_OK || !this->Factor->is_super ||
    static_cast<int>(this->Factor->minor) < this->Size)
  {
    const int status = this->Common.status;
    if (this->Factor)
    {
      cholmod_free_factor(&this->Factor, &this->Common);
    }
    cholmod_finish(&this->Common);
    throw std::runtime_error(
      "CHOLMOD could not factorise the stitching system (status " + std::to_string(status) + ")");
  }

  // The supernodal elimination forest: a supernode's parent holds the first
  // row below its diagonal block. Parents always come after their children.
  const int ns = static_cast<int>(this->Factor->nsuper);
  const int* super = static_cast<const int*>(this->Factor->super);
  const int* pi = static_cast<const int*>(this->Factor->pi);
  const int* rows = static_cast<const int*>(this->Factor->s);
  std::vector<int> superOf(this->Size);
  for (int s = 0; s < ns; ++s)
  {
    std::fill(superOf.begin() + super[s], superOf.begin() + super[s + 1], s);
  }
  std::vector<int> parent(ns, -1);
  std::vector<double> subtree(ns, 0.0);
  std::vector<std::vector<int>> children(ns);
  std::vector<int> candidates;
  for (int s = 0; s < ns; ++s)
  {
    const int ncol = super[s + 1] - super[s], nrow = pi[s + 1] - pi[s];
    subtree[s] += static_cast<double>(ncol) * nrow;
    if (nrow > ncol)
    {
      parent[s] = superOf[rows[pi[s] + ncol]];
      subtree[parent[s]] += subtree[s];
      children[parent[s]].push_back(s);
    }
    else
    {
      candidates.push_back(s);
    }
  }
  // Split: while the two bins (heaviest subtree first into the lighter bin)
  // are more than 5% apart, move the root of the heaviest subtree to the top
  // and consider its children instead. The top is solved by one thread.
  double total = 0.0;
  for (int s : candidates)
  {
    total += subtree[s];
  }
  std::vector<int> bin;
  double top = 0.0;
  for (int round = 0; round < 1000 && !candidates.empty(); ++round)
  {
    std::sort(candidates.begin(), candidates.end(),
      [&](int x, int y) { return subtree[x] != subtree[y] ? subtree[x] > subtree[y] : x < y; });
    double load[2] = { 0.0, 0.0 };
    bin.assign(candidates.size(), 0);
    for (size_t k = 0; k < candidates.size(); ++k)
    {
      bin[k] = load[1] < load[0] ? 1 : 0;
      load[bin[k]] += subtree[candidates[k]];
    }
    if (std::max(load[0], load[1]) <= 0.525 * (total - top) || top > 0.25 * total)
    {
      break;
    }
    const int heaviest = candidates.front();
    candidates.erase(candidates.begin());
    const int ncol = super[heaviest + 1] - super[heaviest];
    top += static_cast<double>(ncol) * (pi[heaviest + 1] - pi[heaviest]);
    this->TopSupernodes.push_back(heaviest);
    candidates.insert(candidates.end(), children[heaviest].begin(), children[heaviest].end());
  }
  std::vector<int> part(ns, -1);
  for (size_t k = 0; k < candidates.size(); ++k)
  {
    // Every supernode of the subtree joins the candidate's bin.
    std::vector<int> stack(1, candidates[k]);
    while (!stack.empty())
    {
      const int s = stack.back();
      stack.pop_back();
      part[s] = bin[k];
      stack.insert(stack.end(), children[s].begin(), children[s].end());
    }
  }
  for (int s = 0; s < ns; ++s)
  {
    if (part[s] >= 0)
    {
      this->PartSupernodes[part[s]].push_back(s);
    }
  }
  std::sort(this->TopSupernodes.begin(), this->TopSupernodes.end());
  std::vector<int> topIndex(this->Size, -1);
  for (int s : this->TopSupernodes)
  {
    for (int c = super[s]; c < super[s + 1]; ++c)
    {
      topIndex[c] = static_cast<int>(this->TopColumns.size());
      this->TopColumns.push_back(c);
    }
  }
  const int nTop = static_cast<int>(this->TopColumns.size());
  this->RedirectedRows.assign(rows, rows + pi[ns]);
  for (int p = 0; p < 2; ++p)
  {
    for (int s : this->PartSupernodes[p])
    {
      for (int r = pi[s]; r < pi[s + 1]; ++r)
      {
        const int c = rows[r];
        if (topIndex[c] >= 0)
        {
          this->RedirectedRows[r] = this->Size + p * nTop + topIndex[c];
        }
      }
    }
  }
  this->Work.resize(3, this->Size + 2 * nTop);
}

SupernodalCholesky::~SupernodalCholesky()
{
  cholmod_free_factor(&this->Factor, &this->Common);
  cholmod_finish(&this->Common);
}

// L y = w for the supernodes listed, in order. Per supernode: the dense
// triangular solve of its diagonal block, then one update of each row below
// it (the three coordinates together).
void SupernodalCholesky::Forward(int which, Points& w) const
{
  const int* super = static_cast<const int*>(this->Factor->super);
  const int* pi = static_cast<const int*>(this->Factor->pi);
  const int* px = static_cast<const int*>(this->Factor->px);
  const double* lx = static_cast<const double*>(this->Factor->x);
  const int* rows = which < 2 ? this->RedirectedRows.data() : static_cast<const int*>(this->Factor->s);
  const std::vector<int>& list = which < 2 ? this->PartSupernodes[which] : this->TopSupernodes;
  for (int s : list)
  {
    const int k1 = super[s], ncol = super[s + 1] - k1, nrow = pi[s + 1] - pi[s];
    const double* l = lx + px[s]; // column-major, nrow x ncol
    for (int j = 0; j < ncol; ++j)
    {
      const double* col = l + static_cast<size_t>(j) * nrow;
      const Vec3 wj = w.col(k1 + j) / col[j];
      w.col(k1 + j) = wj;
      for (int i = j + 1; i < ncol; ++i)
      {
        w.col(k1 + i) -= col[i] * wj;
      }
    }
    const int* below = rows + pi[s];
    for (int i = ncol; i < nrow; ++i)
    {
      Vec3 sum = Vec3::Zero();
      for (int j = 0; j < ncol; ++j)
      {
        sum += l[static_cast<size_t>(j) * nrow + i] * w.col(k1 + j);
      }
      w.col(below[i]) -= sum;
    }
  }
}

// L' x = y for the supernodes listed, in reverse order; reads only the rows
// below each supernode, so it never needs the redirected copies.
void SupernodalCholesky::Backward(int which, Points& w) const
{
  const int* super = static_cast<const int*>(this->Factor->super);
  const int* pi = static_cast<const int*>(this->Factor->pi);
  const int* px = static_cast<const int*>(this->Factor->px);
  const double* lx = static_cast<const double*>(this->Factor->x);
  const int* rows = static_cast<const int*>(this->Factor->s);
  const std::vector<int>& list = which < 2 ? this->PartSupernodes[which] : this->TopSupernodes;
  for (auto it = list.rbegin(); it != list.rend(); ++it)
  {
    const int s = *it;
    const int k1 = super[s], ncol = super[s + 1] - k1, nrow = pi[s + 1] - pi[s];
    const double* l = lx + px[s];
    const int* below = rows + pi[s];
    for (int i = ncol; i < nrow; ++i)
    {
      const Vec3 xi = w.col(below[i]);
      for (int j = 0; j < ncol; ++j)
      {
        w.col(k1 + j) -= l[static_cast<size_t>(j) * nrow + i] * xi;
      }
    }
    for (int j = ncol - 1; j >= 0; --j)
    {
      const double* col = l + static_cast<size_t>(j) * nrow;
      Vec3 xj = w.col(k1 + j);
      for (int i = j + 1; i < ncol; ++i)
      {
        xj -= col[i] * w.col(k1 + i);
      }
      w.col(k1 + j) = xj / col[j];
    }
  }
}

void SupernodalCholesky::Solve(Points& b, bool parallel) const
{
  const int n = this->Size;
  const int nTop = static_cast<int>(this->TopColumns.size());
  const int* perm = static_cast<const int*>(this->Factor->Perm);
  Points& w = this->Work;
  for (int k = 0; k < n; ++k)
  {
    w.col(k) = b.col(perm[k]);
  }
  w.rightCols(2 * nTop).setZero();
  // The two parts touch disjoint columns (their top updates go to their own
  // copies), so they may run at once; the arithmetic is the same either way.
  const bool threads = parallel && n >= ParallelColumns && this->HasTwoParts() && DefaultThreads() > 1;
  RunTwo(threads, [&](int part) { this->Forward(part, w); });
  for (int k = 0; k < nTop; ++k)
  {
    w.col(this->TopColumns[k]) += w.col(n + k);
    w.col(this->TopColumns[k]) += w.col(n + nTop + k);
  }
  this->Forward(2, w);
  this->Backward(2, w);
  RunTwo(threads, [&](int part) { this->Backward(part, w); });
  for (int k = 0; k < n; ++k)
  {
    b.col(perm[k]) = w.col(k);
  }
}
}
