// Options read by name from wherever the user wrote them: a scene file (kernel = "eulerian" in
// [discretisation]), the command line (--kernel eulerian), Python keyword arguments
// (kernel="eulerian") or a sidecar record ("kernel": "eulerian" in a map's .csv.json). Each option
// set (DiscretisationSpec, Material, StabilityOptions, a map's grid, ...) has one reader written
// against OptionSource, so its keys, defaults, allowed ranges and messages exist once; each source
// has one adapter. Every error names the option as the user wrote it in that source:
// "--kernel", "scene.toml: discretisation.kernel", "kernel", "discretisation.kernel" (a sidecar,
// whose file the caller adds).
//
//   inline constexpr OptionName support{"support", "discretisation.support", "support_ratio",
//                                       "support ratio R0/h"};
//   double r = source.number(support, 2.0, Interval::left_open(1.0, 10.0));
//   // --support 20  ->  InvalidInput "--support = 20: allowed (1, 10]"
#pragma once

#include "mfstab/enum_names.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mfstab {

/// One option's names in the sources; an empty name: that source does not offer the option.
struct OptionName {
  std::string_view key = {};  // Python keyword; the command line's flag is --key, '_' written '-'
  std::string_view toml = {}; // scene key, section.key
  std::string_view json = {}; // key in its sidecar record
  std::string_view help = {}; // one line for --help (it may name other options' flags)
  /// SI per unit the user writes (MPa: 1e6); sidecars record SI. See OptionSource::si_number.
  double si_per_unit = 1.0;
  /// A sidecar written before the option existed lacks it: the default is taken.
  bool json_optional = false;
};

/// The allowed values of a number: lo to hi, each end closed or open, and why (for the message).
struct Interval {
  double lo, hi;
  bool lo_open = false, hi_open = false;
  std::string_view why = {}; // "R0 <= h leaves a particle without neighbours"
  static Interval closed(double lo, double hi, std::string_view why = {}) {
    return {lo, hi, false, false, why};
  }
  static Interval left_open(double lo, double hi, std::string_view why = {}) {
    return {lo, hi, true, false, why};
  }
  static Interval positive(); // (0, inf)
  static Interval any();      // every finite number
  bool contains(double v) const;
  /// "0 to 10" (closed), "(1, 10]", "> 0" (open, unbounded above).
  std::string text() const;
  Interval scaled(double factor) const { return {lo * factor, hi * factor, lo_open, hi_open, why}; }
};

/// What a reader asked of a source: for the command line's registration and the Python
/// signatures, which are made from the readers themselves (OptionRecorder).
struct OptionUse {
  enum class Type { text, number, integer, flag, numbers };
  const OptionName* option = nullptr;
  Type type = Type::text;
  std::string fallback; // the default as text: "lagrangian", "2", "0.001", "false"
  std::string allowed;  // "lagrangian, eulerian" | "(1, 10]" | ""
};

class OptionSource {
public:
  virtual ~OptionSource() = default;

  /// Whether this source has a name for the option (a sidecar has no --no-refine).
  virtual bool offers(const OptionName& o) const = 0;
  /// Whether the user gave the option.
  virtual bool given(const OptionName& o) const = 0;
  /// The option as the user wrote it here, for messages: "--kernel", "kernel", ...
  virtual std::string spelling(const OptionName& o) const = 0;

  /// The value or, when not given, the fallback; a value of the wrong type is refused naming the
  /// option. Numbers are finite.
  std::string text(const OptionName& o, const std::string& fallback) const;
  double number(const OptionName& o, double fallback, const Interval& allowed) const;
  long integer(const OptionName& o, long fallback, long lo, long hi) const;
  bool flag(const OptionName& o, bool fallback) const;
  /// A list of numbers ("1,0,0,1" on the command line, an array in Python), if given.
  std::optional<std::vector<double>> numbers(const OptionName& o) const;
  /// A grid range "lo:hi:n" (Python also takes a (lo, hi, n) tuple), as text.
  std::string range(const OptionName& o, const std::string& fallback) const;
  /// A quantity in SI: the user writes it in the option's unit (moduli in MPa), checked against
  /// `allowed` in that unit; a sidecar records it in SI.
  double si_number(const OptionName& o, double fallback, const Interval& allowed) const;
  template <class E>
  E choice(const OptionName& o, E fallback) const {
    note({&o, OptionUse::Type::text, to_string(fallback), allowed_names<E>()});
    return parse_enum<E>(text_or(o, to_string(fallback)), spelling(o));
  }

protected:
  virtual std::string text_or(const OptionName& o, const std::string& fallback) const = 0;
  virtual double number_or(const OptionName& o, double fallback) const = 0;
  virtual long integer_or(const OptionName& o, long fallback) const = 0;
  virtual bool flag_or(const OptionName& o, bool fallback) const = 0;
  virtual std::optional<std::vector<double>> numbers_or(const OptionName& o) const;
  virtual std::string range_or(const OptionName& o, const std::string& fallback) const {
    return text_or(o, fallback);
  }
  /// Whether numbers come in SI rather than in the option's unit (sidecars).
  virtual bool records_si() const { return false; }
  /// Told of every option a reader asks for (OptionRecorder keeps them).
  virtual void note(const OptionUse&) const {}
};

/// The source that gives every default and keeps what was asked, in order (each option once):
/// running a reader on it lists the options of its set that the command line and Python offer
/// (those with a key).
class OptionRecorder : public OptionSource {
public:
  bool offers(const OptionName& o) const override { return !o.key.empty(); }
  bool given(const OptionName&) const override { return false; }
  std::string spelling(const OptionName& o) const override { return std::string(o.key); }
  const std::vector<OptionUse>& uses() const { return uses_; }

protected:
  std::string text_or(const OptionName&, const std::string& fallback) const override {
    return fallback;
  }
  double number_or(const OptionName&, double fallback) const override { return fallback; }
  long integer_or(const OptionName&, long fallback) const override { return fallback; }
  bool flag_or(const OptionName&, bool fallback) const override { return fallback; }
  void note(const OptionUse& use) const override;

private:
  mutable std::vector<OptionUse> uses_;
};

/// A number as the shortest text that reads back to it ("0.001", "2", "1e-06").
std::string shortest_text(double v);

} // namespace mfstab
