#pragma once
// The `buffeting` stage's output (docs/formats.md, "Buffeting response (HDF5)", schema
// "wvbi-buffeting" version kBuffetingSchema.version, checked on read) and its CSV summary.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "meshio/h5io.hpp"
#include "wvbi/buffeting/deck_response.hpp"
#include "wvbi/buffeting/modal_integration.hpp"

namespace wvbi::buffeting {

inline const h5::Schema kBuffetingSchema{"wvbi-buffeting", 1};  // root attributes schema, schema_version

struct BuffetingResult {
  std::string response = "dynamic";  // or "quasi-static" (no time histories)
  std::string config_yaml;           // canonical configuration
  double beta_deg = 90, statistics_from_s = 0;
  Eigen::VectorXd t;                             // nt (empty for quasi-static)
  Eigen::VectorXd frequency_hz, damping_ratio;   // m
  ModalResponse modal;                           // q, q̇, q̈: m × nt
  Eigen::MatrixXd C_ae, K_ae;                    // m × m
  Eigen::VectorXd Q_mean, q_static;              // m
  std::vector<std::int64_t> deck_node_id;        // the loaded deck line, sorted by x
  Eigen::VectorXd deck_x, deck_tributary, deck_U_y;
  MonitorHistories monitor;                      // (3k) × nt
  Eigen::VectorXd monitor_x;
  Eigen::VectorXd monitor_static;                // (3k): Φ q_static at the monitor nodes
  std::vector<std::int64_t> envelope_node_id;    // sorted by x
  Eigen::VectorXd envelope_x;
  Envelope envelope;                             // (3n) rows p, h, α per node
  Eigen::VectorXd static_deflection;             // (3n): Φ q_static
};

// Throws std::runtime_error if any value is not finite (e.g. an aeroelastically unstable
// system) or HDF5 fails. The caller publishes the file atomically.
void write_buffeting_file(const BuffetingResult& r, const std::string& path,
                          const h5::Provenance& provenance);
// Throws std::runtime_error naming the file if it is not a buffeting file of this schema version.
BuffetingResult read_buffeting_file(const std::string& path);

// CSV along the deck: node_id,x_m, then for p_m, h_m, alpha_rad: _static,_mean,_std,_rms,_max,
// _min,_peak (17 significant digits).
std::string format_envelope_csv(const BuffetingResult& r);

// What `wvbi buffeting` prints: static, mean, std, rms and peak of p, h, alpha at the monitor
// nodes from statistics_from_s (a dynamic response), or the quasi-static deflection.
std::string format_monitor_summary(const BuffetingResult& r);

}  // namespace wvbi::buffeting
