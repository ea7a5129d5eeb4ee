// The Python module mfstab: the libraries (analysis, solver, diagnostics, applications) called
// from Python with the CLI's options as keyword arguments (a dash becomes an underscore:
// --k-samples is k_samples; moduli in MPa, rotation in degrees, as on the command line), NumPy
// arrays in and out. Each call reads its keywords with the library's one reader of each option
// set (keyword_options.hpp), and its signature (help(), inspect.signature) is made from the same
// readers.
//
//   import mfstab
//   mfstab.point(kernel="eulerian", lambda1=1.1, lambda2=1.0)["verdict"]       # 'unstable'
//   m = mfstab.map(kernel="eulerian", lambda1="0.5:3:41", lambda2="0.5:3:41")  # arrays (n2, n1)
//   d = mfstab.dispersion([[1.2, 0], [0, 1]], [[1000.0, 0.0]])                 # omega^2 at k
//
// Errors: the library's InvalidInput is a ValueError carrying its message (which names the
// keyword, the value and what is allowed); an unknown keyword is a ValueError naming it and the
// nearest known one; DegenerateDiscretisation is mfstab.DegenerateDiscretisation (a RuntimeError).
#include "calls.hpp"
#include "version.hpp" // the program's (cli/version.hpp.in): version and git revision

#include <pybind11/pybind11.h>

namespace py = pybind11;
using namespace mfstab;
using namespace mfstab::python;

namespace {

const char* const method_keywords =
    " The discretisation (kernel, integration, arrangement, weight, support, gradient, "
    "eulerian_support, stabilisation, spacing in m, density in kg/m^3), the material (material, "
    "mu and lame_lambda in MPa) and the analysis (k_samples, zero_tolerance, imag_tolerance, "
    "no_refine, general_path) are the options of mfstab map.";

} // namespace

PYBIND11_MODULE(mfstab, m) {
  m.doc() = "mfstab: plane-wave stability of meshfree particle discretisations (Xiao & Yang "
            "2006). Keyword options are the CLI's (--k-samples is k_samples; moduli in MPa, "
            "rotation in degrees); bad input raises ValueError with the library's message.";
  static py::exception<DegenerateDiscretisation> degenerate(m, "DegenerateDiscretisation",
                                                            PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InvalidInput& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const DegenerateDiscretisation& e) {
      degenerate(e.what());
    }
  });
  py::options options;
  options.disable_function_signatures(); // each docstring opens with its own (signed_doc)
  m.def("point", &point,
        signed_doc("point", "", point_keywords, "",
                   "One state's verdict, growth rate, critical k and polarisation, what its "
                   "quadrature points carry and the material's own verdict (mfstab point). The "
                   "state: F (2 x 2 or, with dimension=3, 3 x 3 array) or lambda1, lambda2, shear, "
                   "rotation (degrees), lambda3." +
                       std::string(method_keywords))
            .c_str());
  m.def("dispersion", &dispersion, py::arg("F"), py::arg("ks") = py::none(),
        signed_doc("dispersion", "F, ks=None", dispersion_keywords, "",
                   "omega^2 (rad^2/s^2, ascending real part) of D(k) (eq. 9) at state F: at the "
                   "wave vectors ks (rad/m, shape (m, dim)), or with ks=None along G-X-M-Y-G "
                   "(2D; points_per_leg samples per leg)." +
                       std::string(method_keywords))
            .c_str());
  m.def("map", &map,
        signed_doc("map", "", map_keywords, "",
                   "The stable-domain map (mfstab map): arrays of shape (n2, n1) over lambda1 x "
                   "lambda2 (or lambda1 x gamma with axes='lambda1:gamma', at the fixed lambda2, "
                   "default 1), the boundary segments, and the exact material's verdicts, boundary "
                   "and misclassified area (exact=False skips them). Ranges are 'lo:hi:n' or "
                   "(lo, hi, n); rotation in degrees." +
                       std::string(method_keywords))
            .c_str());
  m.def("exact", &exact,
        signed_doc("exact", "", exact_keywords, "",
                   "The material's own (PDE) stable domain (mfstab exact): the material, the "
                   "density and the grid of map.")
            .c_str());
  m.def("modes", &modes,
        signed_doc("modes", "", modes_keywords, "set=None",
                   "Lowest modes K phi = omega^2 M phi of a finite particle model (mfstab modes): "
                   "one of mesh (a Gmsh file), lattice (n) or scene (a 2D scene file, with "
                   "set={'section.key': value}); lambda1, lambda2, fix ('none' | 'boundary'), "
                   "modes, solver ('auto' | 'dense' | 'arpack'), output (a folder for modes.csv "
                   "and mode_*.vtu), the discretisation and the material.")
            .c_str());
  m.def("run", &run, py::arg("scene"), py::arg("overrides") = py::none(),
        signed_doc("run", "scene, overrides=None", run_keywords, "log=None",
                   "Explicit dynamics of a scene file (mfstab run), returning summary.json as a "
                   "dict; a periodic patch is checked against the dispersion prediction "
                   "(summary['twin_check']). overrides: {'section.key': value} or "
                   "['section.key=value', ...]; log: a callable taking each log line (default "
                   "stderr). Ctrl-C writes a checkpoint and raises KeyboardInterrupt; a rerun "
                   "resumes.")
            .c_str());
  m.attr("__version__") = MFSTAB_VERSION;
}
