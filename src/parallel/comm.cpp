// Comm and Environment over the MPI C API. Every MPI return code is checked (DESIGN.md §6):
// Environment sets MPI_ERRORS_RETURN on MPI_COMM_WORLD, so a failing call returns a code and
// POLYDEM_MPI turns it into a polydem::Error naming the call and MPI's error string.
// A Comm without a handle is serial: each collective is the identity and makes no MPI call.

#include "polydem/parallel/comm.hpp"

#include <mpi.h>

#include <climits>
#include <cstdlib>
#include <cstring>
#include <string>

#include "polydem/core/error.hpp"

namespace polydem::parallel {

namespace {

/// Tag of exchange()'s point-to-point messages. Successive exchanges on one communicator cannot
/// cross: each completes all its receives before returning, and MPI does not reorder messages
/// between one pair of ranks with one tag.
constexpr int kExchangeTag = 0x7064; // "pd"

std::string mpi_error_string(int code) {
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  if (MPI_Error_string(code, text, &length) != MPI_SUCCESS) return "MPI error code " + std::to_string(code);
  return std::string(text, static_cast<std::size_t>(length));
}

void check_mpi(int code, const char *call, const char *file, int line) {
  if (code != MPI_SUCCESS)
    fail_verify(file, line, std::string("MPI call failed: ") + call + ": " + mpi_error_string(code));
}

} // namespace

#define POLYDEM_MPI(call) check_mpi((call), #call, __FILE__, __LINE__)

// ---- Environment --------------------------------------------------------------------------------

Environment::Environment(int &argc, char **&argv) {
  int initialized = 0, finalized = 0;
  POLYDEM_MPI(MPI_Initialized(&initialized));
  POLYDEM_MPI(MPI_Finalized(&finalized));
  POLYDEM_VERIFY(!finalized, "parallel::Environment: MPI was already finalized and cannot be initialised again");
  if (!initialized) {
    int provided = MPI_THREAD_SINGLE;
    POLYDEM_MPI(MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided));
    finalize_ = true;
    POLYDEM_VERIFY(provided >= MPI_THREAD_FUNNELED, "parallel::Environment: the MPI library does not provide "
                                                    "MPI_THREAD_FUNNELED (provided level " +
                                                        std::to_string(provided) + ")");
  }
  POLYDEM_MPI(MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN));
}

Environment::~Environment() {
  if (!finalize_) return;
  int finalized = 0;
  if (MPI_Finalized(&finalized) == MPI_SUCCESS && !finalized) MPI_Finalize(); // a destructor cannot throw
}

// ---- Comm ---------------------------------------------------------------------------------------

struct Comm::Handle {
  MPI_Comm comm; ///< not owned: MPI_COMM_WORLD is never freed
};

Comm::Comm() = default;

Comm Comm::world() {
  int initialized = 0, finalized = 0;
  POLYDEM_MPI(MPI_Initialized(&initialized));
  POLYDEM_MPI(MPI_Finalized(&finalized));
  POLYDEM_VERIFY(initialized && !finalized, "Comm::world() needs MPI to be running: create a parallel::Environment "
                                            "in main first (a default Comm is serial and needs none)");
  Comm c;
  c.handle_ = std::make_shared<const Handle>(Handle{MPI_COMM_WORLD});
  POLYDEM_MPI(MPI_Comm_rank(MPI_COMM_WORLD, &c.rank_));
  POLYDEM_MPI(MPI_Comm_size(MPI_COMM_WORLD, &c.size_));
  return c;
}

void Comm::barrier() const {
  if (handle_) POLYDEM_MPI(MPI_Barrier(handle_->comm));
}

void Comm::abort(int code) const {
  if (handle_) MPI_Abort(handle_->comm, code);
  std::exit(code);
}

namespace {

template <class T> T reduce(MPI_Comm comm, T x, MPI_Datatype type, MPI_Op op) {
  T r{};
  POLYDEM_MPI(MPI_Allreduce(&x, &r, 1, type, op, comm));
  return r;
}

} // namespace

