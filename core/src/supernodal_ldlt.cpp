#include "zoo/supernodal_ldlt.h"

#include "simd4.h"

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace zoo {
namespace {

/// The children of every node of a forest given by its parents (−1 at a root), as CSR: the children of v are
/// list[start[v] … start[v + 1]), ascending.
struct Children {
  std::vector<int> start, list;
  explicit Children(const std::vector<int>& parent) : start(parent.size() + 1, 0), list(parent.size()) {
    for (int p : parent)
      if (p >= 0) ++start[p + 1];
    std::partial_sum(start.begin(), start.end(), start.begin());
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int v = 0; v < static_cast<int>(parent.size()); ++v)
      if (parent[v] >= 0) list[fill[parent[v]]++] = v;
  }
};

// Rows [first, last] of each chosen subtree for the two cores, and the ancestor-closed rest (`in_top`), from
// the elimination tree (parent, −1 at a root; in postorder) and each row's cost. Subtrees are opened from the
// roots down, heaviest first, and dealt out largest first to the lighter core; the split kept is the one
// with the shortest critical path max(core 0, core 1) + top.
void split_elimination_tree(const std::vector<int>& parent, const std::vector<double>& cost,
                            std::vector<std::array<int, 2>> (&subtrees)[2], std::vector<char>& in_top,
                            double& top_share) {
  const int n = static_cast<int>(parent.size());
  std::vector<double> sub(cost);
  std::vector<int> first(n), cand;
  std::iota(first.begin(), first.end(), 0);
  for (int v = 0; v < n; ++v)
    if (parent[v] >= 0) {
      sub[parent[v]] += sub[v];
      first[parent[v]] = std::min(first[parent[v]], first[v]);
    } else {
      cand.push_back(v);
    }
  const Children children(parent);
  auto heavier = [&](int a, int b) { return sub[a] != sub[b] ? sub[a] > sub[b] : a < b; };
  std::vector<int> opened;  // nodes moved to the top, in order
  double top_cost = 0, best = std::numeric_limits<double>::infinity();
  size_t best_opened = 0;
  for (int step = 0; step < 4096 && !cand.empty() && cand.size() <= 512; ++step) {
    std::sort(cand.begin(), cand.end(), heavier);
    double load[2] = {0, 0};
    for (int c : cand) load[load[1] < load[0]] += sub[c];
    const double critical = std::max(load[0], load[1]) + top_cost;
    if (critical < best) best = critical, best_opened = opened.size();
    const int h = cand.front();             // open the heaviest subtree: its root joins the top, its children compete
    if (top_cost + cost[h] >= best) break;  // the top alone would cost more than the best split
    cand.erase(cand.begin());
    opened.push_back(h);
    top_cost += cost[h];
    const auto kids = children.list.begin();
    cand.insert(cand.end(), kids + children.start[h], kids + children.start[h + 1]);
  }
  in_top.assign(n, 0);
  double total = 0, top = 0;
  for (size_t k = 0; k < best_opened; ++k) in_top[opened[k]] = 1, top += cost[opened[k]];
  cand.clear();
  for (int v = 0; v < n; ++v) {
    total += cost[v];
    if (!in_top[v] && (parent[v] < 0 || in_top[parent[v]])) cand.push_back(v);
  }
  std::sort(cand.begin(), cand.end(), heavier);
  double load[2] = {0, 0};
  for (int c : cand) {
    const int core = load[1] < load[0];
    load[core] += sub[c];
    subtrees[core].push_back({first[c], c});
  }
  for (auto& s : subtrees) std::sort(s.begin(), s.end());
  top_share = total > 0 ? top / total : 0.0;
}

}  // namespace

bool SupernodalLdlt::compute(const Eigen::SparseMatrix<double>& A) {
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::AMDOrdering<int>> ldlt(A);
  if (ldlt.info() != Eigen::Success) {
    *this = SupernodalLdlt();
    return false;
  }
  compute_from_factor(ldlt.matrixL().nestedExpression(), ldlt.vectorD(), ldlt.permutationP().indices());
  return true;
}

