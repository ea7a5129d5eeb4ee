// Bad input refused where it enters (issue 15): scene numbers finite and integers in range (never
// wrapped), map ranges naming the end at fault, the model-size budget, Gmsh and checkpoint readers
// refusing absurd announced counts, and a run folder holding another run.
#include "mfstab/checkpoint.hpp"
#include "mfstab/input_checks.hpp"
#include "mfstab/io/gmsh_reader.hpp"
#include "mfstab/run.hpp"
#include "mfstab/solver_scene_kinds.hpp"
#include "mfstab/stability_map.hpp"

#include <catch2/catch.hpp>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

using namespace mfstab;

namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("mfstab_checks_" + name + "_" + std::to_string(::getpid())))
      .string();
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Scene small_bar() {
  return Scene::from_string("[scene]\nkind = \"bar\"\ndimension = 1\n[material]\nname = "
                            "\"neo-hookean\"\n[bar]\ncells = 40\n[run]\nvtk = false\nend_time = "
                            "1e-6\n",
                            "bar");
}

} // namespace

TEST_CASE("scene numbers must be finite and integers in range, never truncated") {
  for (const char* a : {"run.end_time=inf", "run.end_time=nan", "run.dt=nan", "run.dt=-inf"}) {
    Scene s = small_bar();
    s.set(a);
    const std::string key = std::string(a).substr(0, std::string(a).find('='));
    INFO(a);
    CHECK_THROWS_WITH(read_run(s, "out"),
                      Catch::Contains(key + " = ") && Catch::Contains("must be a finite number"));
  }
  Scene s = small_bar();
  s.set("bar.cells=4294967316");
  CHECK_THROWS_WITH(s.integer("bar.cells", 400, 20, 2000000000L),
                    Catch::Contains("bar.cells = 4294967316: allowed 20 to 2000000000"));
  s.set("bar.cells=40.5");
  CHECK_THROWS_WITH(s.integer("bar.cells", 400, 20, 2000000000L),
                    Catch::Contains("bar.cells must be an integer"));
  s.set("bar.cells=41");
  CHECK(s.integer("bar.cells", 400, 20, 2000000000L) == 41);
  CHECK(s.number("bar.cells", 1.0, 0.0, 100.0) == 41.0); // an integer is a number
  CHECK_THROWS_WITH(s.number("bar.cells", 1.0, 0.0, 10.0), Catch::Contains("allowed 0 to 10"));
}

TEST_CASE("a scene beyond the machine's memory is refused before it is built") {
  RunOptions o;
  o.dry_run = true;
  Scene bar = small_bar();
  bar.set("bar.cells=2000000000");
  CHECK_THROWS_WITH(run_scene(bar, o, solver_scene_kinds()),
                    Catch::Contains("bar.cells = 2000000000: the model needs about"));
  Scene plate = Scene::from_string("[scene]\nkind = \"plate\"\n[plate]\ncells1 = 100000\n"
                                   "cells2 = 100000\n",
                                   "plate");
  CHECK_THROWS_WITH(run_scene(plate, o, solver_scene_kinds()),
                    Catch::Contains("plate.cells1 x cells2 = 100000 x 100000") &&
                        Catch::Contains("GB, more than this machine's memory"));
  CHECK(machine_memory_bytes() > 0);
  CHECK_NOTHROW(require_memory(1e6, "small"));
  CHECK_THROWS_WITH(require_memory(1e30, "huge"), Catch::Contains("huge: the model needs"));
}

TEST_CASE("map ranges name the end at fault, and a map grid is budgeted") {
  CHECK_THROWS_WITH(GridRange::parse("1:nan:3", "--lambda1"),
                    Catch::Contains("--lambda1 upper end nan"));
  CHECK_THROWS_WITH(GridRange::parse("1:1e300:3", "--lambda1"),
                    Catch::Contains("--lambda1 upper end 1e+300"));
  CHECK_THROWS_WITH(GridRange::parse("nan:2:3", "--lambda1"),
                    Catch::Contains("--lambda1 lower end nan"));
  CHECK_THROWS_WITH(GridRange::parse("-1:inf:3", "--gamma", false),
                    Catch::Contains("--gamma upper end inf"));
  CHECK(GridRange::parse("-0.5:0.5:3", "--gamma", false).hi == 0.5);
  MapRequest r = square_request(1.0, 2.0, 100000, 1e-3, 1);
  CHECK_THROWS_WITH(r.validate(), Catch::Contains("grid of 100000 x 100000 states") &&
                                      Catch::Contains("the model needs about"));
  CHECK_THROWS_WITH(require_stretch(1e200, "--lambda1"), Catch::Contains("--lambda1 = 1e+200"));
}

