// FCS components with memory: filters, pid, integrator, actuator, kinematic, sensor. Their state
// lives in hidden catalog slots (see StateAllocator), never in the component.
#include <algorithm>
#include <cfloat>
#include <cmath>

#include "load_settings.hpp"
#include "systems/components.hpp"
#include "systems/sensor_chain.hpp"

namespace fdm::internal {

namespace {

PropertyIndex intern_checked(const xml::Element& e, PropertyCatalog& catalog, const std::string& name) {
  if (!is_valid_property_name(name)) e.fail("'" + name + "' is not a valid property name");
  return catalog.intern(name);
}

// <lag_filter> C1/(s+C1), <lead_lag_filter> (C1 s+C2)/(C3 s+C4),
// <second_order_filter> (C1 s^2+C2 s+C3)/(C4 s^2+C5 s+C6), <washout_filter> s/(s+C1), all
// discretised with Tustin's rule at the channel step, as JSBSim's FGFilter does. Coefficients may
// be properties. The first run after load outputs 0 and starts from zero memories (JSBSim).
class Filter final : public Component {
 public:
  enum class Kind { Lag, LeadLag, SecondOrder, Washout };
  Filter(const xml::Element& e, LoadContext& ctx, Kind kind)
      : Component(e, ctx, {"c1", "c2", "c3", "c4", "c5", "c6", "trigger"}), kind_(kind) {
    input_ = read_inputs(e, ctx.catalog, 1, 1)[0];
    static const char* kNames[] = {"c1", "c2", "c3", "c4", "c5", "c6"};
    for (int i = 0; i < 6; ++i) c_[i] = optional_operand(e, kNames[i], 0.0, ctx.catalog);
    const int needed = kind == Kind::SecondOrder ? 6 : kind == Kind::LeadLag ? 4 : 1;
    bool any = false;
    for (int i = 0; i < needed; ++i) any = any || e.child(kNames[i]);
    if (!any) e.fail("<" + type_ + "> '" + name_ + "' gives none of its coefficients");
    if (kind == Kind::Lag || kind == Kind::Washout) {
      if (!e.child("c1")) e.fail("<" + type_ + "> '" + name_ + "' needs <c1>");
    }
    if (e.child("trigger")) e.child("trigger").warn("<trigger> applies to <integrator>; ignored here");
    state_ = ctx.state.allocate(5);  // initialised, x1, x2, y1, y2
  }

  void run(const RunContext& ctx) const override {
    double* s = ctx.v + state_;
    const double x = input_.read(ctx.v);
    double c[6];
    for (int i = 0; i < 6; ++i) c[i] = c_[i].read(ctx.v);
    if (ctx.trimming) {
      // Steady state for the present input (the DC gain), memories consistent with it.
      double y = s[3];
      switch (kind_) {
        case Kind::Lag: y = x; break;
        case Kind::LeadLag: if (c[3] != 0.0) y = x * c[1] / c[3]; break;
        case Kind::SecondOrder: if (c[5] != 0.0) y = x * c[2] / c[5]; break;
        case Kind::Washout: y = 0.0; break;
      }
      s[0] = 1.0;
      s[1] = s[2] = x;
      s[3] = s[4] = y;
      finish(y, ctx);
      return;
    }
    if (s[0] == 0.0) {
      s[0] = 1.0;
      s[1] = s[2] = s[3] = s[4] = 0.0;
      finish(0.0, ctx);
      return;
    }
    const double dt = ctx.dt_s;
    double y = s[3];
    if (dt > 0.0) {
      switch (kind_) {
        case Kind::Lag: {
          const double den = 2.0 + dt * c[0];
          if (den != 0.0) y = (x + s[1]) * (dt * c[0] / den) + s[3] * ((2.0 - dt * c[0]) / den);
          break;
        }
        case Kind::LeadLag: {
          const double den = 2.0 * c[2] + dt * c[3];
          if (den != 0.0) {
            y = x * ((2.0 * c[0] + dt * c[1]) / den) + s[1] * ((dt * c[1] - 2.0 * c[0]) / den) +
                s[3] * ((2.0 * c[2] - dt * c[3]) / den);
          }
          break;
        }
        case Kind::SecondOrder: {
          const double dt2 = dt * dt;
          const double den = 4.0 * c[3] + 2.0 * c[4] * dt + c[5] * dt2;
          if (den != 0.0) {
            const double ca = (4.0 * c[0] + 2.0 * c[1] * dt + c[2] * dt2) / den;
            const double cb = (2.0 * c[2] * dt2 - 8.0 * c[0]) / den;
            const double cc = (4.0 * c[0] - 2.0 * c[1] * dt + c[2] * dt2) / den;
            const double cd = (2.0 * c[5] * dt2 - 8.0 * c[3]) / den;
            const double ce = (4.0 * c[3] - 2.0 * c[4] * dt + c[5] * dt2) / den;
            y = x * ca + s[1] * cb + s[2] * cc - s[3] * cd - s[4] * ce;
          }
          break;
        }
        case Kind::Washout: {
          const double den = 2.0 + dt * c[0];
          if (den != 0.0) y = (x - s[1]) * (2.0 / den) + s[3] * ((2.0 - dt * c[0]) / den);
          break;
        }
      }
      s[4] = s[3];
      s[3] = y;
      s[2] = s[1];
      s[1] = x;
    }
    // dt == 0: no time passes, the filter holds its output.
    finish(y, ctx);
  }

