#include "poise/mujoco/robot_check.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <sstream>

#include <Eigen/Geometry>

#include "poise/config/presets.h"
#include "poise/control/preset_fields.h"
#include "poise/control/static_stance.h"
#include "poise/math/support_polygon.h"
#include "poise/mujoco/foot_geometry.h"
#include "poise/mujoco/model.h"
#include "poise/mujoco/robot.h"

namespace poise::mujoco {

namespace {

// An unbalanced static load on the unactuated rows above this share of the weight is a
// problem; below it, passive parts too light to matter (a gripper's fingers).
constexpr double kMaxStaticResidual = 0.01;
// A sole tilted more than this from the floor at the keyframe stands on an edge, deg.
constexpr double kMaxSoleTilt = 5.0;

std::string Name(const mjModel* m, mjtObj type, int id) {
  const char* n = mj_id2name(m, type, id);
  return n && *n ? n : "#" + std::to_string(id);
}

bool IsServo(const mjModel* m, int a) {
  return m->actuator_biastype[a] != mjBIAS_NONE || m->actuator_gaintype[a] != mjGAIN_FIXED ||
         m->actuator_dyntype[a] != mjDYN_NONE;
}

bool InSubtree(const mjModel* m, int body, int root) {
  for (int b = body; b > 0; b = m->body_parentid[b]) {
    if (b == root) return true;
  }
  return root == 0;
}

const char* EqualityType(int t) {
  switch (t) {
    case mjEQ_CONNECT: return "connect";
    case mjEQ_WELD: return "weld";
    case mjEQ_JOINT: return "joint";
    case mjEQ_TENDON: return "tendon";
    default: return "other";
  }
}

// Builds the report's lines: line("mass") << value starts a line; the next call (or the
// end) closes it.
class LineWriter {
 public:
  explicit LineWriter(std::vector<ReportLine>* lines) : lines_(lines) {}
  ~LineWriter() { Close(); }
  std::ostringstream& operator()(std::string label) {
    Close();
    label_ = std::move(label);
    value_.str("");
    open_ = true;
    return value_;
  }
  void Close() {
    if (open_) lines_->push_back({label_, value_.str()});
    open_ = false;
  }

