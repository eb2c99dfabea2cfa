// Stateless FCS components: summer, gains, switch, deadband, fcs_function, angle, waypoints,
// distributor.
#include <cmath>

#include "fdm/units.hpp"
#include "math/function.hpp"
#include "load_settings.hpp"
#include "systems/components.hpp"

namespace fdm::internal {

namespace {

// <summer>: sum of the inputs plus <bias>.
class Summer final : public Component {
 public:
  Summer(const xml::Element& e, LoadContext& ctx) : Component(e, ctx, {"bias"}) {
    inputs_ = read_inputs(e, ctx.catalog, 1, -1);
    bias_ = optional_operand(e, "bias", 0.0, ctx.catalog);
  }
  void run(const RunContext& ctx) const override {
    double sum = bias_.read(ctx.v);
    for (const Operand& in : inputs_) sum += in.read(ctx.v);
    finish(sum, ctx);
  }
  // 1 .. FlatOp::kMaxInputs inputs that are properties read as they are (no '-', no number),
  // a number bias.
  bool flatten(FlatOp& op) const override {
    if (inputs_.empty() || inputs_.size() > FlatOp::kMaxInputs || !bias_.is_constant()) return false;
    if (!flatten_outputs(op)) return false;
    for (std::size_t k = 0; k < inputs_.size(); ++k) {
      if (inputs_[k].is_constant() || inputs_[k].negate) return false;
      op.in[k] = inputs_[k].index;
    }
    constexpr FlatOp::Kind kKinds[] = {FlatOp::Kind::Summer1, FlatOp::Kind::Summer2,
                                       FlatOp::Kind::Summer3, FlatOp::Kind::Summer4};
    op.kind = kKinds[inputs_.size() - 1];
    op.k = bias_.constant;
    return true;
  }

 private:
  std::vector<Operand> inputs_;
  Operand bias_;
};

// <pure_gain>, <scheduled_gain>, <aerosurface_scale>.
class Gain final : public Component {
 public:
  enum class Kind { Pure, Scheduled, AerosurfaceScale };
  Gain(const xml::Element& e, LoadContext& ctx, Kind kind)
      : Component(e, ctx, {"gain", "table", "domain", "range", "zero_centered"}), kind_(kind) {
    input_ = read_inputs(e, ctx.catalog, 1, 1)[0];
    if (kind == Kind::Pure && !e.child("gain")) {
      e.warn("<pure_gain> '" + name_ + "' has no <gain> (default: 1.0)");
    }
    gain_ = optional_operand(e, "gain", 1.0, ctx.catalog);
    if (kind == Kind::Scheduled) {
      const xml::Element t = e.child("table");
      if (!t) e.fail("<scheduled_gain> '" + name_ + "' needs a <table>");
      table_ = compile_table(t, ctx.catalog);
    }
    if (kind == Kind::AerosurfaceScale) {
      if (const xml::Element d = e.child("domain")) {
        if (d.child("min") && d.child("max")) {
          in_min_ = d.required_child_number("min", "");
          in_max_ = d.required_child_number("max", "");
        } else {
          d.warn("<domain> needs both <min> and <max>; using -1 .. 1");
        }
      }
      const xml::Element r = e.child("range");
      if (!r) e.fail("<aerosurface_scale> '" + name_ + "' needs a <range>");
      if (!r.child("min") || !r.child("max")) {
        r.fail("<range> of <aerosurface_scale> needs both <min> and <max>");
      }
      out_min_ = r.required_child_number("min", "");
      out_max_ = r.required_child_number("max", "");
      if (const xml::Element z = e.child("zero_centered")) {
        const std::string s = z.text();
        if (s == "0" || s == "false") zero_centered_ = false;
        else if (s != "1" && s != "true") z.fail("<zero_centered> must be 0, 1, false or true");
      }
      if (!zero_centered_ && in_max_ == in_min_) {
        e.fail("<aerosurface_scale> '" + name_ + "': degenerate <domain> (" +
               std::to_string(in_min_) + " .. " + std::to_string(in_max_) + ")");
      }
    }
  }
  void run(const RunContext& ctx) const override {
    const double in = input_.read(ctx.v);
    double out = 0.0;
    switch (kind_) {
      case Kind::Pure: out = gain_.read(ctx.v) * in; break;
      case Kind::Scheduled: out = gain_.read(ctx.v) * table_.evaluate(ctx.v, ctx.rng) * in; break;
      case Kind::AerosurfaceScale:
        if (zero_centered_) {
          if (in == 0.0) out = 0.0;
          else if (in > 0.0) out = in_max_ != 0.0 ? in / in_max_ * out_max_ : 0.0;
          else out = in_min_ != 0.0 ? in / in_min_ * out_min_ : 0.0;
        } else {
          out = out_min_ + (in - in_min_) / (in_max_ - in_min_) * (out_max_ - out_min_);
        }
        out *= gain_.read(ctx.v);
        break;
    }
    finish(out, ctx);
  }
  // pure_gain and aerosurface_scale whose input is a property read as it is, with a number gain.
  bool flatten(FlatOp& op) const override {
    if (kind_ == Kind::Scheduled || input_.is_constant() || input_.negate) return false;
    if (!gain_.is_constant() || !flatten_outputs(op)) return false;
    op.in[0] = input_.index;
    op.k = gain_.constant;
    if (kind_ == Kind::Pure) {
      op.kind = FlatOp::Kind::PureGain;
    } else if (zero_centered_) {
      if (in_max_ == 0.0 || in_min_ == 0.0) return false;  // (run() gives 0 on that side)
      op.kind = FlatOp::Kind::ScaleZeroCentered;
      op.a = in_max_;
      op.b = out_max_;
      op.c = in_min_;
      op.d = out_min_;
    } else {
      op.kind = FlatOp::Kind::ScaleLinear;
      op.a = out_min_;
      op.b = in_min_;
      op.c = in_max_ - in_min_;    // the differences run() takes, taken once: the same numbers
      op.d = out_max_ - out_min_;
    }
    return true;
  }

