#include "advat/lab/nash.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <nlopt.hpp>
#include <tuple>

#include "advat/rng.h"

namespace advat::lab {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using ConstMap = Eigen::Map<const VectorXd>;

constexpr double kInf = std::numeric_limits<double>::infinity();
// Probabilities above this count as the support when equalising payoffs.
constexpr double kSupport = 1e-7;
// General-sum games up to this many cells also start from every pure profile.
constexpr Eigen::Index kMaxPureStarts = 1024;

// Payoffs mapped affinely onto [0, 1]: equilibria do not change, and the solver's
// tolerances mean the same thing whatever the unit (AR in hundreds, win rates in 0-1).
MatrixXd normalised(const MatrixXd& a) {
  const double lo = a.minCoeff(), r = a.maxCoeff() - lo;
  return r > 0 ? MatrixXd((a.array() - lo) / r) : MatrixXd(MatrixXd::Zero(a.rows(), a.cols()));
}

// Runs NLopt, ignoring its verdict: the caller keeps the best point it saw and certifies it.
// Returns the result's name or the exception's text, for an honest status.
std::string run(nlopt::opt& opt, std::vector<double>& z) {
  double f = 0;
  try {
    return nlopt_result_to_string(nlopt_result(opt.optimize(z, f)));
  } catch (const std::exception& e) {
    return e.what();
  }
}

void set_tolerances(nlopt::opt& opt, int max_evaluations) {
  opt.set_xtol_rel(1e-14);
  opt.set_ftol_abs(1e-16);
  opt.set_maxeval(max_evaluations > 0 ? max_evaluations : 400 * int(opt.get_dimension()) + 2000);
}

// The weights w on a support that make every equation's payoff the same: P w = v 1,
// sum w = 1 (rows of P: the opponent's support; columns: ours). Minimum-norm least squares,
// so a degenerate support still gives an answer; the caller certifies it.
VectorXd equalise(const MatrixXd& p) {
  const Eigen::Index k = p.rows(), s = p.cols();
  MatrixXd m = MatrixXd::Zero(k + 1, s + 1);
  m.topLeftCorner(k, s) = p;
  m.topRightCorner(k, 1).setConstant(-1);
  m.bottomLeftCorner(1, s).setOnes();
  VectorXd rhs = VectorXd::Zero(k + 1);
  rhs(k) = 1;
  return m.completeOrthogonalDecomposition().solve(rhs).head(s);
}

std::vector<int> support(const VectorXd& v) {
  std::vector<int> s;
  for (int i = 0; i < v.size(); ++i)
    if (v(i) > kSupport) s.push_back(i);
  return s;
}

MatrixXd sub(const MatrixXd& a, const std::vector<int>& rows, const std::vector<int>& cols) {
  MatrixXd out(rows.size(), cols.size());
  for (size_t i = 0; i < rows.size(); ++i)
    for (size_t j = 0; j < cols.size(); ++j) out(i, j) = a(rows[i], cols[j]);
  return out;
}

VectorXd scatter(const VectorXd& w, const std::vector<int>& idx, Eigen::Index n) {
  VectorXd v = VectorXd::Zero(n);
  for (size_t i = 0; i < idx.size(); ++i) v(idx[i]) = w(i);
  return to_simplex(v);
}

// ---- zero-sum: max v s.t. A^T x >= v 1, x in the simplex -------------------------------

// One player's side: the maximin mixture of `a` (this player picks a row and maximises).
// NLopt's variables are (x, v); every point it evaluates is projected onto the simplex and
// its guarantee min_j (A^T x)_j kept if it is the best so far.
struct Maximin {
  MatrixXd a;
  VectorXd best;
  double best_lower = -kInf;

  bool offer(const VectorXd& x) {
    const VectorXd p = to_simplex(x);
    const double l = (a.transpose() * p).minCoeff();
    if (l <= best_lower) return false;
    best_lower = l, best = p;
    return true;
  }

