#pragma once
// Comm: the communicator every parallel module is handed (DESIGN.md §8.4: never MPI_COMM_WORLD
// inside modules). A default-constructed Comm is serial — rank 0 of 1 — and makes no MPI call,
// so serial code and tests need no MPI_Init. Comm::world() wraps MPI_COMM_WORLD (after an
// Environment exists). Every collective below is called by all ranks of the communicator in the
// same order. Reductions offered here are exact (max, min, integer sums, logical or): they may
// feed the dynamics. Floating-point sums are deliberately absent — gather and sum in gid order.
// mpi.h stays out of this header: the templates forward to byte-level functions in comm.cpp.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

namespace polydem::parallel {

/// MPI_Init_thread / MPI_Finalize for the executable's lifetime (one, in main).
class Environment {
public:
  Environment(int &argc, char **&argv);
  ~Environment();
  Environment(const Environment &) = delete;
  Environment &operator=(const Environment &) = delete;

private:
  bool finalize_ = false; ///< true when this Environment initialised MPI (and so finalizes it)
};

class Comm {
public:
  Comm(); ///< serial: rank 0 of 1, no MPI
  static Comm world();

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool serial() const { return size_ == 1; }
  bool root() const { return rank_ == 0; }
  /// A pointer to the wrapped MPI_Comm for the io module's parallel HDF5 (nullptr when serial).
  const void *native() const;

  void barrier() const;
  /// Ends every process of the communicator (MPI_Abort) — for an error only this rank saw, which
  /// the others would otherwise wait on for ever. Serial: std::exit(code).
  [[noreturn]] void abort(int code) const;
  // Exact reductions, result on every rank.
  double max(double x) const;
  double min(double x) const;
  std::int64_t max(std::int64_t x) const;
  std::int64_t min(std::int64_t x) const;
  std::int64_t sum(std::int64_t x) const;
  bool any(bool x) const;
  /// The lowest rank for which x is true, or -1 when none is.
  int first(bool x) const;

  /// Root's string/vector on every rank.
  void broadcast(std::string &s, int root) const;
  template <class T> void broadcast(std::vector<T> &v, int root) const {
    static_assert(std::is_trivially_copyable_v<T>);
    std::vector<std::byte> b(as_bytes(v).begin(), as_bytes(v).end());
    broadcast_bytes(b, root);
    v.resize(b.size() / sizeof(T));
    if (!b.empty()) std::memcpy(v.data(), b.data(), b.size());
  }
  /// Every rank's items concatenated in rank order, on every rank.
  template <class T> std::vector<T> allgather(std::span<const T> mine) const {
    static_assert(std::is_trivially_copyable_v<T>);
    return from_bytes<T>(allgather_bytes(std::as_bytes(mine)));
  }
  /// Sparse personalised exchange: out[r] goes to rank r (out.size() == size(); empty lists send
  /// nothing but their count); returns in[r], what rank r sent here, for every r. Only counts go
  /// through a collective (MPI_Alltoall of one integer per rank); the data goes point to point.
  template <class T> std::vector<std::vector<T>> exchange(const std::vector<std::vector<T>> &out) const {
    return exchange_with(out, [&](const auto &o) { return exchange_bytes(o); });
  }
  /// exchange() following a plan: in_counts[r] items arrive from rank r (known from an earlier
  /// exchange, e.g. the halo built at the last rebuild). No collective at all: point to point only.
  /// Into `in`, whose lists keep their capacity from call to call: a per-step exchange allocates
  /// nothing once the sizes have settled.
  template <class T>
  void exchange(const std::vector<std::vector<T>> &out, std::span<const int> in_counts,
                std::vector<std::vector<T>> &in) const {
    static_assert(std::is_trivially_copyable_v<T>);
    std::vector<std::span<const std::byte>> o;
    for (const auto &v : out) o.push_back(std::as_bytes(std::span<const T>(v)));
    in.resize(in_counts.size());
    std::vector<std::span<std::byte>> i;
    for (std::size_t r = 0; r < in_counts.size(); ++r) {
      in[r].resize(static_cast<std::size_t>(in_counts[r]));
      i.push_back(std::as_writable_bytes(std::span<T>(in[r])));
    }
    exchange_into(o, i);
  }

private:
  template <class T> static std::span<const std::byte> as_bytes(const std::vector<T> &v) {
    return std::as_bytes(std::span<const T>(v));
  }
  template <class T> static std::vector<T> from_bytes(const std::vector<std::byte> &b) {
    std::vector<T> v(b.size() / sizeof(T));
    if (!b.empty()) std::memcpy(v.data(), b.data(), b.size());
    return v;
  }
  template <class T, class F>
  static std::vector<std::vector<T>> exchange_with(const std::vector<std::vector<T>> &out, F &&send) {
    static_assert(std::is_trivially_copyable_v<T>);
    std::vector<std::span<const std::byte>> o;
    o.reserve(out.size());
    for (const auto &v : out) o.push_back(std::as_bytes(std::span<const T>(v)));
    std::vector<std::vector<std::byte>> in = send(o);
    std::vector<std::vector<T>> r(in.size());
    for (std::size_t k = 0; k < in.size(); ++k) r[k] = from_bytes<T>(in[k]);
    return r;
  }
  void broadcast_bytes(std::vector<std::byte> &b, int root) const;
  std::vector<std::byte> allgather_bytes(std::span<const std::byte> mine) const;
  std::vector<std::vector<std::byte>> exchange_bytes(const std::vector<std::span<const std::byte>> &out) const;
  /// out[r] to rank r, in[r] (sized by the caller) from rank r, one list per rank each; point to
  /// point only.
  void exchange_into(const std::vector<std::span<const std::byte>> &out,
                     const std::vector<std::span<std::byte>> &in) const;

  struct Handle;
  std::shared_ptr<const Handle> handle_; ///< null when serial
  int rank_ = 0, size_ = 1;
};

} // namespace polydem::parallel
