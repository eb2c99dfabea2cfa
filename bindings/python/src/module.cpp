// avsim._core: the one native module of the avsim Python package. It links libfdm, libavsim and
// libvsm and gives each its submodule (fdm, sim, vsm) through def_submodule.
#include <pybind11/pybind11.h>

#include "fdm/error.hpp"

namespace py = pybind11;

void init_fdm(py::module_& m);
void init_avsim(py::module_& m);
void init_vsm(py::module_& m);
void init_jsbsim(py::module_& m);
void init_dis(py::module_& m);

#ifndef AVSIM_VERSION_STRING
#define AVSIM_VERSION_STRING "0.0.0"
#endif

PYBIND11_MODULE(_core, m) {
  m.doc() = R"pbdoc(Native core of avsim: the flight model (fdm), the simulated vehicle and world
(sim) and the STANAG 4586 VSM (vsm).)pbdoc";
  m.attr("__version__") = AVSIM_VERSION_STRING;

  py::module_ fdm_m = m.def_submodule("fdm", "JSBSim-format 6-DoF flight model (libfdm).");
  init_fdm(fdm_m);
  py::module_ sim_m = m.def_submodule("sim", "Simulated vehicles and worlds (libavsim).");
  init_avsim(sim_m);
  py::module_ vsm_m = m.def_submodule("vsm", "STANAG 4586 vehicle-specific module (libvsm).");
  init_vsm(vsm_m);
  py::module_ jsbsim_m = m.def_submodule("jsbsim", "JSBSim-style executive (FGFDMExec) over libfdm.");
  init_jsbsim(jsbsim_m);
  py::module_ dis_m = m.def_submodule("dis", "DIS (IEEE 1278.1-2012) Entity State PDUs (libdis).");
  init_dis(dis_m);
}
