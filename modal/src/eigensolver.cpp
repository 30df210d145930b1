// The driver: decides which part of the spectrum is wanted, proves its size by Sturm counts,
// cuts it into windows (spectrum slicing), solves them in parallel and merges the result.
#include "modal/eigensolver.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <stdexcept>

#include "eigensolver_cluster.hpp"
#include "eigensolver_spectra.hpp"
#include "eigensolver_window.hpp"
#include "meshio/huge_pages.hpp"
#include "meshio/parallel.hpp"
#include "sturm.hpp"

namespace wvbi::modal {

namespace {

using namespace detail;
using Clock = std::chrono::steady_clock;
constexpr double inf = std::numeric_limits<double>::infinity();

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct Solver {
  const ShiftedPencil& pencil;
  const EigenOptions& options;
  EigenResult& result;
  int modes_per_slice;
  std::vector<Eigenpairs> parts;  // per window, in window order

  // Sturm counts at several points, in parallel, each with the σ it was taken at.
  std::vector<SturmCount> counts_at(const std::vector<double>& sigmas) {
    const auto t0 = Clock::now();
    std::vector<SturmCount> counts(sigmas.size());
    parallel_for(sigmas.size(), options.threads,
                 [&](std::size_t i) { counts[i] = sturm_count(pencil, sigmas[i]); });
    result.timings.sturm_s += seconds_since(t0);
    for (const auto& c : counts)
      if (c.nudged) ++result.near_singular_shifts;
    return counts;
  }

  long long sturm(double sigma) { return counts_at({sigma})[0].below; }

  // The counts below several points, in parallel.
  std::vector<long long> sturm_many(const std::vector<double>& sigmas) {
    std::vector<long long> below;
    for (const auto& c : counts_at(sigmas)) below.push_back(c.below);
    return below;
  }

  // The factor for a single Lanczos run at σ (the probe, or the N nearest a shift), moved off
  // an eigenvalue it might sit on as a window's would be.
  std::unique_ptr<ShiftedFactor> shift_factor(double sigma) {
    bool nudged = false;
    auto factor = regular_factor(
        pencil, sigma, std::max(std::abs(sigma), 1e-10 * pencil.diagonal_scale()), nudged);
    if (nudged) ++result.near_singular_shifts;
    return factor;
  }

  // One Lanczos run at σ for `nev` pairs (the probe of `modes: N`, the run near a shift), its
  // subspace doubled until more than `enough` pairs converge or it spans the whole space.
  Eigenpairs single_shift(double sigma, long long nev, Eigen::Index enough) {
    LanczosSettings s;
    s.nev = static_cast<int>(nev);
    s.tolerance = options.tolerance;
    LanczosWorkspace workspace;
    auto t0 = Clock::now();
    const std::unique_ptr<ShiftedFactor> factor = shift_factor(sigma);
    result.timings.factorisation_s += seconds_since(t0);
    t0 = Clock::now();
    Eigenpairs run;
    // A longer run if the spectrum there is too dense for the default subspace.
    // (Within the memory bound: what converged is enough, the Sturm counts and windows do the
    // rest.)
    const Eigen::Index cap =
        std::min<Eigen::Index>(basis_cap(pencil.size(), 1) - 1, pencil.size() - 1);  // V: steps + 1
    for (Eigen::Index steps = 2 * s.nev + 12;; steps *= 2) {
      s.max_steps = static_cast<int>(std::min<Eigen::Index>(steps, cap));
      run = lanczos_nearest(pencil, *factor, s, Eigen::MatrixXd(pencil.size(), 0), workspace);
      result.operator_applications += run.operator_applications;
      if (run.lambda.size() > enough || s.max_steps >= cap) break;
      ++result.lanczos_restarts;
    }
    result.timings.lanczos_s += seconds_since(t0);
    ++result.slices;
    return run;
  }

  void add(Eigenpairs&& p) {
    result.operator_applications += p.operator_applications;
    result.lanczos_restarts += p.restarts;
    parts.push_back(std::move(p));
  }

  // Solves the windows in parallel; per-window results merged in window order.
  void run_windows(std::vector<Window> windows) {
    std::vector<WindowResult> out(windows.size());
    const Eigen::Index cap =
        basis_cap(pencil.size(), std::min<int>(options.threads, static_cast<int>(windows.size())));
    std::vector<LanczosWorkspace> workspace(static_cast<std::size_t>(std::max(options.threads, 1)));
    // Two phases: first every window but the tight clusters, then those (more than
    // kClusterWindow eigenvalues narrow against their gaps, found by plan_cluster's Sturm
    // bisection), whose subspace iteration runs its products on all the threads. Run side by
    // side (until 2026-12-25), a cluster's whole subspace (238 MB for the 180-span viaduct's
    // 179 eigenvalues) met the other workers' Krylov bases and run outputs at their peak:
    // 616-657 MB on decks of 166,000 DOF. A cluster window that is not tight goes to block
    // Lanczos runs, single-threaded: it stays in the first phase, beside the others.
    // Within a phase the largest windows go first (so that no long one starts last and leaves
    // the other workers idle); results stay in window order and each window's seed is its
    // index, so nothing depends on the order or the thread count.
    const auto t0 = Clock::now();
    std::vector<std::size_t> large;  // more than kClusterWindow: planned first
    for (std::size_t i = 0; i < windows.size(); ++i)
      if (windows[i].expected > kClusterWindow) large.push_back(i);
    parallel_for(large.size(), options.threads, [&](std::size_t k) {
      windows[large[k]].cluster = plan_cluster(pencil, windows[large[k]]);
    });
    std::vector<std::size_t> others, tight;
    for (std::size_t i = 0; i < windows.size(); ++i)
      (windows[i].cluster.tight ? tight : others).push_back(i);
    for (std::vector<std::size_t>* phase : {&others, &tight}) {
      std::vector<std::size_t>& order = *phase;
      std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return windows[a].expected > windows[b].expected;
      });
      const int workers = static_cast<int>(parallel_workers(order.size(), options.threads));
      const int inner =
          std::max(1, options.threads / std::max(workers, 1));  // threads per cluster window
      // Each worker takes windows until none is left, then frees its Krylov basis at once: a
      // long window solved last by one worker does not hold the idle workers' bases too
      // (100 MB each at 166,000 DOF).
      std::atomic<std::size_t> next{0};
      parallel_for(static_cast<std::size_t>(workers), options.threads, [&](std::size_t w) {
        try {
          for (std::size_t k = next++; k < order.size(); k = next++) {
            const std::size_t i = order[k];
            out[i] = solve_window(pencil, windows[i], options.tolerance, 1000003u * (i + 1), cap,
                                  workspace[w], inner);
          }
        } catch (...) {
          next = order.size();  // the others stop after their current window
          throw;
        }
        workspace[w].release();
      });
    }
    const double wall = seconds_since(t0);
    double f = 0, l = 0;
    for (std::size_t i = 0; i < windows.size(); ++i) {
      add(std::move(out[i].pairs));
      f += out[i].factorisation_s;
      l += out[i].lanczos_s;
      result.reruns += out[i].reruns;
      result.block_runs += out[i].block_runs;
      result.max_block_size = std::max(result.max_block_size, out[i].max_block);
      result.new_shifts += out[i].new_shifts;
      result.cluster_windows += out[i].cluster_solved ? 1 : 0;
      result.cluster_fallbacks += !out[i].cluster_solved && out[i].cluster_iterations > 0 ? 1 : 0;
      result.cluster_iterations += out[i].cluster_iterations;
      if (out[i].nudged_sigma) ++result.near_singular_shifts;
    }
    // Windows overlap in time: split the wall time in the ratio of the summed CPU times.
    const double total = std::max(f + l, 1e-300);
    result.timings.factorisation_s += wall * f / total;
    result.timings.lanczos_s += wall * l / total;
    result.slices += static_cast<int>(windows.size());
  }

