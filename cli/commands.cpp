#include "commands.hpp"

#include "version.hpp"

#include "mfstab/input_checks.hpp"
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
  app.add_option("--max-memory", max_memory_gb_,
                 "model-size budget in GB (before the subcommand): maps, scenes and meshes "
                 "estimated above it are refused before anything is allocated (default: the "
                 "machine's memory)");
  for (auto add :
       {add_map_command, add_merge_command, add_charts_command, add_exact_command,
        add_point_command, add_figure1_command, add_chain_command, add_run_command,
        add_modes_command, add_audit_command, add_advise_command, add_paper_table_command,
        add_lattice_map_command, add_nanoplate_mm_command, add_nanoplate_command,
        add_bridging_command, add_compare_command, add_report_command, add_taylor_bar_command})
    commands_.push_back(add(app, inv));
  commands_.push_back(add_kernel_command(app, inv));
  commands_.push_back(add_dt_study_command(app, inv));
}

int Commands::run() {
  set_memory_budget(max_memory_gb_ * 1e9);
  for (const auto& c : commands_)
    if (c->chosen()) return c->run();
  return 2;
}

} // namespace mfstab::cli
