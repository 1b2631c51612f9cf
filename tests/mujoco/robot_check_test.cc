// `poise robot check` and `poise robot init` as library calls: Dodo passes; each problem the
// check knows is reported for a model that has it; init writes a config that loads.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "poise/mujoco/robot.h"
#include "poise/mujoco/robot_check.h"
#include "poise/config/robot_config.h"
#include "support/edited_dodo.h"
#include "support/paths.h"

namespace poise::mujoco {
namespace {

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "test setup: '" << from << "' not found";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// Dodo's config on an edited copy of dodo.xml (every occurrence of `from` replaced).
config::RobotConfig DodoWithModel(const std::string& name, const std::string& from, const std::string& to) {
  return config::LoadRobotConfig(testing::EditedDodoConfig(name, {{from, to}}));
}

// A problem of that kind whose message says needle.
bool HasProblem(const RobotReport& r, CheckItem item, const std::string& needle) {
  for (const Finding& p : r.problems) {
    if (p.item == item && p.message.find(needle) != std::string::npos) return true;
  }
  return false;
}

std::string Problems(const RobotReport& r) {
  std::string s;
  for (const Finding& p : r.problems) s += std::string(ToString(p.item)) + ": " + p.message + "\n";
  return s;
}

// The derived lines as `robot check` prints them.
std::string Text(const RobotReport& r) {
  std::string s;
  for (const ReportLine& l : r.derived) s += l.label + ": " + l.value + "\n";
  return s;
}

TEST(RobotCheck, DodoHasNoProblem) {
  const RobotReport r = CheckRobot(config::LoadRobotConfig(testing::DodoConfig()));
  EXPECT_TRUE(r.problems.empty()) << Problems(r);
  for (const char* item : {"mass: 4.02 kg", "sole 0.15 x 0.075 m (given)", "support polygon",
                           "static stance", "l_ankle_pitch 9", "derived from the model",
                           // Dodo's stepping constants, derived (Dodo is the scaling's reference)
                           "qp-step stepping: swing_time 0.25  step_height 0.03  unload_time 0.02  "
                           "load_time 0.05  max_steps 2  crouch 0.08; derived from the model: "
                           "swing_time step_height unload_time load_time"}) {
    EXPECT_NE(Text(r).find(item), std::string::npos) << item << "\n" << Text(r);
  }
}

TEST(RobotCheck, WeakMotorsCannotHoldTheKeyframe) {
  // Dodo's knees hold about 0.9 N m at the keyframe (3.4% of 27 N m): 0.5 N m is too little
  const RobotReport r = CheckRobot(DodoWithModel("weak", "ctrlrange=\"-27 27\"", "ctrlrange=\"-0.5 0.5\""));
  EXPECT_TRUE(HasProblem(r, CheckItem::kTorqueTooWeak, "too weak to stand")) << Problems(r);
}

TEST(RobotCheck, AKeyframeInTheAirIsStoodOnTheFloor) {
  // 0.1 m up: lowered onto the floor, and then standing
  const RobotReport r = CheckRobot(DodoWithModel("air", "qpos=\"0 0 0.5221346", "qpos=\"0 0 0.6221346"));
  EXPECT_TRUE(r.problems.empty()) << Problems(r);
  EXPECT_NE(Text(r).find("lowered 0.1 m"), std::string::npos) << Text(r);
}

TEST(RobotCheck, AKeyframeWithALiftedFootIsNotStanding) {
  // the left knee bent further (0.3 -> 0.5 rad at hip and ankle, 1.0 at the knee) lifts the
  // left sole by 0.4 (cos 0.3 - cos 0.5) = 0.0311 m
  const RobotReport r = CheckRobot(DodoWithModel(
      "lifted", "0 0 -0.3 0.6 -0.3 0\n               0 0 -0.3 0.6 -0.3 0",
      "0 0 -0.5 1.0 -0.5 0\n               0 0 -0.3 0.6 -0.3 0"));
  EXPECT_TRUE(HasProblem(r, CheckItem::kFootOffFloor, "foot 'left' is 0.0311 m above the floor")) << Problems(r);
}

TEST(RobotCheck, PositionServosAreNamed) {
  const RobotReport r = CheckRobot(DodoWithModel("servos", "<motor ", "<position kp=\"50\" "));
  EXPECT_TRUE(HasProblem(r, CheckItem::kServoActuators, "servos, not torque motors")) << Problems(r);
  EXPECT_TRUE(HasProblem(r, CheckItem::kServoActuators, "l_hip_yaw")) << Problems(r);
}

// Dry friction is not modelled: robot check says which joints have it, as a note.
TEST(RobotCheck, DryFrictionIsNamed) {
  const RobotReport r = CheckRobot(
      DodoWithModel("friction", "<joint name=\"l_knee\"", "<joint name=\"l_knee\" frictionloss=\"1.5\""));
  EXPECT_TRUE(r.problems.empty()) << Problems(r);
  bool named = false;
  for (const Finding& n : r.notes) {
    named = named || (n.item == CheckItem::kDryFriction && n.subject == "l_knee" &&
                      n.message.find("1.5 N m") != std::string::npos);
  }
  EXPECT_TRUE(named) << Text(r);
  EXPECT_NE(Text(r).find("joints with dry friction (1), N m: l_knee 1.5"), std::string::npos)
      << Text(r);
}

TEST(RobotCheck, CoupledLegJointsAreRefused) {
  const RobotReport r = CheckRobot(DodoWithModel(
      "coupled", "  <keyframe>",
      "  <equality><joint joint1=\"l_knee\" joint2=\"r_knee\"/></equality>\n  <keyframe>"));
  EXPECT_TRUE(HasProblem(r, CheckItem::kLegConstraints, "couple leg joints")) << Problems(r);
}

TEST(RobotCheck, AFootWithoutCollisionGeometryIsRefusedByName) {
  // the sole geom's class and the left leg's give the foot's geoms collisions; without them
  // the foot has none
  std::string xml = testing::ReadTextFile(testing::SourcePath("models/dodo/dodo.xml"));
  xml = Replace(Replace(xml, "childclass=\"left_leg\" ", ""), "name=\"l_sole_geom\" class=\"left_sole\"",
                "name=\"l_sole_geom\" contype=\"0\" conaffinity=\"0\"");
  const std::string model = testing::WriteTempFile("no_collision.xml", xml);
  const std::string yaml = Replace(testing::ReadTextFile(testing::DodoConfig()), "model: dodo.xml", "model: " + model);
  try {
    CheckRobot(config::LoadRobotConfig(testing::WriteTempFile("no_collision.yaml", yaml)));
    ADD_FAILURE() << "a foot without collision geometry was accepted";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("no collision geometry"), std::string::npos) << e.what();
  }
}

// init, then load, then check: the config it writes for a model is one poise accepts.
void ExpectInitLoadsAndChecks(const std::string& model, const std::string& name) {
  const std::string yaml = InitialConfig(model, std::filesystem::absolute(model).string());
  const std::string path = testing::WriteTempFile(name + "_init.yaml", yaml);
  const RobotReport r = CheckRobot(config::LoadRobotConfig(path));
  EXPECT_TRUE(r.problems.empty()) << yaml << Problems(r);
}

// A sole made of two cylinders along the foot, one of them turned 1.6 rad instead of pi/2
// (its ends 2.2 mm above and below the other's bottom line), as exports from URDF give: the
// sole is derived from both (the height tolerance is 2% of the foot's 0.15 m, 3 mm), not
// from the low end alone (a line: refused).
TEST(RobotCheck, ASoleOfTwoCylindersOneMisalignedIsDerivedWhole) {
  std::string xml = testing::ReadTextFile(testing::SourcePath("models/dodo/dodo.xml"));
  xml = Replace(xml,
                "<geom name=\"l_sole_geom\" class=\"left_sole\" type=\"box\" size=\"0.075 0.0375 0.004\"\n"
                "                        pos=\"0.01 0 -0.031\" mass=\"0.10\" material=\"foot\"/>",
                "<geom name=\"l_sole_a\" class=\"left_sole\" type=\"cylinder\" size=\"0.008 0.075\" "
                "pos=\"0.01 0.028 -0.027\" euler=\"0 1.5708 0\" mass=\"0.05\"/>"
                "<geom name=\"l_sole_b\" class=\"left_sole\" type=\"cylinder\" size=\"0.008 0.075\" "
                "pos=\"0.01 -0.028 -0.027\" euler=\"0 1.6 0\" mass=\"0.05\"/>");
  const std::string model = testing::WriteTempFile("cylinder_sole.xml", xml);
  std::string yaml = testing::ReadTextFile(testing::DodoConfig());
  yaml = Replace(yaml, "model: dodo.xml", "model: " + model);
  yaml = Replace(yaml, "site: l_sole, sole: [0.150, 0.075]", "body: l_foot");
  const RobotReport r =
      CheckRobot(config::LoadRobotConfig(testing::WriteTempFile("cylinder_sole.yaml", yaml)));
  EXPECT_FALSE(r.HasProblem(CheckItem::kFootNotAnArea)) << Problems(r);
  const std::string text = Text(r);
  const size_t at = text.find("contact left: body l_foot");
  ASSERT_NE(at, std::string::npos) << text;
  const size_t sole = text.find(" sole ", at);
  ASSERT_NE(sole, std::string::npos) << text;
  double length = 0, width = 0;
  ASSERT_EQ(std::sscanf(text.c_str() + sole, " sole %lf x %lf", &length, &width), 2) << text;
  // the straight cylinder's length (0.15 m), both cylinders' spread across (0.056 m between
  // their axes, plus the rim points near each bottom line)
  EXPECT_NEAR(length, 0.15, 0.005) << text;
  EXPECT_GT(width, 0.05) << text;
  EXPECT_LT(width, 0.075) << text;
}

TEST(RobotInit, DodoConfigLoadsAndChecks) {
  const std::string yaml = InitialConfig(testing::SourcePath("models/dodo/dodo.xml"), "dodo.xml");
  // the feet it finds are the feet, on the right sides
  EXPECT_NE(yaml.find("{name: left, body: l_foot}"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("{name: right, body: r_foot}"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("base: torso"), std::string::npos) << yaml;
  ExpectInitLoadsAndChecks(testing::SourcePath("models/dodo/dodo.xml"), "dodo");
}

TEST(RobotInit, SharedRobotConfigLoadsAndChecks) {
  const std::string model = testing::SharedDir() + "/robots/booster_t1/scene_torque.xml";
  if (!std::filesystem::exists(model)) GTEST_SKIP() << "shared robots absent: " << model;
  ExpectInitLoadsAndChecks(model, "booster_t1");
}

// The shared robots poise refuses, each with its reason.
TEST(RobotCheck, SharedRobotsWithCoupledJointsOrLineFeetAreRefused) {
  const std::string shared = testing::SharedDir() + "/robots";
  if (!std::filesystem::exists(shared)) GTEST_SKIP() << "shared robots absent: " << shared;
  const RobotReport toddlerbot =
      CheckRobot(config::LoadRobotConfig(testing::SourcePath("models/toddlerbot/toddlerbot.yaml")));
  EXPECT_TRUE(HasProblem(toddlerbot, CheckItem::kLegConstraints, "close kinematic chains"))
      << Problems(toddlerbot);
  const RobotReport cassie =
      CheckRobot(config::LoadRobotConfig(testing::SourcePath("models/agility_cassie/agility_cassie.yaml")));
  EXPECT_TRUE(HasProblem(cassie, CheckItem::kFootNotAnArea, "not an area")) << Problems(cassie);
  EXPECT_TRUE(HasProblem(cassie, CheckItem::kLegConstraints, "equality constraints")) << Problems(cassie);
}

// What the simulation would leave out that poise balances with: refused by check and init,
// naming the flag; flags that change nothing poise relies on are accepted.
TEST(RobotCheck, DisabledContactConstraintGravityOrActuationIsRefused) {
  for (const std::string flag : {"contact", "constraint", "gravity", "actuation", "clampctrl"}) {
    SCOPED_TRACE(flag);
    const config::RobotConfig c = DodoWithModel(
        "disabled_" + flag, "<size njmax", "<option><flag " + flag + "=\"disable\"/></option>\n  <size njmax");
    const std::string needle = "<flag " + flag + "=\"disable\"/>";
    try {
      CheckRobot(c);
      ADD_FAILURE() << "accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
    try {
      InitialConfig(c.model_path, c.model_path);
      ADD_FAILURE() << "init accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW(CheckRobot(DodoWithModel("frictionloss_disabled", "<size njmax",
                                           "<option><flag frictionloss=\"disable\"/></option>\n  <size njmax")));
}

// poise stands the keyframe on z = 0: a floor plane elsewhere, tilted or facing down is
// refused by name; a floor that is no plane is no floor.
TEST(RobotCheck, AFloorThatIsNotALevelPlaneAtZeroFacingUpIsRefused) {
  const std::string floor = "<geom name=\"floor\" type=\"plane\" size=\"0 0 0.05\" pos=\"0 0 0\"";
  const struct {
    const char* name;
    const char* placement;
    const char* needle;
  } cases[] = {
      {"floor_lowered", "pos=\"0 0 -1\"", "floor plane 'floor' lies at z = -1 m"},
      {"floor_raised", "pos=\"0 0 0.3\"", "floor plane 'floor' lies at z = 0.3 m"},
      {"floor_upside", "pos=\"0 0 0\" euler=\"3.14159 0 0\"", "floor plane 'floor' faces down"},
      {"floor_tilted", "pos=\"0 0 0\" euler=\"0 0.3 0\"", "floor plane 'floor' is tilted 17.18"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const config::RobotConfig config = DodoWithModel(
        c.name, floor, "<geom name=\"floor\" type=\"plane\" size=\"0 0 0.05\" " + std::string(c.placement));
    try {
      CheckRobot(config);
      ADD_FAILURE() << "accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(c.needle), std::string::npos) << e.what();
    }
    EXPECT_THROW(InitialConfig(config.model_path, config.model_path), std::runtime_error);
  }
  try {
    CheckRobot(DodoWithModel("floor_box", floor,
                             "<geom name=\"floor\" type=\"box\" size=\"3 3 0.01\" pos=\"0 0 -0.01\""));
    ADD_FAILURE() << "a box floor was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no floor: no plane"), std::string::npos) << e.what();
  }
}

// A contact frame is fixed to its body: a body (or a site's body) with joints between it
// and the collision geoms below it (the hip link named as the foot) is refused by name.
TEST(RobotCheck, AContactAboveJointsIsRefusedNamingThem) {
  std::string xml = testing::ReadTextFile(testing::SourcePath("models/dodo/dodo.xml"));
  xml = Replace(xml, "<geom name=\"l_hip_yaw_bracket\"", "<site name=\"hip\"/><geom name=\"l_hip_yaw_bracket\"");
  const std::string model = testing::WriteTempFile("site_on_hip.xml", xml);
  std::string yaml = Replace(testing::ReadTextFile(testing::DodoConfig()), "model: dodo.xml", "model: " + model);
  for (const std::string& contact : {std::string("body: l_hip_yaw_link"), std::string("site: hip")}) {
    SCOPED_TRACE(contact);
    const std::string path = testing::WriteTempFile(
        "contact_above_joints.yaml", Replace(yaml, "site: l_sole, sole: [0.150, 0.075]", contact));
    try {
      CheckRobot(config::LoadRobotConfig(path));
      ADD_FAILURE() << "accepted";
    } catch (const config::ConfigError& e) {
      const std::string msg = e.what();
      for (const char* needle : {"contacts[0]", "l_hip_yaw_link", "below joints 'l_hip_roll', 'l_hip_pitch'",
                                 "'l_ankle_roll'"}) {
        EXPECT_NE(msg.find(needle), std::string::npos) << needle << ": " << msg;
      }
    }
  }
}

// Motors robot init cannot give poise (on the free joint, on a tendon) are left out and
// listed with the reason, so that the config it writes loads.
TEST(RobotInit, MotorsPoiseCannotDriveAreLeftOutAndListed) {
  std::string xml = testing::ReadTextFile(testing::SourcePath("models/dodo/dodo.xml"));
  xml = Replace(xml, "ctrl=\"0 0 0 0 0 0 0 0 0 0 0 0\"", "");
  xml = Replace(xml, "<actuator>",
                "<tendon><fixed name=\"tk\"><joint joint=\"l_knee\" coef=\"1\"/></fixed></tendon>\n"
                "  <actuator>\n"
                "    <motor name=\"rootm\" joint=\"root\" gear=\"1 0 0 0 0 0\" ctrlrange=\"-1 1\"/>\n"
                "    <motor name=\"tkm\" tendon=\"tk\" ctrlrange=\"-1 1\"/>");
  const std::string model = testing::WriteTempFile("unusable_motors.xml", xml);
  const std::string yaml = InitialConfig(model, model);
  for (const char* needle : {"2 actuators left out", "rootm (drives a free or ball joint)",
                             "tkm (drives no joint)", "actuators: [l_hip_yaw, "}) {
    EXPECT_NE(yaml.find(needle), std::string::npos) << needle << "\n" << yaml;
  }
  ExpectInitLoadsAndChecks(model, "unusable_motors");
}

TEST(RobotInit, AModelWithoutAMotorPoiseCanDriveIsRefused) {
  const std::string xml = testing::WriteTempFile("free_motor_only.xml", R"(
<mujoco>
  <worldbody>
    <geom name="floor" type="plane" size="1 1 0.1"/>
    <body name="base" pos="0 0 0.5">
      <freejoint name="root"/>
      <geom type="box" size="0.1 0.1 0.1" mass="1"/>
      <body name="l" pos="0 0.1 -0.2"><joint axis="0 1 0"/><geom type="box" size="0.05 0.05 0.01" mass="0.1"/></body>
      <body name="r" pos="0 -0.1 -0.2"><joint axis="0 1 0"/><geom type="box" size="0.05 0.05 0.01" mass="0.1"/></body>
    </body>
  </worldbody>
  <actuator><motor name="rootm" joint="root" gear="1 0 0 0 0 0"/></actuator>
</mujoco>)");
  try {
    InitialConfig(xml, xml);
    ADD_FAILURE() << "accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no actuator is a torque motor on a hinge or slide joint"),
              std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("rootm (drives a free or ball joint)"), std::string::npos) << e.what();
  }
}

