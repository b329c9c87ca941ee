#include "scenario_text.hpp"

#include <fmt/format.h>

#include <cmath>
#include <vector>

#include "dvp/base/error.hpp"

namespace py = pybind11;

namespace dvp::python {
namespace {

// A str as UTF-8; a lone surrogate has none, which is bad input, not a crash.
std::string utf8(const py::handle& s, const std::string& where) {
  Py_ssize_t size = 0;
  const char* bytes = PyUnicode_AsUTF8AndSize(s.ptr(), &size);
  if (!bytes) {
    PyErr_Clear();
    throw InputError(where, "not valid text (a lone surrogate has no UTF-8)");
  }
  return std::string(bytes, static_cast<std::size_t>(size));
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || u == 0x7f) {
      out += fmt::format("\\u{:04x}", u);
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string key_text(const py::handle& key, const std::string& path) {
  if (!py::isinstance<py::str>(key))
    throw py::type_error(fmt::format("scenario{}: keys must be str", path));
  const std::string k = utf8(key, "scenario" + path);
  const bool bare = !k.empty() && k.find_first_not_of(
                                      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrs"
                                      "tuvwxyz0123456789_-") == std::string::npos;
  return bare ? k : quoted(k);
}

bool is_dict_list(const py::handle& v) {
  if (!py::isinstance<py::list>(v) && !py::isinstance<py::tuple>(v)) return false;
  const auto seq = py::reinterpret_borrow<py::sequence>(v);
  if (seq.size() == 0) return false;
  for (const auto& item : seq) {
    if (!py::isinstance<py::dict>(item)) return false;
  }
  return true;
}

std::string value_text(const py::handle& v, const std::string& path) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(v)) return py::str(v).cast<std::string>();
  if (py::isinstance<py::float_>(v)) {
    const double d = v.cast<double>();
    // TOML's own words; the scenario checks refuse them with the file's message.
    if (std::isnan(d)) return "nan";
    if (std::isinf(d)) return d > 0 ? "inf" : "-inf";
    return py::repr(v).cast<std::string>();
  }
  if (py::isinstance<py::str>(v)) return quoted(utf8(v, "scenario" + path));
  if (py::isinstance<py::dict>(v)) {
    std::string out = "{";
    bool first = true;
    for (const auto& [k, item] : py::reinterpret_borrow<py::dict>(v)) {
      const std::string kt = key_text(k, path);
      out += (first ? " " : ", ") + kt + " = " + value_text(item, path + "." + kt);
      first = false;
    }
    return out + (first ? "}" : " }");
  }
  if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
    std::string out = "[";
    std::size_t i = 0;
    for (const auto& item : py::reinterpret_borrow<py::sequence>(v)) {
      out += (i ? ", " : "") + value_text(item, fmt::format("{}[{}]", path, i));
      ++i;
    }
    return out + "]";
  }
  throw py::type_error(
      fmt::format("scenario{}: expected a str, int, float, bool, dict or list, got {}", path,
                  Py_TYPE(v.ptr())->tp_name));
}

// `table`'s plain values as `key = value` lines, then its tables and lists of tables
// under [prefix.key] and [[prefix.key]] headers.
void write_table(std::string& out, const py::dict& table, const std::string& prefix) {
  std::vector<std::pair<std::string, py::handle>> tables, lists;
  for (const auto& [k, v] : table) {
    const std::string kt = key_text(k, prefix.empty() ? "" : "." + prefix);
    const std::string path = prefix.empty() ? kt : prefix + "." + kt;
    if (py::isinstance<py::dict>(v))
      tables.emplace_back(path, v);
    else if (is_dict_list(v))
      lists.emplace_back(path, v);
    else
      out += kt + " = " + value_text(v, "." + path) + "\n";
  }
  for (const auto& [path, v] : tables) {
    out += "\n[" + path + "]\n";
    write_table(out, py::reinterpret_borrow<py::dict>(v), path);
  }
  for (const auto& [path, v] : lists) {
    for (const auto& item : py::reinterpret_borrow<py::sequence>(v)) {
      out += "\n[[" + path + "]]\n";
      write_table(out, py::reinterpret_borrow<py::dict>(item), path);
    }
  }
}

}  // namespace

std::string toml_from_dict(const py::dict& scenario) {
  std::string out;
  write_table(out, scenario, "");
  return out;
}

}  // namespace dvp::python
