#pragma once
/// @file
/// Counter-based random numbers for sweeps: every draw is a pure function of (seed, domain,
/// sample index, parameter index, draw number), so a sample's inputs do not depend on which
/// thread draws them, in which order, or on the machine. No state is carried between draws.
///
/// The mix is SplitMix64's output function (Steele, Lea, Flood, "Fast splittable
/// pseudorandom number generators", OOPSLA 2014; the finalizer of Vigna's splitmix64.c):
/// z = (z ⊕ z≫30)·0xbf58476d1ce4e5b9, z = (z ⊕ z≫27)·0x94d049bb133111eb, z ⊕ z≫31, a
/// bijection of 64-bit words with full avalanche. Each coordinate is folded in by adding it
/// times an odd constant and mixing again, so neighbouring indices give unrelated streams.

#include <cstdint>

namespace drogue::core::sweep {

/// SplitMix64's increment (2^64/φ, odd).
inline constexpr std::uint64_t kGoldenGamma = 0x9e3779b97f4a7c15ULL;

/// SplitMix64's output mix (a bijection on 64-bit words).
constexpr std::uint64_t Mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// What a stream is for: the sample draws themselves, the Latin hypercube permutations, or
/// the bootstrap resamples of the statistics (bootstrap.h).
enum class StreamDomain : std::uint64_t { kSampleDraw = 1, kLatinPermutation = 2, kBootstrap = 3 };

/// The key of one stream: (seed, domain, a, b) folded through Mix64 with distinct odd
/// multipliers. For sample draws a = sample index, b = parameter index.
constexpr std::uint64_t StreamKey(std::uint64_t seed, StreamDomain domain, std::uint64_t a,
                                  std::uint64_t b) {
  std::uint64_t h = Mix64(seed + kGoldenGamma);
  h = Mix64(h + static_cast<std::uint64_t>(domain) * 0xd1b54a32d192ed03ULL);
  h = Mix64(h + a * 0xaef17502108ef2d9ULL);
  h = Mix64(h + b * 0xf1357aea2e62a9c5ULL);
  return h;
}

/// The `k`-th 64-bit word of a stream (SplitMix64's sequence started at `key`).
constexpr std::uint64_t StreamWord(std::uint64_t key, std::uint64_t k) {
  return Mix64(key + (k + 1) * kGoldenGamma);
}

/// A uniform in the open interval (0, 1) from the top 53 bits of a word: (m + ½)·2⁻⁵³,
/// m ∈ [0, 2⁵³). Never 0 or 1, so inverse CDFs stay finite; exact in double.
constexpr double UnitOpen(std::uint64_t word) {
  constexpr double kTwoToMinus53 = 1.0 / 9007199254740992.0;
  return (static_cast<double>(word >> 11) + 0.5) * kTwoToMinus53;
}

}  // namespace drogue::core::sweep