  static double objective(unsigned n, const double* z, double* grad, void* data) {
    static_cast<Maximin*>(data)->offer(ConstMap(z, n - 1));
    if (grad) std::fill(grad, grad + n, 0.0), grad[n - 1] = 1;
    return z[n - 1];
  }
  // v - (A^T x)_j <= 0 for every column j.
  static void columns(unsigned m, double* result, unsigned n, const double* z, double* grad,
                      void* data) {
    const MatrixXd& a = static_cast<Maximin*>(data)->a;
    const VectorXd ax = a.transpose() * ConstMap(z, n - 1);
    for (unsigned j = 0; j < m; ++j) {
      result[j] = z[n - 1] - ax(j);
      if (!grad) continue;
      for (unsigned i = 0; i + 1 < n; ++i) grad[j * n + i] = -a(i, j);
      grad[j * n + n - 1] = 1;
    }
  }
  static double simplex(unsigned n, const double* z, double* grad, void*) {
    if (grad) std::fill(grad, grad + n, 1.0), grad[n - 1] = 0;
    return ConstMap(z, n - 1).sum() - 1;
  }

  // One NLopt run from `start`; returns NLopt's verdict.
  std::string solve(nlopt::algorithm alg, const VectorXd& start, int max_evaluations) {
    const unsigned m = unsigned(a.rows()), n = m + 1;
    nlopt::opt opt(alg, n);
    std::vector<double> lo(n, 0.0), hi(n, 1.0);
    lo[m] = a.minCoeff() - 1, hi[m] = a.maxCoeff() + 1;
    opt.set_lower_bounds(lo);
    opt.set_upper_bounds(hi);
    opt.set_max_objective(objective, this);
    opt.add_inequality_mconstraint(columns, this, std::vector<double>(a.cols(), 1e-13));
    opt.add_equality_constraint(simplex, this, 1e-13);
    set_tolerances(opt, max_evaluations);
    std::vector<double> z(start.data(), start.data() + m);
    z.push_back((a.transpose() * start).minCoeff());
    return run(opt, z);
  }
  // Equalises the payoffs against the opponent's support; true if that improved the guarantee.
  bool polish(const VectorXd& opponent) {
    const auto s = support(best), t = support(opponent);
    return offer(scatter(equalise(sub(a, s, t).transpose()), s, a.rows()));
  }
};

// ---- general-sum: the Mangasarian-Stone program ---------------------------------------
// max x^T (A + B) y - p - q  s.t.  A y <= p 1, B^T x <= q 1, x and y in their simplices.
// Its optimum 0 is reached exactly at the Nash equilibria.
struct Bilinear {
  MatrixXd a, b, c;  // normalised A, B and A + B
  Eigen::Index m, n;
  VectorXd best_x, best_y;
  double best_conv = kInf;

  Bilinear(const MatrixXd& a_raw, const MatrixXd& b_raw)
      : a(normalised(a_raw)), b(normalised(b_raw)), c(a + b), m(a.rows()), n(a.cols()) {}

  bool offer(const VectorXd& x, const VectorXd& y) {
    const VectorXd px = to_simplex(x), py = to_simplex(y);
    const double conv = nash_conv(a, b, px, py);
    if (conv >= best_conv) return false;
    best_conv = conv, best_x = px, best_y = py;
    return true;
  }

  static double objective(unsigned, const double* z, double* grad, void* data) {
    auto* p = static_cast<Bilinear*>(data);
    const ConstMap x(z, p->m), y(z + p->m, p->n);
    p->offer(x, y);
    if (grad) {
      Eigen::Map<VectorXd>(grad, p->m) = p->c * y;
      Eigen::Map<VectorXd>(grad + p->m, p->n) = p->c.transpose() * x;
      grad[p->m + p->n] = grad[p->m + p->n + 1] = -1;
    }
    return x.dot(p->c * y) - z[p->m + p->n] - z[p->m + p->n + 1];
  }
  // (A y)_i - p <= 0 for every row i, then (B^T x)_j - q <= 0 for every column j.
  static void best_responses(unsigned, double* result, unsigned nz, const double* z, double* grad,
                             void* data) {
    auto* p = static_cast<Bilinear*>(data);
    const Eigen::Index m = p->m, n = p->n;
    const ConstMap x(z, m), y(z + m, n);
    Eigen::Map<VectorXd>(result, m) = (p->a * y).array() - z[m + n];
    Eigen::Map<VectorXd>(result + m, n) = (p->b.transpose() * x).array() - z[m + n + 1];
    if (!grad) return;
    std::fill(grad, grad + (m + n) * nz, 0.0);
    for (Eigen::Index i = 0; i < m; ++i) {
      for (Eigen::Index j = 0; j < n; ++j) grad[i * nz + m + j] = p->a(i, j);
      grad[i * nz + m + n] = -1;
    }
    for (Eigen::Index j = 0; j < n; ++j) {
      for (Eigen::Index i = 0; i < m; ++i) grad[(m + j) * nz + i] = p->b(i, j);
      grad[(m + j) * nz + m + n + 1] = -1;
    }
  }
  static void simplices(unsigned, double* result, unsigned nz, const double* z, double* grad,
                        void* data) {
    auto* p = static_cast<Bilinear*>(data);
    result[0] = ConstMap(z, p->m).sum() - 1;
    result[1] = ConstMap(z + p->m, p->n).sum() - 1;
    if (!grad) return;
    std::fill(grad, grad + 2 * nz, 0.0);
    std::fill(grad, grad + p->m, 1.0);
    std::fill(grad + nz + p->m, grad + nz + p->m + p->n, 1.0);
  }

