#include "mfstab/taylor_bar_study.hpp"

#include "mfstab/io/atomic_file.hpp"
#include "mfstab/run.hpp"
#include "mfstab/taylor_bar_plots.hpp"
#include "mfstab/taylor_bar_scene.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace mfstab {

void TaylorBarStudyOptions::validate() const {
  if (model != "quarter" && model != "full" && model != "unfolded")
    throw InvalidInput("--model = '" + model + "': allowed are quarter, full, unfolded");
  for (const std::string& r : resolutions)
    if (r != "coarse" && r != "paper" && r != "fine")
      throw InvalidInput("--resolution '" + r + "': allowed are coarse, paper, fine");
  if (threads < 1 || threads > 256)
    throw InvalidInput("--threads = " + std::to_string(threads) + ": allowed 1 to 256");
}

std::string TaylorBarStudy::report() const {
  return "wrote " + dir + "/paper_numbers.json and figures in " + dir + "\n";
}

namespace {

struct TableRow {
  const char* resolution;
  double radius, length, eps_p; // the paper's Table 1
  const char* what;
};
const TableRow paper_rows[] = {
    {"coarse", 6.88, 21.70, 2.10, "paper, 520 particles / 1920 stress points"},
    {"paper", 7.02, 21.47, 3.16, "paper, 6171 particles / 30000 stress points"},
    {"fine", 7.02, 21.47, 3.16, "paper, 6171 particles / 30000 stress points"}};
constexpr double dyna_radius = 7.03, dyna_length = 21.47, dyna_eps_p = 2.96;

// One run of the study: its summary with the tag, kernel, integration and fault; Figure 6 and the
// history drawn from the main method's runs.
nlohmann::json run_one(const TaylorBarStudyOptions& o, const std::string& res,
                       const std::string& kernel, const std::string& integration, bool figures) {
  Scene scene = Scene::from_file(o.scene);
  scene.set("taylor.resolution=\"" + res + "\"");
  scene.set("taylor.model=\"" + o.model + "\"");
  scene.set("discretisation.kernel=\"" + kernel + "\"");
  scene.set("discretisation.integration=\"" + integration + "\"");
  scene.set("run.threads=" + std::to_string(o.threads));
  scene.set("run.vtk=false");
  // the paper's methods as they are: the stabilisation belongs to the main (Lagrangian,
  // stress-point) discretisation; the Eulerian kernel does not take it
  if (kernel != "lagrangian" || integration == "nodal") scene.set("discretisation.stabilisation=0");
  for (const std::string& a : o.sets)
    scene.set(a);
  const bool one_sided = o.model == "quarter" && !scene.boolean("taylor.mirror_particles", true);
  const std::string tag = res + "_" + o.model + (one_sided ? "_one_sided" : "") +
                          (kernel == "lagrangian" ? "" : "_" + kernel) +
                          (integration == "nodal" ? "_nodal" : "");
  RunOptions opt;
  opt.output_dir = o.dir + "/runs/" + tag;
  opt.overwrite = true;
  opt.resume = false;
  opt.log = o.log;
  if (o.log) o.log("taylor bar " + tag + " ...");
  const RunResult r = run_scene(std::move(scene), opt, SceneKinds({taylor_bar_kind()}));
  nlohmann::json s = r.summary;
  s["tag"] = tag;
  s["kernel"] = kernel;
  s["integration"] = integration;
  if (r.status == RunResult::Status::fault) s["fault"] = r.message;
  const auto& t = s["taylor_bar"];
  std::ostringstream line; // as std::cerr prints doubles (6 digits)
  line << tag << ": " << s["status"].get<std::string>() << ", length "
       << t["final_length_mm"].get<double>() << " mm, radius "
       << t["impact_face_radius_mm"].get<double>() << " mm, max eps_p "
       << t["max_equivalent_plastic_strain"].get<double>() << ", energy error "
       << s["energy"]["relative_balance_error"].get<double>() << ", "
       << s["timing"]["wall_s_this_session"].get<double>() << " s";
  if (o.log) o.log(line.str());
  if (figures && r.status == RunResult::Status::finished) {
    std::vector<std::string> csvs, titles;
    for (const char* t_us : {"015", "030", "060"}) {
      const std::string f = opt.output_dir + "/mid_section_" + t_us + "us.csv";
      if (!std::filesystem::exists(f)) continue;
      csvs.push_back(f);
      titles.push_back("t = " + std::to_string(std::stoi(t_us)) + " us");
    }
    if (!csvs.empty())
      figures::plot_taylor_sections(csvs, titles, o.model == "quarter",
                                    o.dir + "/figure6_" + res + "_" + o.model);
    figures::plot_taylor_history(
        opt.output_dir + "/time_series.csv", 1.0 / t["modelled_fraction"].get<double>(),
        "Taylor bar, " + res + " " + o.model + " model", o.dir + "/history_" + res + "_" + o.model);
  }
  return s;
}

// the model of a row: "(paper, full model)"; the quarter's rows (mirror particles) name none
std::string row_model(const nlohmann::json& row) {
  const std::string q = row.value("quantity", std::string());
  for (const char* model : {"full", "unfolded", "one-sided quarter"})
    if (q.find(std::string(", ") + model + " model") != std::string::npos) return model;
  return "quarter";
}

// the resolution a row of paper_numbers.json belongs to: its "(coarse" ... in the quantity
std::string row_resolution(const nlohmann::json& row) {
  const std::string q = row.value("quantity", std::string());
  for (const char* res : {"coarse", "paper", "fine"})
    if (q.find(std::string("(") + res) != std::string::npos) return res;
  return "";
}

void add_rows(nlohmann::json& rows, const nlohmann::json& s, const std::string& res,
              const std::string& method) {
  const auto& t = s["taylor_bar"];
  const TableRow* p = nullptr;
  for (const TableRow& row : paper_rows)
    if (res == row.resolution) p = &row;
  const std::string status = s["status"].get<std::string>();
  const auto& m = s["taylor_bar_model"];
  const std::string desc =
      res + " " + m["model"].get<std::string>() + " model (" +
      std::to_string(m["particles"].get<long>()) + " particles, " +
      std::to_string(m["tetrahedra"].get<long>()) + " tetrahedra), " + method +
      ", stabilisation alpha = " +
      s["scene_values"].value("discretisation.stabilisation", std::string("0")) +
      (status == "finished" ? "" : "; " + status + ": " + s.value("fault", std::string()));
  const bool main_method = method.rfind("Lagrangian kernel, stress", 0) == 0;
  const std::string when =
      status == "finished" ? "" : ", at t = " + num(s["final_time_s"].get<double>()) + " s";
  std::string model = m["model"].get<std::string>();
  if (model == "quarter" && !m.value("mirror_particles", true)) model = "one-sided quarter";
  auto add = [&](std::string q, const std::string& unit, nlohmann::json paper, double ours,
                 const std::string& note) {
    if (model != "quarter")
      q.insert(q.size() - 1, ", " + model + " model");              // "(paper, full model)"
    if (!main_method) q.insert(q.size() - 1, ", " + method + when); // "(coarse, ...)"
    rows.push_back({{"quantity", q},
                    {"unit", unit},
                    {"paper", paper},
                    {"ours", ours},
                    {"note", note + "; ours: " + desc}});
  };
  const double L = t["final_length_mm"], R = t["impact_face_radius_mm"],
               e = t["max_equivalent_plastic_strain"];
  add("Taylor bar final length (" + res + ")", "mm", p->length, L, p->what);
  add("Taylor bar final length vs DYNA3D (" + res + ")", "mm", dyna_length, L, "DYNA3D");
  add("Taylor bar final impact-face radius (" + res + ")", "mm", p->radius, R, p->what);
  add("Taylor bar final radius vs DYNA3D (" + res + ")", "mm", dyna_radius, R, "DYNA3D");
  add("Taylor bar max equivalent plastic strain (" + res + ")", "", p->eps_p, e, p->what);
  add("Taylor bar max plastic strain vs DYNA3D (" + res + ")", "", dyna_eps_p, e, "DYNA3D");
  if (main_method) {
    add("Taylor bar mushroom radius, side surface 0-2 h above the face (" + res + ")", "mm",
        dyna_radius, t["mushroom_radius_mm"].get<double>(), "DYNA3D; ours of x^h");
    add("Taylor bar largest radius of the face's particles (" + res + ")", "mm", dyna_radius,
        t["face_particle_radius_mm"].get<double>(),
        "DYNA3D; particles are not material points (non-interpolating kernel)");
    add("Taylor bar max plastic strain over the stress points (" + res + ")", "", dyna_eps_p,
        t["max_equivalent_plastic_strain_stress_points"].get<double>(),
        "DYNA3D; ours without the particles' quadrature points");
  }
  if (main_method) {
    add("Taylor bar energy balance error (" + res + ")", "of initial KE", nullptr,
        s["energy"]["relative_balance_error"].get<double>(),
        "acceptance < 0.01; max |E_kin + E_el + W_p + E_wall - E0| / E0 over the run");
    add("Taylor bar initial kinetic energy, full bar (" + res + ")", "J", 239.8,
        s["taylor_bar_model"]["full_bar_initial_kinetic_J"].get<double>(),
        "derived 1/2 rho pi R^2 L v^2 (not printed in the paper); ours on the faceted mesh");
    add("Taylor bar particle-steps per second (" + res + ")", "1/s", nullptr,
        s["timing"]["particle_steps_per_s"].get<double>(),
        "2-core machine, " + std::to_string(s.value("threads", 1)) + " threads");
  }
}

// The table's rows: this invocation's, and the rows of resolutions and models not run now (the
// --full job's paper and fine bars, another model's) kept from <dir>/paper_numbers.json, in the
// order coarse, paper, fine.
nlohmann::json merged_rows(const TaylorBarStudyOptions& o, const nlohmann::json& rows) {
  nlohmann::json all = nlohmann::json::array();
  {
    std::ifstream in(o.dir + "/paper_numbers.json");
    nlohmann::json old;
    if (in) try {
        in >> old;
      } catch (const nlohmann::json::exception&) {
        old = nlohmann::json(); // unreadable: written afresh
      }
    const nlohmann::json kept = old.is_object() && old.contains("rows") && old["rows"].is_array()
                                    ? old["rows"]
                                    : nlohmann::json::array();
    for (const char* res : {"coarse", "paper", "fine"}) {
      const bool now =
          std::find(o.resolutions.begin(), o.resolutions.end(), res) != o.resolutions.end();
      auto run_now = [&](const nlohmann::json& old_row) { // this invocation's resolution and model
        for (const nlohmann::json& r : rows)
          if (row_resolution(r) == res && row_model(r) == row_model(old_row)) return true;
        return false;
      };
      for (const nlohmann::json& r : kept)
        if (r.is_object() && row_resolution(r) == res && !(now && run_now(r))) all.push_back(r);
      if (now)
        for (const nlohmann::json& r : rows)
          if (row_resolution(r) == res) all.push_back(r);
    }
  }
  return all;
}

// The order of runs in runs.json and speed_accuracy.csv: coarse, paper, fine, then by tag.
std::pair<int, std::string> tag_rank(const std::string& tag) {
  const std::string res = tag.substr(0, tag.find('_'));
  return {res == "coarse" ? 0 : res == "paper" ? 1 : res == "fine" ? 2 : 3, tag};
}

// speed_accuracy.csv, the data of the speed-accuracy chart: errors against DYNA3D and the time
// each run took; the rows of earlier invocations (other resolutions and models) are kept, a run of
// the same tag replaces its row.
std::string speed_accuracy_csv(const TaylorBarStudyOptions& o, const nlohmann::json& runs) {
  const std::string header = "tag,status,particles,quadrature_points,steps,wall_s,"
                             "particle_steps_per_s,length_error_vs_dyna3d,"
                             "radius_error_vs_dyna3d";
  std::vector<std::string> kept;
  {
    std::ifstream in(o.dir + "/speed_accuracy.csv");
    std::string line;
    if (std::getline(in, line) && line == header)
      while (std::getline(in, line)) {
        const std::string tag = line.substr(0, line.find(','));
        bool replaced = false;
        for (const nlohmann::json& r : runs)
          replaced = replaced || r["tag"].get<std::string>() == tag;
        if (!replaced && !line.empty()) kept.push_back(line);
      }
  }
  for (const nlohmann::json& r : runs) {
    const auto& t = r["taylor_bar"];
    const auto& m = r["taylor_bar_model"];
    kept.push_back(r["tag"].get<std::string>() + "," + r["status"].get<std::string>() + "," +
                   std::to_string(m["particles"].get<long>()) + "," +
                   std::to_string(m["quadrature_points"].get<long>()) + "," +
                   std::to_string(r["steps"].get<long>()) + "," +
                   fmt(r["timing"]["wall_s_this_session"].get<double>()) + "," +
                   fmt(r["timing"]["particle_steps_per_s"].get<double>()) + "," +
                   fmt(t["final_length_mm"].get<double>() / dyna_length - 1.0) + "," +
                   fmt(t["impact_face_radius_mm"].get<double>() / dyna_radius - 1.0));
  }
  auto line_rank = [](const std::string& line) { return tag_rank(line.substr(0, line.find(','))); };
  std::stable_sort(kept.begin(), kept.end(), [&](const std::string& a, const std::string& b) {
    return line_rank(a) < line_rank(b);
  });
  std::string csv = header + "\n";
  for (const std::string& line : kept)
    csv += line + "\n";
  return csv;
}

// runs.json: this invocation's runs and, kept from <dir>/runs.json, those of other tags (the --full
// job's paper and fine bars), ordered coarse, paper, fine and by tag within one resolution, so that
// the main job's coarse runs leave the committed paper and fine records as they are.
nlohmann::json merged_runs(const TaylorBarStudyOptions& o, const nlohmann::json& runs) {
  nlohmann::json all = runs;
  std::ifstream in(o.dir + "/runs.json");
  nlohmann::json old;
  if (in) try {
      in >> old;
    } catch (const nlohmann::json::exception&) {
      old = nlohmann::json(); // unreadable: written afresh
    }
  auto tag = [](const nlohmann::json& r) { return r.value("tag", std::string()); };
  if (old.is_array())
    for (const nlohmann::json& r : old)
      if (r.is_object() && std::none_of(runs.begin(), runs.end(),
                                        [&](const nlohmann::json& n) { return tag(n) == tag(r); }))
        all.push_back(r);
  std::vector<nlohmann::json> v(all.begin(), all.end());
  std::stable_sort(v.begin(), v.end(), [&](const auto& a, const auto& b) {
    return tag_rank(tag(a)) < tag_rank(tag(b));
  });
  return nlohmann::json(v);
}

} // namespace

