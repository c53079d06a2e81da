// Runs a command line through /bin/sh and captures its exit code, stdout and stderr: the CLI
// tests drive the real `ruleta` executable (RULETA_EXE) exactly as a user does.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace ruleta::test {

struct CommandResult {
  int exit_code = -1;
  std::string out, err;
};

inline std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

inline CommandResult run_command(const std::string& command) {
  char out_path[] = "/tmp/ruleta-test-out-XXXXXX";
  char err_path[] = "/tmp/ruleta-test-err-XXXXXX";
  const int fo = mkstemp(out_path), fe = mkstemp(err_path);
  close(fo);
  close(fe);
  const std::string full = command + " >" + out_path + " 2>" + err_path + " </dev/null";
  const int status = std::system(full.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = read_file(out_path);
  r.err = read_file(err_path);
  std::remove(out_path);
  std::remove(err_path);
  return r;
}

// Runs `ruleta <args>`.
inline CommandResult ruleta(const std::string& args) {
  return run_command(std::string(RULETA_EXE) + " " + args);
}

// The number after "key": in a one-line JSON object (enough for the flat objects we print).
inline double json_number(const std::string& json, const std::string& key) {
  const auto at = json.find("\"" + key + "\":");
  if (at == std::string::npos) return std::nan("");
  return std::strtod(json.c_str() + at + key.size() + 3, nullptr);
}
inline bool json_has(const std::string& json, const std::string& key) {
  return json.find("\"" + key + "\":") != std::string::npos;
}

inline int count_lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

}  // namespace ruleta::test
