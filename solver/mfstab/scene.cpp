#include "mfstab/scene.hpp"

#include "mfstab/types.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>

namespace mfstab {

namespace {

std::string describe(const toml::parse_error& e, const std::string& name) {
  std::ostringstream s;
  s << name << ":" << e.source().begin.line << ":" << e.source().begin.column << ": "
    << e.description();
  return s.str();
}

void collect_keys(const toml::table& t, const std::string& prefix, std::vector<std::string>& out) {
  for (const auto& [k, v] : t) {
    const std::string key =
        prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const toml::table* sub = v.as_table())
      collect_keys(*sub, key, out);
    else
      out.push_back(key);
  }
}

} // namespace

Scene Scene::from_file(const std::string& path) {
  Scene s;
  s.name_ = path;
  try {
    s.table_ = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw InvalidInput("scene " + describe(e, path));
  }
  return s;
}

Scene Scene::from_string(const std::string& text, const std::string& name) {
  Scene s;
  s.name_ = name;
  try {
    s.table_ = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    throw InvalidInput("scene " + describe(e, name));
  }
  return s;
}

void Scene::set(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InvalidInput("--set '" + assignment + "': expected section.key=value");
  const std::string key = assignment.substr(0, eq), value = assignment.substr(eq + 1);
  const auto dot = key.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == key.size() ||
      key.find('.', dot + 1) != std::string::npos)
    throw InvalidInput("--set key '" + key +
                       "': expected section.key (one dot), e.g. state.lambda1");
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    try { // a bare word is taken as a string
      parsed = toml::parse("v = \"" + value + "\"");
    } catch (const toml::parse_error& e) {
      throw InvalidInput("--set " + key + ": value '" + value + "' is not a TOML value");
    }
  }
  const std::string section = key.substr(0, dot), leaf = key.substr(dot + 1);
  if (!table_.contains(section)) table_.insert(section, toml::table{});
  toml::table* sec = table_[section].as_table();
  if (!sec) throw InvalidInput("--set " + key + ": '" + section + "' is not a section");
  sec->insert_or_assign(leaf, *parsed["v"].node());
}

const toml::node* Scene::find(const std::string& key) const {
  return table_.at_path(key).node();
}

double Scene::number(const std::string& key, double fallback) const {
  const toml::node* n = find(key);
  double v = fallback;
  if (n) {
    if (auto d = n->value<double>())
      v = *d;
    else
      throw InvalidInput(name_ + ": " + key + " must be a number");
    if (!std::isfinite(v))
      throw InvalidInput(name_ + ": " + key + " = " + num(v) + ": must be a finite number");
  }
  used_[key] = num(v);
  return v;
}

double Scene::number(const std::string& key, double fallback, double lo, double hi) const {
  const double v = number(key, fallback);
  if (!(v >= lo && v <= hi))
    throw InvalidInput(name_ + ": " + key + " = " + num(v) + ": allowed " + num(lo) + " to " +
                       num(hi));
  return v;
}

long Scene::integer(const std::string& key, long fallback, long lo, long hi) const {
  const toml::node* n = find(key);
  std::int64_t v = fallback;
  const std::string allowed = ": allowed " + std::to_string(lo) + " to " + std::to_string(hi);
  if (n) {
    if (!n->is_integer()) throw InvalidInput(name_ + ": " + key + " must be an integer" + allowed);
    v = n->as_integer()->get();
  }
  if (v < lo || v > hi)
    throw InvalidInput(name_ + ": " + key + " = " + std::to_string(v) + allowed);
  used_[key] = std::to_string(v);
  return static_cast<long>(v);
}

bool Scene::boolean(const std::string& key, bool fallback) const {
  const toml::node* n = find(key);
  bool v = fallback;
  if (n) {
    if (auto b = n->value<bool>())
      v = *b;
    else
      throw InvalidInput(name_ + ": " + key + " must be true or false");
  }
  used_[key] = v ? "true" : "false";
  return v;
}

std::string Scene::text(const std::string& key, const std::string& fallback) const {
  const toml::node* n = find(key);
  std::string v = fallback;
  if (n) {
    if (auto s = n->value<std::string>())
      v = *s;
    else
      throw InvalidInput(name_ + ": " + key + " must be a string");
  }
  used_[key] = v;
  return v;
}

namespace {

// Levenshtein distance: the fewest single-character edits turning a into b.
std::size_t edits(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j)
    row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// " (did you mean state.lambda1?)" for a key within max(1, n/3) edits of a known one, else "".
std::string nearest_key(const std::string& key, const std::map<std::string, std::string>& known) {
  const std::size_t limit = std::max<std::size_t>(1, key.size() / 3);
  std::string best;
  std::size_t best_edits = limit + 1;
  for (const auto& [k, v] : known) {
    const std::size_t e = edits(key, k);
    if (e < best_edits) best = k, best_edits = e;
  }
  return best.empty() ? "" : " (did you mean " + best + "?)";
}

} // namespace

void Scene::reject_unused() const {
  std::vector<std::string> keys;
  collect_keys(table_, "", keys);
  std::string unknown;
  for (const std::string& k : keys)
    if (!used_.count(k)) unknown += (unknown.empty() ? "" : ", ") + k + nearest_key(k, used_);
  if (unknown.empty()) return;
  std::string known;
  for (const auto& [k, v] : used_)
    known += (known.empty() ? "" : ", ") + k;
  throw InvalidInput(name_ + ": unknown key(s) " + unknown + "; keys for this scene: " + known);
}

} // namespace mfstab