TaylorBarStudy run_taylor_bar_study(const TaylorBarStudyOptions& o) {
  o.validate();
  std::filesystem::create_directories(o.dir);
  nlohmann::json rows = nlohmann::json::array(), runs = nlohmann::json::array();
  for (const std::string& res : o.resolutions) {
    const nlohmann::json s = run_one(o, res, "lagrangian", "stress-points", true);
    runs.push_back(s);
    add_rows(rows, s, res, "Lagrangian kernel, stress points");
  }
  if (o.methods) {
    const std::string res = o.resolutions.front();
    for (const auto& [kernel, integration] :
         {std::pair<std::string, std::string>{"eulerian", "stress-points"},
          {"lagrangian", "nodal"}}) {
      const nlohmann::json s = run_one(o, res, kernel, integration, false);
      runs.push_back(s);
      add_rows(rows, s, res, kernel + " kernel, " + integration + " integration");
    }
  }
  const nlohmann::json all = merged_rows(o, rows);
  nlohmann::json table = {{"source", "Xiao & Yang 2006, section 4.1, Table 1 (Taylor bar); "
                                     "initial kinetic energy 239.8 J from rho pi R^2 L v^2 / 2"},
                          {"rows", all}};
  write_file_atomically(o.dir + "/paper_numbers.json", table.dump(2) + "\n");
  write_file_atomically(o.dir + "/runs.json", merged_runs(o, runs).dump(2) + "\n");
  write_file_atomically(o.dir + "/speed_accuracy.csv", speed_accuracy_csv(o, runs));
  figures::plot_taylor_speed_accuracy(o.dir + "/speed_accuracy.csv", o.dir + "/speed_accuracy");
  return TaylorBarStudy{o.dir};
}

} // namespace mfstab