void SupernodalLdlt::compute_from_factor(const Eigen::SparseMatrix<double>& L, const Eigen::VectorXd& D,
                                         const Eigen::VectorXi& P) {
  *this = SupernodalLdlt();
  using Entry = Eigen::SparseMatrix<double>::InnerIterator;
  const int n = n_ = static_cast<int>(L.cols());

  // Postorder of the elimination tree (parent of column j: its first row below the diagonal); entries per
  // column and per row on the way.
  std::vector<int> parent(n, -1), count(n, 0), row_count_old(n, 0);
  for (int j = 0; j < n; ++j)
    for (Entry it(L, j); it; ++it)
      if (it.row() > j) {
        ++count[j];
        ++row_count_old[it.row()];
        if (parent[j] < 0 || it.row() < parent[j]) parent[j] = static_cast<int>(it.row());
      }
  const Children children(parent);
  std::vector<int> post, stack;
  post.reserve(n);
  std::vector<int> next(children.start.begin(), children.start.end() - 1);
  for (int root = 0; root < n; ++root) {
    if (parent[root] >= 0) continue;
    stack.push_back(root);
    while (!stack.empty()) {
      const int v = stack.back();
      if (next[v] < children.start[v + 1]) {
        stack.push_back(children.list[next[v]++]);
      } else {
        post.push_back(v);
        stack.pop_back();
      }
    }
  }
  std::vector<int> label(n);  // old column → new
  for (int k = 0; k < n; ++k) label[post[k]] = k;
  // New column j is old column post[j] with its rows relabelled. Those rows are ancestors of the column in
  // the tree, and both labellings increase along every path to the root: the rows stay in order.
  D_.resize(n);
  Dinv_.resize(n);
  perm_.resize(n);
  for (int j = 0; j < n; ++j) D_[label[j]] = D[j], Dinv_[label[j]] = 1.0 / D[j], perm_[j] = label[P[j]];

  // The two cores' subtrees. A row costs its entries in both passes.
  std::vector<int> new_parent(n), new_count(n);
  std::vector<double> cost(n);
  for (int j = 0; j < n; ++j) {
    new_parent[label[j]] = parent[j] < 0 ? -1 : label[parent[j]];
    new_count[label[j]] = count[j];
    cost[label[j]] = 1.0 + count[j] + row_count_old[j];
  }
  std::vector<std::array<int, 2>> subtrees[2];
  std::vector<char> in_top;
  split_elimination_tree(new_parent, cost, subtrees, in_top, top_share_);

  // Fundamental supernodes: column j + 1 continues column j's supernode if it is j's parent and j's pattern is
  // {j + 1} ∪ its pattern (equal counts then suffice); never across the top's boundary.
  std::vector<int> supernode_of(n);
  values_.reserve(L.nonZeros());
  for (int j = 0; j < n;) {
    int last = j;
    while (last + 1 < n && new_parent[last] == last + 1 && new_count[last] == new_count[last + 1] + 1 &&
           in_top[last] == in_top[last + 1])
      ++last;
    Supernode s;
    s.first = j;
    s.width = last - j + 1;
    s.values = static_cast<long>(values_.size());
    s.rows_begin = static_cast<int>(rows_.size());
    for (Entry it(L, post[last]); it; ++it)
      if (it.row() > post[last]) rows_.push_back(label[it.row()]);
    s.rows_end = static_cast<int>(rows_.size());
    s.rows_split = s.rows_end;
    if (!in_top[j])
      for (int q = s.rows_begin; q < s.rows_end; ++q)
        if (in_top[rows_[q]]) {
          s.rows_split = q;  // a subtree's ancestors: its own rows first, then the top's (higher labels)
          break;
        }
    // Column t holds rows first + t + 1 … last (the diagonal block), then the rows below, in order; stored
    // as the strictly lower diagonal block packed by rows, then the rows below row-major.
    const int w = s.width;
    const long r = s.rows_end - s.rows_begin, diag = static_cast<long>(w) * (w - 1) / 2;
    values_.resize(values_.size() + diag + r * w);
    double* d = values_.data() + s.values;
    for (int t = 0; t < w; ++t) {
      const int old = post[j + t];
      long k = 0;  // entry k of the column's strictly lower part
      for (Entry it(L, old); it; ++it) {
        if (it.row() <= old) continue;
        if (k < w - 1 - t) {
          const long v = t + 1 + k;  // diagonal-block row
          d[v * (v - 1) / 2 + t] = it.value();
        } else {
          d[diag + (k - (w - 1 - t)) * w + t] = it.value();
        }
        ++k;
      }
    }
    for (int c = j; c <= last; ++c) supernode_of[c] = static_cast<int>(supernodes_.size());
    supernodes_.push_back(s);
    j = last + 1;
  }
  for (int core = 0; core < 2; ++core)
    for (const auto& [lo, hi] : subtrees[core]) {
      const int a = supernode_of[lo], b = supernode_of[hi] + 1;
      if (!core_supernodes_[core].empty() && core_supernodes_[core].back()[1] == a)
        core_supernodes_[core].back()[1] = b;
      else
        core_supernodes_[core].push_back({a, b});
    }
  for (size_t k = 0; k < supernodes_.size(); ++k)
    if (in_top[supernodes_[k].first]) top_supernodes_.push_back(static_cast<int>(k));
  for (int j = 0; j < n; ++j)
    if (in_top[j]) top_rows_.push_back(j);
  for (auto& b : buffer_) b.assign(4 * static_cast<size_t>(n), 0.0);
}

// What the solve kernels read (supernodal_kernels.inc).
struct SupernodalView {
  const SupernodalLdlt::Supernode* supernodes;
  const int* rows;
  const double* values;
  const double* dinv;
  const std::vector<std::array<int, 2>>* core_supernodes;  ///< [2]
  const std::vector<int>& top_supernodes;
  const std::vector<int>& top_rows;
  double* buffer[2];
};

namespace supernodal_kernels_base {
namespace simd = ::zoo::simd::native;
#include "supernodal_kernels.inc"
}  // namespace supernodal_kernels_base
#if ZOO_SIMD_DISPATCH
ZOO_AVX2_BEGIN
namespace supernodal_kernels_avx2 {
namespace simd = ::zoo::simd::avx2;
#include "supernodal_kernels.inc"
}  // namespace supernodal_kernels_avx2
ZOO_AVX2_END
#endif

void SupernodalLdlt::solve(double* Y, bool parallel) {
  const SupernodalView view{
      supernodes_.data(), rows_.data(),    values_.data(), Dinv_.data(),
      core_supernodes_,   top_supernodes_, top_rows_,      {buffer_[0].data(), buffer_[1].data()}};
  ZOO_SIMD_CALL(supernodal_kernels_base, supernodal_kernels_avx2, solve(view, Y, parallel));
}

}  // namespace zoo
