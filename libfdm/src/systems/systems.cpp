#include "systems/systems.hpp"

#include <algorithm>
#include <cmath>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "fdm/error.hpp"
#include "fdm/units.hpp"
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

// Runs the flat program (Systems::program_): channel headers and components. The arithmetic of
// each FlatOp kind is that of the component's run() (components_basic.cpp) and of
// Component::finish() and write(), step for step; a channel header does what the channel loop
// of JSBSim's FGFCS does (execute= test, frame count, the channel step). The row ends with a
// FlatOp::Kind::End op. kTimed: rc.dt_s != 0 and not rc.trimming (the usual step; the copy
// without it serves trims and evaluations without time), so the headers need not test them.
template <bool kTimed>
void run_program(const FlatOp* op, RunContext& rc, PropertyIndex channel_dt) {
  double* const v = rc.v;
  const double dt = rc.dt_s;  // the model step (the channels set rc.dt_s to theirs)
  const bool trimming = !kTimed && rc.trimming;
  const bool timed = kTimed || dt != 0.0;
  for (;;) {
    double x;
    switch (op->kind) {
      case FlatOp::Kind::End:
        return;
      case FlatOp::Kind::Channel: {
        if (op->in[0] != kNoProperty && v[op->in[0]] == 0.0) {
          op += op->count + 1;  // switched off: skip its components
          continue;
        }
        double& count = v[op->in[1]];
        if (timed) {
          if (count >= op->k) count = 0.0;
          count += 1.0;
        }
        if (!trimming && count < op->k) {
          op += op->count + 1;  // not its frame
          continue;
        }
        rc.dt_s = dt * op->k;
        v[channel_dt] = rc.dt_s;
        ++op;
        continue;
      }
      case FlatOp::Kind::ChannelEvery: {
        // Channel with k = 1 and no execute=: the same tests and stores (dt * 1.0 is dt).
        double& count = v[op->in[1]];
        if (timed) {
          if (count >= 1.0) count = 0.0;
          count += 1.0;
        }
        if (!trimming && count < 1.0) {
          op += op->count + 1;
          continue;
        }
        rc.dt_s = dt;
        v[channel_dt] = dt;
        ++op;
        continue;
      }
      case FlatOp::Kind::Summer1:
        x = op->k;
        x += v[op->in[0]];
        break;
      case FlatOp::Kind::Summer2:
        x = op->k;
        x += v[op->in[0]];
        x += v[op->in[1]];
        break;
      case FlatOp::Kind::Summer3:
        x = op->k;
        x += v[op->in[0]];
        x += v[op->in[1]];
        x += v[op->in[2]];
        break;
      case FlatOp::Kind::Summer4:
        x = op->k;
        x += v[op->in[0]];
        x += v[op->in[1]];
        x += v[op->in[2]];
        x += v[op->in[3]];
        break;
      case FlatOp::Kind::PureGain:
        x = op->k * v[op->in[0]];
        break;
      case FlatOp::Kind::ScaleZeroCentered: {
        const double in = v[op->in[0]];
        if (in == 0.0) x = 0.0;
        else if (in > 0.0) x = in / op->a * op->b;
        else x = in / op->c * op->d;
        x *= op->k;
        break;
      }
      case FlatOp::Kind::ScaleLinear:
        x = op->a + (v[op->in[0]] - op->b) / op->c * op->d;
        x *= op->k;
        break;
      case FlatOp::Kind::Switch: {
        x = op->fallback.read(v);
        for (const SwitchTest* t = op->tests, *e = op->tests + op->count; t != e; ++t) {
          if (t->condition.evaluate(v)) {
            x = t->value.read(v);
            break;
          }
        }
        break;
      }
      case FlatOp::Kind::Call:
        op->component->run(rc);
        ++op;
        continue;
      default:
        __builtin_unreachable();  // (every kind is a case: no range check in the dispatch)
    }
    if (op->clip) {
      if (x <= op->lo) x = op->lo;
      else if (x >= op->hi) x = op->hi;
    }
    v[op->out[0]] = x;
    v[op->out[1]] = x;
    if (op->rad_pair) {
      v[op->deg] = x * units::kRadToDeg;
      v[op->mag] = std::fabs(x);
    }
    ++op;
  }
}