TEST(RobotInit, AModelWithoutAFreeJointIsRefused) {
  const std::string xml = testing::WriteTempFile(
      "fixed.xml", "<mujoco><worldbody><body><joint/><geom size=\"0.1\"/></body></worldbody></mujoco>");
  EXPECT_THROW(InitialConfig(xml, xml), std::runtime_error);
}

// The legs of Dodo collide with each other (and robot check says so); with the leg classes'
// collision bits cleared they cannot, and the check notes it.
TEST(RobotCheck, LegsThatCannotCollideAreNoted) {
  EXPECT_NE(Text(CheckRobot(config::LoadRobotConfig(testing::DodoConfig())))
                .find("legs collide with each other: yes"),
            std::string::npos);
  // the left leg's class and its sole's class taken off: it has no leg bits at all
  std::string xml = testing::ReadTextFile(testing::SourcePath("models/dodo/dodo.xml"));
  xml = Replace(Replace(xml, "childclass=\"left_leg\" ", ""), "class=\"left_sole\" type", "class=\"collider\" type");
  const std::string model = testing::WriteTempFile("apart.xml", xml);
  const std::string yaml = Replace(testing::ReadTextFile(testing::DodoConfig()), "model: dodo.xml", "model: " + model);
  const Robot robot(config::LoadRobotConfig(testing::WriteTempFile("apart.yaml", yaml)));
  EXPECT_FALSE(robot.LegsCanCollide());
  EXPECT_TRUE(Robot(config::LoadRobotConfig(testing::DodoConfig())).LegsCanCollide());
}

