#include "systems/components.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "fdm/error.hpp"
#include "fdm/units.hpp"
#include "load_settings.hpp"

namespace fdm::internal {

namespace {

// Control surfaces whose -rad/-deg/mag- properties JSBSim's FGFCS keeps in step.
struct SurfaceName {
  const char* stem;
  bool has_mag;
};
constexpr SurfaceName kSurfaces[] = {
    {"left-aileron", true}, {"right-aileron", true}, {"elevator", true}, {"rudder", true},
    {"flap", false},        {"speedbrake", true},    {"spoiler", true},
};

void push_unique(std::vector<OutputTarget>& targets, PropertyIndex index, OutputTarget::Kind kind) {
  for (const OutputTarget& t : targets) {
    if (t.index == index) return;  // one writer per property per component
  }
  targets.push_back({index, kind});
}

}  // namespace

PropertyIndex StateAllocator::allocate(int count, double initial) {
  PropertyIndex first = kNoProperty;
  for (int k = 0; k < count; ++k) {
    std::string name;
    do {
      name = "systems/_state/" + std::to_string(next_++);
    } while (catalog_.find(name) != kNoProperty);
    const PropertyIndex i = catalog_.intern(name, initial);
    catalog_.set_default_value(i, initial);
    if (k == 0) first = i;
    if (i != first + k) throw Error("internal: hidden state slots are not consecutive");
  }
  return first;
}

std::string component_property_path(const std::string& name) {
  if (name.find('/') != std::string::npos) return canonical_property_name(name);
  std::string out = "fcs/";
  for (char c : name) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (std::isupper(u)) out += static_cast<char>(std::tolower(u));
    else if (std::isspace(u)) out += '-';
    else out += c;
  }
  return out;
}

void add_output_targets(std::vector<OutputTarget>& targets, const std::string& name,
                        PropertyCatalog& catalog) {
  const std::string canonical = canonical_property_name(name);
  push_unique(targets, catalog.intern(canonical), OutputTarget::Kind::Plain);
  for (const SurfaceName& s : kSurfaces) {
    const std::string base = std::string("fcs/") + s.stem + "-pos-";
    const std::string mag = std::string("fcs/mag-") + s.stem + "-pos-rad";
    if (canonical == base + "rad") {
      push_unique(targets, catalog.intern(base + "deg"), OutputTarget::Kind::RadToDeg);
      if (s.has_mag) push_unique(targets, catalog.intern(mag), OutputTarget::Kind::Abs);
    } else if (canonical == base + "deg") {
      push_unique(targets, catalog.intern(base + "rad"), OutputTarget::Kind::DegToRad);
      if (s.has_mag) push_unique(targets, catalog.intern(mag), OutputTarget::Kind::AbsDegToRad);
    }
  }
}

Operand optional_operand(const xml::Element& element, const char* child, double fallback,
                         PropertyCatalog& catalog) {
  const xml::Element c = element.child(child);
  if (!c) return constant_operand(fallback);
  return parse_operand_element(c, catalog);
}

