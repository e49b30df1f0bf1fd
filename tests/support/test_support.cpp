#include "tests/support/test_support.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace headscan::test {

std::filesystem::path dataDir() {
  if (const char* env = std::getenv("HEADSCAN_DATA_DIR")) return env;
  return HEADSCAN_TEST_DATA_DIR;
}

std::filesystem::path scratchDir(const std::string& name) {
  const auto dir = std::filesystem::path(HEADSCAN_TEST_BUILD_DIR) / "test-scratch" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::filesystem::path cliPath() {
  return HEADSCAN_TEST_CLI;
}

CommandResult runCli(const std::string& args) {
  static int counter = 0;
  const auto dir = std::filesystem::path(HEADSCAN_TEST_BUILD_DIR) / "test-scratch";
  std::filesystem::create_directories(dir);
  const std::string tag = std::to_string(::getpid()) + "-" + std::to_string(counter++);
  const auto outFile = dir / ("cli-" + tag + ".out");
  const auto errFile = dir / ("cli-" + tag + ".err");
  const std::string command = "'" + cliPath().string() + "' " + args + " >'" + outFile.string() +
                              "' 2>'" + errFile.string() + "' </dev/null";
  const int status = std::system(command.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  auto slurp = [](const std::filesystem::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  r.out = slurp(outFile);
  r.err = slurp(errFile);
  std::filesystem::remove(outFile);
  std::filesystem::remove(errFile);
  return r;
}

std::string quoted(const std::filesystem::path& p) {
  return "'" + p.string() + "'";
}

CommandResult runShell(const std::string& line) {
  CommandResult r;
  int status = -1;
  if (FILE* pipe = ::popen((line + " 2>&1").c_str(), "r")) {
    char buffer[4096];
    while (const std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe))
      r.out.append(buffer, n);
    status = ::pclose(pipe);
  }
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace headscan::test
