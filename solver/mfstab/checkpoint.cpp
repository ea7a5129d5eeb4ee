#include "mfstab/checkpoint.hpp"

#include "mfstab/atomic_file.hpp"

#include <cstdint>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace mfstab {

namespace {

constexpr char magic[8] = {'M', 'F', 'S', 'T', 'C', 'K', '0', '1'};

void put_u64(std::ostream& o, std::uint64_t v) {
  o.write(reinterpret_cast<const char*>(&v), sizeof v);
}
void put_f64(std::ostream& o, double v) {
  o.write(reinterpret_cast<const char*>(&v), sizeof v);
}
void put_str(std::ostream& o, const std::string& s) {
  put_u64(o, s.size());
  o.write(s.data(), static_cast<std::streamsize>(s.size()));
}
void put_vec(std::ostream& o, const double* p, std::size_t n) {
  put_u64(o, n);
  o.write(reinterpret_cast<const char*>(p), static_cast<std::streamsize>(n * sizeof(double)));
}

std::uint64_t get_u64(std::istream& i) {
  std::uint64_t v = 0;
  i.read(reinterpret_cast<char*>(&v), sizeof v);
  if (!i) throw std::runtime_error("truncated checkpoint");
  return v;
}
double get_f64(std::istream& i) {
  double v = 0;
  i.read(reinterpret_cast<char*>(&v), sizeof v);
  if (!i) throw std::runtime_error("truncated checkpoint");
  return v;
}
std::string get_str(std::istream& i) {
  const std::uint64_t n = get_u64(i);
  if (n > (1ull << 32)) throw std::runtime_error("corrupt checkpoint");
  std::string s(n, '\0');
  i.read(s.data(), static_cast<std::streamsize>(n));
  if (!i) throw std::runtime_error("truncated checkpoint");
  return s;
}
std::vector<double> get_vec(std::istream& i) {
  const std::uint64_t n = get_u64(i);
  if (n > (1ull << 32)) throw std::runtime_error("corrupt checkpoint");
  std::vector<double> v(n);
  i.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(double)));
  if (!i) throw std::runtime_error("truncated checkpoint");
  return v;
}
Eigen::VectorXd to_eigen(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

} // namespace

void save_checkpoint(const std::string& path, const Checkpoint& c) {
  std::ostringstream o(std::ios::binary);
  o.write(magic, sizeof magic);
  put_str(o, c.fingerprint);
  put_u64(o, static_cast<std::uint64_t>(c.step));
  put_f64(o, c.t);
  put_f64(o, c.dt);
  put_vec(o, c.x.data(), c.x.size());
  put_vec(o, c.v.data(), c.v.size());
  put_vec(o, c.a.data(), c.a.size());
  put_vec(o, c.scalars.data(), c.scalars.size());
  put_u64(o, c.series.size());
  for (const auto& s : c.series)
    put_vec(o, s.data(), s.size());
  put_u64(o, c.texts.size());
  for (const auto& s : c.texts)
    put_str(o, s);
  write_file_atomically(path, o.str());
}

Checkpoint load_checkpoint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read checkpoint '" + path + "'");
  char m[8];
  in.read(m, sizeof m);
  if (!in || std::string(m, 8) != std::string(magic, 8))
    throw std::runtime_error("'" + path + "' is not an mfstab checkpoint");
  Checkpoint c;
  c.fingerprint = get_str(in);
  c.step = static_cast<long>(get_u64(in));
  c.t = get_f64(in);
  c.dt = get_f64(in);
  c.x = to_eigen(get_vec(in));
  c.v = to_eigen(get_vec(in));
  c.a = to_eigen(get_vec(in));
  c.scalars = get_vec(in);
  const std::uint64_t ns = get_u64(in);
  for (std::uint64_t k = 0; k < ns; ++k)
    c.series.push_back(get_vec(in));
  const std::uint64_t nt = get_u64(in);
  for (std::uint64_t k = 0; k < nt; ++k)
    c.texts.push_back(get_str(in));
  return c;
}

} // namespace mfstab