 private:
  Kind kind_;
  Operand input_, gain_;
  Function table_;
  double in_min_ = -1.0, in_max_ = 1.0, out_min_ = 0.0, out_max_ = 0.0;
  bool zero_centered_ = true;
};

// <switch>: the value of the first <test> that passes, else the <default> value (0 if none).
class Switch final : public Component {
 public:
  Switch(const xml::Element& e, LoadContext& ctx) : Component(e, ctx, {"default", "test"}) {
    const auto defaults = e.children("default");
    if (defaults.size() > 1) defaults[1].fail("<switch> '" + name_ + "' has more than one <default>");
    if (!defaults.empty()) default_ = value_of(defaults[0], ctx.catalog);
    for (const xml::Element& t : e.children("test")) {
      tests_.push_back(SwitchTest{compile_condition(t, ctx.catalog), value_of(t, ctx.catalog)});
    }
    if (tests_.empty() && defaults.empty()) {
      e.fail("<switch> '" + name_ + "' has neither <test> nor <default>");
    }
  }
  void run(const RunContext& ctx) const override {
    double out = default_.read(ctx.v);
    for (const SwitchTest& t : tests_) {
      if (t.condition.evaluate(ctx.v)) {
        out = t.value.read(ctx.v);
        break;
      }
    }
    finish(out, ctx);
  }
  bool flatten(FlatOp& op) const override {
    if (!flatten_outputs(op)) return false;
    if (flatten_single_test(op)) return true;
    op.kind = FlatOp::Kind::Switch;
    op.fallback = default_;
    op.tests = tests_.data();
    op.count = static_cast<std::uint32_t>(tests_.size());
    return true;
  }