 private:
  std::vector<ReportLine>* lines_;
  std::string label_;
  std::ostringstream value_;
  bool open_ = false;
};

std::string Fmt(double v, int digits = 3) {
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

}  // namespace

const char* ToString(CheckItem item) {
  switch (item) {
    case CheckItem::kServoActuators: return "servo actuators";
    case CheckItem::kFootNotAnArea: return "foot not an area";
    case CheckItem::kLegConstraints: return "leg constraints";
    case CheckItem::kOtherConstraints: return "other constraints";
    case CheckItem::kSprings: return "springs";
    case CheckItem::kDryFriction: return "dry friction";
    case CheckItem::kMeshSole: return "mesh sole";
    case CheckItem::kFootOffFloor: return "foot off the floor";
    case CheckItem::kSoleTilted: return "sole tilted";
    case CheckItem::kComOutsidePolygon: return "COM outside the support polygon";
    case CheckItem::kPassiveJoints: return "passive joints";
    case CheckItem::kFewLegJoints: return "few leg joints";
    case CheckItem::kTorqueTooWeak: return "torque limits too weak";
    case CheckItem::kStaticResidual: return "static residual";
    case CheckItem::kContactCreep: return "contact creep";
    case CheckItem::kActuationReach: return "actuation reach";
    case CheckItem::kDoesNotStand: return "does not stand";
    case CheckItem::kLegsPassThrough: return "legs pass through each other";
    case CheckItem::kUnlimitedTorque: return "unlimited torque";
    case CheckItem::kImported: return "imported";
  }
  return "?";
}

bool RobotReport::HasProblem(CheckItem item) const {
  for (const Finding& f : problems) {
    if (f.item == item) return true;
  }
  return false;
}

RobotReport CheckRobot(const config::RobotConfig& config) {
  RobotReport r;
  LineWriter line(&r.derived);
  // servos first: Robot refuses them, check names them all
  {
    const ModelPtr model = LoadModel(config.model_path);
    const mjModel* m = model.get();
    std::vector<std::string> servos;
    for (int a = 0; a < m->nu; ++a) {
      const std::string name = Name(m, mjOBJ_ACTUATOR, a);
      const bool chosen = config.actuators.empty() ||
                          std::find(config.actuators.begin(), config.actuators.end(), name) !=
                              config.actuators.end();
      if (chosen && IsServo(m, a)) servos.push_back(name);
    }
    if (!servos.empty()) {
      std::string list;
      for (size_t i = 0; i < servos.size() && i < 4; ++i) list += (i ? ", " : "") + servos[i];
      if (servos.size() > 4) list += ", ...";
      r.problems.push_back({CheckItem::kServoActuators, list, std::to_string(servos.size()) +
                           " actuators are position or velocity servos, not torque motors (" +
                           list + "): poise drives joint torques; use a model with <motor> "
                           "actuators (the *_torque variants)"});
      line("model") << config.model_path;
      return r;
    }
  }

  // a foot that is a point or a line: Robot refuses it; check says why, with the couplings
  std::unique_ptr<Robot> loaded;
  try {
    loaded = std::make_unique<Robot>(config);
  } catch (const FootNotAnArea& e) {
    const ModelPtr model = LoadModel(config.model_path);
    const mjModel* m = model.get();
    line("model") << config.model_path;
    r.problems.push_back({CheckItem::kFootNotAnArea, "", std::string(e.what()) +
                         ": poise's feet need a sole area (a support polygon in both directions)"});
    if (m->neq > 0) {
      r.problems.push_back({CheckItem::kLegConstraints, "",
                            std::to_string(m->neq) + " equality constraints (closed chains or "
                            "coupled joints) that poise's inverse dynamics does not model"});
    }
    int springs = 0;
    for (int j = 0; j < m->njnt; ++j) springs += m->jnt_stiffness[j] > 0;
    if (springs > 0) {
      r.notes.push_back({CheckItem::kSprings, "",
                         std::to_string(springs) + " joints have springs (passive stiffness)"});
    }
    return r;
  }
  const Robot& robot = *loaded;
  const mjModel* m = robot.model();
  const control::RobotInfo& info = robot.info();
  DataPtr data = MakeData(m);
  mjData* d = data.get();
  robot.ResetToKeyframe(d);
  const control::ModelScale& s = robot.scale();

  line("robot") << robot.config().name << "  (" << config.config_path << ")";
  line("model") << config.model_path;
  line("sizes") << "nq " << m->nq << "  nv " << m->nv << "  nu " << m->nu << " (" << info.nu
      << " driven)  bodies " << m->nbody - 1 << "  timestep " << m->opt.timestep << " s";
  line("base") << robot.config().base_body << "  keyframe: "
      << (robot.keyframe() >= 0 ? Name(m, mjOBJ_KEY, robot.keyframe())
                                : std::string("none (qpos0 set on the floor)"))
      << (robot.floor_offset() != 0
              ? std::string(robot.floor_offset() > 0 ? "  (lowered " : "  (raised ") +
                    Fmt(std::abs(robot.floor_offset())) +
                    " m to stand its lowest sole centre on the floor)"
              : std::string());
  const LegBend& bend = robot.leg_bend();
  line("legs at the keyframe")
      << "least lever " << Fmt(bend.lever, 3) << " m/rad (least singular value of a sole's Jacobian"
      << " over its leg's joints)"
      << (bend.drop > 0 ? ": straight (singular); bent, the base lowered " + Fmt(bend.drop, 3) +
                              " m with the soles kept, to a lever of " + Fmt(bend.lever_after, 3) +
                              " m/rad: the stance poise starts in and returns to"
                        : std::string());
  line("mass") << Fmt(s.mass, 6) << " kg  COM height: " << Fmt(s.com_height, 6)
               << " m  w = sqrt(g/h): " << Fmt(s.NaturalFrequency(), 4) << " 1/s";
  line("rotational inertia about the COM (roll/pitch mean)")
      << Fmt(s.rotational_inertia, 6) << " kg m^2  leg joint inertia (mean M_ii): "
      << Fmt(s.leg_inertia, 6) << " kg m^2";

  // contacts and the support polygon
  std::vector<Eigen::Vector2d> corners;
  for (size_t i = 0; i < info.contacts.size(); ++i) {
    const config::ContactConfig& cc = config.contacts[i];
    const int foot = robot.foot_bodies()[i];
    const Eigen::Vector3d p = robot.ContactPosition(d, static_cast<int>(i));
    const Eigen::Matrix3d R = robot.ContactRotation(d, static_cast<int>(i));
    const math::SoleLimits& sole = info.contacts[i].sole;
    const SoleGeometry g = SoleAroundFrame(m, d, foot, p, R);
    const double tilt = std::acos(std::clamp(R(2, 2), -1.0, 1.0)) * 180.0 / M_PI;
    const bool given = cc.sole.has_value();
    line("contact " + cc.name)
        << (cc.site.empty() ? "body " + cc.body
                            : "site " + cc.site + " on " + Name(m, mjOBJ_BODY, foot))
        << "  frame at (" << Fmt(p.x()) << ", "
        << Fmt(p.y()) << ", " << Fmt(p.z()) << ") m  sole " << Fmt(2 * sole.half_length)
        << " x " << Fmt(2 * sole.half_width) << " m (" << (given ? "given" : "derived from "
        + std::to_string(g.points) + " support points") << ")  mu " << sole.mu
        << "  lowest point z " << Fmt(g.lowest_z) << " m  tilt " << Fmt(tilt, 2) << " deg";
    if (std::abs(g.lowest_z) > kMaxFootGap) {
      r.problems.push_back({CheckItem::kFootOffFloor, cc.name, "foot '" + cc.name + "' is " + Fmt(g.lowest_z) +
                           " m above the floor at the keyframe (stood on its lowest sole centre): the "
                           "keyframe is not a double-support stance"});
    }
    if (tilt > kMaxSoleTilt) {
      r.problems.push_back({CheckItem::kSoleTilted, cc.name, "the sole of '" + cc.name + "' is tilted " + Fmt(tilt, 2) +
                           " deg from the floor at the keyframe"});
    } else if (tilt > 1.0) {
      r.notes.push_back({CheckItem::kSoleTilted, cc.name, "the sole of '" + cc.name + "' is tilted " + Fmt(tilt, 2) +
                        " deg at the keyframe; it settles flat"});
    }
    for (int c = 0; c < 4; ++c) {
      const Eigen::Vector3d corner = p + R * Eigen::Vector3d((c & 1 ? 1 : -1) * sole.half_length,
                                                             (c & 2 ? 1 : -1) * sole.half_width, 0);
      corners.push_back(corner.head<2>());
    }
  }
  const std::vector<Eigen::Vector2d> hull = math::ConvexHull(corners);
  const Eigen::Vector2d com(d->subtree_com[3 * robot.base_body()], d->subtree_com[3 * robot.base_body() + 1]);
  std::ostringstream& polygon = line("support polygon (W, m)");
  for (size_t i = 0; i < hull.size(); ++i) {
    polygon << (i ? " (" : "(") << Fmt(hull[i].x()) << ", " << Fmt(hull[i].y()) << ")";
  }
  double margin = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& dir : {Eigen::Vector2d(1, 0), Eigen::Vector2d(-1, 0),
                                    Eigen::Vector2d(0, 1), Eigen::Vector2d(0, -1)}) {
    margin = std::min(margin, math::DistanceToEdge(hull, com, dir));
  }
  line("COM ground projection") << "(" << Fmt(com.x()) << ", " << Fmt(com.y())
      << ") m, nearest edge along +-x, +-y: " << Fmt(margin) << " m";
  if (hull.size() < 3 || margin <= 0) {
    r.problems.push_back({CheckItem::kComOutsidePolygon, "",
                          "the COM's ground projection is not inside the support polygon "
                          "(or the feet give no area)"});
  }

