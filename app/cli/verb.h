#pragma once
// A verb of the `headscan` command line. Each verb lives in its own file,
// registers itself with HEADSCAN_REGISTER_VERB, declares its options on the
// CLI11 sub-command in `configure` and does its work in `run`. Verbs call the
// engine the same way the studio does; they hold no algorithm.

#include <CLI/CLI.hpp>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "app/cli/console.h"

namespace headscan::cli {

class Verb {
 public:
  virtual ~Verb() = default;
  virtual std::string name() const = 0;
  /// One line for `headscan --help`.
  virtual std::string summary() const = 0;
  /// Declares options and positionals on `command`.
  virtual void configure(CLI::App& command) = 0;
  /// Runs after parsing; returns the exit code. Throws InputError for bad input.
  virtual int run(Console& console) = 0;
};

/// Adds a verb to the table `main` builds the command line from.
bool registerVerb(std::unique_ptr<Verb> verb);

}  // namespace headscan::cli

#define HEADSCAN_REGISTER_VERB(VerbClass)                              \
  [[maybe_unused]] static const bool headscan_registered_##VerbClass = \
      ::headscan::cli::registerVerb(std::make_unique<VerbClass>())