// A foot pressed into the other leg: the contacts between the legs are counted, and the
// foot's measured ground reaction holds only its contacts with the floor.
TEST(Robot, LegContactsAreCountedAndAreNoGroundReaction) {
  const Robot robot(config::LoadRobotConfig(testing::DodoConfig()));
  const mjModel* m = robot.model();
  mjData* d = mj_makeData(m);
  robot.ResetToKeyframe(d);
  EXPECT_EQ(robot.LegContacts(d), 0);
  // the left hip rolled inward to its limit (-0.3 rad) swings the left foot about 0.13 m
  // towards -y, through the right leg, 3.5 cm away
  const int roll = mj_name2id(m, mjOBJ_JOINT, "l_hip_roll");
  d->qpos[m->jnt_qposadr[roll]] = -0.3;
  d->qpos[2] -= 0.001;  // 1 mm into the floor: the right sole's four corners touch it
  mj_forward(m, d);
  EXPECT_GT(robot.LegContacts(d), 0);
  const int floor = mj_name2id(m, mjOBJ_GEOM, "floor");
  Eigen::VectorXi with_floor = Eigen::VectorXi::Zero(2);
  for (int j = 0; j < d->ncon; ++j) {
    const int g = d->contact[j].geom1 == floor ? d->contact[j].geom2 : d->contact[j].geom1;
    if (d->contact[j].geom1 != floor && d->contact[j].geom2 != floor) continue;
    const int foot = robot.FootOfBody(m->geom_bodyid[g]);
    if (foot >= 0) ++with_floor(foot);
  }
  Eigen::VectorXd wrenches = Eigen::VectorXd::Zero(12);
  Eigen::VectorXi points;
  points.setZero(2);
  robot.MeasureContactWrenches(d, &wrenches, &points);
  EXPECT_EQ(with_floor(1), 4);
  EXPECT_EQ(points, with_floor);
  mj_deleteData(d);
}

}  // namespace
}  // namespace poise::mujoco
