// Row extremes of S q by float32 screening (row_extremes.hpp): against the brute-force double
// evaluation of every sample (the fused multiply-add chain, bit for bit) and the double matrix
// product (round-off), for any thread count, and on the inputs that defeat the screening (a
// flat signal, zero rows, huge values).
#include <boost/test/unit_test.hpp>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <random>

#include "wvbi/buffeting/row_extremes.hpp"

using namespace wvbi::buffeting;

namespace {

// A smooth multi-mode record like a modal response: m modes, nt samples at dt = 0.01 s.
Eigen::MatrixXd modal_record(Eigen::Index m, Eigen::Index nt, unsigned seed) {
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> u(0, 1);
  Eigen::MatrixXd q(m, nt);
  for (Eigen::Index k = 0; k < m; ++k) {
    const double f = 0.4 + 0.05 * static_cast<double>(k), a = 1e-3 / (1 + 0.1 * static_cast<double>(k));
    const double f2 = 0.13 + 0.7 * u(gen), p1 = 6.3 * u(gen), p2 = 6.3 * u(gen);
    for (Eigen::Index t = 0; t < nt; ++t) {
      const double s = 0.01 * static_cast<double>(t);
      q(k, t) = a * (std::sin(2 * M_PI * f * s + p1) * (1 + 0.5 * std::sin(2 * M_PI * f2 * s + p2)));
    }
  }
  return q;
}

// Brute force: every sample in double, as the FMA chain in mode order.
void brute_force(const Eigen::MatrixXd& S, const Eigen::MatrixXd& q, Eigen::Index first, Eigen::VectorXd& mx,
                 Eigen::VectorXd& mn) {
  mx = Eigen::VectorXd::Constant(S.rows(), -std::numeric_limits<double>::infinity());
  mn = Eigen::VectorXd::Constant(S.rows(), std::numeric_limits<double>::infinity());
  for (Eigen::Index i = 0; i < S.rows(); ++i)
    for (Eigen::Index t = first; t < q.cols(); ++t) {
      double acc = 0;
      for (Eigen::Index k = 0; k < S.cols(); ++k) acc = std::fma(S(i, k), q(k, t), acc);
      mx(i) = std::max(mx(i), acc);
      mn(i) = std::min(mn(i), acc);
    }
}

double max_rel(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(b.cwiseAbs().maxCoeff(), 1e-300);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(row_extremes_screening)

BOOST_AUTO_TEST_CASE(screened_extremes_equal_the_double_evaluation) {
  const Eigen::Index m = 37, nt = 5000, first = 700;
  const Eigen::MatrixXd q = modal_record(m, nt, 7);
  // 3 x 61 rows: not a multiple of any kernel block; one row of zeros (a fixed DOF).
  Eigen::MatrixXd S = Eigen::MatrixXd::Random(183, m);
  S.row(40).setZero();
  Eigen::VectorXd mx, mn, bx, bn, dx, dn;
  RowExtremesStats st;
  row_extremes(S, q, first, 1, mx, mn, &st);
  brute_force(S, q, first, bx, bn);
  row_extremes_double(S, q, first, 1, dx, dn);
  BOOST_TEST_MESSAGE("screened: " << st.screened << ", " << st.double_rows << " of " << st.rows
                                  << " rows in double, " << st.candidates << " candidates for "
                                  << 2 * (st.rows - st.double_rows) << " extremes");
  BOOST_TEST(st.screened);
  BOOST_TEST(st.candidates < 4 * 2 * st.rows);  // a few per extreme, not the record
  // Bit for bit the brute-force FMA chain wherever it was screened.
  long differ = 0;
  for (Eigen::Index i = 0; i < S.rows(); ++i) differ += (mx(i) != bx(i)) + (mn(i) != bn(i));
  BOOST_TEST_MESSAGE("extremes differing from the brute-force FMA chain: " << differ);
  BOOST_TEST(differ == 0);
  BOOST_TEST(mx(40) == 0.0);
  BOOST_TEST(!std::signbit(mx(40)));
  // Against the double matrix product (Eigen's kernels, another summation order in some rows).
  const double emax = max_rel(mx, dx), emin = max_rel(mn, dn);
  BOOST_TEST_MESSAGE("relative difference from the double product: max " << emax << ", min " << emin);
  BOOST_TEST(emax < 1e-14);
  BOOST_TEST(emin < 1e-14);
}

BOOST_AUTO_TEST_CASE(same_bits_for_any_thread_count) {
  const Eigen::Index m = 20, nt = 4000;
  const Eigen::MatrixXd q = modal_record(m, nt, 3);
  const Eigen::MatrixXd S = Eigen::MatrixXd::Random(3 * 150, m);
  Eigen::VectorXd x1, n1, x2, n2, x3, n3;
  row_extremes(S, q, 100, 1, x1, n1);
  row_extremes(S, q, 100, 2, x2, n2);
  row_extremes(S, q, 100, 3, x3, n3);
  BOOST_TEST((x1.array() == x2.array()).all());
  BOOST_TEST((n1.array() == n2.array()).all());
  BOOST_TEST((x1.array() == x3.array()).all());
  BOOST_TEST((n1.array() == n3.array()).all());
}

BOOST_AUTO_TEST_CASE(flat_signals_and_huge_values_fall_back_to_double) {
  const Eigen::Index m = 5, nt = 3000;
  const Eigen::MatrixXd S = Eigen::MatrixXd::Random(30, m);
  Eigen::VectorXd mx, mn, bx, bn;
  RowExtremesStats st;
  // No wind: q = 0, every row exactly +0.
  row_extremes(S, Eigen::MatrixXd::Zero(m, nt), 0, 2, mx, mn, &st);
  BOOST_TEST((mx.array() == 0).all());
  BOOST_TEST((mn.array() == 0).all());
  BOOST_TEST(!std::signbit(mn(3)));
  // A constant record: every sample a candidate, so every row goes through the double product.
  Eigen::MatrixXd c(m, nt);
  c.colwise() = Eigen::VectorXd::LinSpaced(m, -1, 2);
  row_extremes(S, c, 10, 2, mx, mn, &st);
  brute_force(S, c, 10, bx, bn);
  BOOST_TEST_MESSAGE("constant record: " << st.double_rows << " of " << st.rows << " rows in double, "
                                         << "relative difference " << max_rel(mx, bx));
  BOOST_TEST(st.double_rows == st.rows);
  BOOST_TEST(max_rel(mx, bx) < 1e-15);
  BOOST_TEST(max_rel(mn, bn) < 1e-15);
  // Beyond float range: no screening at all.
  const Eigen::MatrixXd big = 1e42 * modal_record(m, nt, 5);
  row_extremes(S, big, 0, 1, mx, mn, &st);
  brute_force(S, big, 0, bx, bn);
  BOOST_TEST(!st.screened);
  BOOST_TEST(max_rel(mx, bx) < 1e-14);
}

BOOST_AUTO_TEST_CASE(bad_windows_are_refused) {
  Eigen::VectorXd mx, mn;
  BOOST_CHECK_THROW(row_extremes(Eigen::MatrixXd::Ones(3, 2), Eigen::MatrixXd::Ones(2, 10), 10, 1, mx, mn),
                    std::invalid_argument);
  BOOST_CHECK_THROW(row_extremes(Eigen::MatrixXd::Ones(3, 2), Eigen::MatrixXd::Ones(3, 10), 0, 1, mx, mn),
                    std::invalid_argument);
}

BOOST_AUTO_TEST_SUITE_END()
