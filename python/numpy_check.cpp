#include "numpy_check.hpp"

#include <fmt/format.h>
#include <pybind11/pybind11.h>

namespace py = pybind11;

namespace dvp::python {

void require_numpy(const char* what) {
  try {
    (void)py::module_::import("numpy");
  } catch (py::error_already_set& e) {
    if (!e.matches(PyExc_ImportError)) throw;
    // ImportError, not ModuleNotFoundError: numpy may be there and fail to load.
    throw py::import_error(fmt::format(
        "{} needs numpy, which is not installed or does not load ({}); on Debian: apt install "
        "python3-numpy; elsewhere: python3 -m pip install numpy",
        what, py::str(e.value()).cast<std::string>()));
  }
}

}  // namespace dvp::python
