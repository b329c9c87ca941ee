// The dvpsim Python module: a thin binding over the libraries `dvp` itself uses
// (dvp_sim for scenarios and runs, dvp_render for frames, dvp_golden for comparisons),
// so a notebook gets the CLI's results, bytes and error messages. The GIL is released
// while simulating, drawing and comparing, so Python threads run those in parallel.
#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "dvp/base/error.hpp"
#include "dvp/base/whole_file.hpp"
#include "dvp/golden/compare.hpp"
#include "dvp/image/png.hpp"
#include "dvp/record/record.hpp"
#include "dvp/record/scenario.hpp"
#include "dvp/render/camera.hpp"
#include "dvp/render/frame.hpp"
#include "dvp/sim/simulator.hpp"
#include "numpy_check.hpp"
#include "record_arrays.hpp"
#include "scenario_text.hpp"

namespace py = pybind11;

namespace dvp::python {
namespace {

// `--set PATH=VALUE` from a dict entry: VALUE is TOML text, as on the command line. A
// str is passed as typed (a bare word is taken as a string, as there); numbers and bools
// are written the way TOML reads them.
// A str as UTF-8; a lone surrogate ("\ud800") has none, which is bad input, not a crash.
std::string utf8_of(const py::handle& value, const std::string& path) {
  Py_ssize_t size = 0;
  const char* bytes = PyUnicode_AsUTF8AndSize(value.ptr(), &size);
  if (!bytes) {
    PyErr_Clear();
    throw InputError(fmt::format("set['{}']", path),
                     "not valid text (a lone surrogate has no UTF-8)");
  }
  return std::string(bytes, static_cast<std::size_t>(size));
}

std::string override_text(const std::string& path, const py::handle& value) {
  std::string text;
  if (py::isinstance<py::bool_>(value))
    text = value.cast<bool>() ? "true" : "false";
  else if (py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value))
    text = py::repr(value).cast<std::string>();
  else if (py::isinstance<py::str>(value))
    text = utf8_of(value, path);
  else
    throw py::type_error(fmt::format("set['{}']: expected a str, int, float or bool", path));
  return path + "=" + text;
}

// The same LoadOptions `dvp run --weights FILE --max-work N --set ...` builds.
record::LoadOptions load_options(const std::optional<py::dict>& set,
                                 const std::optional<std::filesystem::path>& weights,
                                 double max_work) {
  record::LoadOptions o;
  if (weights) {
    o.base = record::parse_parameters(read_whole_file(*weights, "weight file", kMaxTomlFileBytes),
                                      weights->string(), o.base);
  }
  o.max_work = max_work;
  if (set) {
    for (const auto& [key, value] : *set) {
      const std::string k = utf8_of(py::str(key), "?");
      o.overrides.push_back(override_text(k, value));
    }
  }
  return o;
}

record::Scenario load_scenario(const std::filesystem::path& file,
                               const std::optional<py::dict>& set,
                               const std::optional<std::filesystem::path>& weights,
                               double max_work) {
  const record::LoadOptions o = load_options(set, weights, max_work);
  py::gil_scoped_release release;
  return record::load_scenario(file, o);
}

// A scenario file's text, or a dict of its tables (scenario_text.hpp), checked as a file.
using ScenarioSource = std::variant<std::string, py::dict>;

record::Scenario parse_scenario(const ScenarioSource& source, const std::optional<py::dict>& set,
                                const std::optional<std::filesystem::path>& weights,
                                double max_work, const std::string& where) {
  const record::LoadOptions o = load_options(set, weights, max_work);
  const auto* text = std::get_if<std::string>(&source);
  const std::string toml = text ? *text : toml_from_dict(std::get<py::dict>(source));
  if (toml.size() > kMaxTomlFileBytes) {
    throw InputError(where, fmt::format("the scenario text is {} bytes, more than a scenario "
                                        "file may hold ({})",
                                        toml.size(), kMaxTomlFileBytes));
  }
  py::gil_scoped_release release;
  return record::parse_scenario_text(toml, where, o);
}

Record run(const record::Scenario& scenario, int threads) {
  if (threads < 0)
    throw InputError("threads", fmt::format("expected a whole number >= 0, got {}", threads));
  record::RunRecord record;
  {
    py::gil_scoped_release release;
    record = sim::simulate(scenario, {threads});
  }
  return Record(std::move(record));
}

Record load_run(const std::filesystem::path& file) {
  record::RunRecord record;
  {
    py::gil_scoped_release release;
    record = record::read_run(file);
  }
  return Record(std::move(record));
}

// An Image handed to numpy without a copy: the array owns it through a capsule.
py::array to_array(image::Image image, const char* what) {
  require_numpy(what);
  auto* owned = new image::Image(std::move(image));
  py::capsule owner(owned, [](void* p) { delete static_cast<image::Image*>(p); });
  return py::array_t<std::uint8_t>({owned->height, owned->width, 4}, owned->rgba.data(), owner);
}

using RgbaArray = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>;
// Any array, so that one of another dtype is refused rather than cast (300.0 would wrap
// to 44 and compare equal to it).
using ImageArg = std::variant<std::filesystem::path, py::array>;

// A PNG file (read as `dvp golden diff` reads it) or an (h, w, 4) uint8 array; `name`
// says which argument in errors.
image::Image image_of(const ImageArg& arg, const std::string& name) {
  if (const auto* file = std::get_if<std::filesystem::path>(&arg)) return image::read_png(*file);
  const auto& any = std::get<1>(arg);
  if (!any.dtype().is(py::dtype::of<std::uint8_t>())) {
    throw InputError(name, fmt::format("expected an (h, w, 4) uint8 RGBA array, got dtype {}",
                                       py::str(any.dtype()).cast<std::string>()));
  }
  const auto a = RgbaArray::ensure(any);  // C order: the bytes as they are
  if (a.ndim() != 3 || a.shape(2) != 4 || a.shape(0) < 1 || a.shape(1) < 1) {
    std::string shape;
    for (py::ssize_t i = 0; i < a.ndim(); ++i)
      shape += (i ? ", " : "") + std::to_string(a.shape(i));
    throw InputError(name,
                     fmt::format("expected an (h, w, 4) uint8 RGBA array, got shape ({})", shape));
  }
  image::Image image(static_cast<int>(a.shape(1)), static_cast<int>(a.shape(0)));
  std::copy(a.data(), a.data() + image.rgba.size(), image.rgba.begin());
  return image;
}

std::string name_of(const ImageArg& arg, const char* fallback) {
  const auto* file = std::get_if<std::filesystem::path>(&arg);
  return file ? file->string() : fallback;
}

std::optional<record::View> view_of(const std::optional<std::vector<double>>& view) {
  if (!view) return std::nullopt;
  const auto& v = *view;
  if (v.size() != 4 || !(v[0] < v[1]) || !(v[2] < v[3]) || !is_finite(v[0] + v[1] + v[2] + v[3])) {
    throw InputError("view", "expected (x0, x1, y0, y1) in metres with x0 < x1 and y0 < y1");
  }
  return record::View{v[0], v[1], v[2], v[3]};
}

// No camera: `dvp render` (the figure style, view or the scenario's window). A camera:
// `dvp frames --camera ... [--hud]` (readable marks, the camera's window of the step,
// follow choosing the height itself).
py::array render_step(const Record& record, int step, const std::string& backend_name,
                      std::pair<int, int> size, const std::optional<std::vector<double>>& view,
                      bool hdv_predictions, const std::optional<std::string>& camera_name, bool hud,
                      double trail_s) {
  require_numpy("dvpsim.render");
  const auto backend = render::backend_named(backend_name);
  if (!backend)
    throw InputError("backend",
                     fmt::format("unknown backend '{}' (expected cairo or gl)", backend_name));
  const auto [w, h] = size;
  render::check_frame_size(w, h, "size");
  const record::RunRecord& run = record.run();
  if (run.steps.empty() || step < 0 || step > run.steps.back().step) {
    throw InputError(run.scenario.name,
                     fmt::format("step {} is out of range (the run has steps 0..{})", step,
                                 run.steps.empty() ? -1 : run.steps.back().step));
  }
  render::FrameOptions options;
  options.width_px = w;
  options.height_px = h;
  options.show_hdv_predictions = hdv_predictions;
  options.hud = hud;
  if (!(trail_s >= 0.0 && trail_s <= 600.0))
    throw InputError("trail", fmt::format("expected seconds in 0..600, got {}", trail_s));
  options.trail_s = trail_s;
  const std::optional<record::View> window = view_of(view);
  std::optional<render::CameraMode> camera;
  if (camera_name) {
    camera = render::camera_named(*camera_name);
    if (!camera)
      throw InputError("camera", fmt::format("unknown camera '{}' (expected follow, fit or fixed)",
                                             *camera_name));
    // As --camera and --view: a window is for the fixed camera, which needs one.
    if (*camera == render::CameraMode::kFixed && !window)
      throw InputError("camera", "fixed needs view=(x0, x1, y0, y1)");
    if (*camera != render::CameraMode::kFixed && window)
      throw InputError("view", "a window is for camera='fixed' only");
    options.readable_marks = true;
  } else {
    options.view = window;
  }
  image::Image image;
  {
    py::gil_scoped_release release;
    if (camera) {
      const render::CameraShot shot = render::camera_shot(run, *camera, options, window);
      const auto k = static_cast<std::size_t>(step - run.steps.front().step);
      image = render::render_frame(run, step, render::frame_at(options, shot, k), *backend);
    } else {
      image = render::render_frame(run, step, options, *backend);
    }
  }
  return to_array(std::move(image), "dvpsim.render");
}

// `dvp golden diff A B`: `a` is the baseline (faded into the diff image), `b` the actual.
py::tuple compare(const ImageArg& a_arg, const ImageArg& b_arg, double threshold, bool include_aa) {
  require_numpy("dvpsim.compare");
  const image::Image a = image_of(a_arg, "a");
  const image::Image b = image_of(b_arg, "b");
  golden::CompareOptions options;
  options.threshold = threshold;
  options.include_aa = include_aa;
  options.want_diff_image = true;
  golden::Diff diff;
  try {
    py::gil_scoped_release release;
    diff = golden::compare(b, a, options);
  } catch (const golden::SizeMismatch& e) {
    throw InputError(fmt::format("{} vs {}", name_of(a_arg, "a"), name_of(b_arg, "b")),
                     fmt::format("image sizes differ: {}x{} against {}x{}", e.baseline_width,
                                 e.baseline_height, e.actual_width, e.actual_height));
  }
  return py::make_tuple(diff.mismatched, to_array(std::move(*diff.diff_image), "dvpsim.compare"));
}

void bind_scenario(py::module_& m) {
  py::class_<record::Scenario>(m, "Scenario",
                               "A loaded, validated scenario (dvpsim.load_scenario or "
                               "dvpsim.parse_scenario), ready for dvpsim.run")
      .def_readonly("name", &record::Scenario::name, "The scenario's name (its file's name field)")
      .def_readonly("title", &record::Scenario::title, "The scenario's title, as pages show it")
      .def_readonly("duration_s", &record::Scenario::duration_s, "The simulated time in seconds")
      .def_readonly("dt_s", &record::Scenario::dt_s, "The time step in seconds")
      .def_readonly("overrides", &record::Scenario::overrides,
                    "The set= overrides applied, as PATH=VALUE strings (--set)")
      .def_property_readonly("steps", &record::Scenario::steps,
                             "The number of steps a run records (step 0 included)")
      .def_property_readonly(
          "lanes", [](const record::Scenario& s) { return s.road.lanes; }, "The road's lane count")
      .def_property_readonly(
          "lane_width_m", [](const record::Scenario& s) { return s.road.lane_width_m; },
          "The width of each lane in metres")
      .def_property_readonly(
          "ids",
          [](const record::Scenario& s) {
            std::vector<std::string> ids;
            for (const auto& v : s.vehicles) ids.push_back(v.spec.id);
            return ids;
          },
          "The vehicles' ids in scenario order")
      .def("__repr__", [](const record::Scenario& s) {
        return fmt::format("<dvpsim.Scenario '{}': {} vehicles, {} s>", s.name, s.vehicles.size(),
                           s.duration_s);
      });
}

// The exceptions: bad input, a failed check and a missing file, as the CLI tells them
// apart (exit 2, exit 1).
void bind_errors(py::module_& m) {
  // Bad input, which `dvp` exits 2 for, with the CLI's one-line message; a ValueError,
  // so generic handlers catch it too. A check that ran and failed (`dvp` exit 1) is a
  // CheckFailed. Never freed: they must outlive the interpreter's own teardown.
  static auto* input_error = new py::exception<InputError>(m, "InputError", PyExc_ValueError);
  static auto* check_failed = new py::exception<CheckFailed>(m, "CheckFailed", PyExc_RuntimeError);
  input_error->attr("__doc__") =
      "Bad input, for which `dvp` exits 2: the CLI's one-line message (a ValueError)";
  check_failed->attr("__doc__") =
      "A check that ran and failed, for which `dvp` exits 1 (a RuntimeError)";
  // A missing file is an InputError with the CLI's line and a FileNotFoundError, so
  // either handler catches it.
  py::dict attributes;
  attributes["__module__"] = "dvpsim";
  attributes["__doc__"] =
      "A file dvpsim was given does not exist (an InputError and a FileNotFoundError)";
  static auto* missing_file = new py::object(
      py::module_::import("builtins")
          .attr("type")("MissingFileError",
                        py::make_tuple(*input_error, py::handle(PyExc_FileNotFoundError)),
                        attributes));
  m.attr("MissingFileError") = *missing_file;
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const MissingFile& e) {
      PyErr_SetString(missing_file->ptr(), e.what());
    } catch (const InputError& e) {
      (*input_error)(e.what());
    } catch (const CheckFailed& e) {
      (*check_failed)(e.what());
    } catch (const std::filesystem::filesystem_error& e) {
      (*input_error)(filesystem_error_line(e).c_str());
    }
  });
}

