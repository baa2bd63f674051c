#pragma once
// Units in the last place between two doubles of one sign: their distance in the order of
// doubles, which their bit patterns follow.
#include <bit>
#include <cstdint>

namespace ctrlbench::testing {

inline std::uint64_t ulps_apart(double a, double b) {
  const auto ia = std::bit_cast<std::uint64_t>(a), ib = std::bit_cast<std::uint64_t>(b);
  return ia > ib ? ia - ib : ib - ia;
}

}  // namespace ctrlbench::testing
