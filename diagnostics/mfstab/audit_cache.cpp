#include "mfstab/state_auditor.hpp"

#include "mfstab/io/atomic_file.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

namespace mfstab {

namespace {

Verdict verdict_from_code(int c, const std::string& where) {
  switch (c) {
  case 0:
    return Verdict::stable;
  case 1:
    return Verdict::neutral;
  case 2:
    return Verdict::unstable;
  case 3:
    return Verdict::degenerate;
  }
  throw InvalidInput(where + ": verdict code " + std::to_string(c) + ", allowed 0 to 3");
}

} // namespace

// The cache file: a text line naming the format, then little-endian binary: the key's length and
// bytes, the tolerance, the number of states, and per state its rounded F (dim^2 int64), the two
// verdict codes (one byte each), growth rate, min normalised Re(mu), the material's min Q / mu0,
// k (3 doubles) and the length
// and bytes of the degenerate reason. Binary because a run's audit holds thousands of states and
// the cache is read and written on every audit.
namespace {

constexpr const char* cache_format = "mfstab audit cache 3\n";

template <class T>
void put(std::string& out, const T& v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

struct CacheReader {
  const std::string& bytes;
  const std::string& path;
  std::size_t at = 0;
  template <class T>
  T get() {
    T v;
    if (bytes.size() - at < sizeof v) fail();
    std::memcpy(&v, bytes.data() + at, sizeof v);
    at += sizeof v;
    return v;
  }
  std::string text(std::size_t n) {
    if (bytes.size() - at < n) fail();
    at += n;
    return bytes.substr(at - n, n);
  }
  [[noreturn]] void fail() const {
    throw InvalidInput(path + ": a truncated or damaged audit cache; delete it to start afresh");
  }
};

} // namespace

template <int dim>
bool StateAuditor<dim>::load_cache(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string bytes = buffer.str();
  const std::string head(cache_format);
  if (bytes.compare(0, head.size(), head) != 0) {
    if (bytes.rfind("{", 0) == 0) return false; // the JSON cache of earlier versions: analyse again
    if (bytes.rfind("mfstab audit cache ", 0) == 0) return false; // an earlier binary format
    throw InvalidInput(path + ": not an audit cache (no '" + head.substr(0, head.size() - 1) +
                       "' line); delete it to start afresh");
  }
  CacheReader r{bytes, path, head.size()};
  const auto key_size = r.get<std::uint64_t>();
  if (key_size > bytes.size()) r.fail();
  if (r.text(key_size) != key_) return false;
  r.get<double>(); // the tolerance, part of the key
  const auto count = r.get<std::uint64_t>();
  if (count > bytes.size()) r.fail();
  for (std::uint64_t e = 0; e < count; ++e) {
    Key c{};
    for (long& x : c)
      x = long(r.get<std::int64_t>());
    AuditedState s;
    s.verdict = verdict_from_code(r.get<std::uint8_t>(), path);
    s.material = verdict_from_code(r.get<std::uint8_t>(), path);
    s.growth_rate = r.get<double>();
    s.min_normalised = r.get<double>();
    s.material_min_normalised = r.get<double>();
    for (int a = 0; a < 3; ++a)
      s.k_critical(a) = r.get<double>();
    const auto reason_size = r.get<std::uint32_t>();
    s.reason = r.text(reason_size);
    cached_[c] = s;
  }
  if (r.at != bytes.size()) r.fail();
  return true;
}

template <int dim>
void StateAuditor<dim>::save_cache(const std::string& path) const {
  std::string out(cache_format);
  put(out, std::uint64_t(key_.size()));
  out += key_;
  put(out, options_.tolerance);
  put(out, std::uint64_t(cached_.size()));
  for (const auto& [c, s] : cached_) {
    for (const long x : c)
      put(out, std::int64_t(x));
    put(out, std::uint8_t(verdict_code(s.verdict)));
    put(out, std::uint8_t(verdict_code(s.material)));
    put(out, s.growth_rate);
    put(out, s.min_normalised);
    put(out, s.material_min_normalised);
    for (int a = 0; a < 3; ++a)
      put(out, double(s.k_critical(a)));
    put(out, std::uint32_t(s.reason.size()));
    out += s.reason;
  }
  write_file_atomically(path, out);
}

template bool StateAuditor<1>::load_cache(const std::string&);
template bool StateAuditor<2>::load_cache(const std::string&);
template bool StateAuditor<3>::load_cache(const std::string&);
template void StateAuditor<1>::save_cache(const std::string&) const;
template void StateAuditor<2>::save_cache(const std::string&) const;
template void StateAuditor<3>::save_cache(const std::string&) const;

} // namespace mfstab