void bind_functions(py::module_& m) {
  m.def("load_scenario", &load_scenario, py::arg("path"), py::kw_only(),
        py::arg("set") = py::none(), py::arg("weights") = py::none(),
        py::arg("max_work") = record::limits::kDefaultMaxWork,
        R"(Load and check a scenario file as `dvp run` does.

set: {'vehicles.M1.speed': 12, ...}, each entry a --set PATH=VALUE override;
weights: a weight file (--weights); max_work: the work budget (--max-work).
Raises InputError with the CLI's line on bad input, MissingFileError for a missing file.)");
  m.def("parse_scenario", &parse_scenario, py::arg("source"), py::kw_only(),
        py::arg("set") = py::none(), py::arg("weights") = py::none(),
        py::arg("max_work") = record::limits::kDefaultMaxWork, py::arg("name") = "<scenario>",
        R"(A scenario from the text of a scenario file (a TOML str) or from a dict of its
tables ({'name': ..., 'road': {...}, 'vehicles': [{...}, ...]}), checked exactly as a
file is; name stands for the file in error messages. set, weights and max_work are
load_scenario's.)");
  m.def("run", &run, py::arg("scenario"), py::kw_only(), py::arg("threads") = 0,
        "Simulate a scenario (threads: planning threads, 0 = all cores) into a Record; the "
        "GIL is released meanwhile");
  m.def(
      "run",
      [](const std::filesystem::path& file, int threads) {
        return run(load_scenario(file, std::nullopt, std::nullopt, record::limits::kDefaultMaxWork),
                   threads);
      },
      py::arg("scenario"), py::kw_only(), py::arg("threads") = 0,
      "Load a scenario file as `dvp run` does (no overrides) and simulate it");
  m.def("load_run", &load_run, py::arg("path"),
        "Read a run.json written by `dvp run` or Record.to_json into a Record");
  m.def("render", &render_step, py::arg("record"), py::arg("step"), py::kw_only(),
        py::arg("backend") = "cairo", py::arg("size") = std::pair<int, int>{1600, 600},
        py::arg("view") = py::none(), py::arg("hdv_predictions") = false,
        py::arg("camera") = py::none(), py::arg("hud") = false, py::arg("trail") = 0.0,
        R"(One step as an (h, w, 4) uint8 RGBA array; size=(w, h).

Without camera, as `dvp render` draws it (the figure style; view=(x0, x1, y0, y1) in
metres, else the scenario's window). With camera='follow', 'fit' or 'fixed' (which
needs view), as `dvp frames --camera` draws it (readable marks, the camera's window of
that step; follow keeps the width and chooses the height). hud=True adds the HUD band,
as --hud; trail=S each moving vehicle's path over the last S seconds, as --trail.)");
  m.def("compare", &compare, py::arg("a"), py::arg("b"), py::kw_only(), py::arg("threshold") = 0.1,
        py::arg("include_aa") = false,
        "`dvp golden diff a b`: (mismatched pixel count, diff image); a, b are PNG paths or RGBA "
        "arrays, a the baseline");
  m.def(
      "read_png",
      [](const std::filesystem::path& file) {
        require_numpy("dvpsim.read_png");  // before the file: the answer needs it either way
        return to_array(image::read_png(file), "dvpsim.read_png");
      },
      py::arg("path"), "A PNG file as an (h, w, 4) uint8 RGBA array");
}

}  // namespace
}  // namespace dvp::python

PYBIND11_MODULE(dvpsim, m) {
  namespace dp = dvp::python;
  m.doc() = "dvpsim: cooperative collision avoidance with desired vs planned trajectories";
  m.attr("__version__") = DVP_VERSION;  // CMakeLists.txt's project version, as `dvp --version`
  dp::bind_errors(m);
  dp::bind_scenario(m);
  dp::bind_record(m);
  dp::bind_functions(m);
}
