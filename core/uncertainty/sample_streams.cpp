// SPDX-License-Identifier: GPL-3.0-or-later
#include "uncertainty/sample_streams.h"

namespace pdm {
namespace {

// The SplitMix64 finaliser: a bijection that mixes every input bit into every output bit.
std::uint64_t mix(std::uint64_t x) {
  return SeededRandom(x).next();
}

// Separates these streams from every other use of the plain seed (the PF's own choices, the generator).
constexpr std::uint64_t kDomain = 0x5044'4D2D'554E'4345ull;  // "PDM-UNCE"

std::uint64_t key(std::uint64_t seed, SampleStream stream, std::uint64_t index, std::uint64_t source) {
  return mix(mix(mix(mix(seed ^ kDomain) ^ static_cast<std::uint64_t>(stream)) ^ index) ^ source);
}

}  // namespace

SeededRandom sampleRandom(std::uint64_t seed, SampleStream stream, std::uint64_t index,
                          std::uint64_t source) {
  return SeededRandom(key(seed, stream, index, source));
}

SeededRandom cellRandom(std::uint64_t seed, SampleStream stream, std::uint64_t index, std::uint64_t source,
                        std::uint64_t cell) {
  return cellRandom(pathKey(seed, stream, index, source), cell);
}

std::uint64_t pathKey(std::uint64_t seed, SampleStream stream, std::uint64_t index, std::uint64_t source) {
  return key(seed, stream, index, source);
}

SeededRandom cellRandom(std::uint64_t path_key, std::uint64_t cell) {
  return SeededRandom(mix(path_key ^ cell));
}

}  // namespace pdm
