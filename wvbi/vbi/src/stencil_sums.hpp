#pragma once
// Partial sums of a Stencil over a table (the coupled solver's per-contact columns): the wheels
// of an axle share x, so the part of a vertical stencil that does not depend on y_rel (the
// Hermite UZ entries inside a 2-node element) is summed once for both wheels.
#include <Eigen/Core>

#include <cstddef>

#include "wvbi/vbi/deck_line.hpp"

namespace wvbi::vbi {

// Entries [i0, i1) of a stencil added to value (and slope).
inline void accumulate_range(const Stencil& s, int i0, int i1, const Eigen::MatrixXd& table,
                             Eigen::Ref<Eigen::VectorXd> value, Eigen::Ref<Eigen::VectorXd> slope) {
  for (int i = i0; i < i1; ++i) {
    const auto col = table.col(s.column[static_cast<std::size_t>(i)]);
    value.noalias() += s.w[static_cast<std::size_t>(i)] * col;
    slope.noalias() += s.dw[static_cast<std::size_t>(i)] * col;
  }
}
inline void accumulate_range(const Stencil& s, int i0, int i1, const Eigen::MatrixXd& table,
                             Eigen::Ref<Eigen::VectorXd> value) {
  for (int i = i0; i < i1; ++i)
    value.noalias() += s.w[static_cast<std::size_t>(i)] * table.col(s.column[static_cast<std::size_t>(i)]);
}
inline void apply_range(const Stencil& s, int i0, int i1, const Eigen::MatrixXd& table, Eigen::VectorXd& value,
                        Eigen::VectorXd& slope) {
  value.setZero();
  slope.setZero();
  accumulate_range(s, i0, i1, table, value, slope);
}
inline void apply_range(const Stencil& s, int i0, int i1, const Eigen::MatrixXd& table, Eigen::VectorXd& value) {
  value.setZero();
  accumulate_range(s, i0, i1, table, value);
}
// The first n entries of two stencils are the same columns and weights.
inline bool same_head(const Stencil& a, const Stencil& b, int n) {
  if (b.count < n) return false;
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (a.column[k] != b.column[k] || a.w[k] != b.w[k] || a.dw[k] != b.dw[k]) return false;
  }
  return true;
}
// y += scale * (stencil applied to table).
inline void accumulate(const Stencil& s, const Eigen::MatrixXd& table, double scale, Eigen::Ref<Eigen::VectorXd> y) {
  for (int i = 0; i < s.count; ++i)
    y.noalias() += (scale * s.w[static_cast<std::size_t>(i)]) * table.col(s.column[static_cast<std::size_t>(i)]);
}

}  // namespace wvbi::vbi