  // legs against each other: a step must not pass one leg through the other unseen
  const bool legs_collide = robot.LegsCanCollide();
  line("legs collide with each other")
      << (legs_collide ? "yes" : "no (no pair of geoms on two legs passes the collision filter)");
  if (!legs_collide) {
    r.notes.push_back({CheckItem::kLegsPassThrough, "",
                       "the legs' geoms cannot collide with each other (contype/conaffinity "
                       "bits or <exclude>): legs may pass through each other unseen; give the "
                       "legs collision geoms that collide between legs (not with the floor)"});
  }

  // how far a step can go (qp-step): both legs straight, at the standing height and crouched
  if (robot.leg().length > 0) {
    // qp-step's crouch as the config leaves it (a share: not derived from the model)
    const control::Preset& qp_step =
        control::FindPresetIn(robot.config().unresolved_presets, "qp-step");
    const double crouch =
        qp_step.stepping ? qp_step.stepping->crouch : control::SteppingParams{}.crouch;
    const double drop = crouch * robot.scale().com_height;
    line("step reach (both legs straight)")
        << Fmt(robot.step_reach()) << " m between the sole centres at the standing height, "
        << Fmt(control::StepReach(robot.leg(), drop)) << " m with the hips " << Fmt(drop)
        << " m lower (qp-step's crouch); leg " << Fmt(robot.leg().length) << " m, hip "
        << Fmt(robot.leg().hip_height) << " m above the sole";
  } else {
    line("step reach") << "none (a leg has no hip pitch joint: no hinge within 30 deg of y)";
  }

