#include "json_to_python.hpp"

#include <cmath>
#include <cstdint>
#include <string>

namespace boomsim_py {

namespace py = pybind11;

namespace {

py::str text(const std::string& s) {
  PyObject* o = PyUnicode_DecodeUTF8(s.data(), static_cast<Py_ssize_t>(s.size()), "replace");
  if (o == nullptr) {
    throw py::error_already_set();
  }
  return py::reinterpret_steal<py::str>(o);
}

}  // namespace

py::object to_python(const nlohmann::ordered_json& j) {
  using T = nlohmann::ordered_json::value_t;
  switch (j.type()) {
    case T::null:
    case T::discarded:
      return py::none();
    case T::boolean:
      return py::bool_(j.get<bool>());
    case T::number_integer:
      return py::int_(j.get<std::int64_t>());
    case T::number_unsigned:
      return py::int_(j.get<std::uint64_t>());
    case T::number_float: {
      const double v = j.get<double>();
      return std::isfinite(v) ? py::object(py::float_(v)) : py::object(py::none());
    }
    case T::string:
      return text(j.get_ref<const std::string&>());
    case T::binary: {
      const auto& b = j.get_binary();
      return py::bytes(reinterpret_cast<const char*>(b.data()), b.size());
    }
    case T::array: {
      py::list out;
      for (const auto& e : j) {
        out.append(to_python(e));
      }
      return out;
    }
    case T::object: {
      py::dict out;
      for (const auto& [key, value] : j.items()) {
        out[text(key)] = to_python(value);
      }
      return out;
    }
  }
  return py::none();
}

}  // namespace boomsim_py