 private:
  Kind kind_;
  Operand input_;
  Operand c_[6];
  PropertyIndex state_ = kNoProperty;
};

// <pid> and <integrator> (JSBSim: an integrator is a pid with ki = c1, trapezoidal by default).
// <trigger>: non-zero holds the integral (anti-windup), negative resets it to 0.
class Pid final : public Component {
 public:
  enum class Integration { None, Rect, Trap, Ab2, Ab3 };
  Pid(const xml::Element& e, LoadContext& ctx, bool integrator)
      : Component(e, ctx,
                  integrator ? std::initializer_list<std::string_view>{"c1", "trigger"}
                             : std::initializer_list<std::string_view>{"kp", "ki", "kd", "trigger",
                                                                       "pvdot"}) {
    input_ = read_inputs(e, ctx.catalog, 1, 1)[0];
    const std::string t = e.attribute("type");
    if (!integrator) {
      if (t == "standard") standard_ = true;
      else if (!t.empty()) e.fail("unknown <pid> type '" + t + "' (expected standard)");
    }
    xml::Element ki = e.child(integrator ? "c1" : "ki");
    if (integrator && !ki) e.fail("<integrator> '" + name_ + "' needs <c1>");
    if (ki) {
      const std::string it = ki.attribute("type", integrator ? "trap" : "ab2");
      if (it == "rect") integration_ = Integration::Rect;
      else if (it == "trap") integration_ = Integration::Trap;
      else if (it == "ab2") integration_ = Integration::Ab2;
      else if (it == "ab3") integration_ = Integration::Ab3;
      else ki.fail("unknown integration type '" + it + "' (expected rect, trap, ab2 or ab3)");
      ki_ = parse_operand_element(ki, ctx.catalog);
    }
    kp_ = optional_operand(e, "kp", 0.0, ctx.catalog);
    kd_ = optional_operand(e, "kd", 0.0, ctx.catalog);
    if (const xml::Element tr = e.child("trigger")) trigger_ = parse_operand_element(tr, ctx.catalog);
    if (const xml::Element pv = e.child("pvdot")) {
      pvdot_ = parse_operand_element(pv, ctx.catalog);
      has_pvdot_ = true;
    }
    state_ = ctx.state.allocate(4);  // integral, input(n-1), input(n-2), last initial value seen
    if (!base_path_.empty()) {
      initial_ = intern_checked(e, ctx.catalog, base_path_ + "/initial-integrator-value");
    }
  }