#if defined(__SSE2__)
// The usual case of Systems::sync_surfaces(): when no -rad or -deg of a set of paired surfaces
// has changed since the last sync, its loop only stores mag- = |rad| for each surface. Both
// functions here store those and return whether every surface is unchanged; false: the loop
// runs (and stores every mag- again, from the values it settles on; the stores here touch no
// -rad, -deg or remembered value, so they change nothing the loop reads). _mm_cmpeq_pd is IEEE
// ==, as the scalar test (false for NaN, true for -0 == +0).
//
// all_unchanged() returns at the first changed surface: for the set the channels write, changed
// on every step the surfaces move.
template <class SyncSet>
[[gnu::always_inline]] inline bool all_unchanged(const SyncSet& set, double* v) {
  const PropertyIndex* p = set.with_mag.data();
  for (const PropertyIndex* const e = p + set.with_mag.size(); p != e; p += 3) {
    const __m128d now = _mm_loadu_pd(v + p[0]);  // -rad, -deg
    if (_mm_movemask_pd(_mm_cmpeq_pd(now, _mm_loadu_pd(v + p[1]))) != 3) return false;
    v[p[2]] = std::fabs(_mm_cvtsd_f64(now));
  }
  p = set.without_mag.data();
  for (const PropertyIndex* const e = p + set.without_mag.size(); p != e; p += 2) {
    if (_mm_movemask_pd(_mm_cmpeq_pd(_mm_loadu_pd(v + p[0]), _mm_loadu_pd(v + p[1]))) != 3) return false;
  }
  return true;
}

// all_unchanged_fixed() for a set of exactly kMag surfaces with a mag- and kPlain without (the
// shape of Systems::all_sync_, the standard surfaces), nearly always unchanged (the sync before
// the channels: only writes from outside change it): the loops unrolled, the tests of all
// surfaces ANDed and tested once (no branch per surface).
template <std::size_t kMag, std::size_t kPlain, class SyncSet>
[[gnu::always_inline]] inline bool all_unchanged_fixed(const SyncSet& set, double* v) {
  __m128d same = _mm_castsi128_pd(_mm_set1_epi32(-1));
  const PropertyIndex* p = set.with_mag.data();
  for (std::size_t i = 0; i < kMag; ++i, p += 3) {
    const __m128d now = _mm_loadu_pd(v + p[0]);  // -rad, -deg
    same = _mm_and_pd(same, _mm_cmpeq_pd(now, _mm_loadu_pd(v + p[1])));
    v[p[2]] = std::fabs(_mm_cvtsd_f64(now));
  }
  p = set.without_mag.data();
  for (std::size_t i = 0; i < kPlain; ++i, p += 2) {
    same = _mm_and_pd(same, _mm_cmpeq_pd(_mm_loadu_pd(v + p[0]), _mm_loadu_pd(v + p[1])));
  }
  return _mm_movemask_pd(same) == 3;
}
#endif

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
  plan_surface_sync();
  plan_program();
}

void Systems::plan_program() {
  program_.clear();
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
}

void Systems::plan_surface_sync() {
  std::vector<PropertyIndex> written;
  for (const auto& ch : channels_) {
    for (const auto& comp : ch->components) comp->add_writes(written);
  }
  for (const Function& f : pre_functions_) written.push_back(f.output());
  for (const Function& f : post_functions_) written.push_back(f.output());
  std::sort(written.begin(), written.end());
  auto is_written = [&](PropertyIndex i) {
    return i != kNoProperty && std::binary_search(written.begin(), written.end(), i);
  };
  written_surfaces_.clear();
  for (const Surface& s : surfaces_) {
    if (is_written(s.rad) || is_written(s.deg) || is_written(s.mag)) written_surfaces_.push_back(s);
  }
  all_sync_ = make_sync_set(surfaces_);
  written_sync_ = make_sync_set(written_surfaces_);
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
#if defined(__SSE2__)
    if (s.paired) {
      // -rad, -deg and their remembered values side by side: both == tests at once
      // (_mm_cmpeq_pd is IEEE ==, as the scalar test: false for NaN, true for -0 == +0).
      const __m128d now = _mm_loadu_pd(v + s.rad);
      const __m128d last = _mm_loadu_pd(v + s.last_rad);
      same = _mm_movemask_pd(_mm_cmpeq_pd(now, last)) == 3;
    } else
#endif
    {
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

void Systems::run(StepContext& ctx) const {
  double* v = ctx.values;
  if (!v) return;
#if defined(__SSE2__)
  if (!all_sync_.standard || !all_unchanged_fixed<kMagSurfaces, kPlainSurfaces>(all_sync_, v)) {
    sync_surfaces(all_sync_, v);
  }
#else
  sync_surfaces(all_sync_, v);
#endif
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
  if (!program_.empty()) {
    if (rc.dt_s != 0.0 && !rc.trimming) run_program<true>(program_.data(), rc, channel_dt_);
    else run_program<false>(program_.data(), rc, channel_dt_);
  }
  for (const Function& f : post_functions_) v[f.output()] = f.evaluate(v, ctx.rng);
  // Only the surfaces written since the first sync can have changed: the others' check would
  // find -rad and -deg as that sync left them and store mag- = |rad| again.
#if defined(__SSE2__)
  if (!written_sync_.paired || !all_unchanged(written_sync_, v)) sync_surfaces(written_sync_, v);
#else
  sync_surfaces(written_sync_, v);
#endif
}

}  // namespace fdm::internal