 private:
  // One test of one comparison between a property read as it is and a number (either side):
  // FlatOp::Kind::Switch<comparison>, the property on the left (a < b is b > a, and so on: the same
  // IEEE comparisons, NaN included).
  bool flatten_single_test(FlatOp& op) const {
    if (tests_.size() != 1) return false;
    const Condition::Node* n = tests_[0].condition.single_comparison();
    if (!n) return false;
    const auto plain = [](const Operand& o) { return !o.is_constant() && !o.negate; };
    Comparison c = n->op;
    if (plain(n->lhs) && n->rhs.is_constant()) {
      op.in[0] = n->lhs.index;
      op.k = n->rhs.constant;
    } else if (n->lhs.is_constant() && plain(n->rhs)) {
      op.in[0] = n->rhs.index;
      op.k = n->lhs.constant;
      switch (c) {
        case Comparison::Greater: c = Comparison::Less; break;
        case Comparison::GreaterEqual: c = Comparison::LessEqual; break;
        case Comparison::Less: c = Comparison::Greater; break;
        case Comparison::LessEqual: c = Comparison::GreaterEqual; break;
        case Comparison::Equal: case Comparison::NotEqual: break;
      }
    } else {
      return false;
    }
    switch (c) {
      case Comparison::Equal: op.kind = FlatOp::Kind::SwitchEqual; break;
      case Comparison::NotEqual: op.kind = FlatOp::Kind::SwitchNotEqual; break;
      case Comparison::Greater: op.kind = FlatOp::Kind::SwitchGreater; break;
      case Comparison::GreaterEqual: op.kind = FlatOp::Kind::SwitchGreaterEqual; break;
      case Comparison::Less: op.kind = FlatOp::Kind::SwitchLess; break;
      case Comparison::LessEqual: op.kind = FlatOp::Kind::SwitchLessEqual; break;
    }
    op.fallback = default_;
    op.value = tests_[0].value;
    return true;
  }
  static Operand value_of(const xml::Element& e, PropertyCatalog& catalog) {
    if (!e.has_attribute("value")) e.fail(std::string("<") + e.name() + "> of a <switch> needs a value= attribute");
    return parse_operand(e.attribute("value"), catalog, e);
  }
  Operand default_;
  std::vector<SwitchTest> tests_;  // (FlatOp::tests points here: not changed after load)
};

// <deadband>: zero inside +-width/2, the input shifted towards zero outside, times <gain>.
class Deadband final : public Component {
 public:
  Deadband(const xml::Element& e, LoadContext& ctx) : Component(e, ctx, {"width", "gain"}) {
    input_ = read_inputs(e, ctx.catalog, 1, 1)[0];
    width_ = optional_operand(e, "width", 0.0, ctx.catalog);
    gain_ = optional_operand(e, "gain", 1.0, ctx.catalog);
  }
  void run(const RunContext& ctx) const override {
    const double in = input_.read(ctx.v);
    const double half = 0.5 * width_.read(ctx.v);
    double out = 0.0;
    if (in < -half) out = (in + half) * gain_.read(ctx.v);
    else if (in > half) out = (in - half) * gain_.read(ctx.v);
    finish(out, ctx);
  }

 private:
  Operand input_, width_, gain_;
};

// <fcs_function>: the value of its <function>, times its <input> when it has one (JSBSim's
// FGFCSFunction multiplies the function's value by the first input: the c310's autopilot
// schedules its climb-rate command as <input> altitude error times a function of altitude).
class FcsFunction final : public Component {
 public:
  FcsFunction(const xml::Element& e, LoadContext& ctx) : Component(e, ctx, {"function"}) {
    const xml::Element f = e.child("function");
    if (!f) e.fail("<fcs_function> '" + name_ + "' needs a <function>");
    const std::vector<Operand> in = read_inputs(e, ctx.catalog, 0, -1);
    if (in.size() > 1) e.warn("<fcs_function> '" + name_ + "': only the first <input> is used, as JSBSim does");
    if (!in.empty()) {
      input_ = in.front();
      has_input_ = true;
    }
    function_ = compile_function(f, ctx.catalog);
    if (function_.output() != kNoProperty) {
      add_output_targets(targets_, ctx.catalog.name(function_.output()), ctx.catalog);
      plan_writes();
    }
  }
  void run(const RunContext& ctx) const override {
    double value = function_.evaluate(ctx.v, ctx.rng);
    if (has_input_) value *= input_.read(ctx.v);
    finish(value, ctx);
  }

