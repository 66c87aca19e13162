// The `clyde._clyde` extension (re-exported by the package `clyde`,
// clyde/__init__.py): pybind11 bindings of PythonSession and of runs
// (python_session.hpp holds what they do). A run's columns are NumPy views
// of the stored samples, read-only, that keep the run alive: nothing is
// copied after the simulation stored it.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "blocks/registry.hpp"
#include "interpreter/python/python_session.hpp"

namespace py = pybind11;
using clyde::interp::Results;
using clyde::python::PythonSession;
using RunPtr = std::shared_ptr<const Results>;

namespace {

// What Python holds of a run: a share of it (pybind11 holders are not const).
struct Run {
  RunPtr results;
};

// A read-only view of column `name`, its base a capsule owning the run.
py::array column_array(const RunPtr& run, const std::string& name) {
  const clyde::python::ColumnView v = clyde::python::column(*run, name);
  auto* owner = new RunPtr(run);
  py::capsule base(owner, [](void* p) { delete static_cast<RunPtr*>(p); });
  py::array a(py::dtype::of<double>(), {static_cast<py::ssize_t>(run->rows())},
              {static_cast<py::ssize_t>(v.stride * sizeof(double))}, v.first, base);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

std::vector<std::pair<std::string, double>> pairs(const py::kwargs& kw) {
  std::vector<std::pair<std::string, double>> out;
  for (const auto& [k, v] : kw) out.emplace_back(py::cast<std::string>(k), py::cast<double>(v));
  return out;
}

}  // namespace

PYBIND11_MODULE(_clyde, m) {
  m.doc() = "Clyde, a SIMNON-style simulation language for robot manipulators (docs/python.md)";
  clyde::blocks::register_all();

  // clyde.Error: a command failed; clyde.SimulationError, one of them: a
  // simulation failed after its first step, its run (samples up to the
  // failure) in the exception's `run`.
  static py::exception<clyde::python::CommandError> error(m, "Error", PyExc_RuntimeError);
  static py::exception<clyde::python::SimulationFailed> simulation_error(m, "SimulationError",
                                                                         error.ptr());
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const clyde::python::SimulationFailed& e) {
      py::object exc = py::reinterpret_borrow<py::object>(simulation_error.ptr())(e.message);
      exc.attr("run") = py::cast(Run{e.run});
      PyErr_SetObject(simulation_error.ptr(), exc.ptr());
    } catch (const clyde::python::CommandError& e) {
      error(e.message.c_str());
    }
  });

  py::class_<Run>(m, "Run", "one kept run: its stored columns as NumPy arrays")
      .def_property_readonly("t", [](const Run& r) { return column_array(r.results, r.results->time_name); })
      .def("__getitem__", [](const Run& r, const std::string& name) { return column_array(r.results, name); },
           py::arg("name"))
      .def("__len__", [](const Run& r) { return r.results->rows(); })
      .def_property_readonly("names", [](const Run& r) { return r.results->names; },
                             "the stored columns, time excluded")
      .def_property_readonly("number", [](const Run& r) { return r.results->number; })
      .def_property_readonly("t_reached", [](const Run& r) { return r.results->t_reached; })
      .def_property_readonly(
          "failure",
          [](const Run& r) -> py::object {
            if (!r.results->failure) return py::none();
            return py::str(r.results->failure->message);
          },
          "why the run stopped early, or None");

  py::class_<PythonSession>(m, "Session", "a Clyde session: the prompt's commands and state")
      .def(py::init<>())
      .def("run", &PythonSession::run, py::arg("commands"),
           py::call_guard<py::gil_scoped_release>(),
           "runs command lines as at the prompt; returns what they printed")
      // The GIL is released wherever the session may wait for another
      // thread using it (PythonSession holds a lock while it runs).
      .def("par",
           [](PythonSession& s, const py::kwargs& kw) {
             auto values = pairs(kw);
             py::gil_scoped_release unlocked;
             s.par(values);
           })
      .def("init",
           [](PythonSession& s, const py::kwargs& kw) {
             auto values = pairs(kw);
             py::gil_scoped_release unlocked;
             s.init(values);
           })
      .def("clone", &PythonSession::clone, py::call_guard<py::gil_scoped_release>(),
           "a new, independent session over a clone of the loaded model, with the same "
           "settings and no runs (nothing read, parsed or compiled again; docs/python.md)")
      .def(
          "simu",
          [](PythonSession& s, double t0, double t1, double dt) {
            py::gil_scoped_release unlocked;
            return Run{s.simu(t0, t1, dt)};
          },
          py::arg("t0"), py::arg("t1"), py::arg("dt") = 0.0,
          "simu T0 T1 [DT]; returns the run (the GIL is released while it runs)")
      .def_property_readonly(
          "latest",
          [](const PythonSession& s) -> py::object {
            RunPtr r;
            {
              py::gil_scoped_release unlocked;
              r = s.latest();
            }
            if (r) return py::cast(Run{r});
            return py::none();
          },
          "the latest run, or None");
}
