// Ground reactions (JSBSim's FGLGear model) and external reaction frames, on small test vehicles
// written here: a three-wheeled cart (no aerodynamics, no engine; pushed by an external force),
// a block on four STRUCTURE contacts, and a box held up by external forces. Each test checks a
// number the model's equations give in closed form: static load sharing, rolling and braking
// deceleration with the load transfer, kinematic turn rate, sliding friction, a non-linear strut
// function's rest point, and forces/moments in BODY, LOCAL, INERTIAL axes.
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>
#include <string>

#include "fdm/error.hpp"
#include "fdm/model.hpp"
#include "fdm/units.hpp"
#include "model/definition_impl.hpp"
#include "test_paths.hpp"

namespace {

namespace u = fdm::units;
constexpr double kG = 32.174;  // ft/s^2 (the tests' tolerances are far above the gravity's variation)

// A cart: empty weight 1000 lbs at the structural origin, nose wheel 60 in ahead (steerable,
// max_steer 20 deg), main wheels 20 in behind on LEFT/RIGHT brakes, wheels 24 in below the CG;
// a BODY force "push" at the CG along x.
std::string cart_xml(const std::string& nose_extra = "") {
  std::ostringstream s;
  auto wheel = [&](const char* name, double x, double y, double k, const std::string& extra) {
    s << "<contact type=\"BOGEY\" name=\"" << name << "\"><location unit=\"IN\"><x>" << x << "</x><y>" << y
      << "</y><z>-24</z></location><static_friction>0.8</static_friction><dynamic_friction>0.5"
         "</dynamic_friction><rolling_friction>0.02</rolling_friction>"
      << "<spring_coeff unit=\"LBS/FT\">" << std::to_string(k) << "</spring_coeff><damping_coeff unit=\"LBS/FT/SEC\">"
      << std::to_string(k / 8.0) << "</damping_coeff>"
      << extra << "</contact>\n";
  };
  s << "<?xml version=\"1.0\"?>\n<fdm_config name=\"cart\" version=\"2.0\">\n"
       "<metrics><wingarea unit=\"FT2\">10</wingarea><wingspan unit=\"FT\">5</wingspan><chord unit=\"FT\">2"
       "</chord></metrics>\n<mass_balance><ixx unit=\"SLUG*FT2\">300</ixx><iyy unit=\"SLUG*FT2\">400</iyy>"
       "<izz unit=\"SLUG*FT2\">600</izz><emptywt unit=\"LBS\">1000</emptywt><location name=\"CG\" unit=\"IN\">"
       "<x>0</x><y>0</y><z>0</z></location></mass_balance>\n<ground_reactions>\n";
  wheel("NOSE", -60, 0, 3000, "<max_steer unit=\"DEG\">20</max_steer><brake_group>NONE</brake_group>" + nose_extra);
  wheel("LEFT_MAIN", 20, -30, 6000, "<brake_group>LEFT</brake_group>");
  wheel("RIGHT_MAIN", 20, 30, 6000, "<brake_group>RIGHT</brake_group>");
  s << "</ground_reactions>\n<external_reactions><force name=\"push\" frame=\"BODY\"><location unit=\"IN\">"
       "<x>0</x><y>0</y><z>0</z></location><direction><x>1</x><y>0</y><z>0</z></direction></force>"
       "</external_reactions>\n</fdm_config>\n";
  return s.str();
}

std::shared_ptr<const fdm::AircraftDefinition> load(const test_paths::ScratchDir& dir, const std::string& name,
                                                    const std::string& xml) {
  dir.write("aircraft/" + name + "/" + name + ".xml", xml);
  return fdm::AircraftDefinition::load(dir.path, name);
}

// At the equator, heading north, the CG `agl_ft` above the ground, moving forward at u_fps.
void start(fdm::Model& m, double agl_ft, double u_fps) {
  fdm::InitialConditions ic;
  ic.altitude_agl_m = agl_ft * u::kFtToM;
  ic.velocity_body_m_s = Eigen::Vector3d(u_fps * u::kFtToM, 0.0, 0.0);
  m.set_initial_conditions(ic);
}

}  // namespace

