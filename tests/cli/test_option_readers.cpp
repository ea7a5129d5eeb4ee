// The one reader of each option set (method_options.hpp, analysis_options.hpp) from its four
// sources: a scene file, the command line, Python-style keywords and a sidecar record. The same
// options give the same DiscretisationSpec, Material and StabilityOptions from each; a bad value
// is refused from each naming the option as that source spells it; every enum's name table
// round-trips and its parser lists every name.
#include "options.hpp"

#include "mfstab/audit.hpp"
#include "mfstab/chain_coupling.hpp"
#include "mfstab/finite_body.hpp"
#include "mfstab/finite_body_problem.hpp"
#include "mfstab/kernel_convention.hpp"
#include "mfstab/scene_settings.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <variant>

using namespace mfstab;
using mfstab::cli::CommandLineOptions;
using mfstab::cli::SidecarRecord;

namespace {

// Keyword arguments as the Python module takes them (keyword_options.hpp without the
// interpreter): the option's key, values typed.
class Keywords : public OptionSource {
public:
  using Value = std::variant<std::string, double, long, bool>;
  explicit Keywords(std::map<std::string, Value> given) : given_(std::move(given)) {}
  bool offers(const OptionName& o) const override { return !o.key.empty(); }
  bool given(const OptionName& o) const override { return given_.count(std::string(o.key)); }
  std::string spelling(const OptionName& o) const override { return std::string(o.key); }

protected:
  template <class T>
  T get(const OptionName& o, T fallback) const {
    const auto it = given_.find(std::string(o.key));
    if (it == given_.end()) return fallback;
    if (const T* v = std::get_if<T>(&it->second)) return *v;
    throw InvalidInput(spelling(o) + ": wrong type");
  }
  std::string text_or(const OptionName& o, const std::string& f) const override {
    return get(o, f);
  }
  double number_or(const OptionName& o, double f) const override { return get(o, f); }
  long integer_or(const OptionName& o, long f) const override { return get(o, f); }
  bool flag_or(const OptionName& o, bool f) const override { return get(o, f); }

private:
  std::map<std::string, Value> given_;
};

// A command line parsed by CLI11 into the options of `reader`.
struct CommandLine {
  CLI::App app{"test"};
  CommandLineOptions options;
  CommandLine(const std::function<void(const OptionSource&)>& reader,
              std::vector<std::string> args) {
    options.add(app, reader);
    std::reverse(args.begin(), args.end()); // CLI11 takes them last first
    app.parse(args);
  }
};

void read_method(const OptionSource& s) {
  read_discretisation(s, 2);
  read_material(s);
}

const char* const scene_text = R"(
[discretisation]
kernel = "eulerian"
integration = "nodal"
arrangement = "triangles"
weight = "cubic"
support = 2.5
gradient = "shepard"
eulerian_support = "scaled"
spacing = 0.002
[material]
density = 1200.0
name = "neo-hookean"
mu = 0.7
lame_lambda = 1.3
)";

const std::vector<std::string> command_line = {
    "--kernel",           "eulerian",    "--integration", "nodal", "--arrangement", "triangles",
    "--weight",           "cubic",       "--support",     "2.5",   "--gradient",    "shepard",
    "--eulerian-support", "scaled",      "--spacing",     "0.002", "--density",     "1200",
    "--material",         "neo-hookean", "--mu",          "0.7",   "--lame-lambda", "1.3"};

const Keywords keywords({{"kernel", std::string("eulerian")},
                         {"integration", std::string("nodal")},
                         {"arrangement", std::string("triangles")},
                         {"weight", std::string("cubic")},
                         {"support", 2.5},
                         {"gradient", std::string("shepard")},
                         {"eulerian_support", std::string("scaled")},
                         {"spacing", 0.002},
                         {"density", 1200.0},
                         {"material", std::string("neo-hookean")},
                         {"mu", 0.7},
                         {"lame_lambda", 1.3}});