  // joints: actuated, passive, coupled
  std::vector<bool> actuated(m->nv, false);
  for (const int dof : info.actuated_dof) actuated[dof] = true;
  std::ostringstream& limits = line("actuated joints (" + std::to_string(info.nu) +
                                    "), torque limit = ctrlrange x gear");
  std::string unlimited;
  int unlimited_count = 0;
  for (int k = 0; k < info.nu; ++k) {
    const double lim = std::max(std::abs(info.ctrl_min(k)), std::abs(info.ctrl_max(k))) * std::abs(info.gear(k));
    limits << (k ? ", " : "") << info.actuator_names[k] << " " << Fmt(lim);
    if (!std::isfinite(lim)) {
      unlimited += (unlimited.empty() ? "" : ", ") + info.actuator_names[k];
      ++unlimited_count;
    }
  }
  for (const std::string& n : config.import_notes) {
    r.notes.push_back({CheckItem::kImported, "", "import from the URDF: " + n});
  }
  if (unlimited_count > 0) {
    r.notes.push_back({CheckItem::kUnlimitedTorque, unlimited,
                       std::to_string(unlimited_count) +
                           (unlimited_count == 1 ? " actuator has" : " actuators have") +
                           " no torque limit (no " +
                           "ctrlrange: " + unlimited + "): poise plans their torques unbounded, "
                           "which no motor delivers; give them the motors' ctrlrange"});
  }
  std::vector<std::string> passive, springs;
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] == mjJNT_FREE) continue;
    if (!actuated[m->jnt_dofadr[j]]) passive.push_back(Name(m, mjOBJ_JOINT, j));
    if (m->jnt_stiffness[j] > 0) springs.push_back(Name(m, mjOBJ_JOINT, j));
  }
  std::ostringstream& unactuated =
      line("joints without an actuator (" + std::to_string(passive.size()) + ")");
  for (size_t i = 0; i < passive.size(); ++i) unactuated << (i ? " " : "") << passive[i];
  if (passive.empty()) unactuated << "none";
  // legs with fewer than six actuated joints between the base and the foot (no ankle roll,
  // a passive joint): the foot cannot hold a 6-D pose on its own, and one part of its
  // wrench is set by the others' (the plan keeps to wrenches the joints can deliver)
  for (size_t i = 0; i < robot.foot_bodies().size(); ++i) {
    std::vector<std::string> names;  // base to foot
    int driven = 0;                  // actuated dofs (a ball joint has three)
    for (int b = robot.foot_bodies()[i]; b > 0 && b != robot.base_body(); b = m->body_parentid[b]) {
      for (int j = m->body_jntadr[b]; j >= 0 && j < m->body_jntadr[b] + m->body_jntnum[b]; ++j) {
        const int dofs = m->jnt_type[j] == mjJNT_BALL ? 3 : m->jnt_type[j] == mjJNT_FREE ? 0 : 1;
        int joint_driven = 0;
        for (int k = 0; k < dofs; ++k) joint_driven += actuated[m->jnt_dofadr[j] + k] ? 1 : 0;
        if (joint_driven > 0) names.insert(names.begin(), Name(m, mjOBJ_JOINT, j));
        driven += joint_driven;
      }
    }
    if (driven >= 6) continue;
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : " ") + n;
    const std::string foot = config.contacts[i].name;
    r.notes.push_back({CheckItem::kFewLegJoints, foot,
                       "foot " + foot + " is driven by " + std::to_string(driven) +
                           " actuated joints from the base (" + list +
                           "), not six: it cannot hold its pose alone, and the part of its "
                           "wrench those joints cannot set comes from the rest of the body "
                           "(the plan keeps to what they can deliver; sideways pushes and one-"
                           "foot balance lean on the hips)"});
  }
  // dry friction: a torque against every motion; qp feeds it forward while a joint moves
  std::string friction_list;
  int friction_joints = 0;
  double friction_max = 0;
  std::string friction_worst;
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] == mjJNT_FREE) continue;
    const double loss = m->dof_frictionloss[m->jnt_dofadr[j]];
    if (!(loss > 0)) continue;
    ++friction_joints;
    friction_list += (friction_list.empty() ? "" : ", ") + Name(m, mjOBJ_JOINT, j) + " " + Fmt(loss);
    if (loss > friction_max) {
      friction_max = loss;
      friction_worst = Name(m, mjOBJ_JOINT, j);
    }
  }
  if (friction_joints > 0) {
    line("joints with dry friction (" + std::to_string(friction_joints) + "), N m") << friction_list;
    r.notes.push_back({CheckItem::kDryFriction, friction_worst,
                       std::to_string(friction_joints) + " joints have dry friction (up to " +
                           Fmt(friction_max) + " N m, at " + friction_worst +
                           "): it resists every motion, the recovery from a push included; "
                           "the qp preset feeds it forward while a joint moves "
                           "(friction_compensation), and at rest it holds as the model's "
                           "friction does"});
  }
  // mesh feet (on the floor): MuJoCo's mesh-plane collision gives a contact at each of a few vertices
  // below the floor, so a flat mesh sole rests on about three points that change as the
  // load moves: the foot rocks slightly between them, and the ground delivers the plan
  // only roughly
  for (size_t i = 0; i < robot.foot_bodies().size(); ++i) {
    const std::string meshes = FootCollisionGeoms(m, robot.foot_bodies()[i], mjGEOM_MESH, true);
    if (meshes.empty()) continue;
    const std::string foot = config.contacts[i].name;
    r.notes.push_back({CheckItem::kMeshSole, foot,
                       "foot " + foot + ": its collision geometry on the floor includes the mesh " + meshes +
                           "; MuJoCo finds only a few contact points between a mesh and the "
                           "floor, so the foot rests on about three that change as the load "
                           "moves and rocks slightly under it (the bound and the plan use "
                           "the sole's whole geometry): a box collision geom under the mesh "
                           "gives the sole four fixed corners"});
  }
  if (!springs.empty()) {
    std::ostringstream& sprung = line("joints with springs (" + std::to_string(springs.size()) + ")");
    for (size_t i = 0; i < springs.size(); ++i) sprung << (i ? " " : "") << springs[i];
  }
  if (m->neq > 0) {
    // a constraint on a leg (between the base and a foot) changes the dynamics the
    // controller plans with; one elsewhere (a gripper's mimic joints) only holds a light part
    // a body hangs on a leg when one of its ancestors (or itself), below the base, is on
    // the path from the base to a foot
    const auto on_leg = [&](int body) {
      for (int a = body; a > 0 && a != robot.base_body(); a = m->body_parentid[a]) {
        for (const int foot : robot.foot_bodies()) {
          if (InSubtree(m, foot, a)) return true;
        }
      }
      return false;
    };
    int on_legs = 0;
    std::ostringstream& equalities = line("equality constraints (" + std::to_string(m->neq) + ")");
    for (int e = 0; e < m->neq; ++e) {
      const bool joints = m->eq_type[e] == mjEQ_JOINT;
      const mjtObj obj = joints ? mjOBJ_JOINT : m->eq_type[e] == mjEQ_TENDON ? mjOBJ_TENDON : mjOBJ_BODY;
      equalities << (e ? " " : "") << EqualityType(m->eq_type[e]) << "(" << Name(m, obj, m->eq_obj1id[e]) << ", "
          << (m->eq_obj2id[e] >= 0 ? Name(m, obj, m->eq_obj2id[e]) : std::string("world")) << ")";
      bool leg = m->eq_type[e] == mjEQ_TENDON;  // a tendon coupling: assume it may be
      for (const int id : {m->eq_obj1id[e], m->eq_obj2id[e]}) {
        if (id < 0) continue;
        if (joints) leg = leg || on_leg(m->jnt_bodyid[id]);
        if (m->eq_type[e] == mjEQ_CONNECT || m->eq_type[e] == mjEQ_WELD) leg = leg || on_leg(id);
      }
      on_legs += leg;
    }
    if (on_legs > 0) {
      r.problems.push_back({CheckItem::kLegConstraints, "", std::to_string(on_legs) +
                           " equality constraints couple leg joints or close kinematic chains "
                           "in the legs: poise's whole-body inverse dynamics treats the joints "
                           "as an open tree and knows no constraint forces but the feet's"});
    }
    if (on_legs < m->neq) {
      r.notes.push_back({CheckItem::kOtherConstraints, "", std::to_string(m->neq - on_legs) +
                        " equality constraints away from the legs: poise neglects their "
                        "forces (the parts they couple are held by the posture term)"});
    }
  }
  if (!passive.empty()) {
    r.notes.push_back({CheckItem::kPassiveJoints, "", std::to_string(passive.size()) +
                      " joints have no actuator; the inverse dynamics keeps them as "
                      "unactuated rows"});
  }

  // static feasibility: hold the keyframe at rest on both feet
  control::RobotState state;
  state.Resize(info);
  robot.ExtractState(d, &state);
  const control::StaticStance st = control::SolveStaticStance(info, state);
  std::ostringstream& stance = line("static stance at the keyframe");
  stance << "worst joint " << info.actuator_names[st.worst] << " at "
      << Fmt(100 * st.worst_share) << "% of its limit (|tau| " << Fmt(std::abs(st.tau(st.worst)))
      << "); unactuated residual " << Fmt(st.residual) << " N; foot normal forces";
  for (size_t i = 0; i < info.contacts.size(); ++i) stance << " " << Fmt(st.wrenches(6 * i + 2)) << " N";
  if (st.worst_share > kMaxStaticShare) {
    r.problems.push_back({CheckItem::kTorqueTooWeak, info.actuator_names[st.worst],
                          "torque limits too weak to stand: holding the keyframe needs " +
                         Fmt(100 * st.worst_share) + "% of the limit of " +
                         info.actuator_names[st.worst]});
  }
  // the unactuated rows: the base (balanced by the feet) and passive joints, which only
  // their own constraints or springs can hold
  if (st.residual > kMaxStaticResidual * s.mass * s.gravity) {
    r.problems.push_back({CheckItem::kStaticResidual, "",
                          "the feet and motors cannot hold the keyframe statically (residual " +
                          Fmt(st.residual) + " N on the unactuated rows)"});
  } else if (st.residual > 1e-9 * s.mass * s.gravity) {
    r.notes.push_back({CheckItem::kStaticResidual, "",
                       "the passive joints' static load is " + Fmt(st.residual) +
                       " (N or N m), which neither the feet nor the motors hold"});
  }

  // how far the actuators let the centre of pressure go: the largest static push at the
  // COM they hold, of what the soles alone would (control::MaxStaticPush), per direction
  if (r.problems.empty()) {
    std::ostringstream& reach = line("actuated reach");
    std::string short_of;
    const std::pair<const char*, Eigen::Vector3d> dirs[] = {
        {"+x", Eigen::Vector3d::UnitX()}, {"-x", -Eigen::Vector3d::UnitX()},
        {"+y", Eigen::Vector3d::UnitY()}, {"-y", -Eigen::Vector3d::UnitY()}};
    for (const auto& [name, u] : dirs) {
      const double share = control::ActuationShare(info, state, u);
      reach << (name[1] == 'x' && name[0] == '+' ? "" : ", ") << name << " " << Fmt(100 * share)
            << "%";
      if (share < kMinActuationShare) {
        short_of += std::string(short_of.empty() ? "" : ", ") + name + " " +
                    Fmt(100 * share) + "%";
      }
    }
    reach << " of the static push at the COM the soles allow (torque limits at the keyframe)";
    if (!short_of.empty()) {
      r.notes.push_back({CheckItem::kActuationReach, "",
                         "the torque limits hold a static push at the COM to less than the "
                         "soles allow (" + short_of + "): the centre of pressure stops short "
                         "of the sole's edge, and the push bounds count with that share"});
    }
  }

  // the default preset's gains: derived or set by the config
  const config::RobotPresets presets = config::ResolvePresets(robot.config(), s);
  const control::Preset& p = presets.Find(control::kDefaultPreset);
  // the gains the model's size sets by default (the table's scaled fields), as a config
  // would write them
  std::ostringstream& gains = line("qp gains");
  bool first = true;
  for (const control::PresetField& f : control::PresetFields()) {
    // qp does not step: its stepping fields are qp-step's line below
    if (f.scaling == control::GainScaling::kNone || f.component == "stepping") continue;
    gains << (first ? "" : "  ") << f.name << " " << control::FormatFieldValue(f, f.get(p));
    first = false;
  }
  std::ostringstream& derived = line("derived from the model");
  for (size_t i = 0; i < presets.derived_fields.size(); ++i) {
    derived << (i ? " " : "") << presets.derived_fields[i];
  }
  std::ostringstream& set = line("set by the config");
  for (size_t i = 0; i < presets.set_fields.size(); ++i) set << (i ? " " : "") << presets.set_fields[i];
  // qp-step's stepping fields, and which of them the model's size set
  const control::Preset& step = presets.Find("qp-step");
  std::ostringstream& stepping = line("qp-step stepping");
  first = true;
  for (const control::PresetField& f : control::PresetFields()) {
    if (f.component != "stepping") continue;
    stepping << (first ? "" : "  ") << f.name << " " << control::FormatFieldValue(f, f.get(step));
    first = false;
  }
  std::string step_derived;
  for (const std::string& f : presets.derived_by_preset.at("qp-step")) {
    if (control::FindPresetField(f)->component == "stepping") step_derived += " " + f;
  }
  stepping << "; derived from the model:" << (step_derived.empty() ? " (none)" : step_derived);
  line.Close();
  return r;
}