TEST_CASE("ground: a cart at rest shares its weight between the wheels by the lever rule "
          "(nose 250, mains 375 lbs each within 0.5 %)",
          "[fdm][ground]") {
  test_paths::ScratchDir dir("avsim_ground_cart");
  fdm::Model m(load(dir, "cart", cart_xml()));
  start(m, 2.05, 0.0);
  m.run_until(4.0);
  // nose 60 in ahead, mains 20 in behind: the nose carries 20/80 of the weight
  CHECK(m.property("gear/unit[0]/compression-ft") * 3000.0 == Approx(250.0).epsilon(0.005));
  CHECK(m.property("gear/unit[1]/compression-ft") * 6000.0 == Approx(375.0).epsilon(0.005));
  CHECK(m.property("gear/unit[2]/compression-ft") * 6000.0 == Approx(375.0).epsilon(0.005));
  // the weight in the equator's effective gravity (gravitation less omega^2 r), 0.3 % below 1000 lbs
  const double weight = m.property("inertia/mass-slugs") * (m.property("accelerations/gravity-ft_sec2") - 0.1110);
  CHECK(m.property("forces/fbz-gear-lbs") == Approx(-weight).epsilon(1e-3));
  CHECK(m.property("gear/unit[0]/WOW") == 1.0);
  CHECK(m.property("gear/wow") == 1.0);
  CHECK(std::abs(m.property("velocities/u-fps")) < 1e-4);
  CHECK(m.property("gear/num-units") == 3.0);
}

TEST_CASE("ground: rolling friction decelerates the cart at 0.02 g, full wheel brakes at the "
          "load-transferred 0.8 g share (within 2 %)",
          "[fdm][ground]") {
  test_paths::ScratchDir dir("avsim_ground_brake");
  const auto def = load(dir, "cart", cart_xml());
  // rolling: mu_r g
  {
    fdm::Model m(def);
    start(m, 2.0, 30.0);
    m.run_until(1.0);  // settled onto the wheels
    const double u0 = m.property("velocities/u-fps");
    m.run_until(3.0);
    const double decel = (u0 - m.property("velocities/u-fps")) / 2.0;
    CHECK(decel == Approx(0.02 * kG).epsilon(0.02));
    CHECK(m.property("gear/unit[1]/wheel-speed-fps") == Approx(m.property("velocities/u-fps")).epsilon(0.01));
  }
  // braked mains: with CG height h over the ground, wheelbase L and the nose x_n ahead, the mains
  // x_m behind, the decelerating force F = mu_s N_m + mu_r N_n with N_m = (W x_n - F h) / L,
  // N_n = (W x_m + F h) / L.
  {
    fdm::Model m(def);
    start(m, 2.0, 40.0);
    m.run_until(1.0);
    m.set_property("fcs/left-brake-cmd-norm", 1.0);
    m.set_property("fcs/right-brake-cmd-norm", 1.0);
    m.run_until(1.5);
    const double u0 = m.property("velocities/u-fps");
    m.run_until(2.0);
    const double decel = (u0 - m.property("velocities/u-fps")) / 0.5;
    const double W = 1000.0, L = 80.0 / 12.0, xn = 60.0 / 12.0, xm = 20.0 / 12.0;
    const double hh = 2.0 - m.property("gear/unit[1]/compression-ft");  // CG over the ground
    const double F = W * (0.8 * xn + 0.02 * xm) / (L + (0.8 - 0.02) * hh);
    INFO("deceleration " << decel << " ft/s^2, expected " << F / W * kG);
    CHECK(decel == Approx(F / W * kG).epsilon(0.02));
  }
}

TEST_CASE("ground: the steered nose wheel turns the cart at V tan(delta) / L, fcs/steer-pos-deg[0] = "
          "cmd * max_steer (within 3 %)",
          "[fdm][ground]") {
  test_paths::ScratchDir dir("avsim_ground_steer");
  fdm::Model m(load(dir, "cart", cart_xml()));
  start(m, 2.0, 10.0);
  m.run_until(1.0);
  m.set_property("fcs/steer-cmd-norm", 0.5);
  // push against the rolling friction to hold the speed
  m.set_property("external_reactions/push/magnitude", 0.02 * 1000.0);
  m.run_until(6.0);
  CHECK(m.property("fcs/steer-pos-deg[0]") == 10.0);
  const double v = m.property("velocities/vg-fps");
  const double expected = v * std::tan(10.0 * u::kDegToRad) / (80.0 / 12.0);
  INFO("yaw rate " << m.property("velocities/r-rad_sec") << " rad/s at " << v << " ft/s, expected " << expected);
  CHECK(m.property("velocities/r-rad_sec") == Approx(expected).epsilon(0.03));
  // the fixed main wheels slip a little outwards; the nose wheel carries the turn
  CHECK(std::isfinite(m.property("gear/unit[0]/slip-angle-deg")));
  CHECK(m.property("gear/unit[0]/side_friction_coeff") != 0.0);
  CHECK(m.catalog().find("fcs/steer-pos-deg[1]") == fdm::kNoProperty);  // a FIXED wheel has none
}