bool same(const DiscretisationSpec& a, const DiscretisationSpec& b) {
  return a.dim == b.dim && a.arrangement == b.arrangement && a.integration == b.integration &&
         a.kernel.frame == b.kernel.frame && a.kernel.weight == b.kernel.weight &&
         a.kernel.support_ratio == b.kernel.support_ratio &&
         a.kernel.gradient == b.kernel.gradient &&
         a.kernel.eulerian_support == b.kernel.eulerian_support &&
         a.kernel.stabilisation == b.kernel.stabilisation && a.spacing == b.spacing &&
         a.density == b.density;
}

bool same(const Material& a, const Material& b) {
  return material_name(a) == material_name(b) && shear_modulus(a) == shear_modulus(b) &&
         lame_lambda(a) == lame_lambda(b);
}

// The message of the InvalidInput `read` throws ("" if none).
std::string refusal(const std::function<void()>& read) {
  try {
    read();
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

} // namespace

TEST_CASE("a spec and a material read from a scene, the command line, keywords and a sidecar "
          "are one",
          "[options]") {
  const Scene scene = Scene::from_string(scene_text, "s.toml");
  const CommandLine cli(read_method, command_line);
  const DiscretisationSpec from_scene = read_discretisation(scene, 2);
  const Material material_scene = read_material(scene);
  CHECK(from_scene.kernel.frame == KernelFrame::eulerian);
  CHECK(from_scene.kernel.support_ratio == 2.5);
  CHECK(shear_modulus(material_scene) == 0.7 * 1e6); // MPa in, Pa held
  CHECK(same(from_scene, read_discretisation(cli.options, 2)));
  CHECK(same(from_scene, read_discretisation(keywords, 2)));
  CHECK(same(material_scene, read_material(cli.options)));
  CHECK(same(material_scene, read_material(keywords)));
  // the sidecar a map writes reads back to the same (moduli in Pa there)
  const nlohmann::json disc = cli::to_json(from_scene), mat = cli::to_json(material_scene);
  CHECK(same(from_scene, cli::spec_from_json(disc)));
  CHECK(same(material_scene, cli::material_from_json(mat)));
  // and so do the analysis options
  StabilityOptions o;
  o.k_samples = 9, o.zero_tolerance = 1e-5, o.refine = false, o.fast_path = false;
  const StabilityOptions back = cli::options_from_json(cli::to_json(o));
  CHECK(back.k_samples == 9);
  CHECK(back.zero_tolerance == 1e-5);
  CHECK(!back.refine);
  CHECK(!back.fast_path);
  const CommandLine flags(
      [](const OptionSource& s) { read_stability_options(s); },
      {"--k-samples", "9", "--zero-tolerance", "1e-5", "--no-refine", "--general-path"});
  const StabilityOptions from_cli = read_stability_options(flags.options);
  CHECK(from_cli.k_samples == 9);
  CHECK(from_cli.zero_tolerance == 1e-5);
  CHECK(!from_cli.refine);
  CHECK(!from_cli.fast_path);
}

TEST_CASE("no option given: every source gives the library's defaults", "[options]") {
  const Scene scene = Scene::from_string("", "empty.toml");
  const CommandLine cli(read_method, {});
  const DiscretisationSpec d;
  d.validate();
  CHECK(same(read_discretisation(scene, 2), d));
  CHECK(same(read_discretisation(cli.options, 2), d));
  CHECK(same(read_discretisation(Keywords({}), 2), d));
  CHECK(material_name(read_material(cli.options)) == "paper");
  // a sidecar written before the stabilisation existed: off
  nlohmann::json old = cli::to_json(d);
  old.erase("stabilisation");
  CHECK(cli::spec_from_json(old).kernel.stabilisation == 0.0);
  // every other key of a sidecar record is required
  nlohmann::json no_kernel = cli::to_json(d);
  no_kernel.erase("kernel");
  CHECK_THAT(refusal([&] { cli::spec_from_json(no_kernel); }),
             Catch::Equals("missing key 'discretisation.kernel'"));
}

TEST_CASE("a bad value is refused from each source under the name the user wrote", "[options]") {
  struct Case {
    std::string toml, value, key;
    Keywords::Value keyword;
    std::string json_key;
    nlohmann::json json;
    std::string expected; // the message after the option's name
  };
  const std::vector<Case> cases = {
      {"discretisation.kernel", "\"eulerain\"", "kernel", std::string("eulerain"), "kernel",
       "eulerain", " = 'eulerain': allowed are lagrangian, eulerian"},
      {"discretisation.support", "20.0", "support", 20.0, "support_ratio", 20.0,
       " = 20: allowed (1, 10] (R0 <= h leaves a particle without neighbours)"},
      {"discretisation.stabilisation", "11.0", "stabilisation", 11.0, "stabilisation", 11.0,
       " = 11: allowed 0 to 10 (0 = off; the non-affine stiffness alpha G / R0^2)"},
      {"discretisation.spacing", "1e10", "spacing", 1e10, "spacing_m", 1e10,
       " = 1e+10: allowed 1e-12 to 1000"},
      {"discretisation.weight", "\"gauss\"", "weight", std::string("gauss"), "weight", "gauss",
       " = 'gauss': allowed are quartic, cubic, wendland-c2, wendland-c4, wendland-c6, spiky"},
  };
  for (const Case& c : cases) {
    INFO(c.toml);
    const auto dot = c.toml.find('.');
    const Scene scene = Scene::from_string(
        "[" + c.toml.substr(0, dot) + "]\n" + c.toml.substr(dot + 1) + " = " + c.value, "s.toml");
    CHECK(refusal([&] { read_discretisation(scene, 2); }) == "s.toml: " + c.toml + c.expected);
    std::string text = c.value;
    text.erase(std::remove(text.begin(), text.end(), '"'), text.end());
    std::string flag = "--" + c.key;
    std::replace(flag.begin(), flag.end(), '_', '-');
    const CommandLine cli(read_method, {flag, text});
    CHECK(refusal([&] { read_discretisation(cli.options, 2); }) == flag + c.expected);
    CHECK(refusal([&] {
            read_discretisation(Keywords({{c.key, c.keyword}}), 2);
          }) == c.key + c.expected);
    nlohmann::json record = cli::to_json(DiscretisationSpec{});
    record[c.json_key] = c.json;
    CHECK(refusal([&] { cli::spec_from_json(record); }) ==
          "discretisation." + c.json_key + c.expected);
  }
  // a material's name and its moduli (MPa where the user writes them, Pa in a sidecar)
  const Scene rubber = Scene::from_string("[material]\nname = \"rubber\"", "m.toml");
  CHECK(refusal([&] { read_material(rubber); }) ==
        "m.toml: material.name = 'rubber': allowed are paper, neo-hookean, stvk, cauchy-born-lj, "
        "cauchy-born-lj-chain");
  const CommandLine huge(read_method, {"--mu", "1e300"});
  CHECK(refusal([&] { read_material(huge.options); }) == "--mu = 1e+300: allowed 1e-09 to 1e+09");
  nlohmann::json mat = cli::to_json(Material(NeoHookean{}));
  mat["small_strain_shear_modulus_Pa"] = "soft";
  CHECK(refusal([&] { cli::material_from_json(mat); }) ==
        "material.small_strain_shear_modulus_Pa = \"soft\": expected a number");
  // and a cross-field rule, the library's own (no single option is at fault)
  CHECK_THAT(
      refusal([&] {
        read_discretisation(
            Keywords({{"kernel", std::string("eulerian")}, {"gradient", std::string("sph")}}), 2);
      }),
      Catch::StartsWith("gradient 'sph' with the Eulerian kernel"));
}

TEST_CASE("a map's grid and one state from the command line and keywords", "[options]") {
  auto grid = [](const OptionSource& s) { read_map_grid(s); };
  const CommandLine cli(grid, {"--axes", "lambda1:gamma", "--lambda1", "0.8:1.2:5", "--gamma",
                               "-0.2:0.2:3", "--lambda2", "1.1", "--rotation", "30"});
  const MapRequest r = read_map_grid(cli.options);
  CHECK(r.axes == MapAxes::stretch_shear);
  CHECK(r.lambda1.n == 5);
  CHECK(r.lambda2.lo == -0.2);
  CHECK(r.fixed_lambda2 == 1.1);
  CHECK(r.rotation == Approx(M_PI / 6.0));
  const Keywords kw({{"axes", std::string("lambda1:gamma")},
                     {"lambda1", std::string("0.8:1.2:5")},
                     {"gamma", std::string("-0.2:0.2:3")},
                     {"lambda2", 1.1},
                     {"rotation", 30.0}});
  const MapRequest k = read_map_grid(kw);
  CHECK(k.fixed_lambda2 == r.fixed_lambda2);
  CHECK(k.rotation == r.rotation);
  // a shear range with stretch axes is a mistake, refused (the command line ignored it)
  const CommandLine stray(grid, {"--gamma", "-0.2:0.2:3"});
  CHECK_THAT(refusal([&] { read_map_grid(stray.options); }),
             Catch::StartsWith("--gamma is the shear range of --axes lambda1:gamma"));
  // one state: --F replaces the stretches; its entries are checked one by one
  auto state = [](const OptionSource& s) { read_state<3>(s); };
  const CommandLine F(state, {"--F", "1.1,0.3,0,0.9"});
  const Mat<2> M = read_state<2>(F.options);
  CHECK(M(0, 1) == 0.3);
  CHECK(M(1, 1) == 0.9);
  const CommandLine bad(state, {"--F", "1,0,0,inf"});
  CHECK(refusal([&] { read_state<2>(bad.options); }) ==
        "--F entry = 'inf': expected one finite number");
  const CommandLine flat(state, {"--F", "1,0,0,-1"});
  CHECK(refusal([&] { read_state<2>(flat.options); }) ==
        "--F = (1, 0, 0, -1): det F = -1, must be positive");
  const CommandLine stretch(state, {"--lambda1", "1.2", "--lambda3", "1.1"});
  CHECK_THAT(refusal([&] { read_state<2>(stretch.options); }),
             Catch::StartsWith("--lambda3 = 1.1 with a 2D analysis"));
  CHECK(read_state<3>(stretch.options)(2, 2) == 1.1);
}

namespace {

template <class E>
void check_names() {
  const std::string all = allowed_names<E>();
  for (E v : all_values<E>()) {
    const std::string name = to_string(v);
    INFO(name);
    CHECK(parse_enum<E>(name, "x") == v);       // round trip
    CHECK(all.find(name) != std::string::npos); // listed
  }
  CHECK(all_values<E>().size() == names_of(E{}).size());
  const std::string message = refusal([] { parse_enum<E>("no such name", "--where"); });
  CHECK(message == "--where = 'no such name': allowed are " + all);
}

} // namespace

TEST_CASE("every enum's name table round-trips and its parser lists every name", "[options]") {
  check_names<KernelFrame>();
  check_names<EulerianSupport>();
  check_names<GradientKind>();
  check_names<WeightKind>();
  check_names<Integration>();
  check_names<Arrangement>();
  check_names<CrackRule>();
  check_names<MaterialKind>();
  check_names<Verdict>();
  check_names<MapAxes>();
  check_names<ModesOptions::Solver>();
  check_names<HeldNodes>();
  check_names<MultiplierMatrix>();
  check_names<ChainModelKind>();
  check_names<ConstraintFunctions>();
  check_names<VtkFormat>();
  check_names<FailOn>();
  check_names<KernelCode>();
  // a name with a note: the note is shown, the name alone is parsed
  CHECK(allowed_names<Arrangement>() == "centre, triangles (2D), tetrahedra (3D)");
  CHECK(parse_enum<Arrangement>("triangles", "x") == Arrangement::triangles);
  // the material kinds are the variant's alternatives, in order
  for (MaterialKind k : all_values<MaterialKind>())
    CHECK(kind_of(make_material(k, 1e6, 1e6)) == k);
}
