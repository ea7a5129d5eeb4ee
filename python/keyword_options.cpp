#include "keyword_options.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <sstream>

namespace mfstab::python {

namespace {

std::string repr_of(py::handle v) {
  return py::cast<std::string>(py::repr(v));
}

// A default as a Python literal: 'lagrangian', 2.0, 16, False, None.
std::string python_literal(const OptionUse& use) {
  switch (use.type) {
  case OptionUse::Type::text:
    return repr_of(py::str(use.fallback));
  case OptionUse::Type::number: {
    const bool integral = use.fallback.find_first_of(".en") == std::string::npos;
    return use.fallback + (integral ? ".0" : "");
  }
  case OptionUse::Type::integer:
    return use.fallback;
  case OptionUse::Type::flag:
    return use.fallback == "true" ? "True" : "False";
  case OptionUse::Type::numbers:
    break;
  }
  return "None";
}

} // namespace

KeywordOptions::KeywordOptions(std::string function, const py::kwargs& kw)
    : function_(std::move(function)) {
  for (auto item : kw)
    given_[py::cast<std::string>(item.first)] = py::reinterpret_borrow<py::object>(item.second);
}

bool KeywordOptions::given(const OptionName& o) const {
  known_.insert(std::string(o.key));
  return given_.count(std::string(o.key)) != 0;
}

py::object KeywordOptions::object(const std::string& name) const {
  known_.insert(name);
  used_.insert(name);
  const auto it = given_.find(name);
  return it == given_.end() ? py::none() : it->second;
}

py::object KeywordOptions::take(const OptionName& o) const {
  return object(std::string(o.key));
}

void KeywordOptions::wrong_type(const std::string& name, py::handle v, const char* expected) const {
  throw InvalidInput(name + " = " + repr_of(v) + ": expected " + expected);
}

std::string KeywordOptions::text_or(const OptionName& o, const std::string& fallback) const {
  const py::object v = take(o);
  if (v.is_none()) return fallback;
  if (!py::isinstance<py::str>(v)) wrong_type(spelling(o), v, "a string");
  return py::cast<std::string>(v);
}

double KeywordOptions::number_or(const OptionName& o, double fallback) const {
  const py::object v = take(o);
  if (v.is_none()) return fallback;
  try {
    return py::cast<double>(v);
  } catch (const py::cast_error&) {
    wrong_type(spelling(o), v, "a number");
  }
}

long KeywordOptions::integer_or(const OptionName& o, long fallback) const {
  const py::object v = take(o);
  if (v.is_none()) return fallback;
  if (py::isinstance<py::bool_>(v) || !py::isinstance<py::int_>(v))
    wrong_type(spelling(o), v, "an integer");
  try {
    return py::cast<long>(v);
  } catch (const py::cast_error&) {
    wrong_type(spelling(o), v, "an integer of at most 64 bits");
  }
}

bool KeywordOptions::flag_or(const OptionName& o, bool fallback) const {
  const py::object v = take(o);
  if (v.is_none()) return fallback;
  if (!py::isinstance<py::bool_>(v)) wrong_type(spelling(o), v, "True or False");
  return py::cast<bool>(v);
}

std::optional<std::vector<double>> KeywordOptions::numbers_or(const OptionName& o) const {
  const py::object v = take(o);
  if (v.is_none()) return std::nullopt;
  using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
  Array a;
  try {
    a = Array::ensure(v);
  } catch (const py::error_already_set&) {
  }
  if (!a || a.ndim() != 2 || a.shape(0) != a.shape(1))
    wrong_type(spelling(o), v, "a square array (2 x 2, or 3 x 3 with dimension=3)");
  return std::vector<double>(a.data(), a.data() + a.size());
}

std::string KeywordOptions::range_or(const OptionName& o, const std::string& fallback) const {
  const py::object v = take(o);
  if (v.is_none()) return fallback;
  if (py::isinstance<py::str>(v)) return py::cast<std::string>(v);
  if (py::isinstance<py::sequence>(v) && py::len(v) == 3) {
    const py::sequence s = py::reinterpret_borrow<py::sequence>(v);
    try {
      std::ostringstream t;
      t.precision(17);
      t << py::cast<double>(s[0]) << ':' << py::cast<double>(s[1]) << ':' << py::cast<int>(s[2]);
      return t.str();
    } catch (const py::cast_error&) {
    }
  }
  wrong_type(spelling(o), v, "'lo:hi:n' or (lo, hi, n)");
}

void KeywordOptions::finish() const {
  for (const auto& [name, value] : given_) {
    if (used_.count(name)) continue;
    const std::vector<std::string> known(known_.begin(), known_.end());
    const py::list near =
        py::module_::import("difflib").attr("get_close_matches")(name, py::cast(known), 1, 0.6);
    const std::string hint =
        near.empty() ? "" : " (did you mean '" + py::cast<std::string>(near[0]) + "'?)";
    throw InvalidInput(function_ + ": unknown option '" + name + "'" + hint);
  }
}

std::string signed_doc(const std::string& name, const std::string& positional,
                       const KeywordReader& reader, const std::string& extra,
                       const std::string& doc) {
  OptionRecorder recorder;
  reader(recorder);
  std::string keywords;
  for (const OptionUse& use : recorder.uses())
    keywords += ", " + std::string(use.option->key) + "=" + python_literal(use);
  if (!extra.empty()) keywords += ", " + extra;
  const std::string head = positional.empty() ? "*" : positional + ", *";
  return name + "(" + head + keywords + ")\n--\n\n" + doc;
}

} // namespace mfstab::python
