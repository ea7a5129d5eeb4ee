#include "options.hpp"

#include "mfstab/scene_settings.hpp"

#include <cmath>
#include <sstream>
#include <variant>

namespace mfstab::cli {

namespace {

// "--k-samples" for the key "k_samples".
std::string flag_of(std::string_view key) {
  std::string flag = "--" + std::string(key);
  for (char& c : flag)
    if (c == '_') c = '-';
  return flag;
}

// One finite number, the whole of `text`.
double parse_number(const std::string& text, const std::string& name) {
  try {
    std::size_t end = 0;
    const double v = std::stod(text, &end);
    if (end != text.size()) throw std::invalid_argument("trailing");
    if (!std::isfinite(v)) throw std::invalid_argument("not finite");
    return v;
  } catch (const std::exception&) {
    throw InvalidInput(name + " = '" + text + "': expected one finite number");
  }
}

} // namespace

void CommandLineOptions::add(CLI::App& app,
                             const std::function<void(const OptionSource&)>& reader) {
  OptionRecorder recorder;
  reader(recorder);
  for (const OptionUse& use : recorder.uses()) {
    const std::string key(use.option->key);
    if (key.empty() || values_.count(key)) continue;
    Value& v = values_[key];
    v.type = use.type;
    const std::string flag = flag_of(key), help(use.option->help);
    switch (use.type) {
    case OptionUse::Type::flag:
      v.option = app.add_flag(flag, v.flag, help);
      continue;
    case OptionUse::Type::number:
      v.option = app.add_option(flag, v.number, help);
      break;
    case OptionUse::Type::integer:
      v.option = app.add_option(flag, v.integer, help);
      break;
    case OptionUse::Type::text:
    case OptionUse::Type::numbers:
      v.option = app.add_option(flag, v.text, help);
      break;
    }
    if (!use.fallback.empty()) v.option->default_str(use.fallback);
  }
}

const CommandLineOptions::Value* CommandLineOptions::value(const OptionName& o) const {
  const auto it = values_.find(o.key);
  return it != values_.end() && it->second.option->count() > 0 ? &it->second : nullptr;
}

bool CommandLineOptions::given(const OptionName& o) const {
  return value(o) != nullptr;
}

std::string CommandLineOptions::spelling(const OptionName& o) const {
  return flag_of(o.key);
}

std::string CommandLineOptions::text_or(const OptionName& o, const std::string& fallback) const {
  const Value* v = value(o);
  return v ? v->text : fallback;
}

double CommandLineOptions::number_or(const OptionName& o, double fallback) const {
  const Value* v = value(o);
  if (!v) return fallback;
  // a text option read as one number (--lambda2 of lambda1:gamma axes)
  return v->type == OptionUse::Type::number ? v->number : parse_number(v->text, spelling(o));
}

long CommandLineOptions::integer_or(const OptionName& o, long fallback) const {
  const Value* v = value(o);
  return v ? v->integer : fallback;
}

bool CommandLineOptions::flag_or(const OptionName& o, bool fallback) const {
  const Value* v = value(o);
  return v ? v->flag : fallback;
}

std::optional<std::vector<double>> CommandLineOptions::numbers_or(const OptionName& o) const {
  const Value* v = value(o);
  if (!v) return std::nullopt;
  std::stringstream ss(v->text);
  std::vector<double> out;
  for (std::string item; std::getline(ss, item, ',');)
    out.push_back(parse_number(item, spelling(o) + " entry"));
  return out;
}

void add_method_options(CLI::App& app, MethodOptions& o) {
  add_discretisation_options(app, o.disc);
  add_material_options(app, o.material);
  add_analysis_options(app, o.analysis);
}

void add_discretisation_options(CLI::App& app, DiscretisationOptions& o) {
  o.add(app, [](const OptionSource& s) { read_discretisation(s, 2); });
}

void add_material_options(CLI::App& app, MaterialOptions& o) {
  o.add(app, [](const OptionSource& s) { read_material(s); });
}

void add_analysis_options(CLI::App& app, AnalysisOptions& o) {
  o.add(app, [](const OptionSource& s) { read_stability_options(s); });
}

void add_map_grid_options(CLI::App& app, MapGridOptions& o) {
  const int threads = o.default_threads;
  o.add(app, [threads](const OptionSource& s) { read_map_grid(s, threads); });
}

void add_state_options(CLI::App& app, StateOptions& o) {
  o.add(app, [](const OptionSource& s) { read_state<3>(s); });
}

// ---- sidecar records ------------------------------------------------------------------------

SidecarRecord::SidecarRecord(const nlohmann::json& record, std::string name)
    : record_(record), name_(std::move(name)) {
  if (!record_.is_object()) throw InvalidInput("record '" + name_ + "': expected an object");
}

bool SidecarRecord::given(const OptionName& o) const {
  return !o.json.empty() && record_.contains(std::string(o.json));
}

std::string SidecarRecord::spelling(const OptionName& o) const {
  return name_ + "." + std::string(o.json);
}

const nlohmann::json* SidecarRecord::find(const OptionName& o) const {
  const auto it = record_.find(std::string(o.json));
  if (it != record_.end()) return &*it;
  if (o.json_optional) return nullptr; // written before the option existed
  throw InvalidInput("missing key '" + spelling(o) + "'");
}

void SidecarRecord::wrong_type(const OptionName& o, const char* expected) const {
  throw InvalidInput(spelling(o) + " = " + find(o)->dump() + ": expected " + expected);
}

std::string SidecarRecord::text_or(const OptionName& o, const std::string& fallback) const {
  const nlohmann::json* j = find(o);
  if (!j) return fallback;
  if (!j->is_string()) wrong_type(o, "a string");
  return j->get<std::string>();
}

double SidecarRecord::number_or(const OptionName& o, double fallback) const {
  const nlohmann::json* j = find(o);
  if (!j) return fallback;
  if (!j->is_number()) wrong_type(o, "a number");
  return j->get<double>();
}

long SidecarRecord::integer_or(const OptionName& o, long fallback) const {
  const nlohmann::json* j = find(o);
  if (!j) return fallback;
  if (!j->is_number_integer()) wrong_type(o, "an integer");
  return j->get<long>();
}

bool SidecarRecord::flag_or(const OptionName& o, bool fallback) const {
  const nlohmann::json* j = find(o);
  if (!j) return fallback;
  if (!j->is_boolean()) wrong_type(o, "true or false");
  return j->get<bool>();
}

nlohmann::json to_json(const DiscretisationSpec& s) {
  return discretisation_json(s);
}

nlohmann::json to_json(const Material& m) {
  nlohmann::json j{{std::string(option::material.json), material_name(m)},
                   {std::string(option::mu.json), shear_modulus(m)},
                   {std::string(option::lame_lambda.json), lame_lambda(m)}};
  if (const auto* p = std::get_if<PaperHyperelastic>(&m))
    j["constants_Pa"] = {{"c1", p->c1}, {"c2", p->c2}, {"lambda", p->lambda}};
  if (const auto* cb = std::get_if<CauchyBornTriangular>(&m))
    j["reduced_lj"] = {{"epsilon", cb->potential.epsilon},
                       {"sigma", cb->potential.sigma},
                       {"cutoff", cb->potential.cutoff},
                       {"spacing", cb->spacing},
                       {"lattice", "triangular, bond along x"}};
  if (const auto* ch = std::get_if<CauchyBornChain>(&m))
    j["reduced_lj"] = {{"epsilon", ch->potential.epsilon},
                       {"sigma", ch->potential.sigma},
                       {"cutoff", ch->potential.cutoff},
                       {"spacing", ch->spacing}};
  return j;
}

nlohmann::json to_json(const StabilityOptions& o) {
  auto key = [](const OptionName& n) { return std::string(n.json); };
  return {{key(option::k_samples), o.k_samples},
          {key(option::zero_tolerance), o.zero_tolerance},
          {key(option::imag_tolerance), o.imag_tolerance},
          {key(option::refine), o.refine},
          {key(option::refine_margin), o.refine_margin},
          {key(option::fast_path), o.fast_path},
          {key(option::use_symmetry), o.use_symmetry}};
}

DiscretisationSpec spec_from_json(const nlohmann::json& j) {
  const SidecarRecord record(j, "discretisation");
  return read_discretisation(record, int(record.integer(option::spec_dim, 2, 1, 3)));
}

Material material_from_json(const nlohmann::json& j) {
  return read_material(SidecarRecord(j, "material"));
}

StabilityOptions options_from_json(const nlohmann::json& j) {
  return read_stability_options(SidecarRecord(j, "analysis"));
}

} // namespace mfstab::cli
