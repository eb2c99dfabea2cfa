// Private to libfdm/src/propulsion: JSBSim's turboprop engine (<turboprop_engine>), as JSBSim
// 2020.3 computes it (FGTurboProp), driving a <propeller>. See turboprop.cpp.
#pragma once

#include <Eigen/Core>
#include <memory>

#include "propulsion/turbine.hpp"

namespace fdm::internal {

struct TurbopropSpec;

// Reads a <turboprop_engine> (engine index `i`) and interns its properties.
std::shared_ptr<const TurbopropSpec> load_turboprop_spec(const xml::Element& e, int i,
                                                         PropertyCatalog& catalog);

// One step of turboprop engine `e` and its propeller; adds the force and moment.
void step_turboprop(const PropulsionData& d, const EngineDef& e, double* v, const TurbineEnv& env,
                    Eigen::Vector3d& force_lbf, Eigen::Vector3d& moment_lbsft);

// Starts (JSBSim's InitRunning) or marks not running a turboprop.
void turboprop_set_running(const EngineDef& e, double* v, bool running);

}  // namespace fdm::internal