Component::Component(const xml::Element& element, LoadContext& ctx,
                     std::initializer_list<std::string_view> known, bool publish_name)
    : name_(element.attribute("name")), type_(element.name()) {
  PropertyCatalog& catalog = ctx.catalog;

  // Unknown children: a warning naming file and line, as everywhere in the loader.
  static constexpr std::string_view kCommon[] = {"input", "output", "clipto", "delay",
                                                 "documentation", "description"};
  for (const xml::Element& c : element.children()) {
    const std::string n = c.name();
    const bool ok = std::find(known.begin(), known.end(), n) != known.end() ||
                    std::find(std::begin(kCommon), std::end(kCommon), n) != std::end(kCommon);
    if (!ok && load_settings().warn_unknown_elements) {
      c.warn("unknown element <" + n + "> in <" + type_ + "> '" + name_ + "' ignored");
    }
  }

  if (!name_.empty()) {
    base_path_ = component_property_path(name_);
    if (!is_valid_property_name(base_path_)) {
      element.fail("component name '" + name_ + "' does not make a valid property name ('" +
                   base_path_ + "')");
    }
  }

  for (const xml::Element& out : element.children("output")) {
    const std::string p = canonical_property_name(out.text());
    if (p.empty() || !is_valid_property_name(p)) {
      out.fail("<output> must name a property, found '" + out.text() + "'");
    }
    add_output_targets(targets_, p, catalog);
  }
  if (publish_name && !base_path_.empty()) add_output_targets(targets_, base_path_, catalog);

  if (const xml::Element c = element.child("clipto")) {
    const xml::Element lo = c.child("min");
    const xml::Element hi = c.child("max");
    if (!lo || !hi) {
      c.warn(std::string("<clipto> without <") + (lo ? "max" : "min") +
             "> is ignored (as JSBSim does)");
    } else {
      clip_min_ = parse_operand_element(lo, catalog);
      clip_max_ = parse_operand_element(hi, catalog);
      clip_ = true;
      const std::string t = c.attribute("type");
      if (t == "cyclic") cyclic_ = true;
      else if (!t.empty()) c.fail("unknown <clipto> type '" + t + "' (expected cyclic)");
      if (clip_min_.is_constant() && clip_max_.is_constant() &&
          clip_max_.constant < clip_min_.constant) {
        c.fail("<clipto> max (" + std::to_string(clip_max_.constant) + ") is below min (" +
               std::to_string(clip_min_.constant) + ")");
      }
    }
  }

  if (const xml::Element d = element.child("delay")) {
    const double value = d.number();
    if (value < 0) d.fail("<delay> must not be negative");
    const std::string t = d.attribute("type");
    double frames = 0;
    if (t == "frames") {
      frames = std::floor(value + 1e-9);
    } else if (t.empty() || t == "time") {
      const double channel_dt = ctx.options.nominal_dt_s * ctx.execrate;
      if (!(channel_dt > 0)) d.fail("<delay> in seconds needs a positive nominal step");
      frames = std::floor(value / channel_dt + 1e-9);
    } else {
      d.fail("unknown <delay> type '" + t + "' (expected time or frames)");
    }
    if (frames > 100000) d.fail("<delay> of more than 100000 frames");
    delay_frames_ = static_cast<int>(frames);
    if (delay_frames_ > 0) delay_state_ = ctx.state.allocate(1 + delay_frames_);
  }
  plan_writes();
}

std::vector<Operand> Component::read_inputs(const xml::Element& element, PropertyCatalog& catalog,
                                            int min_inputs, int max_inputs) const {
  std::vector<Operand> inputs;
  for (const xml::Element& in : element.children("input")) {
    inputs.push_back(parse_operand_element(in, catalog));
  }
  const int n = static_cast<int>(inputs.size());
  if (n < min_inputs) {
    element.fail("<" + type_ + "> '" + name_ + "' needs " +
                 (max_inputs == min_inputs ? "exactly " : "at least ") +
                 std::to_string(min_inputs) + " <input>, found " + std::to_string(n));
  }
  if (max_inputs >= 0 && n > max_inputs) {
    element.fail("<" + type_ + "> '" + name_ + "' takes " + std::to_string(max_inputs) +
                 " <input>, found " + std::to_string(n));
  }
  return inputs;
}

// JSBSim's transport delay: a ring of `delay_frames_` values; each frame stores the new value and
// returns the oldest one, so the value comes out delay_frames_-1 frames later (a one-frame buffer
// delays nothing). While trimming the whole ring is filled with the present value.
double Component::delay(double value, const RunContext& ctx) const {
  if (delay_frames_ <= 0) return value;
  double* state = ctx.v + delay_state_;
  double* ring = state + 1;
  if (ctx.trimming) {
    std::fill(ring, ring + delay_frames_, value);
    return value;
  }
  int i = static_cast<int>(state[0]);
  if (i < 0 || i >= delay_frames_) i = 0;
  ring[i] = value;
  i = (i + 1 == delay_frames_) ? 0 : i + 1;
  state[0] = i;
  return ring[i];
}

