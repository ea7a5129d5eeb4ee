// The keyword arguments of one Python call as an OptionSource (src/mfstab/option_source.hpp): the
// options' keys are the keywords (--k-samples is k_samples), moduli in MPa and rotation in
// degrees as on the command line, messages name the keyword ("kernel = 'eulerain': allowed are
// ..."); a keyword no reader asked for is refused with the nearest known one. And the signature
// of a call, made from the readers it runs, so help() and inspect.signature show every keyword
// with its default.
#pragma once

#include "mfstab/option_source.hpp"

#include <pybind11/pybind11.h>

#include <functional>
#include <map>
#include <set>
#include <string>

namespace mfstab::python {

namespace py = pybind11;

class KeywordOptions : public OptionSource {
public:
  KeywordOptions(std::string function, const py::kwargs& kw);
  bool offers(const OptionName& o) const override { return !o.key.empty(); }
  bool given(const OptionName& o) const override;
  std::string spelling(const OptionName& o) const override { return std::string(o.key); }

  /// A keyword taken as a Python object (None when not given): callables, dicts, lists.
  py::object object(const std::string& name) const;
  /// Throws InvalidInput naming the first keyword no reader asked for, and the nearest known one.
  void finish() const;

protected:
  std::string text_or(const OptionName& o, const std::string& fallback) const override;
  double number_or(const OptionName& o, double fallback) const override;
  long integer_or(const OptionName& o, long fallback) const override;
  bool flag_or(const OptionName& o, bool fallback) const override;
  std::optional<std::vector<double>> numbers_or(const OptionName& o) const override;
  std::string range_or(const OptionName& o, const std::string& fallback) const override;

private:
  std::string function_;
  std::map<std::string, py::object> given_;
  mutable std::set<std::string> known_, used_;
  py::object take(const OptionName& o) const; // marks the keyword used; None when not given
  [[noreturn]] void wrong_type(const std::string& name, py::handle v, const char* expected) const;
};

/// What a call reads from its keywords (it runs the readers on them).
using KeywordReader = std::function<void(const OptionSource&)>;

/// A docstring whose first line Python reads as the call's signature (__text_signature__):
/// "name(positional, *, keyword=default, ..., extra)\n--\n\n" + doc. The keywords and defaults are
/// those `reader` asks for; `extra` names keywords read as objects ("log=None").
std::string signed_doc(const std::string& name, const std::string& positional,
                       const KeywordReader& reader, const std::string& extra,
                       const std::string& doc);

} // namespace mfstab::python
