#include "mfstab/option_source.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

namespace mfstab {

Interval Interval::positive() {
  return {0.0, std::numeric_limits<double>::infinity(), true, true, {}};
}

Interval Interval::any() {
  const double inf = std::numeric_limits<double>::infinity();
  return {-inf, inf, true, true, {}};
}

bool Interval::contains(double v) const {
  return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
}

std::string Interval::text() const {
  if (!lo_open && !hi_open) return num(lo) + " to " + num(hi);
  if (std::isinf(hi)) return std::string(lo_open ? "> " : ">= ") + num(lo);
  return (lo_open ? "(" : "[") + num(lo) + ", " + num(hi) + (hi_open ? ")" : "]");
}

std::string shortest_text(double v) {
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string OptionSource::text(const OptionName& o, const std::string& fallback) const {
  note({&o, OptionUse::Type::text, fallback, ""});
  return text_or(o, fallback);
}

double OptionSource::number(const OptionName& o, double fallback, const Interval& allowed) const {
  const bool unbounded = std::isinf(allowed.lo) && std::isinf(allowed.hi);
  note({&o, OptionUse::Type::number, shortest_text(fallback), unbounded ? "" : allowed.text()});
  const double v = number_or(o, fallback);
  if (!std::isfinite(v))
    throw InvalidInput(spelling(o) + " = " + num(v) + ": must be a finite number");
  if (!allowed.contains(v))
    throw InvalidInput(spelling(o) + " = " + num(v) + ": allowed " + allowed.text() +
                       (allowed.why.empty() ? "" : " (" + std::string(allowed.why) + ")"));
  return v;
}

namespace {

// "2, 3" for a few integers, "2 to 4096" for more.
std::string integers_text(long lo, long hi) {
  if (lo < hi && hi - lo < 3) {
    std::string s = std::to_string(lo);
    for (long i = lo + 1; i <= hi; ++i)
      s += ", " + std::to_string(i);
    return s;
  }
  return std::to_string(lo) + " to " + std::to_string(hi);
}

} // namespace

long OptionSource::integer(const OptionName& o, long fallback, long lo, long hi) const {
  const std::string allowed = integers_text(lo, hi);
  note({&o, OptionUse::Type::integer, std::to_string(fallback), allowed});
  const long v = integer_or(o, fallback);
  if (v < lo || v > hi)
    throw InvalidInput(spelling(o) + " = " + std::to_string(v) + ": allowed " + allowed);
  return v;
}

bool OptionSource::flag(const OptionName& o, bool fallback) const {
  note({&o, OptionUse::Type::flag, fallback ? "true" : "false", ""});
  return flag_or(o, fallback);
}

std::optional<std::vector<double>> OptionSource::numbers(const OptionName& o) const {
  note({&o, OptionUse::Type::numbers, "", ""});
  return numbers_or(o);
}

std::optional<std::vector<double>> OptionSource::numbers_or(const OptionName& o) const {
  if (given(o)) throw InvalidInput(spelling(o) + ": not offered here");
  return std::nullopt;
}

std::string OptionSource::range(const OptionName& o, const std::string& fallback) const {
  note({&o, OptionUse::Type::text, fallback, "lo:hi:n"});
  return range_or(o, fallback);
}

double OptionSource::si_number(const OptionName& o, double fallback,
                               const Interval& allowed) const {
  if (!records_si()) return number(o, fallback, allowed) * o.si_per_unit;
  return number(o, fallback * o.si_per_unit, allowed.scaled(o.si_per_unit));
}

void OptionRecorder::note(const OptionUse& use) const {
  const bool seen = std::any_of(uses_.begin(), uses_.end(),
                                [&](const OptionUse& u) { return u.option == use.option; });
  if (!seen) uses_.push_back(use);
}

} // namespace mfstab
