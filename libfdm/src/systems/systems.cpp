#include "systems/systems.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <utility>

#include "fdm/error.hpp"
#include "fdm/units.hpp"
#include "kernels/dispatch.hpp"
#include "kernels/kernels.hpp"
#include "math/templates.hpp"
#include "load_settings.hpp"
#include "systems/components.hpp"

namespace fdm::internal {

struct Systems::Channel {
  std::string name;
  int rate = 1;
  PropertyIndex on_off = kNoProperty;   // execute= property; kNoProperty: always on
  PropertyIndex counter = kNoProperty;  // frames since the last run (hidden state)
  std::vector<std::shared_ptr<const Component>> components;
};

namespace {

struct SurfaceSpec {
  const char* stem;
  bool has_mag;
};
constexpr SurfaceSpec kSurfaceSpecs[] = {
    {"left-aileron", true}, {"right-aileron", true}, {"elevator", true}, {"rudder", true},
    {"flap", false},        {"speedbrake", true},    {"spoiler", true},
};

constexpr const char* kCommands[] = {
    "fcs/aileron-cmd-norm",    "fcs/elevator-cmd-norm",   "fcs/rudder-cmd-norm",
    "fcs/flap-cmd-norm",       "fcs/speedbrake-cmd-norm", "fcs/spoiler-cmd-norm",
    "fcs/pitch-trim-cmd-norm", "fcs/roll-trim-cmd-norm",  "fcs/yaw-trim-cmd-norm",
    "fcs/left-brake-cmd-norm", "fcs/right-brake-cmd-norm", "fcs/center-brake-cmd-norm",
    "fcs/steer-cmd-norm",      "gear/tailhook-pos-norm",  "fcs/wing-fold-pos-norm",
};

// Systems::run() hands out the code addresses of its row loop here when called without values
// (plan_program() sets FlatOp::code from them; the same table every time).
#if defined(AVSIM_FDM_THREADED_DISPATCH)
std::atomic<const void* const*> g_row_labels{nullptr};
std::atomic<const void* const*> g_row_tails{nullptr};  // [clip * 3 + rad_pair]
#endif

namespace k = kernels;

// The usual case of Systems::sync_surfaces(): when no -rad or -deg of a set of paired surfaces
// has changed since the last sync, its loop only stores mag- = |rad| for each surface. Both
// functions here store those and return whether every surface is unchanged; false: the loop
// runs (and stores every mag- again, from the values it settles on; the stores here touch no
// -rad, -deg or remembered value, so they change nothing the loop reads). kernels::equal is IEEE
// ==, as the scalar test (false for NaN, true for -0 == +0).
//
// all_unchanged() returns at the first changed surface: for the set the channels write, changed
// on every step the surfaces move.
template <class SyncSet>
[[gnu::always_inline]] inline bool all_unchanged(const SyncSet& set, double* v) {
  const PropertyIndex* p = set.with_mag.data();
  for (const PropertyIndex* const e = p + set.with_mag.size(); p != e; p += 3) {
    const k::Pair now = k::load(v + p[0]);  // -rad, -deg
    if (!k::all(k::equal(now, k::load(v + p[1])))) return false;
    v[p[2]] = std::fabs(k::low(now));
  }
  p = set.without_mag.data();
  for (const PropertyIndex* const e = p + set.without_mag.size(); p != e; p += 2) {
    if (!k::all(k::equal(k::load(v + p[0]), k::load(v + p[1])))) return false;
  }
  return true;
}

// all_unchanged_fixed() for a set of exactly kMag surfaces with a mag- and kPlain without (the
// shape of Systems::all_sync_, the standard surfaces), nearly always unchanged (the sync before
// the channels: only writes from outside change it): the loops unrolled, the tests of all
// surfaces ANDed and tested once (no branch per surface).
template <std::size_t kMag, std::size_t kPlain, class SyncSet>
[[gnu::always_inline]] inline bool all_unchanged_fixed(const SyncSet& set, double* v) {
  k::PairMask same = k::all_true();
  const PropertyIndex* p = set.with_mag.data();
  for (std::size_t i = 0; i < kMag; ++i, p += 3) {
    const k::Pair now = k::load(v + p[0]);  // -rad, -deg
    same = same & k::equal(now, k::load(v + p[1]));
    v[p[2]] = std::fabs(k::low(now));
  }
  p = set.without_mag.data();
  for (std::size_t i = 0; i < kPlain; ++i, p += 2) {
    same = same & k::equal(k::load(v + p[0]), k::load(v + p[1]));
  }
  return k::all(same);
}

// The standard surfaces as publish_standard() lays them out in a catalog that holds none of
// their names yet: per surface -rad, -deg, -norm, mag- (if any), then its two hidden slots
// (remembered -rad, -deg). kLayoutRad[i]: surface i's -rad from the first -rad.
struct SurfaceLayout {
  PropertyIndex rad[std::size(kSurfaceSpecs)];
};
constexpr SurfaceLayout kLayout = [] {
  SurfaceLayout l{};
  PropertyIndex at = 0;
  for (std::size_t i = 0; i < std::size(kSurfaceSpecs); ++i) {
    l.rad[i] = at;
    at += kSurfaceSpecs[i].has_mag ? 6 : 5;
  }
  return l;
}();
constexpr PropertyIndex layout_mag(std::size_t i) { return kLayout.rad[i] + 3; }
constexpr PropertyIndex layout_last(std::size_t i) {
  return kLayout.rad[i] + (kSurfaceSpecs[i].has_mag ? 4 : 3);
}

// all_unchanged_fixed() for the standard surfaces in the standard layout from `b` (the first
// -rad): every offset a constant, no index list read.
template <std::size_t kI>
[[gnu::always_inline]] inline void layout_one(double* b, k::PairMask& same) {
  const k::Pair now = k::load(b + kLayout.rad[kI]);  // -rad, -deg
  same = same & k::equal(now, k::load(b + layout_last(kI)));
  if constexpr (kSurfaceSpecs[kI].has_mag) b[layout_mag(kI)] = std::fabs(k::low(now));
}
template <std::size_t... kI>
[[gnu::always_inline]] inline bool layout_unchanged(double* b, std::index_sequence<kI...>) {
  k::PairMask same = k::all_true();
  (layout_one<kI>(b, same), ...);
  return k::all(same);
}

constexpr std::size_t kMagSurfaces = [] {
  std::size_t n = 0;
  for (const SurfaceSpec& s : kSurfaceSpecs) n += s.has_mag ? 1 : 0;
  return n;
}();
constexpr std::size_t kPlainSurfaces = std::size(kSurfaceSpecs) - kMagSurfaces;

std::string indexed(const char* base, int i) {
  return i == 0 ? std::string(base) : std::string(base) + "[" + std::to_string(i) + "]";
}

}  // namespace

Systems::Systems() = default;
Systems::~Systems() = default;
Systems::Systems(const Systems&) = default;
Systems& Systems::operator=(const Systems&) = default;
Systems::Systems(Systems&&) noexcept = default;
Systems& Systems::operator=(Systems&&) noexcept = default;

Systems::Systems(PropertyCatalog& catalog, const SystemsOptions& options) : options_(options) {
  if (!(options.nominal_dt_s > 0)) throw Error("Systems: nominal_dt_s must be positive");
  publish_standard(catalog);
}

void Systems::publish_standard(PropertyCatalog& catalog) {
  if (standard_published_) return;
  standard_published_ = true;
  for (const char* name : kCommands) catalog.intern(name);
  catalog.set_default_value(catalog.intern("gear/gear-cmd-norm"), 1.0);  // JSBSim: gear down
  catalog.set_default_value(catalog.intern("gear/gear-pos-norm"), 1.0);
  channel_dt_ = catalog.intern("simulation/channel-dt");
  StateAllocator state(catalog, next_state_);
  for (const SurfaceSpec& s : kSurfaceSpecs) {
    const std::string base = std::string("fcs/") + s.stem + "-pos-";
    Surface surface;
    surface.rad = catalog.intern(base + "rad");
    surface.deg = catalog.intern(base + "deg");
    catalog.intern(base + "norm");
    if (s.has_mag) surface.mag = catalog.intern(std::string("fcs/mag-") + s.stem + "-pos-rad");
    surface.last_rad = state.allocate(2);
    surface.last_deg = surface.last_rad + 1;
    surface.paired = surface.deg == surface.rad + 1;
    surfaces_.push_back(surface);
  }
  all_sync_ = make_sync_set(surfaces_);
  layout_base_ = surfaces_.front().rad;
  standard_layout_ = options_.flat;
  for (std::size_t i = 0; i < surfaces_.size(); ++i) {
    const Surface& s = surfaces_[i];
    const PropertyIndex b = layout_base_;
    standard_layout_ = standard_layout_ && s.paired && s.rad == b + kLayout.rad[i] &&
                       s.last_rad == b + layout_last(i) &&
                       (kSurfaceSpecs[i].has_mag ? s.mag == b + layout_mag(i) : s.mag == kNoProperty);
  }
}

void Systems::set_engine_count(int n, PropertyCatalog& catalog) {
  if (n < 0) throw Error("Systems::set_engine_count: negative engine count " + std::to_string(n));
  publish_standard(catalog);
  static const char* kPairs[][2] = {
      {"fcs/throttle-cmd-norm", "fcs/throttle-pos-norm"},
      {"fcs/mixture-cmd-norm", "fcs/mixture-pos-norm"},
      {"fcs/advance-cmd-norm", "fcs/advance-pos-norm"},
      {"fcs/feather-cmd-norm", "fcs/feather-pos-norm"},
  };
  static_assert(std::size(kPairs) == 4, "run() copies four pairs per engine");
  for (int i = static_cast<int>(engines_.size()); i < n; ++i) {
    std::vector<EnginePair> pairs;
    for (const auto& p : kPairs) {
      pairs.push_back({catalog.intern(indexed(p[0], i)), catalog.intern(indexed(p[1], i))});
    }
    engine_pairs_.insert(engine_pairs_.end(), pairs.begin(), pairs.end());
    engines_.push_back(std::move(pairs));
  }
}

void Systems::load(const xml::Element& element, PropertyCatalog& catalog,
                   const xml::Element& including) {
  publish_standard(catalog);
  const std::string kind = element.name();
  if (kind != "system" && kind != "autopilot" && kind != "flight_control") {
    element.fail("expected <system>, <autopilot> or <flight_control>, found <" + kind + ">");
  }
  if (including && including.name() != kind) {
    element.fail("file holds <" + kind + "> but is included by <" + including.name() + ">");
  }
  warn_unknown_children(element, {"property", "channel", "function", "documentation",
                                 "description", "fileheader"});
  load_properties(element, catalog, false);
  if (including) load_properties(including, catalog, true);
  // JSBSim appends the file's elements to the including element: its own channels come first.
  if (including && including.raw() != element.raw()) {
    load_functions(including, catalog);
    load_channels(including, catalog);
  }
  load_functions(element, catalog);
  load_channels(element, catalog);
  plan_program();
}

void Systems::plan_program() {
  program_.clear();
  timed_.clear();
  for (const auto& ch : channels_) {
    FlatOp header;
    header.kind = options_.flat && ch->rate == 1 && ch->on_off == kNoProperty ? FlatOp::Kind::ChannelEvery
                                                                             : FlatOp::Kind::Channel;
    header.in[0] = ch->on_off;
    header.in[1] = ch->counter;
    header.k = ch->rate;
    header.count = static_cast<std::uint32_t>(ch->components.size());
    program_.push_back(header);
    for (const auto& comp : ch->components) {
      FlatOp op;
      if (!options_.flat || !comp->flatten(op)) {
        op = FlatOp{};
        op.component = comp.get();
      }
      program_.push_back(op);
    }
  }
  if (!program_.empty()) {
    FlatOp end;
    end.kind = FlatOp::Kind::End;
    program_.push_back(end);
  }

  // Every property written, once per writer (component or function).
  std::vector<PropertyIndex> written;
  for (const auto& ch : channels_) {
    for (const auto& comp : ch->components) {
      std::vector<PropertyIndex> w;
      comp->add_writes(w);
      std::sort(w.begin(), w.end());
      w.erase(std::unique(w.begin(), w.end()), w.end());
      written.insert(written.end(), w.begin(), w.end());
    }
  }
  for (const Function& f : pre_functions_) written.push_back(f.output());
  for (const Function& f : post_functions_) written.push_back(f.output());
  std::sort(written.begin(), written.end());

  const std::vector<bool> owned = plan_owned_surfaces(written);
  written_surfaces_.clear();
  std::vector<Surface> owned_surfaces;
  auto is_written = [&](PropertyIndex i) {
    return i != kNoProperty && std::binary_search(written.begin(), written.end(), i);
  };
  for (std::size_t i = 0; i < surfaces_.size(); ++i) {
    const Surface& s = surfaces_[i];
    if (owned[i]) owned_surfaces.push_back(s);
    else if (is_written(s.rad) || is_written(s.deg) || is_written(s.mag)) written_surfaces_.push_back(s);
  }
  all_sync_ = make_sync_set(surfaces_);
  written_sync_ = make_sync_set(written_surfaces_);
  owned_sync_ = make_sync_set(owned_surfaces);
  if (options_.flat && !program_.empty()) plan_timed();
  else timed_ = program_;
  // Each op's code address in run()'s row loop (run() without values hands out the table).
  StepContext none;
  none.values = nullptr;
  run(none);
#if defined(AVSIM_FDM_THREADED_DISPATCH)
  const void* const* labels = g_row_labels.load(std::memory_order_relaxed);
  const void* const* tails = g_row_tails.load(std::memory_order_relaxed);
  for (std::vector<FlatOp>* row : {&program_, &timed_}) {
    for (FlatOp& op : *row) {
      op.code = labels[static_cast<std::size_t>(op.kind)];
      op.tail = tails[(op.clip ? 3 : 0) + op.rad_pair];
    }
  }
#endif
}

std::vector<bool> Systems::plan_owned_surfaces(const std::vector<PropertyIndex>& written) {
  std::vector<bool> owned(surfaces_.size(), false);
  auto writers = [&](PropertyIndex i) {
    const auto r = std::equal_range(written.begin(), written.end(), i);
    return r.second - r.first;
  };
  for (FlatOp& op : program_) {
    if (op.rad_pair != 1) continue;
    for (std::size_t i = 0; i < surfaces_.size(); ++i) {
      const Surface& s = surfaces_[i];
      if ((op.out[0] != s.rad && op.out[1] != s.rad) || op.deg != s.deg || op.mag != s.mag) continue;
      // This op's component writes all three: owned when nothing else writes any of them.
      if (!s.paired || writers(s.rad) != 1 || writers(s.deg) != 1 || writers(s.mag) != 1) break;
      op.rad_pair = 2;
      op.rad = s.rad;
      op.last = s.last_rad;
      if (op.out[0] == s.rad) op.out[0] = op.out[1];  // (stored with -deg; a single target
      if (op.out[1] == s.rad) op.out[1] = op.out[0];  //  that is -rad stays: the same store)
      owned[i] = true;
      break;
    }
  }
  return owned;
}

void Systems::plan_timed() {
  // A channel joins a group when it is execrate 1 without execute= and none of its components
  // writes simulation/channel-dt or a frame counter (the group stores channel-dt once and
  // tests the counters before its first op).
  std::vector<PropertyIndex> counters;
  for (const auto& ch : channels_) counters.push_back(ch->counter);
  auto groupable = [&](const Channel& ch) {
    if (ch.rate != 1 || ch.on_off != kNoProperty) return false;
    std::vector<PropertyIndex> w;
    for (const auto& comp : ch.components) comp->add_writes(w);
    for (const PropertyIndex i : w) {
      if (i == channel_dt_ || std::find(counters.begin(), counters.end(), i) != counters.end()) return false;
    }
    return true;
  };
  struct Group {
    std::size_t header = 0;                // its EveryGroup op in timed_
    std::vector<std::size_t> channel_pos;  // its channels' headers in program_
  };
  std::vector<Group> groups;
  bool open = false;
  std::size_t pos = 0;  // the channel's header in program_
  for (const auto& ch : channels_) {
    const std::size_t n = ch->components.size();
    const auto first = program_.begin() + static_cast<std::ptrdiff_t>(pos);
    if (groupable(*ch)) {
      if (!open || groups.back().channel_pos.size() == FlatOp::kMaxInputs) {
        FlatOp header;
        header.kind = FlatOp::Kind::EveryGroup;
        groups.push_back({timed_.size(), {}});
        timed_.push_back(header);
        open = true;
      }
      Group& g = groups.back();
      FlatOp& header = timed_[g.header];
      header.in[header.counters++] = ch->counter;
      for (unsigned i = header.counters; i < FlatOp::kMaxInputs; ++i) header.in[i] = header.in[0];
      header.count += static_cast<std::uint32_t>(n);
      g.channel_pos.push_back(pos);
      timed_.insert(timed_.end(), first + 1, first + 1 + static_cast<std::ptrdiff_t>(n));
    } else {
      open = false;
      timed_.insert(timed_.end(), first, first + 1 + static_cast<std::ptrdiff_t>(n));
    }
    pos += 1 + n;
  }
  FlatOp end;
  end.kind = FlatOp::Kind::End;
  timed_.push_back(end);
  // Each group's channels with a header each, then a Jump back to the group's end.
  for (const Group& g : groups) {
    timed_[g.header].jump = static_cast<std::int32_t>(timed_.size() - g.header);
    for (const std::size_t p : g.channel_pos) {
      const auto first = program_.begin() + static_cast<std::ptrdiff_t>(p);
      timed_.insert(timed_.end(), first, first + 1 + static_cast<std::ptrdiff_t>(program_[p].count));
    }
    FlatOp jump;
    jump.kind = FlatOp::Kind::Jump;
    const std::size_t back = g.header + 1 + timed_[g.header].count;
    jump.jump = static_cast<std::int32_t>(back) - static_cast<std::int32_t>(timed_.size());
    timed_.push_back(jump);
  }
}

Systems::SyncSet Systems::make_sync_set(const std::vector<Surface>& surfaces) {
  SyncSet set;
  set.surfaces = surfaces;
  set.paired = std::all_of(surfaces.begin(), surfaces.end(), [](const Surface& s) { return s.paired; });
  for (const Surface& s : surfaces) {
    if (s.mag != kNoProperty) set.with_mag.insert(set.with_mag.end(), {s.rad, s.last_rad, s.mag});
    else set.without_mag.insert(set.without_mag.end(), {s.rad, s.last_rad});
  }
  set.standard = set.paired && set.with_mag.size() == 3 * kMagSurfaces &&
                 set.without_mag.size() == 2 * kPlainSurfaces;
  return set;
}

void Systems::load_properties(const xml::Element& element, PropertyCatalog& catalog,
                              bool override) {
  for (const xml::Element& p : element.children("property")) {
    const std::string name = canonical_property_name(p.text());
    if (name.empty() || !is_valid_property_name(name)) {
      p.fail("<property> must name a property, found '" + p.text() + "'");
    }
    const double value = p.number_attribute("value", 0.0);
    if (!override && declared_.count(name)) {
      p.warn("property " + name + " is already declared; this declaration is ignored");
      continue;
    }
    catalog.set_default_value(catalog.intern(name), value);
    declared_.insert(name);
  }
}

void Systems::load_functions(const xml::Element& element, PropertyCatalog& catalog) {
  for (const xml::Element& f : element.children("function")) {
    const std::string type = f.attribute("type");
    if (type == "template") {
      // Declared for the functions and components loaded after it (math/templates.hpp).
      TemplateRegistry* templates = current_templates();
      if (!templates) f.fail("template function '" + f.attribute("name") + "': no template registry is active");
      templates->add(f);
      continue;
    }
    if (!type.empty() && type != "pre" && type != "post") {
      f.fail("unknown function type '" + type + "' (expected pre or post)");
    }
    Function compiled = compile_function(f, catalog);
    if (compiled.output() == kNoProperty) {
      f.warn("<function> without a name= has no effect");
      continue;
    }
    (type == "post" ? post_functions_ : pre_functions_).push_back(std::move(compiled));
  }
}

void Systems::load_channels(const xml::Element& element, PropertyCatalog& catalog) {
  StateAllocator state(catalog, next_state_);
  for (const xml::Element& c : element.children("channel")) {
    auto channel = std::make_shared<Channel>();
    channel->name = c.attribute("name");
    const double rate = c.number_attribute("execrate", 1.0);
    if (!(rate >= 0) || rate > 1e6) c.fail("execrate must be a non-negative frame count");
    channel->rate = rate < 1 ? 1 : static_cast<int>(rate);
    if (c.has_attribute("execute")) {
      const std::string p = canonical_property_name(c.attribute("execute"));
      if (!is_valid_property_name(p)) c.fail("execute= must name a property, found '" + p + "'");
      channel->on_off = catalog.intern(p);
    }
    // JSBSim starts the count at the rate, so a channel first runs on its rate-th frame (and on
    // an evaluation with no time step before that).
    channel->counter = state.allocate(1, channel->rate);
    LoadContext ctx{catalog, state, options_, channel->rate};
    for (const xml::Element& comp : c.children()) {
      const std::string n = comp.name();
      if (n == "documentation" || n == "description") continue;
      channel->components.push_back(make_component(comp, ctx));
    }
    channels_.push_back(std::move(channel));
  }
}

std::size_t Systems::component_count() const {
  std::size_t n = 0;
  for (const auto& c : channels_) n += c->components.size();
  return n;
}

std::vector<Systems::ComponentOutput> Systems::component_outputs() const {
  std::vector<ComponentOutput> out;
  for (const auto& c : channels_) {
    for (const auto& k : c->components) out.push_back({k->name(), k->first_output()});
  }
  return out;
}

std::vector<std::string> Systems::channel_names() const {
  std::vector<std::string> names;
  for (const auto& c : channels_) names.push_back(c->name);
  return names;
}

// Keeps each surface's -rad, -deg and mag- in step whichever of -rad and -deg was last written
// (by a component, a script or the user), as JSBSim's FGFCS setters do.
// (run() calls it only when its fast test, all_unchanged(), does not settle the set.)
void Systems::sync_surfaces(const SyncSet& set, double* v) const {
  const std::vector<Surface>& surfaces = set.surfaces;
  for (const Surface& s : surfaces) {
    bool same;
    if (s.paired) {
      // -rad, -deg and their remembered values side by side: both == tests at once
      // (kernels::equal is IEEE ==, as the scalar test: false for NaN, true for -0 == +0).
      same = k::all(k::equal(k::load(v + s.rad), k::load(v + s.last_rad)));
    } else {
      same = v[s.rad] == v[s.last_rad] && v[s.deg] == v[s.last_deg];
    }
    double r = v[s.rad];
    if (same) {
      // Neither written since: only mag- may need restoring (the other writes would store the
      // values already there).
      if (s.mag != kNoProperty) v[s.mag] = std::fabs(r);
      continue;
    }
    double d = v[s.deg];
    if (r != v[s.last_rad]) d = r * units::kRadToDeg;
    else if (d != v[s.last_deg]) r = d * units::kDegToRad;
    v[s.rad] = r;
    v[s.deg] = d;
    if (s.mag != kNoProperty) v[s.mag] = std::fabs(r);
    v[s.last_rad] = r;
    v[s.last_deg] = d;
  }
}

// run()'s row loop: the code of each FlatOp::Kind (in order), and the tails by clip * 3 + rad_pair.
#define FDM_ROW_LABELS(X)                                                                   \
  X(0, op_call) X(1, op_summer1) X(2, op_summer2) X(3, op_summer3) X(4, op_summer4)         \
  X(5, op_pure_gain) X(6, op_scale_zero) X(7, op_scale_lin) X(8, op_switch) X(9, op_channel) \
  X(10, op_channel_every) X(11, op_every_group) X(12, op_jump) X(13, op_switch_eq)          \
  X(14, op_switch_ne) X(15, op_switch_gt) X(16, op_switch_ge) X(17, op_switch_lt)           \
  X(18, op_switch_le) X(19, op_end)
#define FDM_ROW_TAILS(X) \
  X(0, tail_plain) X(1, tail_rad) X(2, tail_owned) X(3, tail_clip) X(4, tail_clip_rad) X(5, tail_clip_owned)

void Systems::run(StepContext& ctx) const {
  // The row loop below: each op holds the address of its kind's code here (FlatOp::code, set
  // at load from this table: kLabels[kind]), so an op's dispatch is one indirect jump. The
  // arithmetic of each FlatOp kind is that of the component's run() (components_basic.cpp)
  // and of Component::finish() and write(), step for step; a channel header does what the
  // channel loop of JSBSim's FGFCS does (execute= test, frame count, the channel step).
  // Without threaded dispatch (kernels/dispatch.hpp) the jumps go through one switch on the
  // kind (and one on the tail) to the same labels.
  static_assert(static_cast<int>(FlatOp::Kind::End) == 19, "one label per FlatOp::Kind, in order");
#if defined(AVSIM_FDM_THREADED_DISPATCH)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpedantic"  // (labels as values: GCC and Clang)
  static const void* const kLabels[] = {FDM_ROW_LABELS(AVSIM_FDM_LABEL_ADDRESS)};
  // [clip][rad_pair]: the tail a value op jumps to (FlatOp::tail).
  static const void* const kTails[] = {FDM_ROW_TAILS(AVSIM_FDM_LABEL_ADDRESS)};
#endif
  double* v = ctx.values;
  if (!v) {
#if defined(AVSIM_FDM_THREADED_DISPATCH)
    g_row_labels.store(kLabels, std::memory_order_relaxed);
    g_row_tails.store(kTails, std::memory_order_relaxed);
#endif
    return;
  }
  if (standard_layout_) {
    if (!layout_unchanged(v + layout_base_, std::make_index_sequence<std::size(kSurfaceSpecs)>{})) {
      sync_surfaces(all_sync_, v);
    }
  } else if (!all_sync_.standard || !all_unchanged_fixed<kMagSurfaces, kPlainSurfaces>(all_sync_, v)) {
    sync_surfaces(all_sync_, v);
  }
  for (const Function& f : pre_functions_) v[f.output()] = f.evaluate(v, ctx.rng);
  // Four pairs per engine (throttle, mixture, advance, feather), copied in order.
  for (const EnginePair *p = engine_pairs_.data(), *const e = p + engine_pairs_.size(); p != e; p += 4) {
    v[p[0].pos] = v[p[0].cmd];
    v[p[1].pos] = v[p[1].cmd];
    v[p[2].pos] = v[p[2].cmd];
    v[p[3].pos] = v[p[3].cmd];
  }
  RunContext rc;
  rc.v = v;
  rc.dt_s = ctx.dt_s;
  rc.trimming = ctx.trimming;
  rc.rng = ctx.rng;
  // (a channel was loaded, so channel_dt_ was made with the standard properties)
  // The row: timed_ when time passes and no trim runs, else program_ (its headers test both).
  bool resync = false;
  if (!program_.empty()) {
    const double dt = rc.dt_s;  // the model step (the channels set rc.dt_s to theirs)
    const bool trimming = rc.trimming;
    const bool timed = dt != 0.0;
    const PropertyIndex channel_dt = channel_dt_;
    const FlatOp* op = timed && !trimming ? timed_.data() : program_.data();
    double x = 0.0;  // (each value op sets it before its tail)
#if defined(AVSIM_FDM_THREADED_DISPATCH)
#define FDM_NEXT_OP goto* op->code
#define FDM_TAIL goto* op->tail
    FDM_NEXT_OP;
#else
#define FDM_NEXT_OP goto dispatch_op
#define FDM_TAIL goto dispatch_tail
  dispatch_op:
    switch (static_cast<int>(op->kind)) {
      FDM_ROW_LABELS(AVSIM_FDM_LABEL_CASE)
      default: goto op_end;  // (never: every kind is listed)
    }
  dispatch_tail:
    switch ((op->clip ? 3 : 0) + op->rad_pair) {
      FDM_ROW_TAILS(AVSIM_FDM_LABEL_CASE)
      default: goto tail_plain;  // (never: rad_pair is 0, 1 or 2)
    }
#endif
    // (The usual kinds and the tails first, the rarer ones after: GCC keeps this order, and the
    // code a step runs stays on fewer cache lines.)
    op_every_group: {
      // Each channel's header would find its counter 1 (>= 1: 0, then + 1), leave it 1 and run
      // the channel with dt; no op of the group writes a counter or channel-dt (Systems checks at
      // load), so one store of each serves all. (in[counters..] repeat in[0]: always four tests,
      // two pair compares.)
      const k::Pair one = k::splat(1.0);
      const bool every = k::all(k::equal(k::gather(v + op->in[0], v + op->in[1]), one) &
                                k::equal(k::gather(v + op->in[2], v + op->in[3]), one));
      if (!every) [[unlikely]] {
        op += op->jump;
        FDM_NEXT_OP;
      }
      rc.dt_s = dt;
      v[channel_dt] = dt;
      ++op;
      FDM_NEXT_OP;
    }
    op_summer2:
      x = op->k;
      x += v[op->in[0]];
      x += v[op->in[1]];
      FDM_TAIL;
    op_summer1:
      x = op->k;
      x += v[op->in[0]];
      FDM_TAIL;
    op_pure_gain:
      x = op->k * v[op->in[0]];
      FDM_TAIL;
    op_scale_zero: {
      const double in = v[op->in[0]];
      if (in == 0.0) x = 0.0;
      else if (in > 0.0) x = in / op->a * op->b;
      else x = in / op->c * op->d;
      x *= op->k;
      FDM_TAIL;
    }
    op_scale_lin:
      x = op->a + (v[op->in[0]] - op->b) / op->c * op->d;
      x *= op->k;
      FDM_TAIL;
      // The tails (FlatOp::tail, chosen at load from clip and rad_pair): Component::finish()'s
      // clip (one range test for the usual value inside the bounds, then its comparisons; NaN
      // fails the range test and stays), then write(): the plain targets, the -rad companions.
#define FDM_CLIP                                                     \
  if (!(x > op->lo && x < op->hi)) [[unlikely]] {                   \
    if (x <= op->lo) x = op->lo;                                     \
    else if (x >= op->hi) x = op->hi;                                \
  }
    tail_clip:
      FDM_CLIP
    tail_plain:
      v[op->out[0]] = x;
      v[op->out[1]] = x;
      ++op;
      FDM_NEXT_OP;
    tail_clip_rad:
      FDM_CLIP
    tail_rad:
      v[op->out[0]] = x;
      v[op->out[1]] = x;
      v[op->deg] = x * units::kRadToDeg;
      v[op->mag] = std::fabs(x);
      ++op;
      FDM_NEXT_OP;
    tail_clip_owned:
      FDM_CLIP
    tail_owned: {
      // The only writer of this surface: store -rad and -deg, then what Systems::
      // sync_surfaces() would do for it after the channels. Remembered pair == (x, d): only
      // mag- (stored); -rad differs: remember (x, d) (it stores those values again); -rad the
      // same and -deg not: the sync converts -deg back (rare: resync, the sync runs).
      v[op->out[0]] = x;
      v[op->out[1]] = x;
      const double d = x * units::kRadToDeg;
      v[op->mag] = std::fabs(x);
      double* const last = v + op->last;
      const k::Pair now = k::make(x, d);
      k::store(v + op->rad, now);
      const k::PairMask same = k::equal(now, k::load(last));
      if (!k::all(same)) [[unlikely]] {
        if (!k::low(same)) k::store(last, now);
        else resync = true;
      }
      ++op;
      FDM_NEXT_OP;
    }
#undef FDM_CLIP
      // (Condition::holds() of each comparison; the reads have no side effects)
    op_switch_eq:
      x = v[op->in[0]] == op->k ? op->value.read(v) : op->fallback.read(v);
      FDM_TAIL;
    op_switch_ne:
      x = v[op->in[0]] != op->k ? op->value.read(v) : op->fallback.read(v);
      FDM_TAIL;
    op_switch_gt:
      x = v[op->in[0]] > op->k ? op->value.read(v) : op->fallback.read(v);
      FDM_TAIL;
    op_switch_ge:
      x = v[op->in[0]] >= op->k ? op->value.read(v) : op->fallback.read(v);
      FDM_TAIL;
    op_switch_lt:
      x = v[op->in[0]] < op->k ? op->value.read(v) : op->fallback.read(v);
      FDM_TAIL;
    op_switch_le:
      x = v[op->in[0]] <= op->k ? op->value.read(v) : op->fallback.read(v);
      FDM_TAIL;
    op_summer3:
      x = op->k;
      x += v[op->in[0]];
      x += v[op->in[1]];
      x += v[op->in[2]];
      FDM_TAIL;
    op_summer4:
      x = op->k;
      x += v[op->in[0]];
      x += v[op->in[1]];
      x += v[op->in[2]];
      x += v[op->in[3]];
      FDM_TAIL;
    op_switch:
      x = op->fallback.read(v);
      for (const SwitchTest *t = op->tests, *e = op->tests + op->count; t != e; ++t) {
        if (t->condition.evaluate(v)) {
          x = t->value.read(v);
          break;
        }
      }
      FDM_TAIL;
    op_call:
      op->component->run(rc);
      ++op;
      FDM_NEXT_OP;

    op_channel: {
      if (op->in[0] != kNoProperty && v[op->in[0]] == 0.0) {
        op += op->count + 1;  // switched off: skip its components
        FDM_NEXT_OP;
      }
      double& count = v[op->in[1]];
      if (timed) {
        if (count >= op->k) count = 0.0;
        count += 1.0;
      }
      if (!trimming && count < op->k) {
        op += op->count + 1;  // not its frame
        FDM_NEXT_OP;
      }
      rc.dt_s = dt * op->k;
      v[channel_dt] = rc.dt_s;
      ++op;
      FDM_NEXT_OP;
    }
    op_channel_every: {
      // Channel with k = 1 and no execute=: the same tests and stores (dt * 1.0 is dt).
      double& count = v[op->in[1]];
      if (timed) {
        if (count >= 1.0) count = 0.0;
        count += 1.0;
      }
      if (!trimming && count < 1.0) {
        op += op->count + 1;
        FDM_NEXT_OP;
      }
      rc.dt_s = dt;
      v[channel_dt] = dt;
      ++op;
      FDM_NEXT_OP;
    }
    op_jump:
      op += op->jump;
      FDM_NEXT_OP;
#undef FDM_TAIL
#undef FDM_NEXT_OP
    op_end:;
  }
#if defined(AVSIM_FDM_THREADED_DISPATCH)
#pragma GCC diagnostic pop
#endif
  for (const Function& f : post_functions_) v[f.output()] = f.evaluate(v, ctx.rng);
  // Only the surfaces written since the first sync can have changed: the others' check would
  // find -rad and -deg as that sync left them and store mag- = |rad| again. The owned ones
  // (flat mode) were synced by their writer, unless it asked for the sync.
  if (resync) [[unlikely]] sync_surfaces(owned_sync_, v);
  if (written_sync_.surfaces.empty()) return;
  if (!written_sync_.paired || !all_unchanged(written_sync_, v)) sync_surfaces(written_sync_, v);
}

#undef FDM_ROW_TAILS
#undef FDM_ROW_LABELS

}  // namespace fdm::internal
