#pragma once
// n draws of a Boost.Random distribution from its own engine, seeded: the same numbers with
// every standard library, and no global RNG.
#include <cstdint>
#include <vector>

#include <boost/random/mersenne_twister.hpp>

namespace ctrlbench::testing {

template <class Distribution>
std::vector<double> draws(std::size_t n, Distribution distribution, std::uint64_t seed) {
  boost::random::mt19937_64 rng(seed);
  std::vector<double> v(n);
  for (double& x : v) x = distribution(rng);
  return v;
}

}  // namespace ctrlbench::testing