 private:
  Function function_;
  Operand input_;
  bool has_input_ = false;
};

// Reads the factor turning an element's value into radians from its unit= (RAD default, DEG).
double angle_unit(const xml::Element& e) {
  const std::string u = e.attribute("unit");
  if (u.empty() || u == "RAD") return 1.0;
  if (u == "DEG") return units::kDegToRad;
  e.fail("unknown unit '" + u + "' for <" + e.name() + "> (expected DEG or RAD)");
}

// <angle>: the signed smallest angle from source to target, in (-pi, pi], in unit= (RAD default).
class Angle final : public Component {
 public:
  Angle(const xml::Element& e, LoadContext& ctx)
      : Component(e, ctx, {"target_angle", "source_angle"}) {
    const xml::Element t = e.child("target_angle");
    const xml::Element s = e.child("source_angle");
    if (!t) e.fail("<angle> '" + name_ + "' needs a <target_angle>");
    if (!s) e.fail("<angle> '" + name_ + "' needs a <source_angle>");
    target_ = parse_operand_element(t, ctx.catalog);
    source_ = parse_operand_element(s, ctx.catalog);
    target_unit_ = angle_unit(t);
    source_unit_ = angle_unit(s);
    out_unit_ = 1.0 / angle_unit(e);
  }
  void run(const RunContext& ctx) const override {
    const double t = target_.read(ctx.v) * target_unit_;
    const double s = source_.read(ctx.v) * source_unit_;
    // atan2(sin(t - s), cos(t - s)) is the wrapped difference; JSBSim takes acos of the dot
    // product and the sign of the cross product, which is the same angle.
    const double a = std::atan2(std::sin(t - s), std::cos(t - s));
    finish(a * out_unit_, ctx);
  }

 private:
  Operand target_, source_;
  double target_unit_ = 1, source_unit_ = 1, out_unit_ = 1;
};

// <waypoint_heading> / <waypoint_distance>: great-circle bearing (0 .. 2 pi) or distance from
// the source to the target position on a sphere (the latitudes as given; the radius <radius>,
// else the WGS-84 equatorial radius), as the 2020.3 reference binary computes them.
class Waypoint final : public Component {
 public:
  Waypoint(const xml::Element& e, LoadContext& ctx, bool heading)
      : Component(e, ctx, {"target_latitude", "target_longitude", "source_latitude",
                           "source_longitude", "radius"}),
        heading_(heading) {
    read(e, "target_latitude", target_lat_, target_lat_unit_, ctx);
    read(e, "target_longitude", target_lon_, target_lon_unit_, ctx);
    read(e, "source_latitude", source_lat_, source_lat_unit_, ctx);
    read(e, "source_longitude", source_lon_, source_lon_unit_, ctx);
    const std::string u = e.attribute("unit");
    if (heading) {
      if (u.empty() || u == "RAD") out_unit_ = 1.0;
      else if (u == "DEG") out_unit_ = units::kRadToDeg;
      else e.fail("unknown unit '" + u + "' in <waypoint_heading> (expected DEG or RAD)");
    } else {
      if (u.empty() || u == "FT") out_unit_ = 1.0;
      else if (u == "M") out_unit_ = units::kFtToM;
      else e.fail("unknown unit '" + u + "' in <waypoint_distance> (expected FT or M)");
      if (e.child("radius")) radius_ft_ = e.required_child_number("radius", "FT");
      if (e.child("radius") && !(radius_ft_ > 0)) e.child("radius").fail("<radius> must be positive");
    }
  }
  void run(const RunContext& ctx) const override {
    // JSBSim 2020.3's FGWaypoint: the haversine formulas on the latitudes as given (the source's
    // geodetic latitude is not made geocentric), on a sphere of <radius> or of the WGS-84
    // equatorial radius (checked with the 2020.3 binary: the c310's first waypoint from
    // 0.5193993290 N, 1.6609223194 W reads 3.7695537989 rad and 55871.2495 ft in both).
    const double slat = source_lat_.read(ctx.v) * source_lat_unit_;
    const double slon = source_lon_.read(ctx.v) * source_lon_unit_;
    const double tlat = target_lat_.read(ctx.v) * target_lat_unit_;
    const double tlon = target_lon_.read(ctx.v) * target_lon_unit_;
    constexpr double kEquatorialRadiusFt = 20925646.32546;  // WGS-84 semi-major axis
    const double dlon = tlon - slon;
    double out;
    if (heading_) {
      const double y = std::sin(dlon) * std::cos(tlat);
      const double xx = std::cos(slat) * std::sin(tlat) - std::sin(slat) * std::cos(tlat) * std::cos(dlon);
      out = std::atan2(y, xx);
      if (out < 0) out += 2.0 * units::kPi;
    } else {
      const double r = radius_ft_ > 0 ? radius_ft_ : kEquatorialRadiusFt;
      const double s1 = std::sin(0.5 * (tlat - slat)), s2 = std::sin(0.5 * dlon);
      double h = s1 * s1 + std::cos(slat) * std::cos(tlat) * s2 * s2;
      h = h < 0 ? 0 : (h > 1 ? 1 : h);
      out = 2.0 * r * std::atan2(std::sqrt(h), std::sqrt(1.0 - h));
    }
    finish(out * out_unit_, ctx);
  }

