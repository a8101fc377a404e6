#pragma once
// Random numbers keyed by (seed, gid, purpose) with Random123 Philox: no RNG state, so a
// particle's draws do not depend on how many others there are or in which order they are made
// (DESIGN.md §4).

#include <array>
#include <cstdint>

#include <Random123/philox.h>

#include "polydem/core/config.hpp"

namespace polydem {

/// What a draw is for: each purpose is its own stream.
enum class Purpose : std::uint64_t { Orientation = 1, Velocity = 2, Size = 3 };

/// Four uniforms in [0, 1).
inline std::array<Real, 4> keyed_uniforms(std::uint64_t seed, Gid gid, Purpose purpose) {
  r123::Philox4x64 rng;
  const r123::Philox4x64::ctr_type ctr = {{static_cast<std::uint64_t>(gid), static_cast<std::uint64_t>(purpose), 0, 0}};
  const r123::Philox4x64::key_type key = {{seed, 0x706f6c7964656dULL}}; // "polydem"
  const auto r = rng(ctr, key);
  std::array<Real, 4> u;
  for (int k = 0; k < 4; ++k) u[k] = static_cast<Real>(r[k] >> 11) * 0x1.0p-53;
  return u;
}

} // namespace polydem
