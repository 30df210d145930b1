#pragma once
// The deck wind forces of paper Sect. 4 on one line of deck nodes, projected on the modes:
// mean Eq. (18) with Ū_y = Û sin β (Eq. 14a), buffeting Eq. (19) with u, w of Eq. (13),
// self-excited Eq. (20) as constant modal aeroelastic damping and stiffness. The result is the
// ModalWindLoads contract that the `buffeting` stage integrates and that `vbi` adds to the
// bridge's modal equations.
//
// Axes (docs/conventions.md): deck DOFs p = UY, h = UZ, α = −RX; drag along +y, lift along +z,
// the nose-up moment enters the FE moment about X as M_X = −f_M. The along-deck component v is
// ignored (paper Sect. 4: small influence on straight decks of small slope).
//
// Lumping: forces per unit length are evaluated at each deck node from the wind interpolated
// linearly in x between the wind points (nodes beyond the first/last wind point take that
// point's wind), with the node's own coefficients, times the node's tributary length (half the
// distance to each neighbour along the deck line).

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "wvbi/aero/deck_coefficients.hpp"
#include "wvbi/buffeting/modal_wind_loads.hpp"

namespace wvbi::modal {
struct ModalBasis;
}
namespace wvbi::wind {
struct WindFile;
}

namespace wvbi::buffeting {

struct DeckForceOptions {
  double air_density_kg_m3 = 1.225;
  // Multiplies every deck wind force: mean, buffeting and self-excited (paper Sect. 6, ×7).
  double force_scale = 1.0;
  // The wind speed grows linearly from 0 to full over [0, ramp_s] (paper Sect. 5.3: 10 s): Q is
  // scaled by r², and ModalWindLoads::ramp_s tells the integrator to apply r C_ae, r² K_ae
  // (modal_wind_loads.hpp).
  double ramp_s = 0.0;
  bool buffeting = true;     // false: Q holds the mean forces only (u = w = 0)
  bool self_excited = true;  // false: C_ae = K_ae = 0
};

// The line of deck nodes the wind acts on (e.g. the paper's upwind girder), sorted by x.
struct DeckLine {
  std::vector<std::int64_t> node_id;
  std::vector<Eigen::Index> basis_index;  // index of each node in the modal basis
  Eigen::VectorXd x_m;                    // FE X (along the deck)
  Eigen::VectorXd tributary_m;            // lumping length of each node
  std::vector<aero::DeckCoefficients> coeff;
};

// `node_ids` in any order, `coeff` aligned with `node_ids` (one per node, or one for all).
// Throws std::invalid_argument naming the node for: an id not in the basis, repeated ids, two
// nodes at the same x (the model needs one line of nodes, not both girders), fewer than 2
// nodes, B or D not positive, non-finite coefficients.
DeckLine make_deck_line(const modal::ModalBasis& basis, const std::vector<std::int64_t>& node_ids,
                        const std::vector<aero::DeckCoefficients>& coeff);

// Linear interpolation in x from the wind points (ascending x_wind) to the nodes: W (nodes ×
// points), each row sums to 1; constant beyond the ends.
Eigen::MatrixXd interpolation_matrix(const Eigen::VectorXd& x_nodes, const Eigen::VectorXd& x_wind);

// Per-node aerodynamic model in the deck DOFs (p, h, α), per unit length, before lumping:
//   f = f_mean + A_u u + A_w w − C_se [ṗ ḣ α̇]ᵀ − K_se [p h α]ᵀ
// with A_u, A_w the columns of C_se for ṗ and ḣ (relative velocities u − ṗ, w − ḣ).
struct DeckAero {
  Eigen::VectorXd U_y;       // Ū_y at each node, Eq. (14a), m/s
  Eigen::MatrixX3d f_mean;   // Eq. (18): D, L, M per node (N/m, N/m, N·m/m)
  Eigen::MatrixX3d a_u;      // Eq. (19) coefficients of u: ½ρŪ_y(2DC_D, 2BC_L, 2B²C_M)
  Eigen::MatrixX3d a_w;      // Eq. (19) coefficients of w: ½ρŪ_y(DC_D'−BC_L, BC_L'+DC_D, B²C_M')
  Eigen::MatrixX3d k_alpha;  // Eq. (20) coefficients of α: ½ρŪ_y²(DC_D', BC_L', B²C_M')
  Eigen::MatrixXd W;         // nodes × wind points interpolation
};
// `scale` (force_scale) is applied to every coefficient.
DeckAero deck_aero(const DeckLine& deck, const Eigen::VectorXd& x_wind,
                   const Eigen::VectorXd& U_hat, double sin_beta, double air_density_kg_m3,
                   double scale);

// Deck-DOF rows of the mode shapes at the deck nodes: Φ_p, Φ_h, Φ_α (nodes × modes each),
// with α = −RX.
struct DeckShapes {
  Eigen::MatrixXd p, h, alpha;
};
DeckShapes deck_shapes(const modal::ModalBasis& basis, const DeckLine& deck);

// Q (m × nt, one column per sample of the wind file), C_ae and K_ae (m × m). The force
// projection over all steps is two matrix products (u_tot and w_tot, straight from the file's
// buffers), by fixed column blocks on up to `threads` threads (the same bits for any count);
// the mean and −G_u Ū_y enter as one constant column. Throws std::invalid_argument if the wind
// file has fewer than 2 samples or non-uniform time steps.
ModalWindLoads compute_modal_wind_loads(const modal::ModalBasis& basis, const DeckLine& deck,
                                        const wind::WindFile& wind,
                                        const DeckForceOptions& options, int threads = 1);

// The mean generalised force Σ_i L_i Φ_iᵀ f_mean,i (m), the same as Q at full wind with u=w=0.
Eigen::VectorXd modal_mean_force(const DeckAero& aero, const DeckShapes& shapes,
                                 const DeckLine& deck);

}  // namespace wvbi::buffeting
