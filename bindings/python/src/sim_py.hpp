// Private declarations shared by the avsim.sim binding files.
#pragma once

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

/// Registers the enumerations and value types of avsim.sim (sim_types_py.cpp).
void init_sim_types(pybind11::module_& m);
/// Registers the payload and player types of avsim.sim (payload_py.cpp).
void init_payload_types(pybind11::module_& m);

namespace avsim_py {

namespace py = pybind11;

/// Adds __init__(**kwargs) (each keyword sets the field of that name) and a __repr__ listing
/// `fields`.
template <class T>
void with_kwargs(py::class_<T>& c, std::vector<const char*> fields) {
  c.def(py::init([](const py::kwargs& kw) {
          py::object obj = py::cast(T{});
          for (auto item : kw) {
            const std::string key = py::str(item.first);
            if (!py::hasattr(obj, key.c_str())) {
              throw py::attribute_error(std::string(py::str(py::type::handle_of(obj).attr(
                                            "__name__"))) +
                                        ": no field '" + key + "'");
            }
            obj.attr(key.c_str()) = item.second;
          }
          return obj.cast<T>();
        }),
        "Build with the given fields (keyword arguments); the others keep their defaults.");
  c.def("__repr__", [fields](const py::object& self) {
    std::string r = std::string(py::str(py::type::handle_of(self).attr("__name__"))) + "(";
    bool first = true;
    for (const char* f : fields) {
      if (!first) r += ", ";
      first = false;
      r += f;
      r += "=";
      r += std::string(py::repr(self.attr(f)));
    }
    return r + ")";
  });
}

}  // namespace avsim_py
