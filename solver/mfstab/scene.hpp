// Scene files: a run described in TOML (toml++), with command-line overrides.
//
// A scene is a table of sections (scene, discretisation, material, state, patch, perturbation, bar,
// pulse, plate, run). Values are read with typed accessors that record which keys were used; keys
// that no reader asked for are reported as errors, with the known keys listed, so a misspelt key
// never passes silently. `--set section.key=value` overrides any key, value in TOML syntax
// (numbers, true/false, quoted or bare strings).
#pragma once

#include <toml++/toml.h>

#include <map>
#include <set>
#include <string>
#include <vector>

namespace mfstab {

class Scene {
public:
  /// Parses a file; throws InvalidInput with the file, line and reason on a syntax error.
  static Scene from_file(const std::string& path);
  static Scene from_string(const std::string& text, const std::string& name = "<scene>");

  /// Applies "section.key=value"; throws InvalidInput on a malformed override.
  void set(const std::string& assignment);

  /// A finite number (an integer is taken as a number); throws InvalidInput naming the key for
  /// anything else (inf, nan, a string).
  double number(const std::string& key, double fallback) const;
  /// A finite number in [lo, hi]; throws InvalidInput naming the key and the interval.
  double number(const std::string& key, double fallback, double lo, double hi) const;
  /// An integer in [lo, hi], never truncated or wrapped; throws InvalidInput naming the key and
  /// the interval for a float, a string or a value outside it.
  long integer(const std::string& key, long fallback, long lo, long hi) const;
  bool boolean(const std::string& key, bool fallback) const;
  std::string text(const std::string& key, const std::string& fallback) const;
  /// Whether the scene (or an override) sets the key.
  bool contains(const std::string& key) const { return find(key) != nullptr; }

  /// Throws InvalidInput naming every key in the file that no accessor asked for.
  void reject_unused() const;
  /// Every key with the value used (given or default), for --dry-run and the summary.
  const std::map<std::string, std::string>& used() const { return used_; }
  const std::string& name() const { return name_; }

private:
  toml::table table_;
  std::string name_;
  mutable std::map<std::string, std::string> used_;
  const toml::node* find(const std::string& key) const;
};

} // namespace mfstab
