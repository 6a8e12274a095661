// The Python module `vesicle` (docs/python.md).
#include <pybind11/pybind11.h>

#include "common/error.hpp"
#include "common/version.hpp"
#include "python/bindings.hpp"

PYBIND11_MODULE(vesicle, m) {
  m.doc() =
      "vesicle: two-phase fluid deformable surfaces by surface finite elements (docs/python.md)";
  m.attr("__version__") = vesicle::version;
  // Every vesicle::Error (a bad key, a bad mesh, a failed step) arrives as vesicle.Error with
  // the program's one-line message.
  pybind11::register_exception<vesicle::Error>(m, "Error", PyExc_RuntimeError);
  vesicle::python::bind_mesh(m);
  vesicle::python::bind_simulation(m);
}