namespace {

struct FootCandidate {
  int body = -1;
  double z = std::numeric_limits<double>::infinity();
};

}  // namespace

LegFeet FindFeet(const mjModel* m, const mjData* d, int base, const std::string& model_path) {
  // per body: the lowest point of its own collision geoms' bounding spheres (enough to
  // rank the bodies; the sole itself is derived from the exact shapes on load)
  std::vector<double> lowest(m->nbody, std::numeric_limits<double>::infinity());
  for (int g = 0; g < m->ngeom; ++g) {
    const int b = m->geom_bodyid[g];
    if (b == 0 || !IsCollisionGeom(m, g)) continue;
    lowest[b] = std::min(lowest[b], d->geom_xpos[3 * g + 2] - m->geom_rbound[g]);
  }
  // leaves of the base's subtree, and on each chain the body with the lowest geom
  std::vector<bool> has_child(m->nbody, false);
  for (int b = 1; b < m->nbody; ++b) has_child[m->body_parentid[b]] = true;
  std::vector<FootCandidate> chains;
  for (int leaf = 1; leaf < m->nbody; ++leaf) {
    if (has_child[leaf] || !InSubtree(m, leaf, base) || leaf == base) continue;
    FootCandidate c;
    for (int b = leaf; b != base && b > 0; b = m->body_parentid[b]) {
      if (lowest[b] < c.z) c = {b, lowest[b]};
    }
    if (c.body >= 0) chains.push_back(c);
  }
  std::sort(chains.begin(), chains.end(),
            [](const FootCandidate& a, const FootCandidate& b) { return a.z < b.z; });
  if (chains.empty()) throw std::runtime_error(model_path + ": no collision geometry below the base");
  const FootCandidate first = chains.front();
  FootCandidate second;
  for (const FootCandidate& c : chains) {
    if (InSubtree(m, c.body, first.body) || InSubtree(m, first.body, c.body)) continue;
    second = c;
    break;
  }
  if (second.body < 0) throw std::runtime_error(model_path + ": found no second foot");
  // the left foot is on the left of the robot's heading
  const Eigen::Vector3d left_W = Eigen::Vector3d::UnitZ().cross(BaseHeading(d, base));
  const Eigen::Vector3d x_WB(d->xpos + 3 * base);
  const auto side = [&](int b) { return left_W.dot(Eigen::Vector3d(d->xpos + 3 * b) - x_WB); };
  const int left = side(first.body) > side(second.body) ? first.body : second.body;
  const int right = left == first.body ? second.body : first.body;
  return {left, right};
}

