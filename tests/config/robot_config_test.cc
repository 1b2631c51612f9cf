// Robot configs: Dodo's loads and resolves; every kind of bad input is refused with a
// message that names the input.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

#include "poise/control/preset_fields.h"
#include "poise/mujoco/robot.h"
#include "poise/sim/robot_presets.h"
#include "poise/config/robot_config.h"
#include "support/paths.h"

namespace poise::config {
namespace {

using mujoco::DataPtr;
using mujoco::Robot;

// A preset as the config gives it: the built-in one with the config's overrides, before
// the gains derived from the model.
control::Preset ConfigPreset(const RobotConfig& c, const std::string& name) {
  for (const control::Preset& p : c.unresolved_presets) {
    if (p.name == name) return p;
  }
  throw std::invalid_argument("no preset " + name);
}

// Dodo's config with one text replaced, written to a temp file with an absolute model path.
std::string DodoVariant(const std::string& name, const std::string& from, const std::string& to) {
  std::string text = testing::ReadTextFile(testing::DodoConfig());
  const std::string model_line = "model: dodo.xml";
  text.replace(text.find(model_line), model_line.size(),
               "model: " + testing::SourcePath("models/dodo/dodo.xml"));
  if (!from.empty()) {
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "test setup: '" << from << "' not in dodo.yaml";
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  return testing::WriteTempFile(name + ".yaml", text);
}

// Expects building a Robot from the config to throw, with every needle in the message.
void ExpectRefused(const std::string& path, const std::vector<std::string>& needles) {
  try {
    Robot robot(LoadRobotConfig(path));
    ADD_FAILURE() << "config " << path << " was accepted";
  } catch (const std::exception& e) {
    const std::string msg = e.what();
    for (const std::string& n : needles) {
      EXPECT_NE(msg.find(n), std::string::npos) << "message '" << msg << "' lacks '" << n << "'";
    }
  }
}

TEST(RobotConfig, DodoLoadsAndResolves) {
  const Robot robot(LoadRobotConfig(testing::DodoConfig()));
  const control::RobotInfo& info = robot.info();
  EXPECT_EQ(info.nu, 12);
  EXPECT_EQ(info.nv, 18);
  ASSERT_EQ(info.contacts.size(), 2u);
  EXPECT_EQ(info.contacts[0].name, "left");
  // the mass is the model's, not a number in the config
  EXPECT_DOUBLE_EQ(info.mass, mj_getTotalmass(robot.model()));
  // half sizes from the config's sole [0.150, 0.075]
  EXPECT_DOUBLE_EQ(info.contacts[0].sole.half_length, 0.075);
  EXPECT_DOUBLE_EQ(info.contacts[0].sole.half_width, 0.0375);
  // friction from the sole geoms of the model
  EXPECT_DOUBLE_EQ(info.contacts[0].sole.mu, 0.9);
  // ankle limits are 9 N m, hip and knee 27 N m (models/dodo/README.md)
  EXPECT_DOUBLE_EQ(info.ctrl_max(0), 27.0);
  EXPECT_DOUBLE_EQ(info.ctrl_max(4), 9.0);
}

// qp-hip is built on qp: a robot's qp overrides reach it, and its own come after them
// whatever their order in the file.
TEST(RobotConfig, OverridesOfTheBasePresetReachThePresetsBuiltOnIt) {
  const RobotConfig dodo = LoadRobotConfig(testing::DodoConfig());
  const control::Preset qp = ConfigPreset(dodo, "qp");
  const control::Preset hip = ConfigPreset(dodo, "qp-hip");
  EXPECT_EQ(hip.wrench.K_r, qp.wrench.K_r);      // Dodo's qp override (20), not the built-in 60
  EXPECT_EQ(hip.capture_point->gain, qp.capture_point->gain);
  ASSERT_TRUE(hip.capture_point->hip.has_value());
  EXPECT_GT(hip.capture_point->hip->reach, 0.0);
  EXPECT_FALSE(qp.capture_point->hip.has_value());
  // its own override first in the file, qp's after: its own still wins
  const std::string path = DodoVariant("hip_first", "presets:\n", "presets:\n  qp-hip: {K_r: 7}\n");
  const RobotConfig c = LoadRobotConfig(path);
  EXPECT_EQ(ConfigPreset(c, "qp-hip").wrench.K_r, Eigen::Vector3d::Constant(7.0));
  EXPECT_EQ(ConfigPreset(c, "qp-hip").capture_point->gain, qp.capture_point->gain);
  EXPECT_EQ(ConfigPreset(c, "qp").wrench.K_r, qp.wrench.K_r);
}

TEST(RobotConfig, MissingFiles) {
  ExpectRefused("/nonexistent/robot.yaml", {"/nonexistent/robot.yaml", "does not exist"});
  ExpectRefused(DodoVariant("missing_model", "models/dodo/dodo.xml", "models/dodo/nope.xml"),
                {"nope.xml", "does not exist"});
}

TEST(RobotConfig, MalformedYamlAndModel) {
  ExpectRefused(testing::WriteTempFile("malformed.yaml", "model: [unclosed\n"),
                {"malformed.yaml", "malformed YAML"});
  const std::string bad_xml = testing::WriteTempFile("bad.xml", "<mujoco><worldbody><body>");
  ExpectRefused(DodoVariant("bad_model", testing::SourcePath("models/dodo/dodo.xml"), bad_xml),
                {"bad.xml", "could not be loaded"});
}

// One edit of Dodo's config each: the error names the key (and the bad value or name).
struct BadEdit {
  const char* name;
  const char* from;
  const char* to;
  std::vector<std::string> needles;
};

TEST(RobotConfig, EveryBadEditIsRefusedNamingTheKey) {
  const std::vector<BadEdit> edits = {
      // unknown or misplaced keys, repeated keys
      {"unknown_key", "keyframe: stand", "keyframe: stand\nspeed: 3", {"speed", "unknown key"}},
      {"duplicate_key", "keyframe: stand", "keyframe: stand\nkeyframe: stand", {"keyframe", "duplicate key"}},
      {"duplicate_preset_key", "    sole_margin: 0.9", "    sole_margin: 0.9\n    sole_margin: 0.8",
       {"presets.qp.sole_margin", "duplicate key"}},
      {"unknown_contact_key", "site: l_sole,", "site: l_sole, toe: 1,", {"contacts[0].toe", "unknown key"}},
      {"unknown_preset_key", "    dcm_gain: 40", "    dcm_gain: 40\n    gain: 1", {"presets.qp.gain", "unknown key"}},
      {"unknown_settle_key", "kd: 1}", "kd: 1, ki: 2}", {"settle.ki", "unknown key"}},
      // names the model does not have
      {"unknown_site", "site: l_sole", "site: l_heel", {"contacts[0].site", "l_heel"}},
      {"unknown_body", "base: torso", "base: pelvis", {"base", "pelvis"}},
      {"unknown_keyframe", "keyframe: stand", "keyframe: crouch", {"keyframe", "crouch"}},
      {"unknown_actuator", "[l_hip_yaw,", "[l_hip_yawn,", {"actuators[0]", "l_hip_yawn"}},
      {"unknown_preset", "  qp:\n", "  qp-fast:\n", {"presets.qp-fast", "no built-in preset"}},
      {"valid_control_case", "  qp:\n", "  qp:\n    alpha: 0.01\n", {}},  // accepted
      {"base_without_free_joint", "base: torso", "base: l_foot", {"base", "free joint"}},
      {"duplicate_actuator", "[l_hip_yaw, l_hip_roll,", "[l_hip_yaw, l_hip_yaw,", {"actuators", "l_hip_yaw"}},
      {"duplicate_contact", "{name: right,", "{name: left,", {"contacts[1].name", "duplicate contact"}},
      {"site_on_base", "site: r_sole", "site: imu", {"contacts[1].site", "imu"}},
      {"missing_contacts", "contacts:", "contacts_off:", {"contacts_off", "unknown key"}},
      // numbers: sign, finiteness, type, length, size
      {"negative_gain", "K_t: [100, 100, 3000]", "K_t: [100, -100, 3000]", {"presets.qp.K_t[1]", ">= 0"}},
      {"nan_gain", "K_r: 20", "K_r: .nan", {"presets.qp.K_r", "finite"}},
      {"inf_gain", "D_r: 2", "D_r: .inf", {"presets.qp.D_r", "finite"}},
      {"huge_gain", "K_r: 20", "K_r: 1e12", {"presets.qp.K_r", "out of range"}},
      {"text_gain", "D_r: 2", "D_r: soft", {"presets.qp.D_r", "number"}},
      {"list_for_scalar", "dcm_gain: 40", "dcm_gain: [40]", {"presets.qp.dcm_gain", "number"}},
      {"short_gain", "D_t: [20, 20, 100]", "D_t: [20, 20]", {"presets.qp.D_t", "3 numbers"}},
      {"long_gain", "D_t: [20, 20, 100]", "D_t: [20, 20, 100, 1]", {"presets.qp.D_t", "3 numbers"}},
      {"zero_sole", "sole: [0.150, 0.075]", "sole: [0.150, 0]", {"contacts[0].sole[1]", "> 0"}},
      {"sole_in_mm", "sole: [0.150, 0.075]", "sole: [150, 75]", {"contacts[0].sole", "metres"}},
      {"sole_one_number", "sole: [0.150, 0.075]", "sole: [0.150]", {"contacts[0].sole", "[length, width]"}},
      {"margin_above_one", "sole_margin: 0.9", "sole_margin: 1.5", {"presets.qp", "sole_margin"}},
      {"negative_settle", "kp: 50", "kp: -5", {"settle.kp", ">= 0"}},
      {"bad_mapping", "    dcm_gain: 40", "    torque_mapping: magic", {"presets.qp.torque_mapping", "magic"}},
      // optional features: off turns them off; a zero is not a way to say off
      {"zero_for_off", "dcm_gain: 40", "dcm_gain: 0", {"presets.qp.dcm_gain", "> 0", "off"}},
      {"zero_mu", "dcm_gain: 40", "dcm_gain: 40\n    mu: 0", {"presets.qp.mu", "> 0"}},
      {"capture_point_off", "dcm_gain: 40", "dcm_gain: off", {}},  // accepted
      {"observer_off", "push_observer_gain: 100", "push_observer_gain: off", {}},  // accepted
      {"off_not_optional", "sole_margin: 0.95", "sole_margin: off", {"presets.qp.sole_margin", "number"}},
      {"hip_without_capture_point", "  qp:\n", "  report-pinv: {hip_reach: 0.02}\n  qp:\n",
       {"presets.report-pinv.hip_reach", "capture-point law"}},
      {"hip_tilt_without_hip", "dcm_gain: 40", "dcm_gain: 40\n    hip_max_tilt: 0.3",
       {"presets.qp.hip_max_tilt", "hip strategy is off"}},
      {"fractional_count", "dcm_gain: 40", "dcm_gain: 40\n    qp_max_iterations: 2.5",
       {"presets.qp.qp_max_iterations", "whole number"}},
      {"bad_distribution", "dcm_gain: 40", "dcm_gain: 40\n    distribution: lp",
       {"presets.qp.distribution", "one of pinv, report-qp, sole-qp"}},
      // stepping (qp-step): ranges, and stepping fields where stepping is off
      {"nan_swing", "  qp:\n", "  qp-step: {swing_time: .nan}\n  qp:\n", {"presets.qp-step.swing_time", "finite"}},
      {"zero_swing", "  qp:\n", "  qp-step: {swing_time: 0}\n  qp:\n", {"presets.qp-step.swing_time", "> 0", "off"}},
      {"negative_step_height", "  qp:\n", "  qp-step: {step_height: -0.03}\n  qp:\n",
       {"presets.qp-step.step_height", "> 0", "got -0.03"}},
      {"negative_load_time", "  qp:\n", "  qp-step: {load_time: -1}\n  qp:\n", {"presets.qp-step.load_time", "> 0"}},
      {"no_steps", "  qp:\n", "  qp-step: {max_steps: 0}\n  qp:\n", {"presets.qp-step.max_steps", "whole number", "got 0"}},
      {"fractional_steps", "  qp:\n", "  qp-step: {max_steps: 2.5}\n  qp:\n",
       {"presets.qp-step.max_steps", "whole number", "got 2.5"}},
      {"whole_crouch", "  qp:\n", "  qp-step: {crouch: 1}\n  qp:\n", {"presets.qp-step.crouch", "in [0, 1)", "got 1"}},
      {"no_crouch", "  qp:\n", "  qp-step: {crouch: 0}\n  qp:\n", {}},  // accepted
      {"stepping_off", "  qp:\n", "  qp-step: {swing_time: off}\n  qp:\n", {}},  // accepted
      {"step_height_without_stepping", "dcm_gain: 40", "dcm_gain: 40\n    step_height: 0.05",
       {"presets.qp.step_height", "stepping is off", "swing_time"}},
      {"off_step_height", "  qp:\n", "  qp-step: {step_height: off}\n  qp:\n", {"presets.qp-step.step_height", "number"}},
      {"flag_not_bool", "dcm_gain: 40", "dcm_gain: 40\n    torque_limits: 1", {"presets.qp.torque_limits", "true or false"}},
      {"unset_env", "model: /", "model: ${POISE_NO_SUCH_VARIABLE}/", {"model", "POISE_NO_SUCH_VARIABLE"}},
      {"empty_env_name", "model: /", "model: ${:-x}/", {"model", "empty variable name"}},
      // contacts by body
      {"site_and_body", "site: l_sole,", "site: l_sole, body: l_foot,", {"contacts[0]", "either site or body"}},
      {"neither_site_nor_body", "site: l_sole,", "", {"contacts[0]", "expected a site or a body"}},
      {"unknown_contact_body", "site: l_sole,", "body: l_toe,", {"contacts[0].body", "l_toe"}},
      {"contact_body_is_base", "site: l_sole,", "body: torso,", {"contacts[0].body", "not on a limb"}},
      // a contact body whose sole geoms are five joints further down the leg
      {"contact_body_above_joints", "site: l_sole, sole: [0.150, 0.075]", "body: l_hip_yaw_link",
       {"contacts[0].body", "l_hip_yaw_link", "below joints", "'l_hip_roll'", "'l_ankle_roll'"}},
      // names that reach JSON, CSV and terminals: UTF-8 text, control characters escaped
      {"name_not_utf8", "name: dodo", "name: d\xFFo", {"name", "'d\\xFFo'", "0xFF, which is not UTF-8"}},
      {"name_overlong_utf8", "name: dodo", "name: d\xC0\xAFo", {"name", "not UTF-8"}},
      {"name_surrogate", "name: dodo", "name: d\xED\xA0\x80o", {"name", "not UTF-8"}},
      {"contact_not_utf8", "{name: left,", "{name: \"l\xE9" "ft\",", {"contacts[0].name", "not UTF-8"}},
      {"name_control_and_nul", "name: dodo", "name: \"do\\u0007do\\u0000x\"",
       {"name", "'do\\x07do\\x00x' holds control character 7"}},
      {"site_with_nul", "site: l_sole,", "site: \"l_sole\\u0000junk\",",
       {"contacts[0].site", "'l_sole\\x00junk' holds control character 0"}},
      {"unicode_name", "name: dodo", "name: \"dodo \xC3\xBC\xF0\x9F\xA6\xA4\"", {}},  // accepted
      // a value out of range with the digits that put it there
      {"margin_just_above_one", "sole_margin: 0.95", "sole_margin: 1.0000001",
       {"presets.qp.sole_margin", "got 1.0000001"}},
      {"tiny_negative_settle", "kp: 50", "kp: -1e-300", {"settle.kp", "got -1e-300"}},
  };
  for (const BadEdit& e : edits) {
    SCOPED_TRACE(e.name);
    const std::string path = DodoVariant(e.name, e.from, e.to);
    if (e.needles.empty()) {
      EXPECT_NO_THROW(Robot(LoadRobotConfig(path)));
    } else {
      ExpectRefused(path, e.needles);
    }
  }
}

TEST(RobotConfig, EmptyAndNonMappingFiles) {
  ExpectRefused(testing::WriteTempFile("empty.yaml", ""), {"empty.yaml", "empty"});
  ExpectRefused(testing::WriteTempFile("list.yaml", "- a\n- b\n"), {"list.yaml", "mapping"});
  ExpectRefused(testing::WriteTempFile("scalar.yaml", "dodo\n"), {"scalar.yaml", "mapping"});
  // found by the fuzz target: a key that is itself a list
  ExpectRefused(testing::WriteTempFile("list_key.yaml", "model: x.xml\n[a, b]: 1\n"),
                {"list_key.yaml", "plain name"});
  ExpectRefused(testing::WriteTempFile("list_key2.yaml",
                                       "model: x.xml\nkeyframe: k\nbase: b\ncontacts:\n"
                                       "  - {name: l, site: s, [x]: 1}\n"),
                {"contacts[0]", "plain name"});
}

// One YAML document: a second after '---' or after '...' is refused, naming its line;
// comments after '...' and directives before the first '---' are part of the one.
TEST(RobotConfig, OneYamlDocument) {
  const std::string dodo = testing::ReadTextFile(DodoVariant("one_document", "", ""));
  const int lines = static_cast<int>(std::count(dodo.begin(), dodo.end(), '\n'));
  const std::string after = "line " + std::to_string(lines + 2);
  ExpectRefused(testing::WriteTempFile("end_then_doc.yaml", dodo + "...\nname: second\n"),
                {"end_then_doc.yaml", after, "after the end of the YAML document"});
  ExpectRefused(testing::WriteTempFile("end_then_garbage.yaml", dodo + "...\ngarbage: [\n"),
                {after, "after the end"});
  ExpectRefused(testing::WriteTempFile("end_with_text.yaml", dodo + "... x\n"),
                {"line " + std::to_string(lines + 1), "after the end"});
  ExpectRefused(testing::WriteTempFile("end_then_start.yaml", dodo + "...\n---\nname: x\n"),
                {after, "a second YAML document"});
  ExpectRefused(testing::WriteTempFile("two_starts.yaml", "---\n---\n" + dodo), {"line 2", "a second YAML document"});
  ExpectRefused(testing::WriteTempFile("inline_then_start.yaml", "--- {name: x}\n---\n" + dodo),
                {"line 2", "a second YAML document"});
  EXPECT_NO_THROW(LoadRobotConfig(testing::WriteTempFile("end_comments.yaml", dodo + "...\n# done\n\n")));
  EXPECT_NO_THROW(LoadRobotConfig(testing::WriteTempFile("directive.yaml", "%YAML 1.2\n---\n" + dodo)));
  EXPECT_NO_THROW(LoadRobotConfig(
      testing::WriteTempFile("directives.yaml", "# a comment\n%YAML 1.2\n%TAG !p! tag:poise,2024:\n---\n" + dodo + "...\n")));
}

// `actuators: []` is no way to say all of them.
TEST(RobotConfig, AnEmptyActuatorListIsRefused) {
  std::string text = testing::ReadTextFile(DodoVariant("actuators_all", "", ""));
  const size_t from = text.find("actuators: [");
  const size_t to = text.find(']', from);
  ASSERT_NE(to, std::string::npos);
  text.replace(from, to + 1 - from, "actuators: []");
  ExpectRefused(testing::WriteTempFile("actuators_empty.yaml", text),
                {"actuators_empty.yaml", "actuators: an empty list", "leave the key out"});
}

// Without a name the file's stem names the robot: a stem that may not be a name is refused.
TEST(RobotConfig, AStemThatIsNoNameIsRefused) {
  std::string text = testing::ReadTextFile(DodoVariant("stem", "", ""));
  text.replace(text.find("name: dodo\n"), 11, "");
  EXPECT_EQ(LoadRobotConfig(testing::WriteTempFile("stem_ok.yaml", text)).name, "stem_ok");
  ExpectRefused(testing::WriteTempFile("st,em.yaml", text), {"name: not given", "'st,em'", "a comma"});
  ExpectRefused(testing::WriteTempFile("st\xFF" "em.yaml", text), {"name: not given", "'st\\xFF" "em'", "not UTF-8"});
}

TEST(RobotConfig, PositionServosAreRefused) {
  const std::string xml = testing::WriteTempFile("servo.xml", R"(
<mujoco>
  <compiler autolimits="true"/>
  <worldbody>
    <geom name="floor" type="plane" size="1 1 0.1"/>
    <body name="base" pos="0 0 0.5">
      <freejoint/>
      <geom type="box" size="0.1 0.1 0.1" mass="1"/>
      <body name="foot" pos="0 0 -0.2">
        <joint name="j" axis="0 1 0" range="-1 1"/>
        <geom type="box" size="0.05 0.05 0.01" mass="0.1"/>
        <site name="sole" pos="0 0 -0.01"/>
      </body>
    </body>
  </worldbody>
  <actuator><position name="servo" joint="j" kp="10"/></actuator>
  <keyframe><key name="stand" qpos="0 0 0.5 1 0 0 0 0"/></keyframe>
</mujoco>)");
  const std::string yaml = testing::WriteTempFile(
      "servo.yaml", "model: " + xml +
                        "\nkeyframe: stand\nbase: base\ncontacts:\n"
                        "  - {name: foot, site: sole, sole: [0.1, 0.1]}\n");
  ExpectRefused(yaml, {"servo", "not a torque motor"});
}

// The position of Dodo's left sole site in the foot frame, m (models/dodo/dodo.xml).
const Eigen::Vector3d kDodoSoleSite(0.01, 0, -0.035);
// Positions derived from geom sizes and offsets (a few additions of short decimals):
// rounding only.
constexpr double kGeometryTolerance = 1e-12;

TEST(RobotConfig, ContactsByBodyDeriveFrameAndSoleFromTheGeoms) {
  // the left foot by body, sole left out: derived from the sole box l_sole_geom
  // (half sizes 0.075 x 0.0375, bottom face at z = -0.035 in the foot frame)
  const Robot robot(LoadRobotConfig(
      DodoVariant("by_body", "site: l_sole, sole: [0.150, 0.075]", "body: l_foot")));
  const math::SoleLimits& sole = robot.info().contacts[0].sole;
  EXPECT_NEAR(sole.half_length, 0.075, kGeometryTolerance);
  EXPECT_NEAR(sole.half_width, 0.0375, kGeometryTolerance);
  EXPECT_EQ(robot.contact_sites()[0], -1);
  // the derived frame is the site Dodo's config names: the sole's centre, z up
  EXPECT_LT((robot.p_FootContact()[0] - kDodoSoleSite).norm(), kGeometryTolerance);
  EXPECT_LT((robot.R_FootContact()[0] - Eigen::Matrix3d::Identity()).norm(), kGeometryTolerance);
  // and it moves with the foot as the site does
  DataPtr d = mujoco::MakeData(robot.model());
  robot.ResetToKeyframe(d.get());
  const int site = mj_name2id(robot.model(), mjOBJ_SITE, "l_sole");
  const Eigen::Vector3d p_site(d->site_xpos + 3 * site);
  EXPECT_LT((robot.ContactPosition(d.get(), 0) - p_site).norm(), kGeometryTolerance);
}

TEST(RobotConfig, SoleLeftOutAroundASiteIsDerived) {
  const Robot robot(LoadRobotConfig(
      DodoVariant("site_no_sole", "site: l_sole, sole: [0.150, 0.075]", "site: l_sole")));
  EXPECT_NEAR(robot.info().contacts[0].sole.half_length, 0.075, kGeometryTolerance);
  EXPECT_NEAR(robot.info().contacts[0].sole.half_width, 0.0375, kGeometryTolerance);
}

TEST(RobotConfig, KeyframeAndBaseDefaultToTheModels) {
  // Dodo's first key is stand and its free joint is the torso's
  std::string text = testing::ReadTextFile(DodoVariant("defaults", "keyframe: stand", ""));
  text.replace(text.find("base: torso"), 11, "");
  const Robot robot(LoadRobotConfig(testing::WriteTempFile("defaults2.yaml", text)));
  EXPECT_EQ(robot.config().base_body, "torso");
  EXPECT_EQ(robot.keyframe(), mj_name2id(robot.model(), mjOBJ_KEY, "stand"));
}

TEST(RobotConfig, EnvironmentDefaultsExpand) {
  const std::string dir = testing::SourcePath("models/dodo");
  const Robot robot(LoadRobotConfig(DodoVariant(
      "env_default", "model: " + dir, "model: ${POISE_NO_SUCH_VARIABLE:-" + dir + "}")));
  EXPECT_EQ(robot.config().model_path, dir + "/dodo.xml");
}

TEST(RobotConfig, DerivedGainsKeepDodosTunedOnes) {
  // Dodo's config sets most qp gains; derived from the model they come out the same, so a
  // config without the presets section gives Dodo's tuned preset exactly
  const Robot tuned(LoadRobotConfig(testing::DodoConfig()));
  std::string text = testing::ReadTextFile(DodoVariant("no_presets", "", ""));
  text = text.substr(0, text.find("presets:"));
  const Robot derived(LoadRobotConfig(testing::WriteTempFile("no_presets2.yaml", text)));
  const control::Preset a = sim::FindPreset(tuned, "qp");
  const control::Preset b = sim::FindPreset(derived, "qp");
  EXPECT_EQ(a.wrench.K_t, b.wrench.K_t);
  EXPECT_EQ(a.wrench.D_t, b.wrench.D_t);
  EXPECT_EQ(a.wrench.K_r, b.wrench.K_r);
  EXPECT_EQ(a.wrench.D_r, b.wrench.D_r);
  EXPECT_EQ(a.capture_point->gain, b.capture_point->gain);
  EXPECT_EQ(a.push_observer_gain, b.push_observer_gain);
  EXPECT_EQ(a.torques.joint_damping, b.torques.joint_damping);
  EXPECT_EQ(a.torques.inverse_dynamics.foot_hold_kp, b.torques.inverse_dynamics.foot_hold_kp);
  EXPECT_EQ(a.torques.inverse_dynamics.posture_kd, b.torques.inverse_dynamics.posture_kd);
  // the only difference is the sole margin, which is not a derived gain
  EXPECT_EQ(a.distribution.sole_margin, 0.95);
  EXPECT_EQ(b.distribution.sole_margin, control::FindBuiltinPreset("qp").distribution.sole_margin);
  // what was derived and what was set
  // all of qp's but the 4 stepping fields, which qp (not stepping) has none of
  EXPECT_EQ(sim::ResolvePresets(derived).derived_fields.size(), control::DerivedGainFields().size() - 4);
  EXPECT_EQ(sim::ResolvePresets(tuned).derived_fields,
            (std::vector<std::string>{"acceleration_weight", "foot_hold_kp", "foot_hold_kd",
                                      "posture_kp", "posture_kd"}));
  // Dodo's scale is the derivation's reference (to its 6 printed digits)
  EXPECT_NEAR(tuned.scale().mass, control::DodoScale().mass, 1e-6 * control::DodoScale().mass);
  EXPECT_NEAR(tuned.scale().com_height, control::DodoScale().com_height, 1e-5 * 0.378);
}

// qp-step's stepping fields on Dodo, the reference robot: derived, they are its constants
// exactly (so Dodo steps as before); a config's value overrides the derived one; a
// swing_time on qp makes qp step, its other stepping fields at their defaults.
TEST(RobotConfig, SteppingFieldsAreDerivedAndOverridden) {
  const Robot dodo(LoadRobotConfig(testing::DodoConfig()));
  const RobotPresets resolved = sim::ResolvePresets(dodo);
  const control::Preset& step = resolved.Find("qp-step");
  ASSERT_TRUE(step.stepping.has_value());
  const control::SteppingParams defaults;
  EXPECT_EQ(step.stepping->swing_time, defaults.swing_time);
  EXPECT_EQ(step.stepping->step_height, defaults.step_height);
  EXPECT_EQ(step.stepping->unload_time, defaults.unload_time);
  EXPECT_EQ(step.stepping->load_time, defaults.load_time);
  EXPECT_EQ(resolved.derived_by_preset.at("qp-step"),
            (std::vector<std::string>{"acceleration_weight", "foot_hold_kp", "foot_hold_kd",
                                      "posture_kp", "posture_kd", "swing_time", "step_height",
                                      "unload_time", "load_time"}));
  EXPECT_FALSE(resolved.Find("qp").stepping.has_value());
  // set by the config: kept, the rest derived
  const Robot set(LoadRobotConfig(
      DodoVariant("step_set", "  qp:\n", "  qp-step: {swing_time: 0.3, max_steps: 1}\n  qp:\n")));
  const control::Preset set_step = sim::FindPreset(set, "qp-step");
  EXPECT_EQ(set_step.stepping->swing_time, 0.3);
  EXPECT_EQ(set_step.stepping->max_steps, 1);
  EXPECT_EQ(set_step.stepping->load_time, defaults.load_time);
  // on qp: qp steps, and qp-step (built on it) takes the value too
  const Robot on_qp(LoadRobotConfig(DodoVariant("step_on_qp", "dcm_gain: 40", "dcm_gain: 40\n    swing_time: 0.3")));
  const control::Preset qp = sim::FindPreset(on_qp, "qp");
  ASSERT_TRUE(qp.stepping.has_value());
  EXPECT_EQ(qp.stepping->swing_time, 0.3);
  EXPECT_EQ(qp.stepping->crouch, defaults.crouch);
  EXPECT_EQ(sim::FindPreset(on_qp, "qp-step").stepping->swing_time, 0.3);
}

// docs/robots.md lists every field of the table, so the config format's documentation
// cannot fall behind the parser.
TEST(RobotConfig, DocsListEveryPresetField) {
  const std::string text = testing::ReadTextFile(testing::SourcePath("docs/robots.md"));
  for (const control::PresetField& f : control::PresetFields()) {
    EXPECT_NE(text.find("| `" + f.name + "` |"), std::string::npos)
        << "docs/robots.md lacks the row of preset field " << f.name;
  }
}

}  // namespace
}  // namespace poise::config