TEST_CASE("ground: a non-linear <strut_force> is evaluated every step: -k x^2 rests at x = sqrt(N / k) "
          "(within 1 %), and damping_coeff type=SQUARE loads in lbs/ft^2/s^2",
          "[fdm][ground]") {
  test_paths::ScratchDir dir("avsim_ground_strut");
  // every wheel: F = -20000 x^2 - 300 v
  auto strut = [](int unit) {
    const std::string p = "gear/unit[" + std::to_string(unit) + "]/";
    return "<strut_force><function><sum><product><value>-20000</value><property>" + p +
           "compression-ft</property><property>" + p + "compression-ft</property></product><product><value>-300"
           "</value><property>" + p + "compression-velocity-fps</property></product></sum></function></strut_force>";
  };
  std::string xml = cart_xml();
  // give each wheel its own function (the cart writer takes one strut text for all: patch it in)
  for (int i = 0; i < 3; ++i) {
    const std::size_t at = xml.find("<spring_coeff");
    const std::size_t end = xml.find("</damping_coeff>", at) + std::string("</damping_coeff>").size();
    xml.replace(at, end - at, strut(i));
  }
  fdm::Model m(load(dir, "cart", xml));
  start(m, 1.95, 0.0);
  m.run_until(5.0);
  CHECK(m.property("gear/unit[0]/compression-ft") == Approx(std::sqrt(250.0 / 20000.0)).epsilon(0.01));
  CHECK(m.property("gear/unit[1]/compression-ft") == Approx(std::sqrt(375.0 / 20000.0)).epsilon(0.01));

  // SQUARE damping: converted as LBS/FT2/SEC2 (1 N/(m/s)^2 = 0.3048^2 / 4.44822 lbs/(ft/s)^2)
  std::string sq = cart_xml();
  const std::string lin = "<damping_coeff unit=\"LBS/FT/SEC\">375.000000</damping_coeff>";
  const std::size_t at = sq.find(lin);
  REQUIRE(at != std::string::npos);
  sq.replace(at, lin.size(),
             "<damping_coeff type=\"SQUARE\" unit=\"N/M2/SEC2\">1000</damping_coeff>"
             "<damping_coeff_rebound type=\"SQUARE\" unit=\"LBS/FT2/SEC2\">40</damping_coeff_rebound>");
  test_paths::ScratchDir dir2("avsim_ground_square");
  const auto d = load(dir2, "cart", sq);
  const auto& c = d->impl().contacts.at(0);
  CHECK(c.damping_law == fdm::internal::DampingLaw::Square);
  CHECK(c.rebound_law == fdm::internal::DampingLaw::Square);
  CHECK(c.damping_lbs_ft_s == Approx(1000.0 * 0.3048 * 0.3048 / 4.4482216152605).epsilon(1e-9));
  CHECK(c.damping_rebound_lbs_ft_s == Approx(40.0));
  fdm::Model sm(d);
  start(sm, 2.1, 0.0);
  // square-law damping fades slowly at small speeds: the mean over 8..10 s is the rest point
  sm.run_until(8.0);
  double sum = 0.0;
  int n = 0;
  while (sm.time_s() < 10.0) {
    sm.step();
    sum += sm.property("gear/unit[0]/compression-ft");
    ++n;
  }
  CHECK(sum / n * 3000.0 == Approx(250.0).epsilon(0.01));
}