TEST_CASE("the Gmsh reader refuses absurd announced counts with file and line") {
  auto write = [](const std::string& name, const std::string& text) {
    const std::string p = temp_path(name) + ".msh";
    std::ofstream(p) << text;
    return p;
  };
  const std::string head = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 3 1 3\n2 1 0 ";
  const std::string tail = "\n1\n2\n3\n0 0 0\n1 0 0\n0 1 0\n$EndNodes\n";
  for (const char* n : {"2000000000", "-5"}) {
    const std::string p =
        write(std::string("nodes") + (n[0] == '-' ? "neg" : "big"), head + n + tail);
    INFO(n);
    CHECK_THROWS_WITH(read_gmsh<2>(p), Catch::Contains(p + "', line 6: announces " +
                                                       std::string(n) + " nodes in a block"));
    std::filesystem::remove(p);
  }
}

TEST_CASE("a checkpoint announcing more values than its file holds is refused") {
  const std::string p = temp_path("ck") + ".bin";
  {
    std::ofstream o(p, std::ios::binary);
    o.write("MFSTCK01", 8);
    const std::uint64_t zero = 0, n = 1ull << 31;
    const double t = 0.0, dt = 1e-6;
    o.write(reinterpret_cast<const char*>(&zero), 8); // fingerprint ""
    o.write(reinterpret_cast<const char*>(&zero), 8); // step
    o.write(reinterpret_cast<const char*>(&t), 8);
    o.write(reinterpret_cast<const char*>(&dt), 8);
    o.write(reinterpret_cast<const char*>(&n), 8); // x: 2^31 values, none follow
  }
  CHECK_THROWS_WITH(load_checkpoint(p), Catch::Contains("checkpoint '" + p +
                                                        "', byte 48: announces 2147483648 values"));
  std::filesystem::remove(p);
}

TEST_CASE("a run folder holding a finished run is refused unless overwrite") {
  const std::string dir = temp_path("rerun");
  std::filesystem::remove_all(dir);
  RunOptions o;
  o.output_dir = dir;
  const RunResult first = run_scene(small_bar(), o, solver_scene_kinds());
  REQUIRE(first.status == RunResult::Status::finished);
  const std::string series = slurp(dir + "/time_series.csv");
  CHECK_THROWS_WITH(run_scene(small_bar(), o, solver_scene_kinds()),
                    Catch::Contains("holds another run") && Catch::Contains("--overwrite"));
  CHECK(slurp(dir + "/time_series.csv") == series); // untouched
  std::ofstream(dir + "/particles_000099.vtu") << "stale";
  o.overwrite = true;
  const RunResult again = run_scene(small_bar(), o, solver_scene_kinds());
  CHECK(again.status == RunResult::Status::finished);
  CHECK(slurp(dir + "/time_series.csv") == series); // the same run, bit for bit
  CHECK(!std::filesystem::exists(dir + "/particles_000099.vtu"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("a checkpoint carries a version and a checksum") {
  const std::string p = temp_path("sum") + ".bin";
  Checkpoint c;
  c.fingerprint = "scene";
  c.step = 7, c.t = 1e-3, c.dt = 1e-6;
  c.x = Eigen::VectorXd::LinSpaced(5, 0.0, 1.0), c.v = c.x, c.a = c.x;
  c.scalars = {1.0, 2.0};
  c.texts = {"a,b\n"};
  c.history = {1.0, 0.0, 0.5};
  save_checkpoint(p, c);
  const Checkpoint back = load_checkpoint(p);
  CHECK(back.x == c.x);
  CHECK(back.texts == c.texts);
  CHECK(back.history == c.history);
  CHECK(slurp(p).substr(0, 8) == "MFSTCK03");
  std::string bytes = slurp(p);
  bytes[60] ^= 1; // one bit of x
  std::ofstream(p, std::ios::binary) << bytes;
  CHECK_THROWS_WITH(load_checkpoint(p), Catch::Contains("checksum mismatch"));
  std::filesystem::remove(p);
}
