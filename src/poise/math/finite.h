#pragma once
// A finiteness test for the hot path.

#include <Eigen/Core>

namespace poise::math {

// True if every entry is finite: x * 0 is 0 for finite x and NaN otherwise, and the sum is
// a vectorized reduction (DenseBase::allFinite is an early-exit scalar loop, several times
// slower on the matrices of a control tick).
template <typename Derived>
bool AllFinite(const Eigen::DenseBase<Derived>& m) {
  return m.size() == 0 || (m.derived().array() * 0.0).sum() == 0.0;
}

}  // namespace poise::math
