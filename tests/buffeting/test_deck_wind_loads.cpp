// Deck wind loads of paper Eq. (18)-(20) in modal form: against an explicit assembly in FE
// DOFs, zero wind, the force scale, skew scaling, the ramp, and the mean deflection against a
// static solve K u = F of the FE model.
#include <boost/test/unit_test.hpp>

#include <Eigen/SparseCholesky>
#include <cmath>

#include "buffeting_test_util.hpp"
#include "wvbi/buffeting/deck_wind_loads.hpp"
#include "wvbi/buffeting/modal_integration.hpp"

using namespace wvbi;
using namespace wvbi::buffeting;
using buffeting_test::box_girder;
using buffeting_test::synthetic_wind;

namespace {

const buffeting_test::Deck& deck40() {
  static const buffeting_test::Deck d = buffeting_test::three_span_deck(40);
  return d;
}

double rel(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(b.cwiseAbs().maxCoeff(), 1e-300);
}

// Coefficients varying along the deck, so that a mix-up of nodes would show.
std::vector<aero::DeckCoefficients> varying_coefficients(std::size_t n) {
  std::vector<aero::DeckCoefficients> c(n, box_girder());
  for (std::size_t i = 0; i < n; ++i) {
    c[i].CD *= 1.0 + 0.2 * std::sin(0.3 * static_cast<double>(i));
    c[i].dCM *= 1.0 + 0.1 * std::cos(0.5 * static_cast<double>(i));
    c[i].D_m += 0.01 * static_cast<double>(i);
  }
  return c;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(buffeting_loads)

BOOST_AUTO_TEST_CASE(zero_wind_gives_zero_loads_and_zero_response) {
  const auto& d = deck40();
  const auto nodes = buffeting_test::deck_nodes(d);
  const DeckLine line = make_deck_line(d.basis, nodes, {box_girder()});
  // Turbulence present but no mean wind: every LQS term carries Ū_y, so all vanish.
  const auto w = synthetic_wind(7, -5, 105, 0.0, 90, 0.01, 2000, 3.0);
  ModalWindLoads L = compute_modal_wind_loads(d.basis, line, w, {});
  const double qmax = L.Q.cwiseAbs().maxCoeff();
  const double cmax = L.C_ae.cwiseAbs().maxCoeff() + L.K_ae.cwiseAbs().maxCoeff();
  Eigen::VectorXd xi = Eigen::VectorXd::Constant(d.basis.omega_rad_s.size(), 0.01);
  const ModalResponse r = integrate_newmark(d.basis.omega_rad_s, xi, std::move(L));
  const double rmax = r.q.cwiseAbs().maxCoeff() + r.qd.cwiseAbs().maxCoeff() + r.qdd.cwiseAbs().maxCoeff();
  BOOST_TEST_MESSAGE("zero mean wind: max|Q| = " << qmax << ", max|C_ae|+|K_ae| = " << cmax
                     << ", max response = " << rmax);
  BOOST_TEST(qmax == 0.0);
  BOOST_TEST(cmax == 0.0);
  BOOST_TEST(rmax == 0.0);
}

BOOST_AUTO_TEST_CASE(modal_loads_match_an_explicit_assembly_in_fe_dofs) {
  // Independent reference: forces per node from Eq. (18)-(20) written out, wind interpolated by
  // hand, assembled into 6n FE vectors/matrices with UY = drag, UZ = lift, RX = −moment, then
  // projected with the full mode shapes.
  const auto& d = deck40();
  const auto nodes = buffeting_test::deck_nodes(d);
  const auto coeff = varying_coefficients(nodes.size());
  const DeckLine line = make_deck_line(d.basis, nodes, coeff);
  const double beta = 60, rho = 1.225;
  const auto w = synthetic_wind(6, 3, 96, 25.0, beta, 0.02, 50);
  DeckForceOptions o;
  o.air_density_kg_m3 = rho;
  const ModalWindLoads L = compute_modal_wind_loads(d.basis, line, w, o);

  const auto n6 = static_cast<Eigen::Index>(6 * d.basis.num_nodes());
  const Eigen::MatrixXd Phi = d.basis.shapes;  // m x 6n
  Eigen::MatrixXd Cfe = Eigen::MatrixXd::Zero(n6, n6), Kfe = Eigen::MatrixXd::Zero(n6, n6);
  Eigen::MatrixXd F = Eigen::MatrixXd::Zero(n6, w.t.size());
  const double sb = std::sin(beta * M_PI / 180);
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const Eigen::Index bi = [&] {
      for (std::size_t i = 0; i < d.basis.node_ids.size(); ++i)
        if (d.basis.node_ids[i] == nodes[k]) return static_cast<Eigen::Index>(i);
      return Eigen::Index{-1};
    }();
    const double x = d.basis.coords(bi, 0);
    // Tributary length from the neighbours in the set (nodes every 2.5 m, ends half).
    double xl = -1e300, xr = 1e300;
    for (auto id : nodes) {
      for (std::size_t i = 0; i < d.basis.node_ids.size(); ++i)
        if (d.basis.node_ids[i] == id) {
          const double xi = d.basis.coords(static_cast<Eigen::Index>(i), 0);
          if (xi < x) xl = std::max(xl, xi);
          if (xi > x) xr = std::min(xr, xi);
        }
    }
    const double Lt = 0.5 * ((xl > -1e299 ? x - xl : 0) + (xr < 1e299 ? xr - x : 0));
    // Linear interpolation of the wind, clamped at the ends.
    int j0 = 0;
    double t = 0;
    if (x <= w.x(0)) {
      j0 = 0, t = 0;
    } else if (x >= w.x(w.x.size() - 1)) {
      j0 = static_cast<int>(w.x.size()) - 2, t = 1;
    } else {
      while (w.x(j0 + 1) < x) ++j0;
      t = (x - w.x(j0)) / (w.x(j0 + 1) - w.x(j0));
    }
    const double U = ((1 - t) * w.U(j0) + t * w.U(j0 + 1)) * sb;  // Eq. (14a)
    const auto& c = coeff[k];
    const double B = c.B_m, D = c.D_m, q = 0.5 * rho * U;
    const Eigen::Index iy = 6 * bi + 1, iz = 6 * bi + 2, ix = 6 * bi + 3;
    for (Eigen::Index s = 0; s < w.t.size(); ++s) {
      const double ut = (1 - t) * w.u_tot(j0, s) + t * w.u_tot(j0 + 1, s);
      const double u = ut - U;  // Eq. (13a)
      const double ww = (1 - t) * w.w_tot(j0, s) + t * w.w_tot(j0 + 1, s);
      const double fD = q * U * D * c.CD + q * (2 * D * c.CD * u + (D * c.dCD - B * c.CL) * ww);
      const double fL = q * U * B * c.CL + q * (2 * B * c.CL * u + (B * c.dCL + D * c.CD) * ww);
      const double fM = q * U * B * B * c.CM + q * B * B * (2 * c.CM * u + c.dCM * ww);
      F(iy, s) += Lt * fD;
      F(iz, s) += Lt * fL;
      F(ix, s) -= Lt * fM;  // M_X = −f_M
    }
    // Eq. (20): f = q(U D C_D' α − 2 D C_D ṗ − (D C_D' − B C_L) ḣ), ... with p = UY, h = UZ,
    // α = −RX; as FE forces F = −C u̇ − K u.
    const double cDp = 2 * D * c.CD, cDh = D * c.dCD - B * c.CL, kDa = U * D * c.dCD;
    const double cLp = 2 * B * c.CL, cLh = B * c.dCL + D * c.CD, kLa = U * B * c.dCL;
    const double cMp = 2 * B * B * c.CM, cMh = B * B * c.dCM, kMa = U * B * B * c.dCM;
    Cfe(iy, iy) += Lt * q * cDp, Cfe(iy, iz) += Lt * q * cDh;
    Cfe(iz, iy) += Lt * q * cLp, Cfe(iz, iz) += Lt * q * cLh;
    Cfe(ix, iy) -= Lt * q * cMp, Cfe(ix, iz) -= Lt * q * cMh;
    // f_D = q kDa α = −q kDa RX  ->  K(iy, ix) = +q kDa; F_RX = −f_M = q kMa RX -> K(ix,ix) = −q kMa
    Kfe(iy, ix) += Lt * q * kDa;
    Kfe(iz, ix) += Lt * q * kLa;
    Kfe(ix, ix) -= Lt * q * kMa;
  }
  const Eigen::MatrixXd Qref = Phi * F;
  const Eigen::MatrixXd Cref = Phi * Cfe * Phi.transpose(), Kref = Phi * Kfe * Phi.transpose();
  const double eq = rel(L.Q, Qref), ec = rel(L.C_ae, Cref), ek = rel(L.K_ae, Kref);
  BOOST_TEST_MESSAGE("explicit FE assembly vs modal loads (beta = 60 deg): rel. error Q " << eq
                     << ", C_ae " << ec << ", K_ae " << ek);
  BOOST_TEST(eq < 1e-12);
  BOOST_TEST(ec < 1e-12);
  BOOST_TEST(ek < 1e-12);
}

BOOST_AUTO_TEST_CASE(skew_mean_force_scales_with_sin_squared_beta_on_the_true_section) {
  const auto& d = deck40();
  const DeckLine line = make_deck_line(d.basis, buffeting_test::deck_nodes(d), {box_girder()});
  DeckForceOptions o;
  o.buffeting = false;
  const auto L90 = compute_modal_wind_loads(d.basis, line, synthetic_wind(5, 0, 100, 22, 90, 0.01, 3), o);
  for (double beta : {30.0, 45.0, 135.0}) {
    const auto Lb = compute_modal_wind_loads(d.basis, line, synthetic_wind(5, 0, 100, 22, beta, 0.01, 3), o);
    const double s2 = std::pow(std::sin(beta * M_PI / 180), 2), s1 = std::sin(beta * M_PI / 180);
    const double em = rel(Lb.Q, s2 * L90.Q), ec = rel(Lb.C_ae, s1 * L90.C_ae), ek = rel(Lb.K_ae, s2 * L90.K_ae);
    BOOST_TEST_MESSAGE("beta = " << beta << ": mean Q vs sin^2(beta) Q(90): " << em
                       << ", C_ae vs sin(beta): " << ec << ", K_ae vs sin^2(beta): " << ek);
    BOOST_TEST(em < 1e-13);
    BOOST_TEST(ec < 1e-13);
    BOOST_TEST(ek < 1e-13);
  }
}

BOOST_AUTO_TEST_CASE(ramp_and_force_scale) {
  const auto& d = deck40();
  const DeckLine line = make_deck_line(d.basis, buffeting_test::deck_nodes(d), {box_girder()});
  const auto w = synthetic_wind(5, 0, 100, 22, 70, 0.01, 1500);
  DeckForceOptions o;
  const auto L1 = compute_modal_wind_loads(d.basis, line, w, o);
  o.ramp_s = 10;
  const auto Lr = compute_modal_wind_loads(d.basis, line, w, o);
  double eramp = 0;
  for (Eigen::Index k = 0; k < w.t.size(); ++k) {
    // The wind speed ramps (Sect. 5.3): mean and buffeting forces are quadratic in it.
    const double r = std::min(1.0, w.t(k) / 10.0);
    eramp = std::max(eramp, (Lr.Q.col(k) - r * r * L1.Q.col(k)).cwiseAbs().maxCoeff());
  }
  BOOST_TEST_MESSAGE("wind speed ramp over 10 s: max |Q_ramp - r(t)^2 Q| = " << eramp);
  BOOST_TEST(eramp <= 1e-12 * L1.Q.cwiseAbs().maxCoeff());
  BOOST_TEST((Lr.Q.col(0).array() == 0).all());
  // C_ae, K_ae stay the full-wind values; the integrator applies r and r² (ramp_s travels).
  BOOST_TEST(Lr.ramp_s == 10.0);
  BOOST_TEST(L1.ramp_s == 0.0);
  BOOST_TEST((Lr.C_ae - L1.C_ae).cwiseAbs().maxCoeff() == 0.0);
  BOOST_TEST((Lr.K_ae - L1.K_ae).cwiseAbs().maxCoeff() == 0.0);

  // Scale 7 (paper Sect. 6) with the self-excited terms off: the response scales exactly.
  o.ramp_s = 0;
  o.self_excited = false;
  const Eigen::VectorXd xi = Eigen::VectorXd::Constant(d.basis.omega_rad_s.size(), 0.01);
  auto r1 = integrate_newmark(d.basis.omega_rad_s, xi, compute_modal_wind_loads(d.basis, line, w, o));
  o.force_scale = 7;
  auto r7 = integrate_newmark(d.basis.omega_rad_s, xi, compute_modal_wind_loads(d.basis, line, w, o));
  const double e = rel(r7.q, 7.0 * r1.q);
  BOOST_TEST_MESSAGE("force scale 7, no self-excited terms: max |q7 - 7 q1| / max|7 q1| = " << e);
  BOOST_TEST(e < 1e-12);
}

BOOST_AUTO_TEST_CASE(mean_deflection_matches_a_static_fe_solve) {
  // Mean forces of Eq. (18) lumped to the deck nodes, solved on the FE model (reduced K,
  // sparse Cholesky) and by the modal system with 10, 20, 40 modes.
  const auto& d = deck40();
  const auto nodes = buffeting_test::deck_nodes(d);
  const DeckLine line = make_deck_line(d.basis, nodes, varying_coefficients(nodes.size()));
  const auto w = synthetic_wind(6, 0, 100, 25, 75, 0.01, 2);
  const DeckAero a = deck_aero(line, w.x, w.U, w.sin_beta, 1.225, 1.0);
  Eigen::VectorXd F = Eigen::VectorXd::Zero(6 * d.sys.num_nodes());
  for (std::size_t k = 0; k < line.node_id.size(); ++k) {
    const int i = d.sys.node_index(line.node_id[k]);
    const auto kk = static_cast<Eigen::Index>(k);
    F(6 * i + 1) += line.tributary_m(kk) * a.f_mean(kk, 0);
    F(6 * i + 2) += line.tributary_m(kk) * a.f_mean(kk, 1);
    F(6 * i + 3) -= line.tributary_m(kk) * a.f_mean(kk, 2);
  }
  Eigen::SimplicialLDLT<modal::SpMat> chol(d.sys.K);
  BOOST_REQUIRE(chol.info() == Eigen::Success);
  const Eigen::VectorXd u = d.sys.T * chol.solve(d.sys.T.transpose() * F);
  const int mid = d.sys.node_index(21);  // x = 50 m, midspan of the main span
  const Eigen::Vector3d ref(u(6 * mid + 1), u(6 * mid + 2), -u(6 * mid + 3));  // p, h, α

  const DeckShapes s = deck_shapes(d.basis, line);
  const Eigen::VectorXd Qm = modal_mean_force(a, s, line);
  double err40 = 1;
  for (int m : {10, 20, 40}) {
    const Eigen::VectorXd q = static_response(d.basis.omega_rad_s.head(m), Eigen::MatrixXd::Zero(m, m), Qm.head(m));
    const Eigen::Index bi = 6 * mid;
    const Eigen::Vector3d got(d.basis.shapes.block(0, bi + 1, m, 1).col(0).dot(q),
                              d.basis.shapes.block(0, bi + 2, m, 1).col(0).dot(q),
                              -d.basis.shapes.block(0, bi + 3, m, 1).col(0).dot(q));
    const Eigen::Vector3d e = ((got - ref).array() / ref.array().abs()).abs();
    BOOST_TEST_MESSAGE(m << " modes: midspan static p, h, alpha = " << got.transpose() << " vs FE "
                       << ref.transpose() << ", rel. errors " << e.transpose());
    if (m == 40) err40 = e.maxCoeff();
  }
  BOOST_TEST(err40 < 0.01);
}

BOOST_AUTO_TEST_CASE(deck_line_errors_name_the_node) {
  const auto& d = deck40();
  auto msg = [&](const std::vector<std::int64_t>& ids, std::vector<aero::DeckCoefficients> c) {
    try {
      (void)make_deck_line(d.basis, ids, c);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  BOOST_TEST(msg({1, 2, 999999}, {box_girder()}).find("999999") != std::string::npos);
  BOOST_TEST(msg({1, 2, 2}, {box_girder()}).find("twice") != std::string::npos);
  BOOST_TEST(msg({12, 13, 106}, {box_girder()}).find("both at x") != std::string::npos);
  BOOST_TEST(msg({1}, {box_girder()}).find("at least 2") != std::string::npos);
  auto bad = box_girder();
  bad.B_m = 0;
  BOOST_TEST(msg({1, 2}, {bad}).find("positive") != std::string::npos);
  BOOST_TEST(msg({1, 2, 3}, {box_girder(), box_girder()}).find("one per node") != std::string::npos);
}

BOOST_AUTO_TEST_SUITE_END()