TEST_CASE("ground: STRUCTURE contacts publish contact/unit[i]/..., slide at the dynamic coefficient "
          "(JSBSim's default 1: 10 ft/s stops in 0.31 s, 1.55 ft, within 5 %), and leave gear/wow at 0",
          "[fdm][ground]") {
  test_paths::ScratchDir dir("avsim_ground_block");
  std::ostringstream s;
  s << "<?xml version=\"1.0\"?>\n<fdm_config name=\"block\" version=\"2.0\"><metrics><wingarea unit=\"FT2\">1"
       "</wingarea><wingspan unit=\"FT\">1</wingspan><chord unit=\"FT\">1</chord></metrics><mass_balance>"
       "<ixx unit=\"SLUG*FT2\">50</ixx><iyy unit=\"SLUG*FT2\">50</iyy><izz unit=\"SLUG*FT2\">80</izz>"
       "<emptywt unit=\"LBS\">500</emptywt><location name=\"CG\" unit=\"IN\"><x>0</x><y>0</y><z>0</z></location>"
       "</mass_balance><ground_reactions>";
  for (int i = 0; i < 4; ++i) {
    s << "<contact type=\"STRUCTURE\" name=\"c" << i << "\"><location unit=\"IN\"><x>" << (i < 2 ? -24 : 24)
      << "</x><y>" << (i % 2 ? 24 : -24) << "</y><z>-6</z></location>"
      << "<spring_coeff unit=\"LBS/FT\">2000</spring_coeff><damping_coeff unit=\"LBS/FT/SEC\">200"
         "</damping_coeff></contact>";
  }
  // a fifth, high on the block (never touching), with JSBSim's STRUCTURE defaults
  s << "<contact type=\"STRUCTURE\" name=\"top\"><location unit=\"IN\"><x>0</x><y>0</y><z>30</z></location>"
       "</contact>";
  s << "</ground_reactions></fdm_config>\n";
  fdm::Model m(load(dir, "block", s.str()));
  start(m, 0.5, 0.0);
  m.run_until(3.0);
  CHECK(m.property("contact/unit[0]/WOW") == 1.0);
  CHECK(m.property("contact/unit/WOW") == 1.0);  // the [0] may be left out, as in JSBSim's names
  CHECK(m.property("gear/wow") == 0.0);
  CHECK(m.catalog().find("gear/unit[0]/WOW") == fdm::kNoProperty);
  // each corner carries a quarter of the weight (the equator's effective gravity: 0.6 % less)
  CHECK(m.property("contact/unit[0]/compression-ft") * 2000.0 == Approx(125.0 * 0.994).epsilon(0.005));
  CHECK(m.property("contact/unit[3]/compression-ft") * 2000.0 == Approx(125.0 * 0.994).epsilon(0.005));
  // JSBSim's STRUCTURE defaults: a spring of the empty weight per foot, damping as much, rebound
  // damping ten times that, friction coefficients 1
  const auto& c3 = m.definition().impl().contacts.at(4);
  CHECK(c3.spring_lbs_ft == 500.0);
  CHECK(c3.damping_lbs_ft_s == 500.0);
  CHECK(c3.damping_rebound_lbs_ft_s == 5000.0);
  CHECK(m.property("contact/unit[0]/static_friction_coeff") == 1.0);
  // slide: at rest on the ground, then set moving at 10 ft/s
  fdm::Model slide(load(dir, "block", s.str()));
  start(slide, 0.5 - 0.0625, 0.0);
  slide.run_until(1.0);
  fdm::InitialConditions ic;
  ic.altitude_agl_m = slide.property("position/h-agl-ft") * u::kFtToM;  // resting on the corners
  ic.velocity_body_m_s = Eigen::Vector3d(10.0 * u::kFtToM, 0.0, 0.0);
  slide.set_initial_conditions(ic);
  double t_stop = -1.0;
  const double lat0 = slide.property("position/lat-geod-rad");
  while (slide.time_s() < 1.0) {
    slide.step();
    if (t_stop < 0.0 && slide.property("velocities/u-fps") < 0.01) t_stop = slide.time_s();
  }
  // the meridian's radius of curvature at the equator: a (1 - e^2)
  const double distance_ft = (slide.property("position/lat-geod-rad") - lat0) * 6335439.3 / u::kFtToM;
  INFO("stopped at " << t_stop << " s after " << distance_ft << " ft");
  CHECK(t_stop == Approx(10.0 / kG).epsilon(0.05));
  CHECK(distance_ft == Approx(100.0 / (2.0 * kG)).epsilon(0.05));
}