  // One SLSQP run from (x0, y0); the best point of this run only.
  void solve(const VectorXd& x0, const VectorXd& y0, int max_evaluations) {
    best_conv = kInf;
    const unsigned nz = unsigned(m + n + 2);
    nlopt::opt opt(nlopt::LD_SLSQP, nz);
    std::vector<double> lo(nz, 0.0), hi(nz, 1.0);
    lo[nz - 2] = lo[nz - 1] = -1, hi[nz - 2] = hi[nz - 1] = 2;
    opt.set_lower_bounds(lo);
    opt.set_upper_bounds(hi);
    opt.set_max_objective(objective, this);
    opt.add_inequality_mconstraint(best_responses, this, std::vector<double>(m + n, 1e-13));
    opt.add_equality_mconstraint(simplices, this, std::vector<double>(2, 1e-13));
    set_tolerances(opt, max_evaluations);
    std::vector<double> z(x0.data(), x0.data() + m);
    z.insert(z.end(), y0.data(), y0.data() + n);
    z.push_back((a * y0).maxCoeff());
    z.push_back((b.transpose() * x0).maxCoeff());
    run(opt, z);
  }
  // Makes each player indifferent on the other's support (the equalities every mixed
  // equilibrium satisfies); true if that lowered NashConv.
  bool polish() {
    const auto s = support(best_x), t = support(best_y);
    return offer(scatter(equalise(sub(b, s, t).transpose()), s, m),
                 scatter(equalise(sub(a, s, t)), t, n));
  }
};

VectorXd random_simplex(Rng& rng, Eigen::Index n) {
  VectorXd v(n);
  for (Eigen::Index i = 0; i < n; ++i) v(i) = -std::log(1.0 - rng.uniform01());
  return v / v.sum();
}

bool same(const Equilibrium& e, const VectorXd& x, const VectorXd& y) {
  return (e.x - x).cwiseAbs().maxCoeff() < 1e-6 && (e.y - y).cwiseAbs().maxCoeff() < 1e-6;
}

}  // namespace

VectorXd to_simplex(const VectorXd& v) {
  VectorXd p = v.cwiseMax(0.0);
  const double s = p.sum();
  if (!(s > 0) || !std::isfinite(s)) return VectorXd::Constant(v.size(), 1.0 / double(v.size()));
  return p / s;
}

double zero_sum_gap(const MatrixXd& a, const VectorXd& x, const VectorXd& y) {
  return (a * y).maxCoeff() - (a.transpose() * x).minCoeff();
}

double nash_conv(const MatrixXd& a, const MatrixXd& b, const VectorXd& x, const VectorXd& y) {
  const double va = x.dot(a * y), vb = x.dot(b * y);
  return ((a * y).maxCoeff() - va) + ((b.transpose() * x).maxCoeff() - vb);
}

