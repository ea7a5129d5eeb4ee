// The calls of the Python module mfstab, each reading its keyword arguments with the library's
// readers (keyword_options.hpp) and returning plain Python objects and NumPy arrays. What each
// reads is a KeywordReader too: the module's signatures are made from them.
#pragma once

#include "keyword_options.hpp"

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

namespace mfstab::python {

namespace py = pybind11;

py::dict point(const py::kwargs& kw);
py::dict dispersion(py::handle F, py::object ks, const py::kwargs& kw);
py::dict map(const py::kwargs& kw);
py::dict exact(const py::kwargs& kw);
py::dict modes(const py::kwargs& kw);
py::object run(const std::string& scene_file, py::object overrides, const py::kwargs& kw);

/// Scene overrides, {'section.key': value} or ['section.key=value', ...], as section.key=value
/// (InvalidInput naming `name` for anything else).
std::vector<std::string> assignments(py::object overrides, const std::string& name);

/// The keywords of each call (with the defaults).
void point_keywords(const OptionSource& s);
void dispersion_keywords(const OptionSource& s);
void map_keywords(const OptionSource& s);
void exact_keywords(const OptionSource& s);
void modes_keywords(const OptionSource& s);
void run_keywords(const OptionSource& s);

} // namespace mfstab::python