  void run(const RunContext& ctx) const override {
    double* s = ctx.v + state_;
    const double x = input_.read(ctx.v);
    const double dt = ctx.dt_s;
    if (initial_ != kNoProperty && ctx.v[initial_] != s[3]) {
      s[3] = ctx.v[initial_];  // written since the last run: it sets the integral
      s[0] = s[3];
    }
    double d = 0.0;
    if (has_pvdot_) d = pvdot_.read(ctx.v);
    else if (dt > 0.0 && !ctx.trimming) d = (x - s[1]) / dt;

    const double test = trigger_.read(ctx.v);
    double delta = 0.0;
    if (std::fabs(test) < 1e-6) {
      switch (integration_) {
        case Integration::None: break;
        case Integration::Rect: delta = x; break;
        case Integration::Trap: delta = 0.5 * (x + s[1]); break;
        case Integration::Ab2: delta = 1.5 * x - 0.5 * s[1]; break;
        case Integration::Ab3: delta = (23.0 * x - 16.0 * s[1] + 5.0 * s[2]) / 12.0; break;
      }
    }
    if (test < 0.0) s[0] = 0.0;
    if (!ctx.trimming) s[0] += ki_.read(ctx.v) * dt * delta;  // trimming: the integral holds
    const double kp = kp_.read(ctx.v), kd = kd_.read(ctx.v);
    const double out = standard_ ? kp * (x + s[0] + kd * d) : kp * x + s[0] + kd * d;
    s[2] = test < 0.0 ? 0.0 : s[1];
    s[1] = x;
    finish(out, ctx);
  }

 private:
  Operand input_, kp_, ki_, kd_, trigger_, pvdot_;
  bool has_pvdot_ = false;
  bool standard_ = false;
  Integration integration_ = Integration::None;
  PropertyIndex state_ = kNoProperty;
  PropertyIndex initial_ = kNoProperty;
};

// <actuator>: failures, then lag, rate limit, deadband, hysteresis, bias, delay, clip (JSBSim's
// order). fcs/<name>/malfunction/fail_zero|fail_hardover|fail_stuck are inputs (non-zero: on),
// fcs/<name>/saturated an output. The first run after load and every run while trimming pass the
// input straight through and reset the memories to it.
class Actuator final : public Component {
 public:
  Actuator(const xml::Element& e, LoadContext& ctx)
      : Component(e, ctx, {"lag", "rate_limit", "bias", "deadband_width", "hysteresis_width"}) {
    input_ = read_inputs(e, ctx.catalog, 1, 1)[0];
    if (const xml::Element l = e.child("lag")) {
      lag_ = parse_operand_element(l, ctx.catalog);
      has_lag_ = !(lag_.is_constant() && lag_.constant == 0.0);
    }
    for (const xml::Element& r : e.children("rate_limit")) {
      const Operand op = parse_operand_element(r, ctx.catalog);
      if (r.has_attribute("sense")) {
        const std::string sense = r.attribute("sense");
        if (sense.rfind("incr", 0) == 0) { incr_ = op; has_incr_ = true; }
        else if (sense.rfind("decr", 0) == 0) { decr_ = op; has_decr_ = true; }
        else r.fail("unknown rate_limit sense '" + sense + "' (expected incr or decr)");
      } else {
        incr_ = decr_ = op;
        has_incr_ = has_decr_ = true;
      }
    }
    bias_ = optional_operand(e, "bias", 0.0, ctx.catalog);
    deadband_ = optional_operand(e, "deadband_width", 0.0, ctx.catalog);
    hysteresis_ = optional_operand(e, "hysteresis_width", 0.0, ctx.catalog);
    if (base_path_.empty()) e.fail("<actuator> needs a name= attribute");
    fail_zero_ = intern_checked(e, ctx.catalog, base_path_ + "/malfunction/fail_zero");
    fail_hardover_ = intern_checked(e, ctx.catalog, base_path_ + "/malfunction/fail_hardover");
    fail_stuck_ = intern_checked(e, ctx.catalog, base_path_ + "/malfunction/fail_stuck");
    saturated_ = intern_checked(e, ctx.catalog, base_path_ + "/saturated");
    other_writes_.push_back(saturated_);
    // initialised, previous output, lag input, lag output, rate-limit output, hysteresis output
    state_ = ctx.state.allocate(6);
  }

