#include "eigensolver_window.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "eigensolver_block.hpp"
#include "eigensolver_cluster.hpp"
#include "meshio/huge_pages.hpp"
#include "sturm.hpp"

namespace wvbi::modal::detail {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

std::string show_hz(double lambda) {
  if (!std::isfinite(lambda)) return lambda < 0 ? "-inf" : "inf";
  return fmt::format("{:.9g} Hz", std::copysign(std::sqrt(std::abs(lambda)), lambda) / (2 * M_PI));
}

std::unique_ptr<ShiftedFactor> regular_factor(const ShiftedPencil& pencil, double sigma,
                                              double width, bool& nudged) {
  std::unique_ptr<ShiftedFactor> factor;
  // Up first (a window's shift is at its centre), then down by more than the width: a shift
  // just below rigid-body modes meets their rounding-level pivots and must step away from them.
  for (double nudge : {0.0, 1e-7, 1e-5, 1e-3, -3.0, -10.0}) {
    factor = std::make_unique<ShiftedFactor>(pencil, sigma + nudge * std::max(width, 1e-300));
    if (factor->inertia().zero == 0) return factor;
    nudged = true;
  }
  // Near zero, beside rigid-body modes: away from them in units of the spectrum's scale.
  const double spectrum = pencil.mean_diagonal_ratio().value_or(1.0);
  if (std::abs(sigma) < 1e-6 * spectrum)
    for (double nudge : {1e-9, 1e-8, 1e-7}) {
      factor = std::make_unique<ShiftedFactor>(pencil, std::min(sigma, 0.0) - nudge * spectrum);
      if (factor->inertia().zero == 0) return factor;
    }
  reject_singular_pencil(pencil);
  throw std::runtime_error(
      fmt::format("eigensolver: cannot factorise K − σM near σ = {}", show_hz(sigma)));
}

namespace {

// The pairs of the window found so far (kept M-orthonormal: each run deflates the ones before),
// in storage for the window's Sturm count allocated once: growing it run by run copied the whole
// set each time (old and new copies at once: 2 x 238 MB in the 180-span viaduct's cluster), and
// the window's result is this storage itself, sorted in place.
struct Found {
  Eigen::VectorXd lambda;
  Eigen::MatrixXd phi;
  Eigen::Index used = 0;
  Found(Eigen::Index n, long long expected) : lambda(expected), phi(n, expected) {
    advise_huge_pages(phi);
  }
  void add(const Eigenpairs& p, double lo, double hi) {
    Eigen::Index in = 0;
    for (Eigen::Index k = 0; k < p.lambda.size(); ++k)
      in += (p.lambda[k] >= lo && p.lambda[k] < hi);
    if (used + in > phi.cols()) {  // more than the Sturm count (duplicates): the window fails later
      lambda.conservativeResize(used + in);
      phi.conservativeResize(p.phi.rows(), used + in);
    }
    for (Eigen::Index k = 0; k < p.lambda.size(); ++k)
      if (p.lambda[k] >= lo && p.lambda[k] < hi) {
        lambda[used] = p.lambda[k];
        phi.col(used++) = p.phi.col(k);
      }
  }
  long long count() const { return used; }
  long long count_in(double lo, double hi) const {
    return (lambda.head(used).array() >= lo && lambda.head(used).array() < hi).count();
  }
  // The found pairs: the leading columns (no copy).
  Eigen::Ref<const Eigen::MatrixXd> locked() const { return phi.leftCols(used); }
};

}  // namespace

Eigen::Index basis_cap(Eigen::Index n, int threads) {
  const double columns =
      kBasisBudgetBytes / (8.0 * double(std::max<Eigen::Index>(n, 1)) * std::max(threads, 1));
  return std::min<Eigen::Index>(n, std::max<Eigen::Index>(48, static_cast<Eigen::Index>(columns)));
}

WindowResult solve_window(const ShiftedPencil& pencil, const Window& window, double tolerance,
                          std::uint64_t seed, Eigen::Index max_basis, LanczosWorkspace& workspace,
                          int threads) {
  WindowResult result;
  if (window.expected <= 0) return result;
  auto t0 = std::chrono::steady_clock::now();
  const double width = std::isfinite(window.lo) ? window.hi - window.lo : std::abs(window.hi);
  Found found(pencil.size(), window.expected);

  // 0. A window that slicing could not cut below kClusterWindow eigenvalues is a cluster: if it
  //    is tight against its gaps, subspace iteration resolves it whole (eigensolver_cluster.hpp);
  //    whatever it leaves goes to block runs (step 2) with the converged pairs locked.
  bool spread = window.expected <= kClusterWindow;  // no tight cluster: a single-vector run first
  if (window.expected > kClusterWindow) {
    const ClusterPlan plan = window.cluster.planned ? window.cluster : plan_cluster(pencil, window);
    spread = !plan.tight;
    const ClusterRun cluster =
        solve_cluster(pencil, window, plan, tolerance, seed, threads, found.phi, found.lambda);
    found.used = cluster.converged;
    result.cluster_iterations = cluster.iterations;
    result.cluster_solved = plan.tight && cluster.converged == window.expected;
  }
  if (found.count() < window.expected) {
    // The Lanczos shift must not sit on an eigenvalue: move it a little if the factor says so.
    const auto t_factor = std::chrono::steady_clock::now();
    std::unique_ptr<ShiftedFactor> factor =
        regular_factor(pencil, window.sigma, width, result.nudged_sigma);
    result.factorisation_s = seconds_since(t_factor);

    // 1. A window of a few eigenvalues: one single-vector Lanczos run, the cheapest way through a
    //    spectrum of simple eigenvalues (most windows of most decks); it sees one vector of every
    //    eigenspace only. A cluster window skips it and goes straight to a block run (step 2)
    //    with a block as large as what is missing.
    if (spread) {
      LanczosSettings settings;
      settings.nev =
          static_cast<int>(window.expected + std::max<long long>(4, window.expected / 5 + 2));
      settings.max_steps = static_cast<int>(
          std::min<Eigen::Index>(3 * settings.nev + 10, max_basis - 1));  // V: steps + 1
      settings.tolerance = tolerance;
      settings.seed = seed;
      settings.window_lo = window.lo;
      settings.window_hi = window.hi;
      settings.needed_in_window = window.expected;
      const auto t_run = std::chrono::steady_clock::now();
      const Eigenpairs run = lanczos_nearest(pencil, *factor, settings, found.locked(), workspace);
      result.pairs.operator_applications += run.operator_applications;
      found.add(run, window.lo, window.hi);
      spdlog::debug(
          "eigensolver: window [{}, {}) single-vector run: {} of {} found ({} solves, {:.3f} s)",
          show_hz(window.lo), show_hz(window.hi), found.count(), window.expected,
          run.operator_applications, seconds_since(t_run));
    }

    // 2. Block Lanczos on what is missing, the found pairs locked: the deficit d bounds the
    //    multiplicity of every eigenvalue still missing in the window, so block size d resolves
    //    it (Grimes, Lewis & Simon 1994). Then, if rounding still hides some, new shifts inside
    //    the window: its halves, each with its own factor and its own Sturm count.
    const auto block_run = [&](const ShiftedFactor& f, double lo, double hi, long long missing,
                               int attempt) {
      BlockSettings b;
      // Block size ≥ what is missing (≥ any multiplicity there), the basis within the memory
      // bound: at least four block steps fit; a run that reaches the bound locks what converged
      // and the next run goes on from there.
      b.block = static_cast<int>(
          std::clamp<long long>(missing, 2, std::max<Eigen::Index>(2, max_basis / 4)));
      // (V holds max_basis + block columns. Taking the block out of the cap instead was tried: on
      // the 180-span viaduct the basis fell from 75 to 57 columns, three block steps of 18, and
      // no run converged anything inside its 179-eigenvalue cluster.)
      b.max_basis = static_cast<int>(std::min<long long>(
          max_basis, std::max<long long>(6 * b.block, 3 * (window.expected + 4) + 4 * b.block)));
      b.tolerance = tolerance;
      b.seed = seed + 7919u * static_cast<std::uint64_t>(attempt + 1);
      // Every converged pair of the whole window counts, not only those of [lo, hi): inside a
      // cluster the pairs nearest a sub-window's shift often lie just across its boundary.
      b.window_lo = window.lo;
      b.window_hi = window.hi;
      b.needed_in_window = missing;
      const auto t_run = std::chrono::steady_clock::now();
      const Eigenpairs run = block_lanczos(pencil, f, b, found.locked(), workspace);
      result.pairs.operator_applications += run.operator_applications;
      result.pairs.restarts += 1;
      ++result.reruns;
      ++result.block_runs;
      result.max_block = std::max(result.max_block, b.block);
      const long long before = found.count();
      found.add(run, window.lo, window.hi);
      spdlog::debug(
          "eigensolver: window [{}, {}) block run (b = {}, basis {}, σ = {}): {} of {} found "
          "({} solves, {:.3f} s)",
          show_hz(lo), show_hz(hi), b.block, b.max_basis, show_hz(f.sigma()), run.lambda.size(),
          missing, run.operator_applications, seconds_since(t_run));
      return found.count() - before;
    };
    // At the window's own shift while runs make progress: each locks the pairs nearest σ it
    // converged (a cluster of 100+ nearly equal eigenvalues takes one run per block of them);
    // new shifts as soon as a run at σ finds nothing more (until 2026-12-25 two more runs at σ
    // followed, with new random starts: on the decks of the family they never found anything and
    // were up to 48 ms of a 16k deck's solve, the thread's tail).
    const long long max_attempts = 3 + window.expected / 2;
    // Block runs at one shift while something is missing in [lo, hi) and each finds something;
    // run `attempt` gets the seed salt salt0 + stride * attempt.
    const auto runs_while_progress = [&](const ShiftedFactor& f, double lo, double hi,
                                         const auto& missing, int salt0, int stride) {
      for (int attempt = 0; attempt < max_attempts; ++attempt) {
        const long long m = missing();
        if (m <= 0 || block_run(f, lo, hi, m, salt0 + stride * attempt) == 0) break;
      }
    };
    runs_while_progress(
        *factor, window.lo, window.hi, [&] { return window.expected - found.count(); }, 0, 1);
    factor.reset();
    if (found.count() < window.expected) {
      // New shifts: bisect the window by Sturm counts down to the sub-windows that still miss
      // something, each solved with a block run at its own centre. A window open below (-inf)
      // is cut at a finite point below its eigenvalues: its centre shift.
      struct Piece {
        double lo, hi;
        long long count_lo, count_hi;  // Sturm counts at lo and hi
      };
      const long long count_lo =
          std::isfinite(window.lo) ? sturm_count(pencil, window.lo).below : 0;
      std::vector<Piece> todo{{window.lo, window.hi, count_lo, count_lo + window.expected}};
      const auto finite_lo = [&](const Piece& p) {
        return std::isfinite(p.lo) ? p.lo : std::min(window.sigma, p.hi) - std::max(width, 1e-300);
      };
      for (int round = 0; round < 8 && found.count() < window.expected && !todo.empty(); ++round) {
        std::vector<Piece> next;
        for (const Piece& p : todo) {
          const double mid = 0.5 * (finite_lo(p) + p.hi);
          const long long c = sturm_count(pencil, mid).below;
          ++result.new_shifts;
          for (const Piece& half :
               {Piece{p.lo, mid, p.count_lo, c}, Piece{mid, p.hi, c, p.count_hi}}) {
            const long long missing =
                (half.count_hi - half.count_lo) - found.count_in(half.lo, half.hi);
            if (missing <= 0) continue;
            bool nudged = false;
            const double lo = finite_lo(half);
            const auto f = regular_factor(pencil, 0.5 * (lo + half.hi), half.hi - lo, nudged);
            // At this shift while runs make progress, as at the window's own (a cluster of 100+
            // takes one run per block of them); bisected further only once one finds nothing.
            runs_while_progress(
                *f, half.lo, half.hi,
                [&] { return (half.count_hi - half.count_lo) - found.count_in(half.lo, half.hi); },
                2 + static_cast<int>(next.size()) + 16 * round, 256);
            if ((half.count_hi - half.count_lo) > found.count_in(half.lo, half.hi))
              next.push_back(half);
          }
        }
        todo = std::move(next);
      }
    }
  }  // (steps 1-3: only if step 0 did not resolve the window)
  if (found.count() != window.expected)
    throw std::runtime_error(fmt::format(
        "eigensolver: found {} of the {} eigenvalues that the Sturm count puts in [{}, {}) after a "
        "single-vector run, {} block Lanczos runs (block size up to {}) and {} new shifts inside "
        "the window; the spectrum there is degenerate beyond what the solver resolves (try "
        "--solver spectra)",
        found.count(), window.expected, show_hz(window.lo), show_hz(window.hi), result.block_runs,
        result.max_block, result.new_shifts));
  // The window's pairs, ascending: sorted in place (cycles of the permutation, one column of
  // scratch) and handed over without a copy (count == expected == the storage's size here).
  std::vector<Eigen::Index> order(static_cast<std::size_t>(found.count()));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) {
    return found.lambda[a] < found.lambda[b];
  });
  {
    std::vector<bool> done(order.size(), false);
    Eigen::VectorXd scratch(pencil.size());
    for (std::size_t start = 0; start < order.size(); ++start) {
      if (done[start] || order[start] == static_cast<Eigen::Index>(start)) continue;
      // Position c takes the pair now at order[c]: follow the cycle from `start`.
      const double lambda0 = found.lambda[static_cast<Eigen::Index>(start)];
      scratch = found.phi.col(static_cast<Eigen::Index>(start));
      std::size_t c = start;
      for (;;) {
        done[c] = true;
        const auto src = static_cast<std::size_t>(order[c]);
        if (src == start) {
          found.lambda[static_cast<Eigen::Index>(c)] = lambda0;
          found.phi.col(static_cast<Eigen::Index>(c)) = scratch;
          break;
        }
        found.lambda[static_cast<Eigen::Index>(c)] = found.lambda[static_cast<Eigen::Index>(src)];
        found.phi.col(static_cast<Eigen::Index>(c)) = found.phi.col(static_cast<Eigen::Index>(src));
        c = src;
      }
    }
  }
  result.pairs.lambda = std::move(found.lambda);
  result.pairs.phi = std::move(found.phi);
  result.lanczos_s = seconds_since(t0) - result.factorisation_s;
  return result;
}

}  // namespace wvbi::modal::detail
