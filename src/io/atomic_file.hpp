#pragma once
// Internal to src/io: publishing a file atomically. A writer writes `path.tmp`, closes it, then
// publish() syncs it, renames it onto `path` and syncs the directory, so `path` is always either
// the previous file or the complete new one, also after a crash or a kill; remove_tmp() drops a
// temporary left by a failed write.

#include <functional>
#include <string>

#include "agreement.hpp"
#include "h5_handle.hpp"

namespace polydem::io {

/// fsync(2) of a closed file; throws polydem::Error naming it.
void sync_file(const std::string &path);
/// Syncs the closed `tmp`, renames it onto `path` and syncs their directory.
void publish(const std::string &tmp, const std::string &path);
/// Removes `tmp` if it is a regular file (errors ignored: used while another error is reported).
void remove_tmp(const std::string &tmp);

/// The end of a two-phase collective write (packing.h5, checkpoints): the collective close of
/// `file` (the temporary `tmp`), then rank 0 alone reopens it, `metadata` adds what parallel
/// HDF5 cannot write collectively (variable-length strings), and publishes it onto `path`. On a
/// failure in any step so far every rank throws "<label> '<path>': cannot write it: <the first
/// failing rank's message>" and the temporary is removed.
void finish_collective(Agreement &ok, const parallel::Comm &comm, h5::Handle &file, const std::string &tmp,
                       const std::string &path, const char *label,
                       const std::function<void(const h5::Handle &)> &metadata);

} // namespace polydem::io