  void run(const RunContext& ctx) const override {
    double* v = ctx.v;
    double* s = v + state_;
    const bool initialised = s[0] != 0.0 && !ctx.trimming;
    const double dt = ctx.dt_s;
    double x = input_.read(v);
    if (v[fail_zero_] != 0.0) x = 0.0;
    if (v[fail_hardover_] != 0.0) x = x < 0.0 ? clip_min_.read(v) : clip_max_.read(v);
    double out = x;
    if (v[fail_stuck_] != 0.0) {
      out = s[1];
    } else {
      if (has_lag_) {
        const double lag = lag_.read(v);
        const double in = out;
        if (initialised) {
          const double den = 2.0 + dt * lag;
          if (den != 0.0) out = (dt * lag / den) * (in + s[2]) + s[3] * ((2.0 - dt * lag) / den);
        }
        s[2] = in;
        s[3] = out;
      }
      if (has_incr_ || has_decr_) {
        if (initialised) {
          const double delta = out - s[4];
          if (has_incr_) {
            const double r = incr_.read(v);
            if (delta > dt * r) out = s[4] + r * dt;
          }
          if (has_decr_) {
            const double r = -decr_.read(v);
            if (delta < dt * r) out = s[4] + r * dt;
          }
        }
        s[4] = out;
      }
      const double db = deadband_.read(v);
      if (db != 0.0) {
        if (out < -0.5 * db) out += 0.5 * db;
        else if (out > 0.5 * db) out -= 0.5 * db;
        else out = 0.0;
      }
      const double hw = hysteresis_.read(v);
      if (hw != 0.0) {
        if (initialised) {
          if (out > s[5]) out = std::max(s[5], out - 0.5 * hw);
          else if (out < s[5]) out = std::min(s[5], out + 0.5 * hw);
        }
        s[5] = out;
      }
      out += bias_.read(v);
      out = delay(out, ctx);
    }
    s[1] = out;
    s[0] = 1.0;
    out = clip(out, v);
    if (clip_) {
      const double hi = clip_max_.read(v), lo = clip_min_.read(v);
      v[saturated_] = ((out >= hi && hi != 0.0) || (out <= lo && lo != 0.0)) ? 1.0 : 0.0;
    }
    write(out, v);
  }

 private:
  Operand input_, lag_, incr_, decr_, bias_, deadband_, hysteresis_;
  bool has_lag_ = false, has_incr_ = false, has_decr_ = false;
  PropertyIndex fail_zero_ = kNoProperty, fail_hardover_ = kNoProperty, fail_stuck_ = kNoProperty;
  PropertyIndex saturated_ = kNoProperty;
  PropertyIndex state_ = kNoProperty;
};

// <kinematic>: moves towards the input through the <traverse> detents, each interval taking its
// <time> for the full interval. Without <noscale/> the input is normalised (0..1 of the last
// detent). While trimming the output jumps to the input.
class Kinematic final : public Component {
 public:
  Kinematic(const xml::Element& e, LoadContext& ctx)
      : Component(e, ctx, {"traverse", "noscale"}) {
    input_ = read_inputs(e, ctx.catalog, 1, 1)[0];
    scale_ = !e.child("noscale");
    const xml::Element t = e.child("traverse");
    if (!t) e.fail("<kinematic> '" + name_ + "' needs a <traverse>");
    warn_unknown_children(t, {"setting"});
    for (const xml::Element& s : t.children("setting")) {
      detents_.push_back(s.required_child_number("position", ""));
      times_.push_back(s.required_child_number("time", "SEC"));
      if (detents_.size() > 1 && detents_.back() < detents_[detents_.size() - 2]) {
        s.fail("<kinematic> detent positions must not decrease");
      }
    }
    if (detents_.size() < 2) t.fail("<kinematic> '" + name_ + "' needs at least 2 <setting>s");
    state_ = ctx.state.allocate(1);
    // With an <output>, the travel starts from that property's value in every pass, as JSBSim's
    // FGKinemat reads its output node first: a gear kinematic writing gear/gear-pos-norm (1,
    // gear down, until something moves it) starts down, and a position written from outside
    // (a script, the API) is where the next pass moves on from.
    if (e.child("output")) from_output_ = first_output();
  }