std::string InitialConfig(const std::string& model_path, const std::string& model_ref) {
  const ModelPtr model = LoadModel(model_path);
  const mjModel* m = model.get();
  // a config cannot mend these: no config is written for such a model
  CheckModelForControl(m, model_path);
  if (m->njnt < 1 || m->jnt_type[0] != mjJNT_FREE) {
    throw std::runtime_error(model_path + ": the first joint is not a free joint: no floating base");
  }
  const int base = m->jnt_bodyid[0];
  DataPtr data = MakeData(m);
  mjData* d = data.get();
  if (m->nkey > 0) {
    mj_resetDataKeyframe(m, d, 0);
  } else {
    mj_resetData(m, d);
  }
  mj_forward(m, d);
  const LegFeet feet = FindFeet(m, d, base, model_path);
  const int left = feet.left, right = feet.right;
  std::vector<bool> foot_body(m->nbody, false);
  for (int b = 1; b < m->nbody; ++b) foot_body[b] = InSubtree(m, b, left) || InSubtree(m, b, right);
  if (!HasFloorFor(m, foot_body)) throw std::runtime_error(NoFloorMessage(model_path));

  // torque motors, servos, and motors Robot refuses for their transmission (each with why)
  std::vector<std::string> motors, servos, unusable;
  std::vector<int> motor_dofs;
  for (int a = 0; a < m->nu; ++a) {
    const std::string name = Name(m, mjOBJ_ACTUATOR, a);
    if (IsServo(m, a)) {
      servos.push_back(name);
      continue;
    }
    const int j = m->actuator_trntype[a] == mjTRN_JOINT ? m->actuator_trnid[2 * a] : -1;
    std::string why;
    if (j < 0) {
      why = "drives no joint";
    } else if (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE) {
      why = "drives a free or ball joint";
    } else if (m->actuator_gear[6 * a] == 0) {
      why = "zero gear";
    } else if (m->actuator_gainprm[a * mjNGAIN] != 1.0) {
      why = "gain " + Fmt(m->actuator_gainprm[a * mjNGAIN]) + ", not 1";
    } else if (std::find(motor_dofs.begin(), motor_dofs.end(), m->jnt_dofadr[j]) != motor_dofs.end()) {
      why = "a second motor on joint " + Name(m, mjOBJ_JOINT, j);
    }
    if (why.empty()) {
      motors.push_back(name);
      motor_dofs.push_back(m->jnt_dofadr[j]);
    } else {
      unusable.push_back(name + " (" + why + ")");
    }
  }
  if (motors.empty() && servos.empty()) {
    std::string list;
    for (const std::string& u : unusable) list += (list.empty() ? "" : ", ") + u;
    throw std::runtime_error(model_path + ": no actuator is a torque motor on a hinge or slide "
                             "joint, which is what poise drives: " + list);
  }

  std::ostringstream y;
  const std::string name = std::filesystem::path(model_path).parent_path().filename().string();
  y << "# poise robot config written by `poise robot init`; check it with `poise robot check`.\n";
  y << "# Keys left out are derived from the model (docs/robots.md).\n";
  y << "name: " << (name.empty() ? "robot" : name) << "\n";
  y << "model: " << model_ref << "\n";
  if (m->nkey > 0) {
    const char* key = mj_id2name(m, mjOBJ_KEY, 0);
    if (key && *key) {
      y << "keyframe: " << key << "\n";
    } else {
      y << "# keyframe: the model's first key (unnamed)\n";
    }
  } else {
    y << "# keyframe: the model has none; qpos0 set on the floor\n";
  }
  y << "base: " << Name(m, mjOBJ_BODY, base) << "\n";
  if (!servos.empty()) {
    y << "# " << servos.size() << " actuators are servos, not torque motors (poise robot check "
      << "refuses them):";
    for (const std::string& s : servos) y << " " << s;
    y << "\n";
  }
  if (!unusable.empty()) {
    y << "# " << unusable.size() << (unusable.size() == 1 ? " actuator" : " actuators")
      << " left out: poise drives torque motors on hinge or slide joints:";
    for (size_t i = 0; i < unusable.size(); ++i) y << (i ? ", " : " ") << unusable[i];
    y << "\n";
  }
  if ((!servos.empty() || !unusable.empty()) && !motors.empty()) {
    y << "actuators: [";
    for (size_t i = 0; i < motors.size(); ++i) y << (i ? ", " : "") << motors[i];
    y << "]\n";
  } else {
    y << "# actuators: all " << m->nu << " of the model\n";
  }
  y << "contacts:   # frames and soles derived from each foot body's collision geoms\n";
  y << "  - {name: left, body: " << Name(m, mjOBJ_BODY, left) << "}\n";
  y << "  - {name: right, body: " << Name(m, mjOBJ_BODY, right) << "}\n";
  return y.str();
}

}  // namespace poise::mujoco