  // Windows covering [lo, hi) whose counts below lo and hi are known: boundaries equally spaced
  // in λ^(1/3) (beam spectra thin out upwards), each counted exactly by Sturm.
  std::vector<Window> plan(double lo, long long count_lo, double hi, long long count_hi) {
    const long long wanted = count_hi - count_lo;
    const long long slices =
        std::max<long long>(1, (wanted + modes_per_slice / 2) / std::max(modes_per_slice, 1));
    const double base = std::isfinite(lo) ? std::max(lo, 0.0) : 0.0;
    const double p = 1.0 / 3.0;
    auto to_t = [&](double l) { return std::pow(std::max(l, base), p); };
    auto from_t = [&](double t) { return std::pow(t, 1.0 / p); };
    std::vector<double> bounds{lo, hi};
    std::vector<long long> counts{count_lo, count_hi};
    std::vector<double> fresh;
    // No boundary inside the rounding cloud of rigid-body modes (|λ| ≲ ε·max K_ii/M_ii): the
    // computed zero eigenvalues are only accurate to that level, so a window there could never
    // be matched to its count. They stay together in the lowest window.
    const double zero_level = 1e-11 * pencil.diagonal_scale();
    for (long long k = 1; k < slices; ++k) {
      const double b = from_t(to_t(base) + (to_t(hi) - to_t(base)) * double(k) / double(slices));
      if (b > zero_level) fresh.push_back(b);
    }
    // The λ^(1/3) guess is only a guess: windows holding much more than the target are halved
    // (new boundaries counted in parallel) for a few rounds, so no Krylov basis grows large.
    // A window narrower than 1e-7 relative is a cluster (or an exact multiple eigenvalue) that
    // no cut can split: it is left to solve_window() (subspace iteration if it is tight against
    // its gaps, block Lanczos runs otherwise).
    // (Ten rounds at most: cutting a dense cluster finer puts the shifts of its windows so near
    // it that a block run's Ritz pairs no longer converge there, measured on the 180-span
    // viaduct: 179 eigenvalues within 3e-7 relative.)
    for (int round = 0; round < 10 && !fresh.empty(); ++round) {
      const std::vector<long long> c = sturm_many(fresh);
      for (std::size_t k = 0; k < fresh.size(); ++k) {
        const auto at = std::upper_bound(bounds.begin(), bounds.end(), fresh[k]) - bounds.begin();
        bounds.insert(bounds.begin() + at, fresh[k]);
        counts.insert(counts.begin() + at, c[k]);
      }
      fresh.clear();
      for (std::size_t k = 0; k + 1 < bounds.size(); ++k)
        if (counts[k + 1] - counts[k] > modes_per_slice &&
            !(std::isfinite(bounds[k]) &&
              bounds[k + 1] - bounds[k] < 1e-7 * std::abs(bounds[k + 1]))) {
          const double left = std::isfinite(bounds[k]) ? bounds[k] : base;
          const double b = from_t(0.5 * (to_t(left) + to_t(bounds[k + 1])));
          if (b > zero_level) fresh.push_back(b);
        }
    }
    std::vector<Window> windows;
    for (std::size_t k = 0; k + 1 < bounds.size(); ++k) {
      Window w;
      w.lo = bounds[k];
      w.hi = bounds[k + 1];
      w.expected = counts[k + 1] - counts[k];
      const double left = std::isfinite(w.lo) ? w.lo : std::min(0.0, w.hi);
      w.sigma = 0.5 * (left + w.hi);
      if (w.expected > 0) windows.push_back(w);
    }
    return windows;
  }

