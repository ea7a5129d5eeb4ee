// The subcommands of mfstab, one file each (command.hpp). Registers them all and runs the chosen.
#pragma once

#include "command.hpp"

#include <CLI/CLI.hpp>

#include <memory>
#include <string>
#include <vector>

namespace mfstab::cli {

std::string version_string();

class Commands {
public:
  Commands(CLI::App& app, int argc, char** argv);
  /// Runs the chosen subcommand; its exit code (2 if none was chosen).
  int run();

private:
  std::vector<std::unique_ptr<Command>> commands_;
  double max_memory_gb_ = 0.0; // --max-memory: the model-size budget, 0: the machine's memory
};

} // namespace mfstab::cli
