#pragma once
/// @file
/// Seeds of independent random streams keyed by what they are for, so that a number depends
/// only on its key (suite seed, sample index, ...), never on which thread, shard or order drew
/// it. A key is hashed to the 64-bit seed of its own generator: a counter-based derivation of
/// the seed, as good as jump-ahead for reproducibility and simpler to shard.

#include <cstdint>
#include <string_view>

namespace ctrlbench {

/// The SplitMix64 finaliser (Steele, Lea & Flood 2014): a bijection of 64 bits with full
/// avalanche, so keys that differ in one bit seed unrelated generators.
constexpr std::uint64_t mix64(std::uint64_t z) noexcept {
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

/// FNV-1a (64 bit) of a name, to key a stream by a parameter's name.
constexpr std::uint64_t name_key(std::string_view name) noexcept {
  std::uint64_t h = 14695981039346656037ull;
  for (const char ch : name) h = (h ^ static_cast<unsigned char>(ch)) * 1099511628211ull;
  return h;
}

/// What a stream is for: the plant draw and the sensor noise never share numbers.
enum class StreamKind : std::uint64_t {
  plant_draw = 1,
  sensor_noise = 2,
  bootstrap = 3,
  tuning_start = 4,
  training_plants = 5,  ///< the uncertainty seed of the plants a tuning trains on
};

/// The seed of the stream (kind, seed, a, b): each part chained through mix64, so (1, 2) and
/// (2, 1) are different streams.
constexpr std::uint64_t stream_seed(StreamKind kind, std::uint64_t seed, std::uint64_t a,
                                    std::uint64_t b = 0) noexcept {
  std::uint64_t h = mix64(static_cast<std::uint64_t>(kind));
  h = mix64(h ^ seed);
  h = mix64(h ^ a);
  return mix64(h ^ b);
}

}  // namespace ctrlbench
