#include "mfstab/map_csv.hpp"

#include <cstdio>
#include <sstream>

namespace mfstab {

std::string map_csv_header(const MapRequest& request) {
  return request.axis_name(0) + ',' + request.axis_name(1) +
         ",verdict,min_omega2,growth_rate,k1,k2,min_normalised,max_omega,"
         "pol1_re,pol1_im,pol2_re,pol2_im";
}

std::string map_csv(const StabilityMap& map, const std::string& header) {
  std::ostringstream s;
  s << (header.empty() ? map_csv_header(map.request) : header) << '\n';
  const int n1 = map.request.lambda1.n;
  const std::pair<int, int> rows = map.request.tile_rows();
  const int row0 = rows.first, row1 = rows.second;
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

namespace {

nlohmann::json column(const std::string& name, const std::string& unit,
                      const std::string& meaning) {
  return {{"name", name}, {"unit", unit}, {"meaning", meaning}};
}

nlohmann::json axis_columns(const MapRequest& r) {
  return {column(r.axis_name(0), "1", "stretch along the first stretch axis"),
          r.axes == MapAxes::stretches
              ? column("lambda2", "1", "stretch along the second stretch axis")
              : column("gamma", "1", "simple shear F12 superposed on the stretch"),
          column("verdict", "",
                 "stable | neutral | unstable | degenerate (why: the sidecar's "
                 "degenerate_states)")};
}

} // namespace

nlohmann::json map_columns(const MapRequest& r) {
  nlohmann::json c = axis_columns(r);
  for (const nlohmann::json& x :
       {column("min_omega2", "rad^2/s^2", "min over the zone of Re(mu)/(rho0 V0), eq. 9"),
        column("growth_rate", "1/s", "max Im(omega) over the zone (0 unless unstable)"),
        column("k1", "rad/m", "critical wave vector: fastest-growing, or the minimiser of r"),
        column("k2", "rad/m", "second component of the critical wave vector"),
        column("min_normalised", "1", "min over the zone of r = Re(mu)/(mu0 V0 |k|^2)"),
        column("max_omega", "rad/s", "max |omega| over the sampled zone"),
        column("pol1_re", "1", "polarisation at the critical k, real part of component 1"),
        column("pol1_im", "1", "imaginary part of component 1"),
        column("pol2_re", "1", "real part of component 2"),
        column("pol2_im", "1", "imaginary part of component 2")})
    c.push_back(x);
  return c;
}

std::string exact_csv_header(const MapRequest& r) {
  return r.axis_name(0) + ',' + r.axis_name(1) +
         ",verdict,min_Q_over_rho0,growth_per_kappa,N1,N2,min_Q_over_mu0,unused,"
         "g1_re,g1_im,g2_re,g2_im";
}

nlohmann::json exact_columns(const MapRequest& r) {
  nlohmann::json c = axis_columns(r);
  for (const nlohmann::json& x :
       {column("min_Q_over_rho0", "m^2/s^2",
               "min over directions N of the acoustic tensor's least eigenvalue / rho0 (omega^2 "
               "per kappa^2)"),
        column("growth_per_kappa", "m/s", "sqrt(-min Q / rho0): Im omega per wave number"),
        column("N1", "1", "critical unit direction N, component 1"),
        column("N2", "1", "component 2"),
        column("min_Q_over_mu0", "1", "min Q / mu0 (mu0: small-strain shear modulus)"),
        column("unused", "", "always 0 (the column of max_omega in a method map)"),
        column("g1_re", "1", "polarisation (eigenvector of Q(N)), component 1"),
        column("g1_im", "1", "always 0"), column("g2_re", "1", "component 2"),
        column("g2_im", "1", "always 0")})
    c.push_back(x);
  return c;
}

nlohmann::json degenerate_states(const StabilityMap& map, std::size_t limit) {
  nlohmann::json list = nlohmann::json::array();
  const int n1 = map.request.lambda1.n;
  const std::pair<int, int> rows = map.request.tile_rows();
  const int row0 = rows.first, row1 = rows.second;
  for (int i2 = row0; i2 < row1 && list.size() < limit; ++i2)
    for (int i1 = 0; i1 < n1 && list.size() < limit; ++i1) {
      const StateResult<2>& r = map.at(i1, i2);
      if (r.verdict == Verdict::degenerate)
        list.push_back({{map.request.axis_name(0), map.request.lambda1.value(i1)},
                        {map.request.axis_name(1), map.request.lambda2.value(i2)},
                        {"reason", r.reason}});
    }
  return list;
}

std::string map_vti(const StabilityMap& map) {
  const MapRequest& r = map.request;
  const std::pair<int, int> rows = r.tile_rows();
  const int row0 = rows.first, row1 = rows.second;
  const int n1 = r.lambda1.n;
  std::ostringstream s;
  s.precision(12);
  s << "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"0.1\" "
       "byte_order=\"LittleEndian\">\n<ImageData WholeExtent=\"0 "
    << n1 - 1 << ' ' << row0 << ' ' << row1 - 1 << " 0 0\" Origin=\"" << r.lambda1.lo << ' '
    << r.lambda2.lo << " 0\" Spacing=\"" << (n1 > 1 ? r.lambda1.step() : 1.0) << ' '
    << (r.lambda2.n > 1 ? r.lambda2.step() : 1.0) << " 1\">\n<Piece Extent=\"0 " << n1 - 1 << ' '
    << row0 << ' ' << row1 - 1 << " 0 0\">\n<PointData Scalars=\"verdict_code\">\n";
  auto array = [&](const char* name, const char* type, auto value) {
    s << "<DataArray type=\"" << type << "\" Name=\"" << name << "\" format=\"ascii\">\n";
    for (int i2 = row0; i2 < row1; ++i2)
      for (int i1 = 0; i1 < n1; ++i1)
        s << value(map.at(i1, i2)) << ' ';
    s << "\n</DataArray>\n";
  };
  array("verdict_code", "Int32",
        [](const StateResult<2>& x) { return static_cast<int>(x.verdict); });
  array("in_stable_domain", "Int32",
        [](const StateResult<2>& x) { return int(in_stable_domain(x.verdict)); });
  array("growth_rate", "Float64", [](const StateResult<2>& x) { return x.growth_rate; });
  array("min_normalised", "Float64", [](const StateResult<2>& x) { return x.min_normalised; });
  array("min_omega2", "Float64", [](const StateResult<2>& x) { return x.min_omega2; });
  array("k1", "Float64", [](const StateResult<2>& x) { return x.k_critical(0); });
  array("k2", "Float64", [](const StateResult<2>& x) { return x.k_critical(1); });
  s << "</PointData>\n</Piece>\n</ImageData>\n</VTKFile>\n";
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

} // namespace mfstab
