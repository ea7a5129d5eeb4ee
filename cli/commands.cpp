#include "commands.hpp"

#include "version.hpp"

#include "mfstab/types.hpp"

namespace mfstab::cli {

std::string version_string() {
  return std::string(MFSTAB_VERSION) + " (" + MFSTAB_GIT_REVISION + ")";
}

void require_output(const std::string& output) {
  if (output.empty()) throw InvalidInput("--output is required (a .csv file)");
}

Commands::Commands(CLI::App& app, int argc, char** argv) {
  const Invocation inv{argc, argv};
  for (auto add : {add_map_command, add_merge_command, add_charts_command, add_exact_command,
                   add_point_command, add_figure1_command, add_chain_command, add_run_command,
                   add_modes_command, add_taylor_bar_command})
    commands_.push_back(add(app, inv));
}

int Commands::run() {
  for (const auto& c : commands_)
    if (c->chosen()) return c->run();
  return 2;
}

} // namespace mfstab::cli
