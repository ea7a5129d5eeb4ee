#include "usage_error.hpp"

#include "did_you_mean.hpp"

#include <algorithm>
#include <cctype>

namespace mfstab::cli {

namespace {

/// The subcommand the user chose (the deepest one), or the program itself.
const CLI::App& chosen(const CLI::App& app) {
  const std::vector<CLI::App*> parsed = app.get_subcommands();
  return parsed.empty() ? app : chosen(*parsed.back());
}

std::vector<std::string> subcommand_names(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    names.push_back(sub->get_name());
  return names;
}

/// The options of `app` and of the programs above it (CLI11 hands an option it does not know up).
std::vector<std::string> option_names(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* a = &app; a != nullptr; a = a->get_parent())
    for (const CLI::Option* o : a->get_options()) {
      for (const std::string& l : o->get_lnames())
        names.push_back("--" + l);
      for (const std::string& s : o->get_snames())
        names.push_back("-" + s);
    }
  return names;
}

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names)
    s += (s.empty() ? "" : ", ") + n;
  return s;
}

std::string suggestion(const std::string& typed, const std::vector<std::string>& known) {
  const std::optional<std::string> near = nearest_name(typed, known);
  return near ? " (did you mean '" + *near + "'?)" : "";
}

/// "mfstab map" for the subcommand map of mfstab.
std::string command_path(const std::string& program, const CLI::App& app) {
  return app.get_parent() == nullptr
             ? program
             : command_path(program, *app.get_parent()) + " " + app.get_name();
}

} // namespace

std::string usage_message(const CLI::App& app, const CLI::ParseError& e) {
  const CLI::App& sub = chosen(app);
  const std::vector<std::string> left = app.remaining(true);
  // an option nobody knows, with or without "=value"
  const auto option = std::find_if(left.begin(), left.end(), [](const std::string& a) {
    return a.size() > 1 && a[0] == '-' && a.find_first_not_of("-") != std::string::npos &&
           !std::isdigit(static_cast<unsigned char>(a[a.find_first_not_of("-")]));
  });
  if (option != left.end()) {
    const std::string name = option->substr(0, option->find('='));
    return "unknown option '" + name + "'" + suggestion(name, option_names(sub));
  }
  if (&sub == &app && !subcommand_names(app).empty()) {
    if (!left.empty())
      return "unknown subcommand '" + left.front() + "'" +
             suggestion(left.front(), subcommand_names(app)) + "; the subcommands are " +
             join(subcommand_names(app));
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::RequiredError))
      return "a subcommand is required: one of " + join(subcommand_names(app));
  }
  if (!left.empty()) return "unexpected argument '" + left.front() + "'";
  return e.what();
}

int report_parse_error(const std::string& program, const CLI::App& app, const CLI::ParseError& e,
                       std::ostream& out, std::ostream& err) {
  if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success))
    return app.exit(e, out, err); // --help, --version
  const std::string where = command_path(program, chosen(app));
  err << where << ": error: " << usage_message(app, e) << "\n"
      << "Run '" << where << " --help' for the options.\n";
  return 2;
}

} // namespace mfstab::cli
