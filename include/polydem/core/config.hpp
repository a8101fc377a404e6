#pragma once
// Host/device portability: kernels marked POLYDEM_HD compile for the host and, with
// POLYDEM_WITH_CUDA, for the device. Real is the one floating-point type (SI units inside).

#if defined(__CUDACC__)
#define POLYDEM_HD __host__ __device__
#else
#define POLYDEM_HD
#endif

#include <cstdint>

namespace polydem {
using Real = double;
using Gid = std::int64_t;
} // namespace polydem
