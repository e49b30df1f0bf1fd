// headscan: the command line. Every stage of the pipeline is a verb.

#include <iostream>
#include <map>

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

}  // namespace headscan::cli

int main(int argc, char** argv) {
  using namespace headscan;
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