 private:
  void read(const xml::Element& e, const char* child, Operand& op, double& unit, LoadContext& ctx) {
    const xml::Element c = e.child(child);
    if (!c) e.fail("<" + e.name() + "> '" + name_ + "' needs a <" + child + ">");
    op = parse_operand_element(c, ctx.catalog);
    unit = angle_unit(c);
  }
  bool heading_;
  Operand target_lat_, target_lon_, source_lat_, source_lon_;
  double target_lat_unit_ = 1, target_lon_unit_ = 1, source_lat_unit_ = 1, source_lon_unit_ = 1;
  double out_unit_ = 1;
  double radius_ft_ = 0;  // 0: the WGS-84 equatorial radius, as JSBSim 2020.3
};

// <distributor type="inclusive|exclusive">: each <case> whose <test> passes (or that has none)
// sets its <property value="...">name</property> pairs; exclusive stops after the first passing
// tested case.
class Distributor final : public Component {
 public:
  Distributor(const xml::Element& e, LoadContext& ctx) : Component(e, ctx, {"case"}, false) {
    const std::string t = e.attribute("type");
    if (t == "inclusive") exclusive_ = false;
    else if (t == "exclusive") exclusive_ = true;
    else e.fail("<distributor> '" + name_ + "' needs type=\"inclusive\" or type=\"exclusive\", found '" + t + "'");
    for (const xml::Element& c : e.children("case")) {
      warn_unknown_children(c, {"test", "property"});
      Case k;
      const auto tests = c.children("test");
      if (tests.size() > 1) tests[1].fail("a <case> takes at most one <test>");
      if (!tests.empty()) {
        k.has_test = true;
        k.test = compile_condition(tests[0], ctx.catalog);
      }
      for (const xml::Element& p : c.children("property")) {
        const std::string target = canonical_property_name(p.text());
        if (!is_valid_property_name(target)) p.fail("<property> must name a property, found '" + p.text() + "'");
        if (!p.has_attribute("value")) p.fail("<property> in a <case> needs a value= attribute");
        k.pairs.push_back({ctx.catalog.intern(target), parse_operand(p.attribute("value"), ctx.catalog, p)});
        other_writes_.push_back(k.pairs.back().target);
      }
      cases_.push_back(std::move(k));
    }
    if (cases_.empty()) e.fail("<distributor> '" + name_ + "' has no <case>");
  }
  void run(const RunContext& ctx) const override {
    bool done = false;
    for (const Case& c : cases_) {
      if (c.has_test) {
        if (exclusive_ && done) continue;
        if (!c.test.evaluate(ctx.v)) continue;
        done = true;
      }
      for (const Pair& p : c.pairs) ctx.v[p.target] = p.value.read(ctx.v);
    }
  }

 private:
  struct Pair {
    PropertyIndex target;
    Operand value;
  };
  struct Case {
    bool has_test = false;
    Condition test;
    std::vector<Pair> pairs;
  };
  bool exclusive_ = false;
  std::vector<Case> cases_;
};

}  // namespace

std::shared_ptr<const Component> make_basic_component(const xml::Element& e, LoadContext& ctx) {
  const std::string n = e.name();
  if (n == "summer") return std::make_shared<Summer>(e, ctx);
  if (n == "pure_gain") return std::make_shared<Gain>(e, ctx, Gain::Kind::Pure);
  if (n == "scheduled_gain") return std::make_shared<Gain>(e, ctx, Gain::Kind::Scheduled);
  if (n == "aerosurface_scale") return std::make_shared<Gain>(e, ctx, Gain::Kind::AerosurfaceScale);
  if (n == "switch") return std::make_shared<Switch>(e, ctx);
  if (n == "deadband") return std::make_shared<Deadband>(e, ctx);
  if (n == "fcs_function") return std::make_shared<FcsFunction>(e, ctx);
  if (n == "angle") return std::make_shared<Angle>(e, ctx);
  if (n == "waypoint_heading") return std::make_shared<Waypoint>(e, ctx, true);
  if (n == "waypoint_distance") return std::make_shared<Waypoint>(e, ctx, false);
  if (n == "distributor") return std::make_shared<Distributor>(e, ctx);
  return nullptr;
}

}  // namespace fdm::internal
