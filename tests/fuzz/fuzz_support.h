// Shared pieces of the libFuzzer targets (tests/fuzz/README.md): the input as text lines, quiet
// output streams, and the rule every target enforces — bad input ends in the error a user sees
// (a located ParseError, an ImageError, a UsageError), anything else is a defect and aborts.
#pragma once

#include <fcntl.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <streambuf>
#include <string>
#include <string_view>
#include <typeinfo>
#include <vector>

namespace ruleta::fuzz {

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// The input split at '\n' (a final empty piece is dropped).
inline std::vector<std::string> lines(std::string_view text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) {
      out.emplace_back(text.substr(start));
      break;
    }
    out.emplace_back(text.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

// std::cout, std::cerr and file descriptor 1 go nowhere; libFuzzer reports on stderr (fd 2).
inline void silence_output() {
  struct NullBuffer : std::streambuf {
    int overflow(int c) override { return c; }
  };
  static NullBuffer null;
  std::cout.rdbuf(&null);
  std::cerr.rdbuf(&null);
  const int fd = ::open("/dev/null", O_WRONLY);
  if (fd >= 0) {
    ::dup2(fd, 1);
    ::close(fd);
  }
}

// A defect: an exception that bad input must never produce.
[[noreturn]] inline void defect(const std::exception& e) {
  std::fprintf(stderr, "defect: %s escaped: %s\n", typeid(e).name(), e.what());
  std::abort();
}

}  // namespace ruleta::fuzz
