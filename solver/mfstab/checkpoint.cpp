#include "mfstab/checkpoint.hpp"

#include "mfstab/io/atomic_file.hpp"

#include "mfstab/types.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

namespace mfstab {

namespace {

// Format version 03: "MFSTCK03", the payload (version 02's, then the history), then the FNV-1a
// 64-bit hash of everything after the magic. Versions 02 (no history) and 01 (no hash) are still
// read, so an interrupted run of an older build resumes.
constexpr char magic[8] = {'M', 'F', 'S', 'T', 'C', 'K', '0', '3'};

std::uint64_t fnv1a(const char* p, std::size_t n) {
  std::uint64_t h = 1469598103934665603ull;
  for (std::size_t i = 0; i < n; ++i)
    h = (h ^ static_cast<unsigned char>(p[i])) * 1099511628211ull;
  return h;
}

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

// A checkpoint being read: every announced size is checked against the bytes left in the file
// before anything is allocated for it, and every failure names the file and the byte offset.
struct Source {
  std::istringstream in;
  std::string path;
  std::uint64_t size = 0;
  [[noreturn]] void fail(const std::string& what) {
    in.clear();
    throw InvalidInput("checkpoint '" + path + "', byte " + std::to_string(offset()) + ": " + what);
  }
  std::uint64_t offset() {
    const auto p = in.tellg();
    return p < 0 ? size : static_cast<std::uint64_t>(p);
  }
  std::uint64_t left() { return size - std::min(size, offset()); }
};

std::uint64_t get_u64(Source& s) {
  std::uint64_t v = 0;
  s.in.read(reinterpret_cast<char*>(&v), sizeof v);
  if (!s.in) s.fail("truncated (expected an 8-byte count)");
  return v;
}
double get_f64(Source& s) {
  double v = 0;
  s.in.read(reinterpret_cast<char*>(&v), sizeof v);
  if (!s.in) s.fail("truncated (expected an 8-byte number)");
  return v;
}
// An announced count of `width`-byte items, at most what the rest of the file can hold.
std::uint64_t get_count(Source& s, std::uint64_t width, const char* what) {
  const std::uint64_t n = get_u64(s);
  if (n > s.left() / width)
    s.fail("announces " + std::to_string(n) + " " + what + ", but only " +
           std::to_string(s.left()) + " bytes follow");
  return n;
}
std::string get_str(Source& s) {
  const std::uint64_t n = get_count(s, 1, "characters");
  std::string str(n, '\0');
  s.in.read(str.data(), static_cast<std::streamsize>(n));
  if (!s.in) s.fail("truncated text");
  return str;
}
std::vector<double> get_vec(Source& s) {
  const std::uint64_t n = get_count(s, sizeof(double), "values");
  std::vector<double> v(n);
  s.in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(double)));
  if (!s.in) s.fail("truncated values");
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
  put_vec(o, c.history.data(), c.history.size());
  std::string bytes = o.str();
  const std::uint64_t h = fnv1a(bytes.data() + sizeof magic, bytes.size() - sizeof magic);
  bytes.append(reinterpret_cast<const char*>(&h), sizeof h);
  write_file_atomically(path, bytes);
}

Checkpoint load_checkpoint(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw std::runtime_error("cannot read checkpoint '" + path + "'");
  std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  const std::string head = bytes.substr(0, 8);
  if (head != std::string(magic, 8) && head != "MFSTCK02" && head != "MFSTCK01")
    throw InvalidInput("'" + path + "' is not an mfstab checkpoint (no MFSTCK01/02/03 header)");
  if (head != "MFSTCK01") {
    std::uint64_t h = 0;
    if (bytes.size() < 16) throw InvalidInput("checkpoint '" + path + "' is truncated");
    std::copy_n(bytes.data() + bytes.size() - 8, 8, reinterpret_cast<char*>(&h));
    bytes.resize(bytes.size() - 8);
    if (fnv1a(bytes.data() + 8, bytes.size() - 8) != h)
      throw InvalidInput("checkpoint '" + path +
                         "': checksum mismatch, the file is damaged; remove it to start afresh");
  }
  Source in{std::istringstream(bytes, std::ios::binary), path, bytes.size()};
  in.in.seekg(8);
  Checkpoint c;
  c.fingerprint = get_str(in);
  const std::uint64_t step = get_u64(in);
  if (step > (1ull << 62)) in.fail("step " + std::to_string(step) + " out of range");
  c.step = static_cast<long>(step);
  c.t = get_f64(in);
  c.dt = get_f64(in);
  if (!std::isfinite(c.t) || !std::isfinite(c.dt) || !(c.dt > 0.0))
    in.fail("time " + num(c.t) + " s, step " + num(c.dt) + " s: must be finite, the step > 0");
  c.x = to_eigen(get_vec(in));
  c.v = to_eigen(get_vec(in));
  c.a = to_eigen(get_vec(in));
  c.scalars = get_vec(in);
  const std::uint64_t ns = get_count(in, 8, "series");
  for (std::uint64_t k = 0; k < ns; ++k)
    c.series.push_back(get_vec(in));
  const std::uint64_t nt = get_count(in, 8, "texts");
  for (std::uint64_t k = 0; k < nt; ++k)
    c.texts.push_back(get_str(in));
  if (head == std::string(magic, 8)) c.history = get_vec(in);
  return c;
}

} // namespace mfstab