double Comm::max(double x) const { return handle_ ? reduce(handle_->comm, x, MPI_DOUBLE, MPI_MAX) : x; }
double Comm::min(double x) const { return handle_ ? reduce(handle_->comm, x, MPI_DOUBLE, MPI_MIN) : x; }
std::int64_t Comm::max(std::int64_t x) const { return handle_ ? reduce(handle_->comm, x, MPI_INT64_T, MPI_MAX) : x; }
std::int64_t Comm::min(std::int64_t x) const { return handle_ ? reduce(handle_->comm, x, MPI_INT64_T, MPI_MIN) : x; }
std::int64_t Comm::sum(std::int64_t x) const { return handle_ ? reduce(handle_->comm, x, MPI_INT64_T, MPI_SUM) : x; }

bool Comm::any(bool x) const {
  if (!handle_) return x;
  return reduce(handle_->comm, x ? 1 : 0, MPI_INT, MPI_LOR) != 0;
}

int Comm::first(bool x) const {
  if (!handle_) return x ? 0 : -1;
  const int r = reduce(handle_->comm, x ? rank_ : INT_MAX, MPI_INT, MPI_MIN);
  return r == INT_MAX ? -1 : r;
}

// ---- broadcast ----------------------------------------------------------------------------------

namespace {

/// Root's byte count everywhere, then root's bytes: buffer is resized to root's size on every rank.
template <class Buffer> void broadcast_buffer(MPI_Comm comm, Buffer &buffer, int root) {
  std::int64_t n = static_cast<std::int64_t>(buffer.size());
  POLYDEM_MPI(MPI_Bcast(&n, 1, MPI_INT64_T, root, comm));
  // Every rank sees the same n, so every rank throws together: a collective error.
  POLYDEM_VERIFY(n <= INT_MAX, "Comm::broadcast: " + std::to_string(n) + " bytes exceed one MPI message (INT_MAX)");
  buffer.resize(static_cast<std::size_t>(n));
  if (n > 0) POLYDEM_MPI(MPI_Bcast(buffer.data(), static_cast<int>(n), MPI_BYTE, root, comm));
}

} // namespace

void Comm::broadcast(std::string &s, int root) const {
  POLYDEM_VERIFY(root >= 0 && root < size_, "Comm::broadcast: root " + std::to_string(root) +
                                                " is not a rank of this communicator (size " + std::to_string(size_) +
                                                ")");
  if (handle_) broadcast_buffer(handle_->comm, s, root);
}

void Comm::broadcast_bytes(std::vector<std::byte> &b, int root) const {
  POLYDEM_VERIFY(root >= 0 && root < size_, "Comm::broadcast: root " + std::to_string(root) +
                                                " is not a rank of this communicator (size " + std::to_string(size_) +
                                                ")");
  if (handle_) broadcast_buffer(handle_->comm, b, root);
}

// ---- allgather ----------------------------------------------------------------------------------

std::vector<std::byte> Comm::allgather_bytes(std::span<const std::byte> mine) const {
  if (!handle_) return {mine.begin(), mine.end()};
  const auto p = static_cast<std::size_t>(size_);
  const std::int64_t n = static_cast<std::int64_t>(mine.size());
  std::vector<std::int64_t> sizes(p);
  POLYDEM_MPI(MPI_Allgather(&n, 1, MPI_INT64_T, sizes.data(), 1, MPI_INT64_T, handle_->comm));
  // Allgatherv counts and displacements are ints. All ranks see the same sizes: a collective error.
  std::vector<int> counts(p), displs(p);
  std::int64_t total = 0;
  for (std::size_t r = 0; r < p; ++r) {
    POLYDEM_VERIFY(total + sizes[r] <= INT_MAX, "Comm::allgather: " + std::to_string(total + sizes[r]) +
                                                    " bytes in all exceed one MPI message (INT_MAX)");
    counts[r] = static_cast<int>(sizes[r]);
    displs[r] = static_cast<int>(total);
    total += sizes[r];
  }
  std::vector<std::byte> all(static_cast<std::size_t>(total));
  POLYDEM_MPI(MPI_Allgatherv(mine.data(), static_cast<int>(n), MPI_BYTE, all.data(), counts.data(), displs.data(),
                             MPI_BYTE, handle_->comm));
  return all;
}

// ---- exchange -----------------------------------------------------------------------------------

