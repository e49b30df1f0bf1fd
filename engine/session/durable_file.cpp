// Durable file operations (POSIX): what makes a session survive its writer
// being killed, and an acknowledged write survive a power cut.

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>

#include "engine/core/error.h"
#include "engine/session/session_internal.h"

namespace headscan {

namespace session_detail {

void fsyncDirectory(const std::filesystem::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0)
    throw InputError(dir, std::string("cannot open directory to sync: ") + std::strerror(errno));
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  // Some file systems (and tmpfs) refuse fsync on directories: not an error there.
  if (rc != 0 && err != EINVAL && err != ENOTSUP)
    throw InputError(dir, std::string("cannot sync directory: ") + std::strerror(err));
}

}  // namespace session_detail

void writeFileAtomically(const std::filesystem::path& file, const std::string& text) {
  static std::atomic<unsigned> counter{0};
  std::filesystem::path dir = file.parent_path();
  if (dir.empty()) dir = ".";
  // Unique per process and call, in the same folder so that rename is atomic.
  // Built by appending: GCC 12 warns falsely (-Wrestrict) on "." + string.
  std::string tmpName(1, '.');
  tmpName += file.filename().string();
  tmpName += ".tmp-";
  tmpName += std::to_string(::getpid());
  tmpName += '-';
  tmpName += std::to_string(counter.fetch_add(1));
  const std::filesystem::path tmp = dir / tmpName;
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0)
    throw InputError(file, std::string("cannot create temporary file: ") + std::strerror(errno));
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      ::unlink(tmp.c_str());
      throw InputError(file, std::string("cannot write: ") + std::strerror(err));
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    ::unlink(tmp.c_str());
    throw InputError(file, std::string("cannot sync: ") + std::strerror(err));
  }
  ::close(fd);
  if (::rename(tmp.c_str(), file.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw InputError(file, std::string("cannot rename into place: ") + std::strerror(err));
  }
  session_detail::fsyncDirectory(dir);
}

}  // namespace headscan