  // Every eigenpair below `hi` (count known).
  void all_below(double hi, long long count) {
    if (count == 0) return;
    std::vector<Window> windows;
    if (options.shift_hz) {
      windows.push_back(Window{-inf, hi, count, hz_to_lambda(*options.shift_hz), {}});
    } else {
      windows = plan(-inf, 0, hi, count);
    }
    run_windows(windows);
    result.sturm_lower = -inf;
    result.sturm_upper = hi;
    result.sturm_window_count = count;
  }

  // The N lowest: an upper bound with at least N eigenvalues below it, bracketed by Sturm
  // counts alone (one factorisation each, several at a time in parallel), then every
  // eigenpair below it found by slicing and the lowest N kept. (Until 2026-12-25 a single-
  // vector Lanczos probe found the bottom of the spectrum first: it ran on one thread, 1.05 s of
  // a 166,000-DOF viaduct's 3 s, and its growth estimate put 221 eigenvalues below the bound
  // for N = 100. A Sturm count there costs 2-3 ms.)
  void lowest(long long N) {
    const auto t0 = Clock::now();
    const double scale = pencil.diagonal_scale();
    const double zero_level = 1e-11 * scale;  // the rigid-body rounding cloud: no bound inside it
    // Per round, counted in parallel; fixed, so the bound never depends on the threads.
    const int points = 3;
    // The largest point known to have fewer than N below it (-inf: none), and the smallest
    // known to have at least N, with its count (at the Sturm count's own, possibly nudged σ).
    double under = -inf, hi = 1e-8 * scale;
    SturmCount at_hi = counts_at({hi})[0];
    hi = at_hi.sigma_used;
    if (at_hi.below >= N) {
      // Down by factors of 4 until fewer than N are below (or the rigid-body level is reached).
      for (int step = 0; step < 80; ++step) {
        std::vector<double> xs;
        for (int k = 1; k <= points; ++k) xs.push_back(hi / std::pow(4.0, k));
        if (xs.back() <= zero_level) break;
        const std::vector<SturmCount> c = counts_at(xs);
        std::size_t k = 0;
        while (k < c.size() && c[k].below >= N) {
          hi = c[k].sigma_used;
          at_hi = c[k];
          ++k;
        }
        if (k < c.size()) {
          under = c[k].sigma_used;
          break;
        }
      }
    }
    // Counts ascending points: the first with at least N below becomes the bound, the ones
    // before it raise `under`.
    long long below_under = at_hi.below;
    const auto climb = [&](const std::vector<double>& xs) {
      for (const SturmCount& ck : counts_at(xs)) {
        if (ck.below >= N) {
          hi = ck.sigma_used;
          at_hi = ck;
          return;
        }
        under = std::max(under, ck.sigma_used);
        below_under = ck.below;
      }
    };
    if (at_hi.below < N) {
      under = hi;
      for (int step = 0; at_hi.below < N; ++step) {
        // σ has grown by 4^180: the count no longer grows, every finite eigenvalue is below.
        if (step > 60)
          throw std::runtime_error(
              fmt::format("eigensolver: {} modes asked for, but the model has only {} finite "
                          "eigenvalues (its other free DOFs carry no mass, e.g. massless "
                          "rotations): at most {} modes",
                          N, below_under, below_under));
        std::vector<double> xs;
        for (int k = 1; k <= points; ++k) xs.push_back(under * std::pow(4.0, k));
        climb(xs);
      }
    }
    // Tighten: every eigenvalue below the bound beyond N + N/4 + 4 is Lanczos work for nothing.
    // Points equally spaced in log λ between the two, `points` per round.
    constexpr double kGap = 1e-3;  // relative, in λ: no eigenvalue this close above the bound
    for (int round = 0; round < 16 && std::isfinite(under) && under > 0 &&
                        hi > (1 + kGap) * under && at_hi.below > N + N / 4 + 4;
         ++round) {
      std::vector<double> xs;
      for (int k = 1; k <= points; ++k)
        xs.push_back(under * std::pow(hi / under, double(k) / double(points + 1)));
      climb(xs);
    }
    // The bound in a gap: a cluster just above it would attract every Lanczos run of the window
    // below it and never be locked there (measured: tightened onto the top of the 180-span
    // viaduct's cluster, the bound left one of its eigenvalues 1e-7 above, and the window's
    // block runs found nothing more). Moved up past any eigenvalue within kGap.
    for (int step = 0; step < 32; ++step) {
      const SturmCount above = counts_at({hi * (1 + kGap)})[0];
      if (above.below == at_hi.below) break;
      hi = above.sigma_used;
      at_hi = above;
    }
    const std::vector<Window> windows = plan(-inf, 0, hi, at_hi.below);
    spdlog::debug(
        "eigensolver: {} lowest modes bracketed by {} below {:.6g} Hz, {} windows ({:.3f} s)", N,
        at_hi.below, std::sqrt(std::max(hi, 0.0)) / (2 * M_PI), windows.size(), seconds_since(t0));
    run_windows(windows);
    result.sturm_lower = -inf;
    result.sturm_upper = hi;
    result.sturm_window_count = at_hi.below;
  }

