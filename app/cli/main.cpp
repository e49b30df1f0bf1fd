// headscan: the command line. Every stage of the pipeline is a verb.
//
// Built twice (app/CMakeLists.txt): as headscan-full with every verb, and as
// the `headscan` front with the verbs that need no heavy library (PCL, VTK,
// OpenNI: a hundred shared libraries, tenths of a second to load). The front
// runs its own verbs and hands any other command line to headscan-full
// beside it with execv, so the user sees one program.

#include <iostream>
#include <map>

#ifdef HEADSCAN_CLI_FULL
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#endif

#include "app/cli/verb.h"
#include "engine/core/error.h"

namespace headscan::cli {

namespace {
std::map<std::string, std::unique_ptr<Verb>>& verbTable() {
  static std::map<std::string, std::unique_ptr<Verb>> table;
  return table;
}
}  // namespace

bool registerVerb(std::unique_ptr<Verb> verb) {
  const std::string name = verb->name();
  verbTable().emplace(name, std::move(verb));
  return true;
}

#ifdef HEADSCAN_CLI_FULL
namespace {

// The verb a command line names: its first argument that is not an option
// (the top level has no option that takes a value).
std::string namedVerb(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (argv[i][0] != '-') return argv[i];
  return {};
}

bool asksVersionOnly(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--version") == 0) return true;
  return false;
}

// Replaces this process by headscan-full with the same arguments.
[[noreturn]] void handOver(char** argv) {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::filesystem::path full =
      ec ? std::filesystem::path(HEADSCAN_CLI_FULL) : exe.parent_path() / HEADSCAN_CLI_FULL;
  execv(full.c_str(), argv);
  std::cerr << "headscan: cannot run " << full.string() << " (the verbs not built into this "
            << "front live there): " << std::strerror(errno) << std::endl;
  std::_Exit(127);
}

}  // namespace
#endif

}  // namespace headscan::cli

int main(int argc, char** argv) {
  using namespace headscan;
#ifdef HEADSCAN_CLI_FULL
  // Help, no verb and unknown verbs go to the full program too: it knows them all.
  if (const std::string verb = cli::namedVerb(argc, argv);
      verb.empty() ? !cli::asksVersionOnly(argc, argv) : !cli::verbTable().count(verb))
    cli::handOver(argv);
#endif
  CLI::App app{"headscan: scan a seated person or a head on a table, fuse, crop, compare, print"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "headscan 0.1.0");
  bool json = false;
  bool quiet = false;
  cli::Verb* chosen = nullptr;
  for (auto& [name, verb] : cli::verbTable()) {
    CLI::App* command = app.add_subcommand(name, verb->summary());
    command->add_flag("--json", json, "Print the result as JSON on stdout");
    command->add_flag("-q,--quiet", quiet, "No progress or messages on stderr");
    verb->configure(*command);
    cli::Verb* raw = verb.get();
    command->callback([&chosen, raw] { chosen = raw; });
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  if (!chosen) return 2;
  cli::Console console(json, quiet);
  try {
    return chosen->run(console);
  } catch (const Cancelled&) {
    console.finishProgress();
    std::cerr << "headscan " << chosen->name() << ": cancelled" << std::endl;
    return 130;
  } catch (const InputError& e) {
    console.finishProgress();
    std::cerr << "headscan " << chosen->name() << ": error: " << e.what() << std::endl;
    return 1;
  } catch (const std::exception& e) {
    console.finishProgress();
    std::cerr << "headscan " << chosen->name() << ": error: " << e.what() << std::endl;
    return 1;
  }
}