  void run(const RunContext& ctx) const override {
    double* s = ctx.v + state_;
    const std::size_t n = detents_.size();
    double x = input_.read(ctx.v);
    if (scale_) x *= detents_.back();
    x = std::clamp(x, detents_.front(), detents_.back());
    double out = from_output_ != kNoProperty ? ctx.v[from_output_] : s[0];
    if (ctx.trimming) {
      out = x;
    } else {
      double left = ctx.dt_s;
      for (std::size_t guard = 0; left > 0.0 && !equal_to_roundoff(x, out) && guard < 2 * n + 2;
           ++guard) {
        std::size_t k = 1;
        while (k < n - 1 && (x < out ? detents_[k] < out : detents_[k] <= out)) ++k;
        if (times_[k] <= 0.0) {
          out = x;
          break;
        }
        const double rate = (detents_[k] - detents_[k - 1]) / times_[k];
        const double target = std::clamp(x, detents_[k - 1], detents_[k]);
        double step = rate > 0.0 ? std::fabs(target - out) / rate : 0.0;
        if (left < step) {
          out += (out < x ? 1.0 : -1.0) * left * rate;
          step = left;
        } else {
          out = target;
        }
        left -= step;
        if (rate <= 0.0 && step == 0.0 && out != x) {
          out = target;  // zero-width interval: nothing to traverse
        }
      }
    }
    s[0] = out;
    finish(out, ctx);
  }

 private:
  static bool equal_to_roundoff(double a, double b) {
    return std::fabs(a - b) <= 2.0 * DBL_EPSILON * std::max(std::fabs(a), std::fabs(b));
  }
  Operand input_;
  bool scale_ = true;
  std::vector<double> detents_, times_;
  PropertyIndex state_ = kNoProperty;
  PropertyIndex from_output_ = kNoProperty;  // the first <output>, read before each pass
};

// <sensor>: lag, noise, drift, gain, bias, delay, failures, quantization, clip (JSBSim's order).
// fcs/<name>/malfunction/fail_low|fail_high|fail_stuck are inputs; a named <quantization>
// publishes the quantized count at fcs/<quantization-name>.
class Sensor final : public ChainedSensor {
 public:
  Sensor(const xml::Element& e, LoadContext& ctx)
      : ChainedSensor(e, ctx, {"lag", "noise", "quantization", "drift_rate", "gain", "bias"}) {
    input_ = read_inputs(e, ctx.catalog, 1, 1)[0];
    if (base_path_.empty()) e.fail("<sensor> needs a name= attribute");
    chain_.load(e, ctx, base_path_);
    if (chain_.quantized() != kNoProperty) other_writes_.push_back(chain_.quantized());
  }

 private:
  double measure(const double* v) const override { return input_.read(v); }

  Operand input_;
};

}  // namespace

std::shared_ptr<const Component> make_dynamic_component(const xml::Element& e, LoadContext& ctx) {
  const std::string n = e.name();
  if (n == "lag_filter") return std::make_shared<Filter>(e, ctx, Filter::Kind::Lag);
  if (n == "lead_lag_filter") return std::make_shared<Filter>(e, ctx, Filter::Kind::LeadLag);
  if (n == "second_order_filter") return std::make_shared<Filter>(e, ctx, Filter::Kind::SecondOrder);
  if (n == "washout_filter") return std::make_shared<Filter>(e, ctx, Filter::Kind::Washout);
  if (n == "pid") return std::make_shared<Pid>(e, ctx, false);
  if (n == "integrator") return std::make_shared<Pid>(e, ctx, true);
  if (n == "actuator") return std::make_shared<Actuator>(e, ctx);
  if (n == "kinematic") return std::make_shared<Kinematic>(e, ctx);
  if (n == "sensor") return std::make_shared<Sensor>(e, ctx);
  return nullptr;
}

}  // namespace fdm::internal