  // The N nearest a shift: one window, proved by the counts at σ ± r.
  void nearest(long long N, double sigma) {
    const Eigenpairs near = single_shift(sigma, N + std::max<long long>(4, N / 5), N);
    if (near.lambda.size() <= N)
      throw std::runtime_error(fmt::format(
          "eigensolver: Lanczos converged only {} eigenpairs near the shift", near.lambda.size()));
    std::vector<double> dist;
    for (Eigen::Index i = 0; i < near.lambda.size(); ++i)
      dist.push_back(std::abs(near.lambda[i] - sigma));
    std::sort(dist.begin(), dist.end());
    const double r =
        0.5 * (dist[static_cast<std::size_t>(N - 1)] + dist[static_cast<std::size_t>(N)]);
    const std::vector<long long> c = sturm_many({sigma - r, sigma + r});
    Window w{sigma - r, sigma + r, c[1] - c[0], sigma, {}};
    run_windows({w});
    result.sturm_lower = w.lo;
    result.sturm_upper = w.hi;
    result.sturm_window_count = w.expected;
  }
};

// The final set in one copy: the `keep` best pairs of all windows by `key` (all if keep < 0),
// in ascending λ. Ties keep window order, so the result never depends on the threads.
template <class Key>
Eigenpairs gather(std::vector<Eigenpairs>& parts, long long keep, Key key) {
  std::vector<std::pair<std::size_t, Eigen::Index>> all;
  for (std::size_t p = 0; p < parts.size(); ++p)
    for (Eigen::Index k = 0; k < parts[p].lambda.size(); ++k) all.emplace_back(p, k);
  auto lambda = [&](const std::pair<std::size_t, Eigen::Index>& e) {
    return parts[e.first].lambda[e.second];
  };
  if (keep >= 0 && static_cast<long long>(all.size()) > keep) {
    std::stable_sort(all.begin(), all.end(),
                     [&](const auto& a, const auto& b) { return key(lambda(a)) < key(lambda(b)); });
    all.resize(static_cast<std::size_t>(keep));
  }
  std::stable_sort(all.begin(), all.end(),
                   [&](const auto& a, const auto& b) { return lambda(a) < lambda(b); });
  Eigenpairs out;
  const auto m = static_cast<Eigen::Index>(all.size());
  out.lambda.resize(m);
  std::vector<std::vector<std::pair<Eigen::Index, Eigen::Index>>> from(parts.size());
  for (Eigen::Index k = 0; k < m; ++k) {
    const auto& e = all[static_cast<std::size_t>(k)];
    out.lambda[k] = lambda(e);
    from[e.first].emplace_back(e.second, k);
  }
  // The result is built in the largest part's own storage when it can hold it: a tight
  // cluster's window can be most of the pairs (249 of 277 on the 250-span viaduct), and a fresh
  // n x m result beside it was the run's peak (621 MB there). Its columns move in place: the
  // part's pairs and the result are both ascending, so src → dst is increasing, and columns
  // moving left (in increasing order) or right (in decreasing order) never overwrite one still
  // to move. The other parts' columns then fill the remaining places.
  std::size_t host = parts.size();
  for (std::size_t p = 0; p < parts.size(); ++p)
    if (parts[p].phi.cols() >= m && !from[p].empty() &&
        (host == parts.size() || parts[p].phi.cols() > parts[host].phi.cols()))
      host = p;
  if (host < parts.size()) {
    const auto& moves = from[host];
    for (std::size_t j = 1; j < moves.size(); ++j)
      if (moves[j].first <= moves[j - 1].first)
        host = parts.size();  // not increasing: copy instead
  }
  if (host < parts.size()) {
    Eigen::MatrixXd& phi = parts[host].phi;
    const auto& moves = from[host];
    for (const auto& [src, dst] : moves)
      if (dst < src) phi.col(dst) = phi.col(src);
    for (auto it = moves.rbegin(); it != moves.rend(); ++it)
      if (it->second > it->first) phi.col(it->second) = phi.col(it->first);
    for (std::size_t p = 0; p < parts.size(); ++p) {
      if (p == host) continue;
      for (const auto& [src, dst] : from[p]) phi.col(dst) = parts[p].phi.col(src);
      parts[p] = Eigenpairs();
    }
    phi.conservativeResize(phi.rows(), m);  // shrinks in place (realloc of the same block)
    out.phi = std::move(phi);
    parts[host] = Eigenpairs();
    return out;
  }
  out.phi.resize(parts.empty() ? 0 : parts.front().phi.rows(), m);
  advise_huge_pages(out.phi);
  // Part by part, each freed once copied: the peak is the result plus one window, not twice
  // the result (which matters at 166,000 DOF x 100 modes).
  for (std::size_t p = 0; p < parts.size(); ++p) {
    for (const auto& [src, dst] : from[p]) out.phi.col(dst) = parts[p].phi.col(src);
    parts[p] = Eigenpairs();
  }
  return out;
}

