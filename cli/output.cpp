#include "output.hpp"

#include "version.hpp"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <sstream>

namespace mfstab::cli {

std::string map_csv_header(const MapRequest& request) {
  return request.axis_name(0) + ',' + request.axis_name(1) +
         ",verdict,min_omega2,growth_rate,k1,k2,min_normalised,max_omega,"
         "pol1_re,pol1_im,pol2_re,pol2_im";
}

std::string map_csv(const StabilityMap& map) {
  std::ostringstream s;
  s << map_csv_header(map.request) << '\n';
  const int n1 = map.request.lambda1.n;
  const auto [row0, row1] = map.request.tile_rows();
  for (int i2 = row0; i2 < row1; ++i2)
    for (int i1 = 0; i1 < n1; ++i1) {
      const StateResult<2>& r = map.at(i1, i2);
      s << fmt(map.request.lambda1.value(i1)) << ',' << fmt(map.request.lambda2.value(i2)) << ','
        << to_string(r.verdict) << ',' << fmt(r.min_omega2) << ',' << fmt(r.growth_rate) << ','
        << fmt(r.k_critical(0)) << ',' << fmt(r.k_critical(1)) << ',' << fmt(r.min_normalised)
        << ',' << fmt(r.max_omega) << ',' << fmt(r.polarisation(0).real()) << ','
        << fmt(r.polarisation(0).imag()) << ',' << fmt(r.polarisation(1).real()) << ','
        << fmt(r.polarisation(1).imag()) << '\n';
    }
  return s.str();
}

std::string boundary_csv(const StabilityMap& map) {
  std::ostringstream s;
  const std::string a = map.request.axis_name(0), b = map.request.axis_name(1);
  s << a << "_a," << b << "_a," << a << "_b," << b << "_b\n";
  for (const BoundarySegment& b : map.boundary)
    s << fmt(b.a(0)) << ',' << fmt(b.a(1)) << ',' << fmt(b.b(0)) << ',' << fmt(b.b(1)) << '\n';
  return s.str();
}

std::string boundary_path(const std::string& csv_path) {
  const std::string ext = ".csv";
  std::string stem = csv_path;
  if (stem.size() > ext.size() && stem.compare(stem.size() - ext.size(), ext.size(), ext) == 0)
    stem.resize(stem.size() - ext.size());
  return stem + "_boundary.csv";
}

nlohmann::json provenance(int argc, char** argv) {
  nlohmann::json j;
  j["program"] = "mfstab";
  j["version"] = MFSTAB_VERSION;
  j["git_revision"] = MFSTAB_GIT_REVISION;
  std::string cmd;
  for (int i = 0; i < argc; ++i)
    cmd += (i ? " " : "") + std::string(argv[i]);
  j["command_line"] = cmd;
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  j["created_utc"] = buf;
  return j;
}

} // namespace mfstab::cli
