// Runs a FlexTeach executable as a user would, for the tests of tests/app/ and tests/ui/.
//
// ctest runs every discovered test as its own process and several at once, so nothing here uses a
// fixed file name: stderr goes to a fresh mkstemp file per call, and TempDir is a fresh mkdtemp
// directory per test (a fixed name let two tests read each other's stderr — a flaky CI failure).
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include "support/temp_dir.hpp"

namespace flexteach::test {

struct CliResult {
  int status = -1;  // exit code, or -1 when the program did not exit normally
  std::string out;  // everything written to stdout
  std::string err;  // everything written to stderr
};

// `program args` through the shell (args are shell words, quote as a user would).
inline CliResult runProgram(const std::string& program, const std::string& args) {
  std::string err_file =
      (std::filesystem::temp_directory_path() / "flexteach_stderr_XXXXXX").string();
  const int fd = ::mkstemp(err_file.data());
  if (fd < 0) throw std::runtime_error("mkstemp failed");
  ::close(fd);
  const std::string cmd = program + " " + args + " 2>'" + err_file + "'";
  CliResult r;
  if (FILE* p = ::popen(cmd.c_str(), "r")) {
    std::array<char, 4096> buf{};
    std::size_t n = 0;
    while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
    const int st = ::pclose(p);
    r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  }
  r.err = slurp(err_file);
  std::filesystem::remove(err_file);
  return r;
}

#ifdef FLEXTEACH_CLI
inline CliResult runCli(const std::string& args) { return runProgram(FLEXTEACH_CLI, args); }
#endif

inline std::string example(const std::string& name) {
  return std::string(FLEXTEACH_SOURCE_DIR) + "/resources/examples/" + name;
}

// The paper's belt project, the example most CLI tests run.
inline const std::string kPaperBelt = example("paper-belt.json");

}  // namespace flexteach::test
