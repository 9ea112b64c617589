#include "hydrobem/io/moored_blocks.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include <Eigen/Eigenvalues>

#include "hydrobem/core/constants.hpp"
#include "hydrobem/io/json_object.hpp"
#include "hydrobem/io/json_rules.hpp"
#include "hydrobem/mooring/catenary.hpp"
#include "hydrobem/mooring/lumped_line.hpp"

namespace hydrobem::io {

using nlohmann::json;
using Eigen::Vector3d;

namespace {

// Far beyond any moored turbine, short of numbers that overflow its sums.
constexpr Range coordinate_m{-1e4, 1e4}, mass_kg{0.0, 1e9, true}, volume_m3{0.0, 1e6, true}, inertia_kgm2{-1e12, 1e12};
constexpr Range coefficient{0.0, 100.0}, diameter_m{0.0, 100.0, true}, length_m{0.0, 1e5, true};
constexpr Range stiffness_N{0.0, 1e13, true}, damping_Ns{0.0, 1e13}, bed_stiffness{0.0, 1e12}, bed_damping{0.0, 1e12};
constexpr Range speed_mps{-100.0, 100.0}, rate_dps{-3600.0, 3600.0}, attitude_deg{-180.0, 180.0};

std::optional<Vector3d> vector3(JsonObject& o, const char* key, bool required, const Range& r) {
  const json* j = o.member(key, required);
  if (!j) return std::nullopt;
  const std::string where = o.at(key);
  Problems& p = o.problems();
  if (!j->is_array() || j->size() != 3) {
    p.add(where, "must be [x, y, z] in metres or their unit (got " + json_excerpt(*j) + ")");
    return std::nullopt;
  }
  Vector3d v;
  bool ok = true;
  for (int k = 0; k < 3; ++k) {
    const std::string at = where + "/" + std::to_string(k);
    const auto x = in_range(json_number((*j)[k], at, p), r, at, p);
    ok = ok && x.has_value();
    v[k] = x.value_or(0.0);
  }
  return ok ? std::optional(v) : std::nullopt;
}

Names<int> dof_names{{"surge", 0}, {"sway", 1}, {"heave", 2}, {"roll", 3}, {"pitch", 4}, {"yaw", 5}};

bool read_member(const json& j, const std::string& where, Member& m, Problems& p) {
  JsonObject o(j, where, p);
  const std::size_t before = p.list().size();
  m.name = o.string("name", true).value_or("");
  const auto a = vector3(o, "end_a_m", true, coordinate_m), b = vector3(o, "end_b_m", true, coordinate_m);
  if (a) m.end_a = *a;
  if (b) m.end_b = *b;
  if (a && b && !((*a - *b).norm() > 1e-6)) p.add(o.at("end_b_m"), "must differ from end_a_m (a member has a length)");
  m.diameter = ranged(o, "diameter_m", true, diameter_m).value_or(1.0);
  m.cd_normal = ranged(o, "cd_normal", false, coefficient).value_or(m.cd_normal);
  m.cd_axial = ranged(o, "cd_axial", false, coefficient).value_or(m.cd_axial);
  m.ca_normal = ranged(o, "ca_normal", false, coefficient).value_or(m.ca_normal);
  m.ca_axial = ranged(o, "ca_axial", false, coefficient).value_or(m.ca_axial);
  m.strips = ranged_integer(o, "strips", {1.0, 1000.0}).value_or(m.strips);
  o.reject_unknown();
  return p.list().size() == before;
}

// {"xx", "yy", "zz", "xy", "xz", "yz"} about O: moments and products of inertia, I_xz = ∫ x z dm, so the
// tensor is [[xx, −xy, −xz], [−xy, yy, −yz], [−xz, −yz, zz]] (Fossen's and OrcaFlex's sign).
bool read_inertia(const json& j, const std::string& where, Eigen::Matrix3d& I, Problems& p) {
  JsonObject o(j, where, p);
  const auto xx = ranged(o, "xx", true, positive), yy = ranged(o, "yy", true, positive), zz = ranged(o, "zz", true, positive);
  const double xy = ranged(o, "xy", false, inertia_kgm2).value_or(0.0), xz = ranged(o, "xz", false, inertia_kgm2).value_or(0.0),
               yz = ranged(o, "yz", false, inertia_kgm2).value_or(0.0);
  o.reject_unknown();
  if (!xx || !yy || !zz) return false;
  I << *xx, -xy, -xz, -xy, *yy, -yz, -xz, -yz, *zz;
  return true;
}

}  // namespace

bool read_body_block(const json& j, BodySettings& b, Problems& p) {
  const std::size_t before = p.list().size();
  JsonObject o(j, "/body", p);
  if (!o.valid()) return false;
  b.rigid.mass = ranged(o, "mass_kg", true, mass_kg).value_or(1.0);
  b.rigid.center_of_mass = vector3(o, "center_of_mass_m", true, coordinate_m).value_or(Vector3d::Zero());
  bool inertia_ok = false;
  if (const json* i = o.member("inertia_kgm2", true)) inertia_ok = read_inertia(*i, o.at("inertia_kgm2"), b.rigid.inertia, p);
  b.rigid.displaced_volume = ranged(o, "displaced_volume_m3", true, volume_m3).value_or(1.0);
  b.rigid.center_of_buoyancy = vector3(o, "center_of_buoyancy_m", true, coordinate_m).value_or(Vector3d::Zero());
  if (const json* ms = o.member("members", false)) {
    if (!ms->is_array()) p.add(o.at("members"), "must be an array of members {\"name\", \"end_a_m\", \"end_b_m\", \"diameter_m\", ...}");
    else {
      std::set<std::string> names;
      for (std::size_t k = 0; k < ms->size(); ++k) {
        Member m;
        const std::string where = o.at("members") + "/" + std::to_string(k);
        if (read_member((*ms)[k], where, m, p)) {
          if (!names.insert(m.name).second) p.add(where + "/name", "must be unique among the members (\"" + message_excerpt(m.name, max_quoted_length) + "\" twice)");
          b.members.push_back(m);
        }
      }
    }
  }
  if (const json* init = o.member("initial", false)) {
    JsonObject io(*init, "/body/initial", p);
    b.start.position = vector3(io, "position_m", false, coordinate_m).value_or(b.start.position);
    if (const json* a = io.member("attitude_deg", false)) {
      JsonObject ao(*a, "/body/initial/attitude_deg", p);
      const double roll = ranged(ao, "roll", false, attitude_deg).value_or(0.0), pitch = ranged(ao, "pitch", false, {-90.0, 90.0}).value_or(0.0),
                   yaw = ranged(ao, "yaw", false, attitude_deg).value_or(0.0);
      ao.reject_unknown();
      b.start.attitude = from_roll_pitch_yaw(roll * deg, pitch * deg, yaw * deg);
    }
    b.start.velocity = vector3(io, "velocity_mps", false, speed_mps).value_or(Vector3d::Zero());
    b.start.angular_velocity = vector3(io, "angular_velocity_dps", false, rate_dps).value_or(Vector3d::Zero()) * deg;
    if (const auto from = choice<InitialPose>(io, "from", false, {{"given", InitialPose::given}, {"equilibrium", InitialPose::equilibrium}}))
      b.start.from = *from;
    io.reject_unknown();
  }
  if (const json* f = o.member("free_dof", false)) {
    const std::string where = o.at("free_dof");
    if (!f->is_array() || f->empty()) p.add(where, "must be a non-empty array of \"surge\", \"sway\", \"heave\", \"roll\", \"pitch\", \"yaw\"");
    else {
      b.free.fill(false);
      for (std::size_t k = 0; k < f->size(); ++k) {
        const std::string at = where + "/" + std::to_string(k);
        if (!(*f)[k].is_string()) {
          p.add(at, "must be a DOF name (got " + json_excerpt((*f)[k]) + ")");
          continue;
        }
        if (const auto d = match((*f)[k].get<std::string>(), dof_names, at, p)) {
          if (b.free[*d]) p.add(at, "names a DOF twice");
          b.free[*d] = true;
        }
      }
    }
  }
  o.reject_unknown();
  const bool sound = p.list().size() == before;
  if (sound && inertia_ok) {
    // Physical only if the inertia about G (I_O less the mass at G's share) is positive definite with principal
    // moments that satisfy the triangle inequality (each at most the sum of the other two).
    const Vector3d g = b.rigid.center_of_mass;
    const Eigen::Matrix3d about_g = b.rigid.inertia - b.rigid.mass * (g.squaredNorm() * Eigen::Matrix3d::Identity() - g * g.transpose());
    const Vector3d principal = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(about_g).eigenvalues();
    if (!(principal.minCoeff() > 0.0))
      p.add("/body/inertia_kgm2", "must be positive definite about the centre of mass (the inertia about O less m (|r_G|² I − r_G r_Gᵀ) has a principal moment of " +
                                      message_number(principal.minCoeff()) + " kg m^2; products of inertia are I_xz = ∫ x z dm)");
    else if (principal[2] > principal[0] + principal[1] * (1.0 + 1e-9))
      p.add("/body/inertia_kgm2", "has principal moments about the centre of mass (" + message_number(principal[0]) + ", " +
                                      message_number(principal[1]) + ", " + message_number(principal[2]) +
                                      " kg m^2) that no body has: the largest exceeds the sum of the other two");
  }
  return p.list().size() == before;
}

bool read_mooring_block(const json& j, MooringSettings& m, Problems& p) {
  const std::size_t before = p.list().size();
  JsonObject o(j, "/mooring", p);
  if (!o.valid()) return false;
  if (const json* s = o.member("seabed", false)) {
    JsonObject so(*s, "/mooring/seabed", p);
    m.seabed.stiffness = ranged(so, "stiffness_Pa_per_m", false, bed_stiffness).value_or(m.seabed.stiffness);
    m.seabed.damping = ranged(so, "damping_Pa_s_per_m", false, bed_damping).value_or(m.seabed.damping);
    so.reject_unknown();
  }
  m.line_step = ranged(o, "line_step_s", false, {0.0, 1.0, true});
  const json* lines = o.member("lines", true);
  if (lines && (!lines->is_array() || lines->empty())) p.add("/mooring/lines", "must be a non-empty array of lines");
  else if (lines) {
    std::set<std::string> names;
    for (std::size_t k = 0; k < lines->size(); ++k) {
      const std::string where = "/mooring/lines/" + std::to_string(k);
      JsonObject lo((*lines)[k], where, p);
      MooringLine l;
      LineProperties& q = l.props;
      q.name = lo.string("name", true).value_or("");
      if (!q.name.empty() && !names.insert(q.name).second)
        p.add(where + "/name", "must be unique among the lines (\"" + message_excerpt(q.name, max_quoted_length) + "\" twice)");
      if (q.name.find_first_of(",\"\n\r") != std::string::npos) p.add(where + "/name", "must not hold commas, quotes or line breaks (it names CSV columns)");
      q.model = choice<LineModel>(lo, "model", false, {{"lumped-mass", LineModel::lumped_mass}, {"catenary", LineModel::catenary}}).value_or(q.model);
      l.anchor = vector3(lo, "anchor_m", true, coordinate_m).value_or(Vector3d::Zero());
      l.fairlead = vector3(lo, "fairlead_m", true, coordinate_m).value_or(Vector3d::Zero());
      q.length = ranged(lo, "length_m", true, length_m).value_or(1.0);
      q.segments = ranged_integer(lo, "segments", {1.0, 1000.0}).value_or(q.segments);
      q.diameter = ranged(lo, "diameter_m", true, diameter_m).value_or(0.1);
      q.mass_per_length = ranged(lo, "mass_per_length_kgpm", true, {0.0, 1e6, true}).value_or(1.0);
      q.ea = ranged(lo, "ea_N", true, stiffness_N).value_or(1.0);
      q.ba = ranged(lo, "ba_Ns", false, damping_Ns).value_or(0.0);
      q.cd_normal = ranged(lo, "cd_normal", false, coefficient).value_or(q.cd_normal);
      q.cd_tangential = ranged(lo, "cd_tangential", false, coefficient).value_or(q.cd_tangential);
      q.ca_normal = ranged(lo, "ca_normal", false, coefficient).value_or(q.ca_normal);
      q.ca_tangential = ranged(lo, "ca_tangential", false, coefficient).value_or(q.ca_tangential);
      lo.reject_unknown();
      m.lines.push_back(l);
    }
  }
  o.reject_unknown();
  return p.list().size() == before;
}

void check_moored_case(const MooredCase& mc, bool body_motion_given, const char* attitude_key, Problems& p) {
  const SimulationCase& c = mc.sim;
  const Fluid& fluid = c.env.fluid;
  const std::optional<double> depth = c.env.site.water_depth;
  if (mc.body) {
    if (body_motion_given)
      p.add("/body_motion", "must not be given with /body: the body's motion is computed from its loads (model.md §10); remove body_motion, "
                            "or remove body to prescribe the motion");
    if (attitude_key)
      p.add(std::string("/") + attitude_key, "must not be given with /body: the rotor's yaw and tilt are the body's attitude, set by "
                                             "body.initial.attitude_deg and the loads (model.md §10)");
    const BodyStart& s = mc.body->start;
    const double R = c.rotor.tip_radius;
    // The rotor's disc and every member stay under the mean surface at the start (model.md §10: fully submerged).
    if (!(s.position.z() + R < 0.0))
      p.add("/body/initial/position_m/2", "puts the rotor's tips above the mean surface (z = " + message_number(s.position.z()) +
                                              " m, tip radius " + message_number(R) + " m): the body is fully submerged");
    if (depth && !(s.position.z() - R > -*depth))
      p.add("/body/initial/position_m/2", "puts the rotor's tips below the seabed (z = " + message_number(s.position.z()) +
                                              " m, water depth " + message_number(*depth) + " m)");
    for (std::size_t k = 0; k < mc.body->members.size(); ++k) {
      const Member& m = mc.body->members[k];
      for (const Vector3d& e : {m.end_a, m.end_b}) {
        const double z = (s.position + s.attitude * e).z();
        if (z + 0.5 * m.diameter > 0.0) {
          p.add("/body/members/" + std::to_string(k), "pierces the surface at the start (an end at z = " + message_number(z) +
                                                          " m): members are fully submerged (model.md §10)");
          break;
        }
        if (depth && z - 0.5 * m.diameter < -*depth) {
          p.add("/body/members/" + std::to_string(k), "reaches below the seabed at the start (an end at z = " + message_number(z) + " m)");
          break;
        }
      }
    }
  }
  if (!mc.mooring) return;
  if (!depth) {
    p.add("/mooring", "needs the site's water depth (water_depth_m in the case or the blade file): it places the seabed the lines lie on");
    return;
  }
  if (mc.mooring->line_step && !(*mc.mooring->line_step <= c.time.step))
    p.add("/mooring/line_step_s", "must be <= time/step_s (" + message_number(c.time.step) + " s): the lines sub-step within the rotor's step");
  const Vector3d start = mc.body ? mc.body->start.position : Vector3d(0.0, 0.0, -c.env.site.hub_depth.value_or(0.0));
  const Eigen::Quaterniond attitude = mc.body ? mc.body->start.attitude : Eigen::Quaterniond::Identity();
  for (std::size_t k = 0; k < mc.mooring->lines.size(); ++k) {
    const MooringLine& l = mc.mooring->lines[k];
    const std::string where = "/mooring/lines/" + std::to_string(k);
    const double tol = 1e-6;
    if (l.anchor.z() < -*depth - tol)
      p.add(where + "/anchor_m/2", "puts the anchor below the seabed (z = " + message_number(l.anchor.z()) + " m, water depth " + message_number(*depth) + " m)");
    if (l.anchor.z() > 0.0) p.add(where + "/anchor_m/2", "puts the anchor above the mean surface (z = " + message_number(l.anchor.z()) + " m)");
    const Vector3d fairlead = start + attitude * l.fairlead;
    if (!(fairlead.z() < 0.0))
      p.add(where + "/fairlead_m", "puts the fairlead above the mean surface at the start (z = " + message_number(fairlead.z()) + " m)");
    if (fairlead.z() < -*depth)
      p.add(where + "/fairlead_m", "puts the fairlead below the seabed at the start (z = " + message_number(fairlead.z()) + " m)");
    const double distance = (fairlead - l.anchor).norm();
    if (distance > l.props.length * (1.0 + catenary_max_strain))
      p.add(where + "/length_m", "is " + message_number(l.props.length) + " m, but the fairlead starts " + message_number(distance) +
                                     " m from the anchor: more than the " + message_number(100.0 * catenary_max_strain) +
                                     " % stretch a line's EA describes (a longer line, or an anchor nearer the body)");
    const double w = submerged_weight(l.props, fluid);
    if (l.props.model == LineModel::catenary && !(w > 0.0))
      p.add(where + "/mass_per_length_kgpm", "gives a submerged weight of " + message_number(w) +
                                                 " N/m: a catenary line must sink (mass per length above rho pi d^2/4); model a buoyant line as lumped-mass");
    if (l.props.model == LineModel::lumped_mass) {
      const LumpedLine line = make_lumped_line(l.props, l.anchor, fluid, Seabed{*depth, mc.mooring->seabed.stiffness, mc.mooring->seabed.damping});
      const double limit = line_stable_step(line);
      if (mc.mooring->line_step && *mc.mooring->line_step > limit)
        p.add("/mooring/line_step_s", "is " + message_number(*mc.mooring->line_step) + " s, above line " + l.props.name +
                                          "'s RK4 stability limit of " + message_number(limit) +
                                          " s (its fastest axial mode, from EA, BA, the segment length and the mass per length): at most that, or leave it out for four fifths of it");
      const double steps = c.time.step / (mc.mooring->line_step ? *mc.mooring->line_step : line_step_fraction * limit);
      if (steps > 1e5)
        p.add(where + "/segments", "needs " + message_number(std::ceil(steps)) + " line sub-steps per time step (stability limit " + message_number(limit) +
                                       " s): fewer segments or a softer line (at most 1e5 sub-steps)");
    }
  }
}

}  // namespace hydrobem::io