namespace {

int message_size(std::int64_t n, const char *what, int peer) {
  POLYDEM_VERIFY(n <= INT_MAX, std::string("Comm::exchange: ") + what + " " + std::to_string(n) + " bytes with rank " +
                                   std::to_string(peer) + " exceeds one MPI message (INT_MAX)");
  return static_cast<int>(n);
}

void wait_all(std::vector<MPI_Request> &requests) {
  std::vector<MPI_Status> statuses(requests.size());
  const int code = MPI_Waitall(static_cast<int>(requests.size()), requests.data(), statuses.data());
  if (code == MPI_ERR_IN_STATUS) // report the first failed request's own error
    for (const MPI_Status &s : statuses)
      if (s.MPI_ERROR != MPI_ERR_PENDING)
        check_mpi(s.MPI_ERROR, "MPI_Waitall (a request of Comm::exchange)", __FILE__, __LINE__);
  check_mpi(code, "MPI_Waitall (Comm::exchange)", __FILE__, __LINE__);
}

} // namespace

std::vector<std::vector<std::byte>> Comm::exchange_bytes(const std::vector<std::span<const std::byte>> &out) const {
  POLYDEM_VERIFY(out.size() == static_cast<std::size_t>(size_),
                 "Comm::exchange: out has " + std::to_string(out.size()) + " lists but the communicator has size " +
                     std::to_string(size_) + " (one list per destination rank, empty ones included)");
  const auto p = static_cast<std::size_t>(size_);
  const auto me = static_cast<std::size_t>(rank_);
  std::vector<std::int64_t> send_counts(p), recv_counts(p);
  for (std::size_t r = 0; r < p; ++r) send_counts[r] = r == me ? 0 : static_cast<std::int64_t>(out[r].size());
  if (handle_)
    POLYDEM_MPI(MPI_Alltoall(send_counts.data(), 1, MPI_INT64_T, recv_counts.data(), 1, MPI_INT64_T, handle_->comm));
  recv_counts[me] = static_cast<std::int64_t>(out[me].size());
  std::vector<std::vector<std::byte>> in(p);
  std::vector<std::span<std::byte>> spans;
  for (std::size_t r = 0; r < p; ++r) {
    in[r].resize(static_cast<std::size_t>(message_size(recv_counts[r], "receiving", static_cast<int>(r))));
    spans.emplace_back(in[r]);
  }
  exchange_into(out, spans);
  return in;
}

void Comm::exchange_into(const std::vector<std::span<const std::byte>> &out,
                         const std::vector<std::span<std::byte>> &in) const {
  const auto p = static_cast<std::size_t>(size_);
  const auto me = static_cast<std::size_t>(rank_);
  POLYDEM_VERIFY(out.size() == p && in.size() == p,
                 "Comm::exchange: out has " + std::to_string(out.size()) + " lists and the plan " +
                     std::to_string(in.size()) + " counts, but the communicator has size " + std::to_string(size_));
  POLYDEM_VERIFY(in[me].size() == out[me].size(), "Comm::exchange: the plan expects " + std::to_string(in[me].size()) +
                                                      " bytes from this rank, it sends " +
                                                      std::to_string(out[me].size()));
  if (!out[me].empty()) std::memcpy(in[me].data(), out[me].data(), out[me].size()); // to self: a plain copy
  if (!handle_) return;
  std::vector<MPI_Request> requests;
  for (std::size_t r = 0; r < p; ++r) {
    if (r == me || in[r].empty()) continue;
    const int n = message_size(static_cast<std::int64_t>(in[r].size()), "receiving", static_cast<int>(r));
    POLYDEM_MPI(MPI_Irecv(in[r].data(), n, MPI_BYTE, static_cast<int>(r), kExchangeTag, handle_->comm,
                          &requests.emplace_back()));
  }
  for (std::size_t r = 0; r < p; ++r) {
    if (r == me || out[r].empty()) continue;
    const int n = message_size(static_cast<std::int64_t>(out[r].size()), "sending", static_cast<int>(r));
    POLYDEM_MPI(MPI_Isend(out[r].data(), n, MPI_BYTE, static_cast<int>(r), kExchangeTag, handle_->comm,
                          &requests.emplace_back()));
  }
  wait_all(requests);
}

} // namespace polydem::parallel

namespace polydem::parallel {

const void *Comm::native() const { return handle_ ? &handle_->comm : nullptr; }

} // namespace polydem::parallel
