#pragma once
// Internal to src/io: publishing a file atomically. A writer writes `path.tmp`, closes it, then
// publish() syncs it, renames it onto `path` and syncs the directory, so `path` is always either
// the previous file or the complete new one, also after a crash or a kill; remove_tmp() drops a
// temporary left by a failed write.

#include <string>

namespace polydem::io {

/// fsync(2) of a closed file; throws polydem::Error naming it.
void sync_file(const std::string &path);
/// Syncs the closed `tmp`, renames it onto `path` and syncs their directory.
void publish(const std::string &tmp, const std::string &path);
/// Removes `tmp` if it is a regular file (errors ignored: used while another error is reported).
void remove_tmp(const std::string &tmp);

} // namespace polydem::io
