// One subcommand of mfstab: it registers its options on the program's CLI11 app and, when chosen,
// runs: parse and validate the options, call one library function, write the results. Each
// subcommand lives in its own <name>_command.cpp.
#pragma once

#include <CLI/CLI.hpp>

#include <memory>

namespace mfstab::cli {

/// The program's command line, recorded in every sidecar (provenance).
struct Invocation {
  int argc = 0;
  char** argv = nullptr;
};

class Command {
public:
  virtual ~Command() = default;
  /// Whether the user chose this subcommand.
  bool chosen() const { return app_ != nullptr && app_->parsed(); }
  /// The exit code: 0 on success; throws InvalidInput for bad input.
  virtual int run() = 0;

protected:
  Command(CLI::App* app, Invocation invocation) : app_(app), invocation_(invocation) {}
  CLI::App* app_;
  Invocation invocation_;
};

std::unique_ptr<Command> add_map_command(CLI::App& app, Invocation invocation);
std::unique_ptr<Command> add_merge_command(CLI::App& app, Invocation invocation);
std::unique_ptr<Command> add_charts_command(CLI::App& app, Invocation invocation);
std::unique_ptr<Command> add_exact_command(CLI::App& app, Invocation invocation);
std::unique_ptr<Command> add_point_command(CLI::App& app, Invocation invocation);
std::unique_ptr<Command> add_figure1_command(CLI::App& app, Invocation invocation);
std::unique_ptr<Command> add_chain_command(CLI::App& app, Invocation invocation);
std::unique_ptr<Command> add_run_command(CLI::App& app, Invocation invocation);
std::unique_ptr<Command> add_modes_command(CLI::App& app, Invocation invocation);
std::unique_ptr<Command> add_compare_command(CLI::App& app, Invocation invocation);
std::unique_ptr<Command> add_report_command(CLI::App& app, Invocation invocation);
std::unique_ptr<Command> add_audit_command(CLI::App& app, Invocation invocation);
std::unique_ptr<Command> add_advise_command(CLI::App& app, Invocation invocation);
std::unique_ptr<Command> add_paper_table_command(CLI::App& app, Invocation invocation);
std::unique_ptr<Command> add_lattice_map_command(CLI::App& app, Invocation invocation);
std::unique_ptr<Command> add_nanoplate_mm_command(CLI::App& app, Invocation invocation);
std::unique_ptr<Command> add_nanoplate_command(CLI::App& app, Invocation invocation);
std::unique_ptr<Command> add_bridging_command(CLI::App& app, Invocation invocation);
std::unique_ptr<Command> add_taylor_bar_command(CLI::App& app, Invocation invocation);
std::unique_ptr<Command> add_kernel_command(CLI::App& app, Invocation invocation);
std::unique_ptr<Command> add_dt_study_command(CLI::App& app, Invocation invocation);

/// "--output is required (a .csv file)" unless output is set.
void require_output(const std::string& output);

} // namespace mfstab::cli