void validate(const EigenOptions& o, Eigen::Index n) {
  if (!o.fmax_hz && !o.num_modes)
    throw std::invalid_argument(
        "eigensolver: ask for a number of modes, a maximum frequency, or both");
  if (o.fmax_hz && !(*o.fmax_hz > 0 && std::isfinite(*o.fmax_hz)))
    throw std::invalid_argument(
        fmt::format("eigensolver: fmax must be a positive frequency, got {}", *o.fmax_hz));
  if (o.num_modes && *o.num_modes < 1)
    throw std::invalid_argument(
        fmt::format("eigensolver: the number of modes must be at least 1, got {}", *o.num_modes));
  if (o.num_modes && *o.num_modes >= n)
    throw std::invalid_argument(fmt::format(
        "eigensolver: {} modes asked for, but the model has only {} free DOFs (at most {} modes)",
        *o.num_modes, n, n - 1));
  if (o.shift_hz && !std::isfinite(*o.shift_hz))
    throw std::invalid_argument("eigensolver: the shift must be a finite frequency");
  if (o.threads < 1) throw std::invalid_argument("eigensolver: threads must be at least 1");
  if (!(o.tolerance > 0 && o.tolerance < 1e-2))
    throw std::invalid_argument("eigensolver: tolerance must be in (0, 1e-2)");
}

}  // namespace

