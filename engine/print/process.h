#pragma once
// Running an external program (the slicer) without a shell: arguments are
// passed as they are, so file names with spaces or quotes are safe.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace headscan::print_detail {

struct ProcessResult {
  int exit_code = -1;  // -1 when killed or not started
  bool timed_out = false;
  bool not_found = false;  // the executable could not be started
  std::string output;      // stdout and stderr together (the last 64 KiB)
};

/// Runs argv[0] (looked up in PATH) with the arguments; stdout and stderr go
/// to `log` (and are returned). Kills it after `timeout_s` seconds.
/// `cancelled` is polled every 50 ms; a true answer kills the child too.
ProcessResult runProcess(const std::vector<std::string>& argv, const std::filesystem::path& log,
                         double timeout_s, const std::function<bool()>& cancelled = {});

/// Finds an executable in PATH (or checks a path); empty when absent.
std::filesystem::path findExecutable(const std::string& name);

}  // namespace headscan::print_detail
