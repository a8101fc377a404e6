#include "atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include <fmt/format.h>

#include "polydem/core/error.hpp"

namespace polydem::io {

namespace {

void sync_path(const std::string &path, int flags) {
  const int fd = ::open(path.c_str(), flags | O_CLOEXEC);
  POLYDEM_VERIFY(fd >= 0, fmt::format("cannot open '{}' to sync it: {}", path, std::strerror(errno)));
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  POLYDEM_VERIFY(rc == 0, fmt::format("cannot sync '{}': {}", path, std::strerror(err)));
}

} // namespace

void sync_file(const std::string &path) { sync_path(path, O_RDONLY); }

void publish(const std::string &tmp, const std::string &path) {
  sync_file(tmp);
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  POLYDEM_VERIFY(!ec, fmt::format("cannot rename '{}' to '{}': {}", tmp, path, ec.message()));
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  sync_path(dir.empty() ? std::string(".") : dir.string(), O_RDONLY | O_DIRECTORY);
}

void remove_tmp(const std::string &tmp) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(tmp, ec)) std::filesystem::remove(tmp, ec); // never leave a half file
}

void finish_collective(Agreement &ok, const parallel::Comm &comm, h5::Handle &file, const std::string &tmp,
                       const std::string &path, const char *label,
                       const std::function<void(const h5::Handle &)> &metadata) {
  ok.step([&] { file.close({tmp, ""}); }); // collective H5Fclose
  ok.step([&] {
    if (!comm.root()) return;
    h5::Handle f = h5::open_file(tmp);
    metadata(f);
    h5::flush(f, tmp);
    f.close({tmp, ""});
    publish(tmp, path);
  });
  if (!ok.failed()) return;
  file = h5::Handle(); // collective close, errors ignored, before the .tmp goes
  if (comm.root()) remove_tmp(tmp);
  ok.raise(fmt::format("{} '{}': cannot write it: ", label, path));
}

} // namespace polydem::io