TEST_CASE("ground: airborne, no contact is touched and no gear property moves", "[fdm][ground]") {
  test_paths::ScratchDir dir("avsim_ground_air");
  fdm::Model m(load(dir, "cart", cart_xml()));
  start(m, 500.0, 0.0);
  m.run_until(1.0);
  CHECK(m.property("gear/unit[0]/WOW") == 0.0);
  CHECK(m.property("forces/fbz-gear-lbs") == 0.0);
  CHECK(m.property("velocities/v-down-fps") == Approx(kG * 1.0).epsilon(0.01));
  // on the ground, then set in the air again: the contacts read airborne at once
  start(m, 2.0, 0.0);
  m.run_until(1.0);
  REQUIRE(m.property("gear/unit[0]/WOW") == 1.0);
  start(m, 500.0, 0.0);
  CHECK(m.property("gear/unit[0]/WOW") == 0.0);
  CHECK(m.property("gear/unit[1]/compression-ft") == 0.0);
  CHECK(m.property("gear/wow") == 0.0);
}

TEST_CASE("external reactions: LOCAL and INERTIAL forces hold a pitched box up where a BODY one "
          "cannot; a <moment> gives M / Ixx (1e-3)",
          "[fdm][external]") {
  test_paths::ScratchDir dir("avsim_external_frames");
  auto box = [](const std::string& frame, const std::string& dir_xyz) {
    return "<?xml version=\"1.0\"?>\n<fdm_config name=\"box\" version=\"2.0\"><metrics><wingarea unit=\"FT2\">1"
           "</wingarea><wingspan unit=\"FT\">1</wingspan><chord unit=\"FT\">1</chord></metrics><mass_balance>"
           "<ixx unit=\"SLUG*FT2\">50</ixx><iyy unit=\"SLUG*FT2\">60</iyy><izz unit=\"SLUG*FT2\">80</izz>"
           "<emptywt unit=\"LBS\">500</emptywt><location name=\"CG\" unit=\"IN\"><x>0</x><y>0</y><z>0</z>"
           "</location></mass_balance><external_reactions><force name=\"lift\" frame=\"" +
           frame + "\"><location unit=\"IN\"><x>0</x><y>0</y><z>0</z></location><direction>" + dir_xyz +
           "</direction></force><moment name=\"twist\" frame=\"BODY\"><direction><x>1</x><y>0</y><z>0</z>"
           "</direction></moment></external_reactions></fdm_config>\n";
  };
  const std::string up_ned = "<x>0</x><y>0</y><z>-1</z>", up_body = "<x>0</x><y>0</y><z>-1</z>";
  // At the equator, longitude 0, t = 0: the ECI x axis is the local up.
  const std::string up_eci = "<x>1</x><y>0</y><z>0</z>";
  struct Case {
    const char* frame;
    std::string dir;
    bool holds;
  } cases[] = {{"LOCAL", up_ned, true}, {"INERTIAL", up_eci, true}, {"BODY", up_body, false}};
  for (const Case& c : cases) {
    fdm::Model m(load(dir, std::string("box_") + c.frame, box(c.frame, c.dir)));
    fdm::InitialConditions ic;
    ic.altitude_msl_m = 1000.0;
    ic.theta_rad = 30.0 * u::kDegToRad;
    ic.velocity_body_m_s = Eigen::Vector3d::Zero();
    m.set_initial_conditions(ic);
    // the effective gravity: gravitation less omega^2 r (0.1113 ft/s^2 at 1000 m over the equator)
    m.set_property("external_reactions/lift/magnitude",
                   m.property("inertia/mass-slugs") * (m.property("accelerations/gravity-ft_sec2") - 0.1113));
    m.run_until(1.0);
    INFO(c.frame << ": descent rate " << m.property("velocities/v-down-fps") << " ft/s");
    if (c.holds) CHECK(std::abs(m.property("velocities/v-down-fps")) < 0.01);
    else CHECK(std::abs(m.property("velocities/v-down-fps")) > 1.0);
  }
  // the moment: 100 lbs*ft about body x
  fdm::Model m(load(dir, "box_LOCAL", box("LOCAL", up_ned)));
  fdm::InitialConditions ic;
  ic.altitude_msl_m = 1000.0;
  ic.velocity_body_m_s = Eigen::Vector3d::Zero();
  m.set_initial_conditions(ic);
  m.set_property("external_reactions/twist/magnitude-lbsft", 100.0);
  m.run_until(0.5);
  CHECK(m.property("velocities/p-rad_sec") == Approx(100.0 / 50.0 * 0.5).epsilon(1e-3));
  CHECK(m.property("external_reactions/twist/l") == 1.0);
  CHECK(m.property("external_reactions/lift/location-x-in") == 0.0);
}