EigenResult solve_eigenproblem(const SpMat& K, const SpMat& M, const EigenOptions& options) {
  validate(options, K.rows());
  if (options.backend == EigenOptions::Backend::Spectra)
    return detail::solve_with_spectra(K, M, options);
  EigenResult result;
  auto t0 = Clock::now();
  const ShiftedPencil pencil(K, M);
  result.timings.factorisation_s += seconds_since(t0);
  // About this many modes per window: small windows keep the Krylov basis (whose
  // orthogonalisation dominates the cost, ∝ n·ncv²) short; each window costs two factorisations.
  const int per_slice = options.modes_per_slice > 0 ? options.modes_per_slice : 8;
  Solver solver{pencil, options, result, per_slice, {}};
  // Just below the rigid-body modes of a free model, well under any elastic mode.
  const double default_sigma =
      options.shift_hz ? hz_to_lambda(*options.shift_hz) : -1e-10 * pencil.diagonal_scale();

  const auto by_lambda = [](double l) { return l; };
  Eigenpairs modes;
  if (options.fmax_hz) {
    const double lf = hz_to_lambda(*options.fmax_hz);
    result.sturm_count = solver.sturm(lf);
    if (options.num_modes && *options.num_modes < result.sturm_count) {
      result.capped_by_num_modes = true;
      if (options.shift_hz)
        solver.nearest(*options.num_modes, default_sigma);
      else
        solver.lowest(*options.num_modes);
      modes = gather(solver.parts, *options.num_modes, by_lambda);
    } else {
      solver.all_below(lf, result.sturm_count);
      modes = gather(solver.parts, -1, by_lambda);
    }
  } else if (options.shift_hz) {
    solver.nearest(*options.num_modes, default_sigma);
    modes = gather(solver.parts, *options.num_modes,
                   [&](double l) { return std::abs(l - default_sigma); });
  } else {
    solver.lowest(*options.num_modes);
    modes = gather(solver.parts, *options.num_modes, by_lambda);
  }
  solver.parts.clear();

  t0 = Clock::now();
  const FinalCheck check = finalize_modes(pencil, modes, options.threads);
  result.timings.merge_s = seconds_since(t0);
  result.timings.lanczos_s += result.timings.merge_s;
  pencil.to_original_order(modes.phi);
  result.omega2 = std::move(modes.lambda);
  result.phi = std::move(modes.phi);
  result.orthonormality_error = check.orthonormality_error;
  result.max_relative_residual = check.max_relative_residual;
  if (check.rayleigh_ritz)
    result.notes.push_back("windows met inside an eigenvalue cluster: merged by Rayleigh-Ritz");
  if (options.fmax_hz) {
    const double lf = hz_to_lambda(*options.fmax_hz);
    result.found_below_fmax = (result.omega2.array() < lf).count();
    if (!result.capped_by_num_modes && result.found_below_fmax != result.sturm_count)
      throw std::runtime_error(fmt::format(
          "eigensolver: found {} modes below fmax but the Sturm count proves {}: refusing to "
          "return an incomplete basis",
          result.found_below_fmax, result.sturm_count));
  }
  if (const auto& ratio = pencil.mean_diagonal_ratio())
    result.rigid_body_modes =
        static_cast<int>((result.omega2.array().abs() <= 1e-12 * *ratio).count());
  const long long negative = (result.omega2.array() < 0).count();
  if (negative > 0)
    result.notes.push_back(fmt::format(
        "{} mode(s) with ω² < 0 (rigid-body modes within rounding; frequency reported as 0)",
        negative));
  if (result.block_runs > 0)
    result.notes.push_back(fmt::format(
        "{} block Lanczos run(s) (block size up to {}) resolved repeated or clustered eigenvalues "
        "a single-vector run had left short of the Sturm count{}",
        result.block_runs, result.max_block_size,
        result.new_shifts > 0
            ? fmt::format(", with {} new shift(s) inside those windows", result.new_shifts)
            : ""));
  if (result.cluster_windows > 0)
    result.notes.push_back(
        fmt::format("{} window(s) holding a tight cluster were resolved whole by shift-invert "
                    "subspace iteration ({} Rayleigh–Ritz step(s) in all)",
                    result.cluster_windows, result.cluster_iterations));
  if (result.cluster_fallbacks > 0)
    result.notes.push_back(
        fmt::format("subspace iteration left {} tight cluster window(s) short of the Sturm count; "
                    "block Lanczos runs completed them (slower, as complete)",
                    result.cluster_fallbacks));
  if (result.near_singular_shifts > 0)
    result.notes.push_back(
        fmt::format("{} shift(s) fell within rounding of an eigenvalue and were moved slightly",
                    result.near_singular_shifts));
  return result;
}

}  // namespace wvbi::modal
