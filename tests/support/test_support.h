#pragma once
// Shared helpers for tests: where the real data is, a scratch directory per
// test, and running the `headscan` executable.

#include <filesystem>
#include <string>

namespace headscan::test {

/// ../shared/data (HEADSCAN_DATA_DIR at configure time, or the environment
/// variable of the same name at run time).
std::filesystem::path dataDir();
/// A fresh, empty directory under the build tree for the calling test.
std::filesystem::path scratchDir(const std::string& name);
/// Path of the built `headscan` executable.
std::filesystem::path cliPath();

struct CommandResult {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};
/// Runs `headscan <args>` (args are passed to /bin/sh, quote them) and captures both streams.
CommandResult runCli(const std::string& args);

/// `p` in single quotes, for the command lines runCli and runShell take.
std::string quoted(const std::filesystem::path& p);
/// Runs a /bin/sh command line; `out` holds its stdout and stderr together.
CommandResult runShell(const std::string& line);

}  // namespace headscan::test
