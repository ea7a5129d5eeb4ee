// What every output of the program records: the provenance (program, version, git revision,
// command line, time); the map's files are the analysis' (map_csv.hpp, map_job.hpp).
#pragma once

#include "mfstab/io/atomic_file.hpp"
#include "mfstab/map_csv.hpp"

#include <nlohmann/json.hpp>

namespace mfstab::cli {

using mfstab::write_file_atomically;

/// The provenance every sidecar records: program, version, git revision, command line, time.
nlohmann::json provenance(int argc, char** argv);

/// The provenance keys summary.json records (RunOptions::provenance).
nlohmann::json run_provenance(int argc, char** argv);

} // namespace mfstab::cli
