#pragma once
// The tests' random helpers are the benchmarks' (polydem/bench/random.hpp), one implementation.

#include "polydem/bench/random.hpp"

namespace polydem::test {
using bench::random_in_ball;
using bench::random_rotation;
using bench::random_unit;
using bench::Rng;
using bench::uniform;
} // namespace polydem::test