ZeroSumSolution solve_zero_sum(const MatrixXd& a, const SolverOptions& o) {
  nlopt::srand(o.seed);
  const Eigen::Index m = a.rows(), n = a.cols();
  Maximin row{normalised(a), {}, -kInf}, col{-normalised(a).transpose(), {}, -kInf};
  const double range = a.maxCoeff() - a.minCoeff(), tol = o.tolerance;
  auto gap = [&] { return -col.best_lower - row.best_lower; };  // on the [0, 1] scale

  std::string solver = "LD_SLSQP", verdict;
  verdict = row.solve(nlopt::LD_SLSQP, VectorXd::Constant(m, 1.0 / double(m)), o.max_evaluations);
  col.solve(nlopt::LD_SLSQP, VectorXd::Constant(n, 1.0 / double(n)), o.max_evaluations);
  auto both = [&](nlopt::algorithm alg) {
    row.solve(alg, row.best, o.max_evaluations), col.solve(alg, col.best, o.max_evaluations);
  };
  // Polishing steps, cheapest first, each only while the certificate is not yet met.
  const std::pair<const char*, std::function<void()>> steps[] = {
      {"restart", [&] { both(nlopt::LD_SLSQP); }},
      {"LN_COBYLA", [&] { both(nlopt::LN_COBYLA); }},
  };
  auto polish = [&] {
    for (int round = 0; round < 3 && gap() > tol; ++round) {
      const bool r = row.polish(col.best), c = col.polish(row.best);
      if (!r && !c) break;
      if (solver.find("support") == std::string::npos) solver += "+support";
    }
  };
  polish();
  for (const auto& [name, step] : steps) {
    if (gap() <= tol) break;
    step();
    solver += std::string("+") + name;
    polish();
  }

  ZeroSumSolution s;
  s.x = row.best, s.y = col.best;
  s.lower = (a.transpose() * s.x).minCoeff();
  s.upper = (a * s.y).maxCoeff();
  s.value = 0.5 * (s.lower + s.upper);
  s.gap = zero_sum_gap(a, s.x, s.y);
  s.solver = range > 0 ? solver : "constant";
  s.certified = s.gap <= tol * std::max(range, 1e-300) || range == 0;
  s.status = s.certified ? "optimal"
                         : fmt::format("gap {:.3g} above tolerance {:.3g} (NLopt: {})", s.gap,
                                       tol * range, verdict);
  return s;
}

std::vector<Equilibrium> solve_general_sum(const MatrixXd& a, const MatrixXd& b,
                                           const SolverOptions& o) {
  nlopt::srand(o.seed);
  Bilinear bl(a, b);
  // Starts: the uniform profile; every pure profile, so that every pure equilibrium is found
  // (the program is at its optimum there, and the first point evaluated is kept); then
  // seeded random profiles.
  const Eigen::Index pure = bl.m * bl.n <= kMaxPureStarts ? bl.m * bl.n : 0;
  const int random = o.starts > 0 ? o.starts : std::max<int>(64, 16 * int(bl.m + bl.n));
  const Eigen::Index starts = 1 + pure + random;
  std::vector<Equilibrium> found;
  for (Eigen::Index k = 0; k < starts; ++k) {
    VectorXd x0 = VectorXd::Constant(bl.m, 1.0 / double(bl.m)),
             y0 = VectorXd::Constant(bl.n, 1.0 / double(bl.n));
    if (k >= 1 && k <= pure) {
      x0 = VectorXd::Unit(bl.m, (k - 1) / bl.n), y0 = VectorXd::Unit(bl.n, (k - 1) % bl.n);
    } else if (k > pure) {
      Rng rng(derive_seed(o.seed, uint64_t(k)));
      x0 = random_simplex(rng, bl.m), y0 = random_simplex(rng, bl.n);
    }
    bl.solve(x0, y0, o.max_evaluations);
    std::string solver = "LD_SLSQP";
    for (int round = 0; round < 3 && bl.best_conv > o.tolerance && bl.polish(); ++round)
      if (round == 0) solver += "+support";
    if (bl.best_conv > o.tolerance) continue;  // a local optimum that is no equilibrium
    const auto it = std::find_if(found.begin(), found.end(), [&](const Equilibrium& e) {
      return same(e, bl.best_x, bl.best_y);
    });
    const double conv = nash_conv(a, b, bl.best_x, bl.best_y);
    if (it != found.end()) {
      if (conv < it->nash_conv) it->x = bl.best_x, it->y = bl.best_y, it->nash_conv = conv;
      continue;
    }
    found.push_back({bl.best_x, bl.best_y, 0, 0, conv, solver, true, "equilibrium"});
  }
  for (auto& e : found) e.row_value = e.x.dot(a * e.y), e.column_value = e.x.dot(b * e.y);
  std::sort(found.begin(), found.end(), [](const Equilibrium& l, const Equilibrium& r) {
    return std::tie(r.row_value, r.column_value) < std::tie(l.row_value, l.column_value);
  });
  return found;
}

}  // namespace advat::lab
