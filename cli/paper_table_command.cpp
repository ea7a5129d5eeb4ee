// mfstab paper-table: the paper's numbers beside ours, collected from the paper_numbers.json every
// figure command writes (figures/<application>/paper_numbers.json: {"source": ..., "rows":
// [{"quantity", "unit", "paper", "ours", "note"}]}) into one Markdown file with a section per
// source, which names the source once; the last step of the main job.
#include "command.hpp"

#include "mfstab/io/atomic_file.hpp"
#include "mfstab/types.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace mfstab::cli {

namespace {

// A Markdown table cell: a bar inside the text (|d - d_full|) is escaped.
std::string cell(const nlohmann::json& v) {
  if (v.is_null()) return "-";
  if (v.is_number()) return num(v.get<double>());
  std::string text = v.is_string() ? v.get<std::string>() : v.dump(), escaped;
  for (char c : text)
    escaped += c == '|' ? std::string("\\|") : std::string(1, c);
  return escaped;
}

class PaperTableCommand : public Command {
public:
  PaperTableCommand(CLI::App& app, Invocation inv)
      : Command(app.add_subcommand("paper-table", "the paper's numbers beside ours, collected "
                                                  "from <dir>/*/paper_numbers.json"),
                inv) {
    app_->add_option("--input-dir", input_, "folder holding one sub-folder per application")
        ->capture_default_str();
    app_->add_option("--output", output_, "Markdown file of the table (and <output>.json)")
        ->capture_default_str();
  }

  int run() override {
    namespace fs = std::filesystem;
    if (!fs::is_directory(input_))
      throw InvalidInput("--input-dir '" + input_ + "' is not a folder");
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(input_))
      if (e.is_directory() && fs::exists(e.path() / "paper_numbers.json"))
        files.push_back(e.path() / "paper_numbers.json");
    std::sort(files.begin(), files.end());
    if (files.empty())
      throw InvalidInput("--input-dir '" + input_ +
                         "' holds no <application>/paper_numbers.json: run the figure commands "
                         "first");
    std::ostringstream md;
    md << "# The paper's numbers beside ours\n\nCollected by `mfstab paper-table` from " << input_
       << "/*/paper_numbers.json, one section per source.\n";
    nlohmann::json all = nlohmann::json::array();
    for (const fs::path& f : files) {
      nlohmann::json j;
      try {
        std::ifstream in(f);
        in >> j;
        md << "\n## " << j.at("source").get<std::string>() << "\n\nFrom `" << f.generic_string()
           << "`.\n\n| quantity | unit | paper | ours | note |\n|---|---|---|---|---|\n";
        for (const auto& r : j.at("rows"))
          md << "| " << cell(r.at("quantity")) << " | " << cell(r.value("unit", "")) << " | "
             << cell(r.value("paper", nlohmann::json())) << " | "
             << cell(r.value("ours", nlohmann::json())) << " | " << cell(r.value("note", ""))
             << " |\n";
      } catch (const nlohmann::json::exception& e) {
        throw InvalidInput(f.string() + ": not a paper_numbers record (" + e.what() + ")");
      }
      all.push_back(j);
    }
    write_file_atomically(output_ + ".json", all.dump(2) + "\n");
    write_file_atomically(output_, md.str());
    std::cout << "The paper's numbers beside ours (" << files.size() << " sources):\n\n"
              << md.str() << "\nwrote " << output_ << ", " << output_ << ".json\n";
    return 0;
  }

private:
  std::string input_ = "figures", output_ = "figures/paper_table.md";
};

} // namespace

std::unique_ptr<Command> add_paper_table_command(CLI::App& app, Invocation inv) {
  return std::make_unique<PaperTableCommand>(app, inv);
}

} // namespace mfstab::cli
