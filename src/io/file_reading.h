// Reading a file that a scene or a command line names: a regular file only, read in full by its
// size. A device (/dev/zero, /dev/urandom), a FIFO or a socket has no size and would be read
// until memory runs out or would block forever, so it is refused at once, as is a directory.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace ruleta::io {

// what() is the reason alone ("is a directory", "not a regular file (a character device)",
// "cannot open: No such file or directory"); callers name the file or the directive.
class FileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws FileError unless `path` names (through symbolic links) a regular file that can be
// opened for reading. For libraries that open files by name themselves.
void require_regular_file(const std::string& path);

// The whole file. Opened without blocking (a FIFO does not wait for a writer), checked to be a
// regular file on the open descriptor, then read up to the size it had when opened; a file that
// shrinks meanwhile is a FileError.
std::string read_regular_file(const std::string& path);

}  // namespace ruleta::io
