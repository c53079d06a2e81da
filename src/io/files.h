// Files that a scene or a command line names. Inputs: a regular file only, read in full by its
// size — a device (/dev/zero, /dev/urandom), a FIFO or a socket has no size and would be read
// until memory runs out or would block forever, so it is refused at once, as is a directory.
// Outputs: checked before a long run that they can be created, so that a render does not
// fail at its end.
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

// Throws FileError unless a file can be created at `path` (its folder exists and takes a new
// file): creates and removes a temporary file beside it. An existing file is not touched.
void check_can_create(const std::string& path);

}  // namespace ruleta::io
