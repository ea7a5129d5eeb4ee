// mfstab-mpi: `mfstab map` across MPI processes and hosts (Debian's OpenMPI).
//
// Sample run:
//   mpirun -np 4 build/cli/mfstab-mpi map --kernel eulerian --lambda1 0.5:3:101 --lambda2 0.5:3:101
//          --output eul.csv
//
// Steps: (1) every rank parses the same options; (2) rank r computes tile r of n (a block of
// lambda2 rows, as `mfstab map --tile r/n`), on --threads threads; (3) rank 0 gathers the tiles'
// rows, locates the boundary, compares with the exact domain and writes the same files as the
// serial command, byte for byte the same CSV and boundary.
#include "map_runs.hpp"
#include "options.hpp"
#include "output.hpp"
#include "usage_error.hpp"
#include "version.hpp"

#include <CLI/CLI.hpp>
#include <mpi.h>

#include <iostream>

namespace {

int run(int argc, char** argv, int rank, int size) {
  using namespace mfstab;
  using namespace mfstab::cli;
  CLI::App app{
      "mfstab-mpi: mfstab map split over MPI processes; output identical to the serial map"};
  app.require_subcommand(1);
  DiscretisationOptions disc;
  MaterialOptions mat;
  AnalysisOptions an;
  MapGridOptions grid;
  grid.default_threads = 1;
  std::string output;
  CLI::App* map = app.add_subcommand("map", "stable-domain map (the options of mfstab map)");
  add_discretisation_options(*map, disc);
  add_material_options(*map, mat);
  add_analysis_options(*map, an);
  add_map_grid_options(*map, grid);
  map->add_option("--output", output, "CSV file of states (written by rank 0)")->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return rank == 0 ? report_parse_error("mfstab-mpi", app, e) : (e.get_exit_code() == 0 ? 0 : 2);
  }
  try {
    const DiscretisationSpec spec = disc.to_spec(2);
    const Material material = mat.to_material();
    const StabilityOptions options = an.to_options();
    MapRequest request = grid.to_request();
    request.tile_index = rank;
    request.tile_count = size;
    request.validate();
    const MapRun r = run_map_with_progress(spec, material, options, request);
    std::string rows = map_csv(r.map);
    const std::string header = rows.substr(0, rows.find('\n') + 1);
    rows.erase(0, header.size());
    // gather every tile's rows on rank 0, in rank order
    const int len = static_cast<int>(rows.size());
    std::vector<int> lens(size), offsets(size);
    MPI_Gather(&len, 1, MPI_INT, lens.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
    std::string all;
    if (rank == 0) {
      int total = 0;
      for (int i = 0; i < size; ++i)
        offsets[i] = total, total += lens[i];
      all.resize(total);
    }
    MPI_Gatherv(rows.data(), len, MPI_CHAR, all.data(), lens.data(), offsets.data(), MPI_CHAR, 0,
                MPI_COMM_WORLD);
    if (rank != 0) return 0;
    StabilityMap whole;
    whole.request = request;
    whole.request.tile_index = 0;
    whole.request.tile_count = 1;
    whole.states.resize(static_cast<std::size_t>(request.lambda1.n) * request.lambda2.n);
    if (read_verdicts(all, whole, 0) != whole.states.size())
      throw InvalidInput("the gathered tiles do not cover the grid");
    nlohmann::json j = provenance(argc, argv);
    j["what"] = "stable-domain map of a meshfree discretisation";
    j["discretisation"] = to_json(spec);
    j["material"] = to_json(material);
    j["analysis"] = to_json(options);
    j["grid"] = to_json(whole.request);
    j["mpi_processes"] = size;
    const double area = finish_joined_map(whole, header + all, spec, material, options, j, output);
    std::cout << "mfstab-mpi map: " << whole.states.size() << " states on " << size
              << " processes; " << whole.boundary.size()
              << " boundary segments; misclassified area " << fmt(area) << "; wrote " << output
              << "\n";
    return 0;
  } catch (const mfstab::InvalidInput& e) {
    if (rank == 0) std::cerr << "mfstab-mpi: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "mfstab-mpi (rank " << rank << "): error: " << e.what() << "\n";
    return 1;
  }
}

} // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const int status = run(argc, argv, rank, size);
  int worst = 0;
  MPI_Allreduce(&status, &worst, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  MPI_Finalize();
  return worst;
}
