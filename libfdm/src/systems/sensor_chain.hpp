// JSBSim's sensor chain, shared by <sensor> (components_dynamic.cpp) and the oriented sensors
// <accelerometer>, <gyro>, <magnetometer> (components_sensors.cpp). In JSBSim's order:
//   <lag> (1/s, first order, Tustin), <noise variation="PERCENT|ABSOLUTE"
//   distribution="UNIFORM|GAUSSIAN">, <drift_rate> (per s), <gain> (0 or absent: none), <bias>,
//   then the component's <delay>, the malfunctions fcs/<name>/malfunction/fail_low|fail_high|
//   fail_stuck, <quantization name=> (<bits>, <min>, <max>), then the component's <clipto>.
#pragma once

#include <string>

#include "systems/components.hpp"

namespace fdm::internal {

// The children it reads: lag, noise, quantization, drift_rate, gain, bias (list them in the
// component's known children).
class SensorChain {
 public:
  /// Reads the chain from `element`; `base_path` is the component's fcs/<name>.
  /// @throws fdm::XmlError naming file and line for bad values.
  void load(const xml::Element& element, LoadContext& ctx, const std::string& base_path);

  /// True while fail_stuck is set: the component then repeats last_output().
  bool stuck(const double* v) const { return v[fail_stuck_] != 0.0; }
  double last_output(const double* v) const { return v[state_ + 3]; }

  /// Lag, noise, drift, gain and bias applied to the measured value `x` (before the delay).
  double front(double x, const RunContext& ctx) const;
  /// Fail low/high and quantization after the delay.
  double back(double value, double* v) const;
  /// Records the final (clipped) output for fail_stuck.
  void remember(double value, double* v) const { v[state_ + 3] = value; }
  /// The quantized-count property back() writes (kNoProperty: none).
  PropertyIndex quantized() const { return quantized_; }

 private:
  double lag_ = 0, drift_rate_ = 0, gain_ = 0, bias_ = 0, noise_ = 0;
  bool percent_ = true, gaussian_ = false;
  int bits_ = 0;
  double qmin_ = 0, qmax_ = 0, granularity_ = 0;
  PropertyIndex quantized_ = kNoProperty;
  PropertyIndex fail_low_ = kNoProperty, fail_high_ = kNoProperty, fail_stuck_ = kNoProperty;
  PropertyIndex state_ = kNoProperty;  // lag input, lag output, drift, last output
};

// A component whose output is a measured value passed through the chain, then the component's
// delay and clipping: the run sequence of every JSBSim sensor. Derived classes give measure() and
// call chain_.load() in their constructor once their own checks are done.
class ChainedSensor : public Component {
 public:
  void run(const RunContext& ctx) const final {
    double* v = ctx.v;
    if (chain_.stuck(v)) {
      write(chain_.last_output(v), v);
      return;
    }
    double out = chain_.front(measure(v), ctx);
    out = chain_.back(delay(out, ctx), v);
    out = clip(out, v);
    chain_.remember(out, v);
    write(out, v);
  }

 protected:
  ChainedSensor(const xml::Element& element, LoadContext& ctx,
                std::initializer_list<std::string_view> known)
      : Component(element, ctx, known) {}
  // The raw measured value (JSBSim units).
  virtual double measure(const double* v) const = 0;

  SensorChain chain_;
};

}  // namespace fdm::internal
