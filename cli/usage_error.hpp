// Usage errors of the command line (CLI11's ParseError): one message on stderr, exit code 2.
//
// CLI11 returns its own codes (106 for a missing argument or subcommand, 109 for an unexpected
// one, 104/105 for a value it cannot convert or validate); the programs promise 2 for every bad
// input. The message names what was not understood, with the nearest known name:
//   mfstab: error: unknown subcommand 'mapp' (did you mean 'map'?); the subcommands are ...
//   mfstab map: error: unknown option '--kernal' (did you mean '--kernel'?)
#pragma once

#include <CLI/CLI.hpp>

#include <iostream>
#include <string>

namespace mfstab::cli {

/// What went wrong in the failed parse of `app` (no trailing newline).
std::string usage_message(const CLI::App& app, const CLI::ParseError& e);

/// Prints what CLI11 prints for --help and --version (exit code 0, on out); for any other parse
/// error prints "<program> [subcommand]: error: <usage_message>" and where to find the options, on
/// err. Returns the exit code: 0 or 2.
int report_parse_error(const std::string& program, const CLI::App& app, const CLI::ParseError& e,
                       std::ostream& out = std::cout, std::ostream& err = std::cerr);

} // namespace mfstab::cli