TEST_CASE("external reactions: a WIND-frame force acts against the relative wind (drag-like, "
          "decelerates at F/m), an unknown frame warns and acts in BODY axes",
          "[fdm][external]") {
  test_paths::ScratchDir dir("avsim_external_wind");
  const std::string xml =
      "<?xml version=\"1.0\"?>\n<fdm_config name=\"dart\" version=\"2.0\"><metrics><wingarea unit=\"FT2\">1"
      "</wingarea><wingspan unit=\"FT\">1</wingspan><chord unit=\"FT\">1</chord></metrics><mass_balance>"
      "<ixx unit=\"SLUG*FT2\">50</ixx><iyy unit=\"SLUG*FT2\">60</iyy><izz unit=\"SLUG*FT2\">80</izz>"
      "<emptywt unit=\"LBS\">321.74</emptywt><location name=\"CG\" unit=\"IN\"><x>0</x><y>0</y><z>0</z>"
      "</location></mass_balance><external_reactions><force name=\"drag\" frame=\"WIND\"><location unit=\"IN\">"
      "<x>0</x><y>0</y><z>0</z></location><direction><x>-1</x><y>0</y><z>0</z></direction>"
      "<function><value>50</value></function></force></external_reactions></fdm_config>\n";
  fdm::Model m(load(dir, "dart", xml));
  fdm::InitialConditions ic;
  ic.altitude_msl_m = 3000.0;
  // flying along body x with a 10 deg angle of attack: the force is along the velocity, not x
  ic.velocity_body_m_s = Eigen::Vector3d(std::cos(0.1745329), 0.0, std::sin(0.1745329)) * 60.0;
  m.set_initial_conditions(ic);
  m.step();
  // body axes: -(cos a, 0, sin a) * 50 lbs
  CHECK(m.property("forces/fbx-total-lbs") == Approx(-50.0 * std::cos(0.1745329)).epsilon(1e-3));
  CHECK(m.property("forces/fbz-total-lbs") == Approx(-50.0 * std::sin(0.1745329)).epsilon(1e-3));
  test_paths::ScratchDir dir2("avsim_external_badframe");
  std::string bad = xml;
  bad.replace(bad.find("frame=\"WIND\""), 12, "frame=\"STABILITY\"");
  const auto d = load(dir2, "dart", bad);
  CHECK(d->impl().external_forces.at(0).frame == fdm::internal::Definition::ReactionFrame::Body);
}

TEST_CASE("ground: a retracted unit carries nothing (gear/gear-pos-norm 0: the cart sinks onto its "
          "other wheels), and a CASTERED wheel turns with its velocity",
          "[fdm][ground]") {
  test_paths::ScratchDir dir("avsim_ground_retract");
  std::string xml = cart_xml();
  // the nose wheel retractable
  const std::string steer = "<max_steer unit=\"DEG\">20</max_steer>";
  xml.replace(xml.find(steer), steer.size(), steer + "<retractable>1</retractable>");
  fdm::Model m(load(dir, "cart", xml));
  start(m, 2.05, 0.0);
  m.run_until(2.0);
  CHECK(m.property("gear/unit[0]/pos-norm") == 1.0);
  CHECK(m.property("gear/unit[0]/WOW") == 1.0);
  m.set_property("gear/gear-pos-norm", 0.0);
  m.run_until(4.0);
  // the nose unit no longer pushes (JSBSim leaves its WOW and compression as they were): the
  // cart tips forward past its nose wheel's place
  CHECK(m.property("attitude/theta-deg") < -5.0);

  // castered: a wheel that turns freely follows its velocity; with all three castered nothing
  // resists a sideways drift, and each wheel lines up with it
  test_paths::ScratchDir dir2("avsim_ground_caster");
  std::string cx = cart_xml();
  cx.replace(cx.find("<max_steer unit=\"DEG\">20</max_steer>"), std::string("<max_steer unit=\"DEG\">20</max_steer>").size(),
             "<max_steer unit=\"DEG\">360</max_steer>");
  for (const char* group : {"<brake_group>LEFT", "<brake_group>RIGHT"}) {
    cx.insert(cx.find(group), "<max_steer unit=\"DEG\">360</max_steer>");
  }
  const auto d = load(dir2, "cart", cx);
  CHECK(d->impl().contacts.at(0).steer_type == fdm::internal::SteerType::Castered);
  fdm::Model c(d);
  fdm::InitialConditions ic;
  ic.altitude_agl_m = 2.0 * u::kFtToM;
  ic.velocity_body_m_s = Eigen::Vector3d(10.0, 1.0, 0.0) * u::kFtToM;  // drifting right at 5.7 deg
  c.set_initial_conditions(ic);
  c.step(10);
  CHECK(c.property("gear/unit[0]/WOW") == 1.0);
  INFO("steering angle " << c.property("gear/unit[0]/steering-angle-deg") << " deg");
  CHECK(c.property("gear/unit[0]/steering-angle-deg") == Approx(std::atan2(1.0, 10.0) * u::kRadToDeg).margin(0.1));
  CHECK(c.property("gear/unit[2]/steering-angle-deg") == Approx(std::atan2(1.0, 10.0) * u::kRadToDeg).margin(0.1));
  CHECK(c.property("gear/unit[0]/castered") == 1.0);
  c.run_until(1.0);
  // the drift keeps its direction (only the rolling friction, along each wheel, slows it)
  CHECK(c.property("velocities/v-fps") / c.property("velocities/u-fps") == Approx(0.1).epsilon(0.01));
  CHECK(std::abs(c.property("velocities/r-rad_sec")) < 1e-3);
}