double Component::clip(double x, const double* v) const {
  if (!clip_) return x;
  const double lo = clip_min_.read(v);
  const double hi = clip_max_.read(v);
  if (cyclic_ && hi > lo) {
    const double range = hi - lo;
    double y = std::fmod(x - lo, range) + lo;
    if (y < lo) y += range;
    return y;
  }
  if (x <= lo) return lo;
  return x >= hi ? hi : x;
}

void Component::plan_writes() {
  plain_targets_.clear();
  to_deg_.clear();
  to_rad_.clear();
  to_abs_.clear();
  to_abs_rad_.clear();
  for (const OutputTarget& t : targets_) {
    switch (t.kind) {
      case OutputTarget::Kind::Plain: plain_targets_.push_back(t.index); break;
      case OutputTarget::Kind::RadToDeg: to_deg_.push_back(t.index); break;
      case OutputTarget::Kind::DegToRad: to_rad_.push_back(t.index); break;
      case OutputTarget::Kind::Abs: to_abs_.push_back(t.index); break;
      case OutputTarget::Kind::AbsDegToRad: to_abs_rad_.push_back(t.index); break;
    }
  }
  has_derived_ = plain_targets_.size() != targets_.size();
  rad_pair_ = to_deg_.size() == 1 && to_abs_.size() == 1 && to_rad_.empty() && to_abs_rad_.empty();
  simple_clip_ = clip_ && !cyclic_ && clip_min_.is_constant() && clip_max_.is_constant();
}

void Component::write_derived(double x, double* v) const {
  if (rad_pair_) {  // the usual case: a surface's -rad, with its -deg and mag- companions
    v[to_deg_[0]] = x * units::kRadToDeg;
    v[to_abs_[0]] = std::fabs(x);
    return;
  }
  for (const PropertyIndex i : to_deg_) v[i] = x * units::kRadToDeg;
  for (const PropertyIndex i : to_abs_) v[i] = std::fabs(x);
  for (const PropertyIndex i : to_rad_) v[i] = x * units::kDegToRad;
  for (const PropertyIndex i : to_abs_rad_) v[i] = std::fabs(x * units::kDegToRad);
}

bool Component::flatten_outputs(FlatOp& op) const {
  if (delay_frames_ > 0) return false;
  if (clip_ && !simple_clip_) return false;
  if (plain_targets_.empty() || plain_targets_.size() > 2) return false;
  if (has_derived_ && !rad_pair_) return false;
  op.clip = simple_clip_;
  op.lo = clip_min_.constant;
  op.hi = clip_max_.constant;
  op.out[0] = plain_targets_[0];
  op.out[1] = plain_targets_.back();  // the first again when there is one: the same store twice
  op.rad_pair = has_derived_;
  if (has_derived_) {
    op.deg = to_deg_[0];
    op.mag = to_abs_[0];
  }
  return true;
}

std::shared_ptr<const Component> make_component(const xml::Element& element, LoadContext& ctx) {
  if (auto c = make_basic_component(element, ctx)) return c;
  if (auto c = make_dynamic_component(element, ctx)) return c;
  if (auto c = make_sensor_component(element, ctx)) return c;
  element.fail("unknown FCS component <" + element.name() +
               "> (supported: summer, pure_gain, scheduled_gain, aerosurface_scale, switch, pid, "
               "integrator, actuator, kinematic, lag_filter, lead_lag_filter, "
               "second_order_filter, washout_filter, deadband, fcs_function, sensor, "
               "accelerometer, gyro, magnetometer, waypoint_heading, waypoint_distance, angle, "
               "distributor)");
}

}  // namespace fdm::internal
