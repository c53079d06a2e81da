#include "io/files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

namespace ruleta::io {

namespace {

const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "is a directory";
  if (S_ISCHR(mode)) return "not a regular file (a character device)";
  if (S_ISBLK(mode)) return "not a regular file (a block device)";
  if (S_ISFIFO(mode)) return "not a regular file (a FIFO)";
  if (S_ISSOCK(mode)) return "not a regular file (a socket)";
  return "not a regular file";
}

// An open descriptor that closes itself.
struct Descriptor {
  int fd = -1;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

void require_regular_file(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    throw FileError(std::string("cannot open: ") + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) throw FileError(kind_of(st.st_mode));
  if (::access(path.c_str(), R_OK) != 0)
    throw FileError(std::string("cannot open: ") + std::strerror(errno));
}

std::string read_regular_file(const std::string& path) {
  Descriptor file;
  file.fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
  if (file.fd < 0) {
    const int err = errno;
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
      throw FileError(kind_of(st.st_mode));
    throw FileError(std::string("cannot open: ") + std::strerror(err));
  }
  struct stat st {};
  if (::fstat(file.fd, &st) != 0)
    throw FileError(std::string("cannot read: ") + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) throw FileError(kind_of(st.st_mode));
  std::string bytes(static_cast<std::size_t>(st.st_size), '\0');
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::read(file.fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw FileError(std::string("cannot read: ") + std::strerror(errno));
    }
    if (n == 0) throw FileError("cannot read: the file shrank while it was read");
    done += static_cast<std::size_t>(n);
  }
  return bytes;
}

void check_can_create(const std::string& path) {
  const std::filesystem::path target(path);
  const std::filesystem::path folder =
      target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
  std::error_code ec;
  if (std::filesystem::is_directory(target, ec)) throw FileError("is a directory");
  if (!std::filesystem::is_directory(folder, ec))
    throw FileError("cannot create: folder '" + folder.string() + "' does not exist");
  const std::string probe =
      (folder / ("." + target.filename().string() + ".ruleta-probe-" + std::to_string(::getpid())))
          .string();
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0)
    throw FileError("cannot create a file in '" + folder.string() + "': " + std::strerror(errno));
  ::close(fd);
  std::remove(probe.c_str());
}

}  // namespace ruleta::io