TEST_CASE("forces/hold-down keeps the vehicle still relative to the Earth (1e-3 ft over 2 s, in the "
          "air too) while its forces are published; released, it moves at F/m",
          "[fdm][ground]") {
  test_paths::ScratchDir dir("avsim_ground_hold");
  fdm::Model m(load(dir, "cart", cart_xml()));
  start(m, 100.0, 0.0);  // in the air
  m.set_property("forces/hold-down", 1.0);
  m.set_property("external_reactions/push/magnitude", 200.0);
  const double h0 = m.property("position/h-sl-ft"), lat0 = m.property("position/lat-geod-rad");
  m.run_until(2.0);
  CHECK(std::abs(m.property("position/h-sl-ft") - h0) < 1e-3);
  CHECK(std::abs(m.property("position/lat-geod-rad") - lat0) * 2.09e7 < 1e-3);
  CHECK(std::abs(m.property("velocities/u-fps")) < 1e-4);
  CHECK(std::abs(m.property("velocities/q-rad_sec")) < 1e-6);
  CHECK(m.property("forces/fbx-total-lbs") == Approx(200.0));  // the aircraft's own forces
  CHECK(std::abs(m.property("accelerations/udot-ft_sec2")) < 1e-3);
  // released: falls and accelerates along x at 200 lbs / (1000 lbs / g)
  m.set_property("forces/hold-down", 0.0);
  m.run_until(2.5);
  CHECK(m.property("velocities/u-fps") == Approx(200.0 / 1000.0 * kG * 0.5).epsilon(0.02));
  CHECK(m.property("velocities/v-down-fps") == Approx(kG * 0.5).epsilon(0.02));
}

TEST_CASE("ground: bad contact input is an error naming file and line (SQUARE damping in a linear "
          "unit, <strut_force> without a function, an unknown brake group)",
          "[fdm][ground]") {
  test_paths::ScratchDir dir("avsim_ground_bad");
  const std::string base = cart_xml();
  const std::string lin = "<damping_coeff unit=\"LBS/FT/SEC\">375.000000</damping_coeff>";
  struct Bad {
    std::string replacement, message;
  } cases[] = {
      {"<damping_coeff type=\"SQUARE\" unit=\"LBS/FT/SEC\">30</damping_coeff>", "force per speed squared"},
      {"<strut_force/>", "<strut_force> needs a <function>"},
      {"<damping_coeff unit=\"LBS/FT/SEC\">375</damping_coeff><brake_group>MIDDLE</brake_group>", "unknown brake_group 'MIDDLE'"},
  };
  int n = 0;
  for (const Bad& b : cases) {
    std::string xml = base;
    xml.replace(xml.find(lin), lin.size(), b.replacement);
    const std::string name = "cart" + std::to_string(n++);
    dir.write("aircraft/" + name + "/" + name + ".xml", xml);
    try {
      (void)fdm::AircraftDefinition::load(dir.path, name);
      FAIL("loaded without an error: " << b.message);
    } catch (const fdm::Error& e) {
      const std::string what = e.what();
      INFO(what);
      CHECK(what.find(b.message) != std::string::npos);
      CHECK(what.find(name + ".xml:") != std::string::npos);
    }
  }
}
