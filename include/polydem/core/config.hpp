#pragma once
// Host/device portability: kernels marked POLYDEM_HD compile for the host and, with
// POLYDEM_WITH_CUDA, for the device. Real is the one floating-point type (SI units inside).

#if defined(__CUDACC__)
#define POLYDEM_HD __host__ __device__
#else
#define POLYDEM_HD
#endif

// Tiny hot kernels that must be inlined: in the large link-time-optimised units GCC keeps some
// (the quaternion rotation) out of line, a call per use on the narrow phase's hot path.
#if defined(__CUDACC__)
#define POLYDEM_INLINE __forceinline__
#else
#define POLYDEM_INLINE [[gnu::always_inline]] inline
#endif

#include <cstdint>

namespace polydem {
using Real = double;
using Gid = std::int64_t;
} // namespace polydem
