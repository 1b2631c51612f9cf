// Hostile but realistic input to every command, one row each: what poise must answer (the
// exit code) and the words its message must hold (naming the input). Rows are added as new
// cases are found; each must fail without output lost, a hang or a silent default.
// Exit codes (apps/poise/exit_codes.h): 1 a check's failure, 2 bad input, 3 MuJoCo or an
// unstable simulation, 5 a file that cannot be read or written.

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/paths.h"
#include "support/shell.h"

namespace {

namespace fs = std::filesystem;
using poise::testing::Outcome;

// Dodo's files with one edit, in a folder of this test process.
class Fixtures {
 public:
  Fixtures() {
    dir_ = (fs::temp_directory_path() / ("poise_hostile_" + std::to_string(getpid()))).string();
    fs::create_directories(dir_);
    const std::string yaml = poise::testing::ReadTextFile(poise::testing::DodoConfig());
    const std::string xml =
        poise::testing::ReadTextFile(poise::testing::SourcePath("models/dodo/dodo.xml"));
    // the config with its model named absolutely, then edits of it
    base_ = Edit(yaml, "model: dodo.xml", "model: " + poise::testing::SourcePath("models/dodo/dodo.xml"));
    Write("base.yaml", base_);
    Write("empty.yaml", "");
    Write("syntax.yaml", "name: x\nmodel: [unclosed\n");
    Write("deep.yaml", "a: " + std::string(5000, '[') + std::string(5000, ']') + "\n");
    Write("no_model.yaml", Edit(base_, "model: " + poise::testing::SourcePath("models/dodo/dodo.xml"),
                                "model: /no/such/model.xml"));
    Write("bad_site.yaml", Edit(base_, "site: l_sole", "site: l_wing"));
    Write("bad_key.yaml", Edit(base_, "keyframe: stand", "keyframe: sit"));
    Write("bad_base.yaml", Edit(base_, "base: torso", "base: tail"));
    Write("bad_actuator.yaml", Edit(base_, "[l_hip_yaw,", "[l_hip_yawn,"));
    Write("negative_sole.yaml", Edit(base_, "sole: [0.150, 0.075]}   #", "sole: [-0.150, 0.075]}   #"));
    Write("nan_kp.yaml", Edit(base_, "kp: 50", "kp: .nan"));
    Write("negative_settle.yaml", Edit(base_, "duration: 0.2", "duration: -1"));
    Write("unknown_key.yaml", base_ + "bogus_key: 1\n");
    Write("duplicate_presets.yaml", base_ + "presets:\n  qp: {K_r: 3}\n");
    // models: a timestep of 0 (never advances), negative, 1 s; no floor; malformed XML
    const std::string dt = "timestep=\"0.001\"";
    Model("dt_zero", Edit(xml, dt, "timestep=\"0\""));
    Model("dt_negative", Edit(xml, dt, "timestep=\"-0.001\""));
    Model("dt_second", Edit(xml, dt, "timestep=\"1\""));
    Model("no_floor", Edit(xml, "contype=\"1\" conaffinity=\"1\"", "contype=\"0\" conaffinity=\"0\""));
    Model("bad_xml", "<mujoco><worldbody><body");
    // a NaN that MuJoCo's compiler lets through: a joint's damping, the keyframe, the timestep
    Model("nan_damping", Edit(xml, "damping=\"0.05\"", "damping=\"nan\""));
    Model("nan_key", Edit(xml, "qpos=\"0 0 0.5221346", "qpos=\"0 nan 0.5221346"));
    Model("inf_timestep", Edit(xml, dt, "timestep=\"inf\""));
    Model("tiny_timestep", Edit(xml, dt, "timestep=\"1e-9\""));
    Model("negative_damping", Edit(xml, "damping=\"0.05\"", "damping=\"-5\""));
    Write("two_documents.yaml", base_ + "---\nname: second\n");
    Write("empty_keyframe.yaml", Edit(base_, "keyframe: stand", "keyframe: \"\""));
    Write("observer_1e4.yaml", Edit(base_, "push_observer_gain: 100 ", "push_observer_gain: 1e4 "));
    Write("settle_1e9.yaml", Edit(base_, "duration: 0.2", "duration: 1e9"));
    Write("tiny_sole.yaml", Edit(base_, "sole: [0.150, 0.075]}   #", "sole: [1e-300, 0.075]}   #"));
    mkfifo((dir_ + "/fifo.yaml").c_str(), 0600);
    Write("comma_contact.yaml", Edit(base_, "name: left", "name: \"le,ft\""));
    Write("log_com_error.png", "t\n");
    Write("drag_twice.txt", "wait 1\ndrag body=torso dx=0.1 dx=5 dy=0 frames=5\n");
    // names that are no UTF-8 text; one YAML document; a value just out of range
    Write("bad_utf8.yaml", Edit(base_, "name: dodo", "name: d\xFFo"));
    Write("doc_end.yaml", base_ + "...\nname: second\n");
    Write("yaml_directive.yaml", "%YAML 1.2\n---\n" + base_);
    Write("margin_1p.yaml", Edit(base_, "sole_margin: 0.95", "sole_margin: 1.0000001"));
    // the stepping fields: a crouch of the whole COM height, no steps, a fraction of a step,
    // a stepping field where stepping is off
    const auto step = [this](const std::string& fields) {
      return Edit(base_, "presets:\n", "presets:\n  qp-step: {" + fields + "}\n");
    };
    Write("crouch_1.yaml", step("crouch: 1"));
    Write("crouch_0.yaml", step("crouch: 0, max_steps: 1"));
    Write("max_steps_0.yaml", step("max_steps: 0"));
    Write("max_steps_2p5.yaml", step("max_steps: 2.5"));
    Write("swing_nan.yaml", step("swing_time: .nan"));
    Write("height_negative.yaml", step("step_height: -0.03"));
    Write("height_no_stepping.yaml", Edit(base_, "    dcm_gain: 40", "    dcm_gain: 40\n    step_height: 0.05"));
    // models: contact off, the floor 1 m down, a motor on the free joint, a body whose name
    // is not UTF-8 (a push on it reaches the summary's JSON)
    Model("contact_off", Edit(xml, "<size njmax", "<option><flag contact=\"disable\"/></option>\n  <size njmax"));
    Model("floor_low", Edit(xml, "size=\"0 0 0.05\" pos=\"0 0 0\"", "size=\"0 0 0.05\" pos=\"0 0 -1\""));
    Model("motor_on_free", Edit(Edit(xml, "ctrl=\"0 0 0 0 0 0 0 0 0 0 0 0\"", ""), "<actuator>",
                                "<actuator>\n    <motor name=\"rootm\" joint=\"root\" gear=\"1 0 0 0 0 0\"/>"));
    Model("utf8_body", Edit(xml, "<body name=\"l_foot\"", "<body name=\"l_fo\xFF" "ot\""));
    // servos only: robot init writes a config that robot check refuses, and says so
    Write("servos_only.xml", R"(<mujoco><worldbody><geom name="floor" type="plane" size="1 1 0.1"/>
      <body name="base" pos="0 0 0.5"><freejoint/><geom type="box" size="0.1 0.1 0.1" mass="1"/>
        <body name="l" pos="0 0.1 -0.2"><joint name="lj" axis="0 1 0"/><geom type="box" size="0.05 0.05 0.01"/></body>
        <body name="r" pos="0 -0.1 -0.2"><joint name="rj" axis="0 1 0"/><geom type="box" size="0.05 0.05 0.01"/></body>
      </body></worldbody>
      <actuator><position joint="lj" kp="10"/><position joint="rj" kp="10"/></actuator></mujoco>)");
    // URDFs as published ones go wrong: a cycle, a joint to a link that is not there, an
    // inertia of NaN, a mesh nowhere, a robot with no collision geometry below its base
    const std::string link = R"(<link name="%s"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>)";
    const auto named = [&](const std::string& n) { return Edit(link, "%s", n); };
    const auto joint = [](const std::string& n, const std::string& p, const std::string& c) {
      return "<joint name=\"" + n + "\" type=\"revolute\"><parent link=\"" + p + "\"/><child link=\"" + c +
             "\"/><axis xyz=\"0 1 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"5\" velocity=\"1\"/></joint>";
    };
    Write("cycle.urdf", "<robot name=\"c\">" + named("a") + named("b") + joint("ab", "a", "b") +
                            joint("ba", "b", "a") + "</robot>");
    Write("ghost_link.urdf", "<robot name=\"g\">" + named("a") + joint("ax", "a", "x") + "</robot>");
    Write("nan_inertia.urdf", "<robot name=\"n\">" + Edit(named("a"), "ixx=\"0.01\"", "ixx=\"nan\"") +
                                  named("b") + joint("ab", "a", "b") + "</robot>");
    Write("mesh_nowhere.urdf", "<robot name=\"m\">" +
                                   Edit(named("a"), "</link>", "<collision><geometry><mesh filename=\"package://nopkg/x.stl\"/></geometry></collision></link>") +
                                   "</robot>");
    Write("no_feet.urdf", "<robot name=\"f\">" + named("a") + named("b") + joint("ab", "a", "b") + "</robot>");
    // an output that is a symlink loop
    fs::create_symlink(dir_ + "/loop_b", dir_ + "/loop_a");
    fs::create_symlink(dir_ + "/loop_a", dir_ + "/loop_b");
  }
  ~Fixtures() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  const std::string& dir() const { return dir_; }

 private:
  static std::string Edit(std::string text, const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    if (at == std::string::npos) throw std::runtime_error("fixture: no '" + from + "'");
    return text.replace(at, from.size(), to);
  }
  void Write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ + "/" + name) << text;
  }
  // NAME.xml and NAME.yaml, the config naming that model
  void Model(const std::string& name, const std::string& xml) const {
    Write(name + ".xml", xml);
    Write(name + ".yaml", Edit(base_, "model: " + poise::testing::SourcePath("models/dodo/dodo.xml"),
                               "model: " + dir_ + "/" + name + ".xml"));
  }
  std::string dir_, base_;
};

const Fixtures& Files() {
  static const Fixtures f;
  return f;
}

struct Case {
  std::string args;    // {R}: Dodo's config, {T}: the fixtures' folder
  int code;            // expected exit code
  std::string needle;  // the message must hold this
};

std::string Expand(std::string s) {
  const auto replace_all = [&s](const std::string& key, const std::string& value) {
    for (size_t at = s.find(key); at != std::string::npos; at = s.find(key, at + value.size())) {
      s.replace(at, key.size(), value);
    }
  };
  replace_all("{R}", poise::testing::DodoConfig());
  replace_all("{T}", Files().dir());
  return s;
}

const std::vector<Case>& Cases() {
  static const std::vector<Case> cases = {
      // configs
      {"run -q -t 0.2 -r {T}/empty.yaml", 2, "empty.yaml"},
      {"run -q -t 0.2 -r {T}/syntax.yaml", 2, "malformed YAML"},
      {"run -q -t 0.2 -r {T}/deep.yaml", 2, "deep.yaml: malformed YAML: nested more than"},
      {"run -q -t 0.2 -r {T}/no_model.yaml", 2, "/no/such/model.xml"},
      {"run -q -t 0.2 -r {T}/bad_site.yaml", 2, "no site named 'l_wing'"},
      {"run -q -t 0.2 -r {T}/bad_key.yaml", 2, "no keyframe named 'sit'"},
      {"run -q -t 0.2 -r {T}/bad_base.yaml", 2, "no body named 'tail'"},
      {"run -q -t 0.2 -r {T}/bad_actuator.yaml", 2, "no actuator named 'l_hip_yawn'"},
      {"run -q -t 0.2 -r {T}/negative_sole.yaml", 2, "sole[0]"},
      {"run -q -t 0.2 -r {T}/nan_kp.yaml", 2, "settle.kp"},
      {"run -q -t 0.2 -r {T}/negative_settle.yaml", 2, "settle.duration"},
      {"run -q -t 0.2 -r {T}/unknown_key.yaml", 2, "bogus_key"},
      {"run -q -t 0.2 -r {T}/duplicate_presets.yaml", 2, "duplicate key"},
      {"run -q -t 0.2 -r /no/such/robot.yaml", 2, "/no/such/robot.yaml"},
      {"robot check {T}/bad_site.yaml", 2, "l_wing"},
      // models
      {"run -q -t 0.2 -r {T}/dt_zero.yaml", 2, "timestep 0 s"},
      {"run -q -t 0.2 -r {T}/dt_negative.yaml", 2, "timestep -0.001 s"},
      {"run -q -t 0.2 -r {T}/dt_second.yaml", 2, "timestep 1 s"},
      {"robot check {T}/dt_zero.yaml", 2, "timestep"},
      {"run -q -t 0.2 -r {T}/no_floor.yaml", 2, "no floor"},
      {"robot check {T}/no_floor.yaml", 2, "no floor"},
      {"run -q -t 0.2 -r {T}/bad_xml.yaml", 2, "bad_xml.xml"},
      {"robot init {T}/bad_xml.xml", 2, "bad_xml.xml"},
      {"run -q -t 0.2 -r {T}/nan_damping.yaml", 2, "dof_damping of joint 'l_hip_yaw' is not finite"},
      {"robot check {T}/nan_damping.yaml", 2, "dof_damping of joint 'l_hip_yaw' is not finite"},
      {"run -q -t 0.2 -r {T}/nan_key.yaml", 2, "key_qpos of key 'stand' is not finite"},
      {"run -q -t 0.2 -r {T}/inf_timestep.yaml", 2, "option timestep is not finite"},
      {"run -q -t 0.2 -r {T}/tiny_timestep.yaml", 2, "timestep 1e-09 s: must be in"},
      {"run -q -t 0.2 -r {T}/negative_damping.yaml", 2, "dof_damping of joint 'l_hip_yaw' is -5"},
      {"run -q -t 0.2 -r {T}/two_documents.yaml", 2, "a second YAML document"},
      {"run -q -t 0.2 -r {T}/empty_keyframe.yaml", 2, "keyframe: an empty name"},
      {"run -q -t 0.2 -r {T}/observer_1e4.yaml", 2, "presets.qp: push_observer_gain 10000"},
      {"run -q -t 0.2 -r {T}/settle_1e9.yaml", 2, "settle.duration: at most 60 s"},
      {"run -q -t 0.2 -r {T}/tiny_sole.yaml", 2, "below 5 mm"},
      {"run -q -t 0.2 -r {T}/fifo.yaml", 5, "not a regular file"},
      {"run -q -t 0.2 -r /dev/zero", 5, "not a regular file"},
      {"run -q -t 0.2 -r {T}", 5, "is a directory"},
      // robot init writes no config that a model's own defect would make useless
      {"robot init {T}/nan_key.xml", 2, "key_qpos of key 'stand' is not finite"},
      {"robot init {T}/dt_zero.xml", 2, "timestep 0 s"},
      {"robot init {T}/no_floor.xml -o {T}/no_floor_init.yaml", 2, "no floor"},
      // run options and specs
      {"run -q -r {R} -t 0", 2, "duration"},
      {"run -q -r {R} -t inf", 2, "duration"},
      {"run -q -r {R} -t 1 --log-every 0", 2, "--log-every"},
      {"run -q -r {R} -t 1 --log-every 2.5", 2, "--log-every"},
      {"run -q -r {R} -t 1 -p wobble", 2, "unknown preset 'wobble'"},
      {"run -q -r {R} -t 1 --push force,dir=x,mag=1,mag=2,start=0.5,dur=0.1", 2, "'mag' given twice"},
      {"run -q -r {R} -t 1 --push force,dir=x,mag=10,start=5,dur=0.1", 2, "after the end"},
      {"run -q -r {R} -t 1 --push force,dir=x,mag=nan,start=0.5,dur=0.1", 2, "magnitude"},
      {"run -q -r {R} -t 1 --push force,dir=0:0:0,mag=1,start=0.5,dur=0.1", 2, "vector"},
      {"run -q -r {R} -t 1 --push force,dir=x,mag=1,start=0.5,dur=0", 2, "duration"},
      {"run -q -r {R} -t 1 --push force,dir=x,mag=1,start=0.5,dur=0.1,body=wing", 2, "'wing'"},
      {"run -q -r {R} -t 1 --push shove,dir=x,mag=1,start=0.5,dur=0.1", 2, "'force' or 'torque'"},
      {"run -q -r {R} -t 1 --push force,dir=x,mag=1,start=0.5", 2, "needs dir=, mag=, start= and dur="},
      {"run -q -r {R} -t 3 --one-foot left,hold=1,hold=2", 2, "'hold' given twice"},
      {"run -q -r {R} -t 3 --one-foot middle", 2, "no contact named 'middle'"},
      {"run -q -r {R} -t 3 --one-foot left,start=9", 2, "after the end"},
      {"run -q -r {R} -t 3 --fault delay=2 --fault delay=3", 2, "delay given twice"},
      {"run -q -r {R} -t 3 --fault delay=1e9", 2, "delay must be in [0, 1000]"},
      {"run -q -r {R} -t 3 --fault delay=1.5", 2, "whole number"},
      {"run -q -r {R} -t 3 --fault mass-scale=-1", 2, "mass-scale"},
      {"run -q -r {R} -t 3 --fault wobble=1", 2, "wobble"},
      // outputs: two outputs on one file, an output on an input, unwritable places
      {"run -q -r {R} -t 0.2 --log {T}/x.csv --summary {T}/x.csv", 2, "name the same file"},
      {"run -q -r {R} -t 0.2 --log {T}/x.csv --summary {T}/../" +
           fs::path(Files().dir()).filename().string() + "/x.csv", 2, "name the same file"},
      {"run -q -r {T}/base.yaml -t 0.2 --log {T}/base.yaml", 2, "is the robot config"},
      {"run -q -r {R} -t 0.2 --summary " + poise::testing::SourcePath("models/dodo/dodo.xml"), 2,
       "is the robot's model"},
      {"push-limit -r {T}/base.yaml -T 0.1 --json {T}/base.yaml", 2, "is the robot config"},
      {"run -q -r {R} -t 0.2 --log /dev/full", 5, "cannot write '/dev/full'"},
      {"run -q -r {R} -t 0.2 --summary /dev/full", 5, "cannot write '/dev/full'"},
      {"run -q -r {R} -t 0.2 --log /proc/no-such-folder/x.csv", 5, "/proc/no-such-folder/x.csv"},
      {"run -q -r {R} -t 0.2 --log {T}", 5, "is a directory"},
      {"robot init " + poise::testing::SourcePath("models/dodo/dodo.xml") + " -o /dev/full -f", 5,
       "/dev/full"},
      {"record -r {R} -t 0.2 --fps 5 -o /dev/full", 5, "cannot write '/dev/full'"},
      {"record -r {R} -t 0.2 --fps 5 -o {T}", 5, "is a directory"},
      // push searches
      {"push-limit -r {R} --max-factor 1e300", 2, "--max-factor"},
      {"push-limit -r {R} --step 1e-3 --resolution 1e-4 --max-factor 20", 2, "--step"},
      {"push-limit -r {R} --step 0.5 --resolution 1e-17", 2, "--resolution 1e-17: at least"},
      {"push-limit -r {R} -T 1e308", 2, "at most 60"},
      {"push-limit -r {T}/base.yaml -T 0.1 --one-foot left,hold=1", 2, "hold= is the push trial's own"},
      {"push-sweep -r {R} --durations 0.1,0.1 --directions 1", 2, "'0.1' given twice"},
      {"report-table -r {R} --presets qp,qp", 2, "'qp' given twice"},
      {"fault-matrix -r {R} --fault delay=1", 2, "--fault"},
      {"push-limit -r {R} --step 0 --resolution 0", 2, "--step"},
      {"push-limit -r {R} --step 0.1 --resolution 0.2", 2, "resolution <= step"},
      {"push-limit -r {R} -k torque -d 1:1:1", 2, "horizontal or vertical"},
      {"push-limit -r {R} -T -1", 2, "duration"},
      {"push-sweep -r {R} --directions 100000", 2, "--directions must be in [1, 360]"},
      {"push-sweep -r {R} --directions 0", 2, "--directions"},
      // poise serve refuses its inputs before it binds (and never serves a bad config)
      {"serve -q -r /no/such/robot.yaml", 2, "/no/such/robot.yaml"},
      {"serve -q -r {R} -p no-such-preset", 2, "no-such-preset"},
      {"serve -q -r {R} -e tcp://no-such-host.invalid:1", 2, "no-such-host.invalid"},
      {"serve -q -r {R} -e carrier-pigeon", 2, "carrier-pigeon"},
      {"serve -q -r {R} -p qp-step --one-foot left", 2, "cannot stand on one foot"},
      // impossible pushes (an unstable simulation: NeverNaN.AnUnstableSimulationEndsTheRun...)
      {"run -q -r {R} -t 3 --push force,dir=x,mag=1e9,start=0.5,dur=0.1", 2,
       "more than 100 times the robot's weight"},
      {"run -q -r {R} -t 3 --push torque,dir=x,mag=1e6,start=0.5,dur=0.1", 2, "refused as impossible"},
      {"run -q -r {R} -t 1 --push force,dir=x,mag=5,start=0.5,dur=1e30", 2, "after the end"},
      {"run -q -r {R} -t 1 --push force,dir=x,mag=5,start=0.5,dur=0.1,", 2, "field '' is not"},
      {"run -q -r {R} -t 3 --one-foot left,hold=1e300", 2, "hold must be >= 0 and at most 86400"},
      {"run -q -r {R} -t 1e12", 2, "at most 86400 s"},
      {"run -q -r {R} -t 1e-9", 2, "shorter than one physics step"},
      {"run -q -r {R} -t 1 --push force,dir=x,mag=100,start=0.5005,dur=0.0001", 2,
       "not a whole number of physics steps"},
      {"run -q -r {R} -t 1 --push force,dir=x,mag=0x10,start=0.5,dur=0.1", 2, "'0x10' is not a number"},
      {"run -q -r {R} -t 1 --fault \"delay= 1\"", 2, "' 1' is not a number"},
      {"run -q -r {R} -t 1 --fault payload-offset=1:1:1", 2, "give payload=KG too"},
      {"run -q -r {R} -t 1 --fault friction=0", 2, "friction = 0: must be in (0, 10]"},
      {"run -q -r {R} -t 1 --push force,dir=1e-300:1e-300:0,mag=10,start=0.5,dur=0.1 --summary /dev/null",
       0, ""},
      {"run -q -r {R} -t 0.3 --log -", 2, "--log '-': expected the name of a file"},
      {"run -q -r {R} -t 0.3 -p \"\"", 2, "an empty value names nothing"},
      {"run -q -r \"\" -t 0.3", 2, "an empty value names nothing"},
      {"robot frob", 2, "unknown command 'robot frob'"},
      {"robot init " + poise::testing::SourcePath("models/dodo/dodo.xml") + " > /dev/full", 5,
       "cannot write standard output"},
      {"push-limit -r {R} -T 0.1 --step 0.5 --resolution 0.5 --fault floor-tilt=44", 1, "DOES NOT STAND"},
      {"record -r {R} -t 0.05 --fps 5 --frames-dir {T}/frames", 2, "shorter than one frame"},
      {"report-table -r {T}/base.yaml --durations 0.1 --presets qp -o {T}/base.yaml", 2,
       "is the robot config"},
      {"fault-matrix -r {T}/base.yaml -o " + poise::testing::SourcePath("models/dodo/dodo.xml"), 2,
       "is the robot's model"},
      {"push-sweep -r {T}/base.yaml --directions 1 -o {T}/", 2, "expected the name of a file"},
      {"robot init {T}/nan_key.xml -o {T}/nan_key.xml -f", 2, "is the model"},
      {"view -r {T}/base.yaml --screenshot {T}/base.yaml", 2, "is the robot config"},
      {"view -r {R} --script /dev/zero", 5, "not a regular file"},
      {"plot {T}/log_com_error.png -o {T}/log", 2, "is the log"},
      {"record -r {R} -t 0.2 --fps 5 -o {T}/clip.png", 2, "name it NAME.mp4"},
      {"fault-matrix -r {R} --one-foot left", 2, "--one-foot"},
      {"run -q -t 0.3 -r {T}/comma_contact.yaml", 2, "holds a comma"},
      {"run -q -t 0.2 -r {T}/bad_utf8.yaml --summary {T}/bad_utf8.json", 2,
       "name: 'd\\xFFo' holds the byte 0xFF, which is not UTF-8"},
      {"robot check {T}/bad_utf8.yaml", 2, "which is not UTF-8"},
      {"run -q -t 0.3 -r {T}/utf8_body.yaml --push force,dir=x,mag=1,start=0.1,dur=0.1,body=l_fo\xFF"
       "ot --summary {T}/utf8_body.json", 0, ""},
      {"run -q -t 0.2 -r {T}/doc_end.yaml", 2, "after the end of the YAML document"},
      {"run -q -t 0.2 -r {T}/yaml_directive.yaml --summary /dev/null", 0, ""},
      {"run -q -t 0.2 -r {T}/margin_1p.yaml", 2, "sole_margin: must be in (0, 1], got 1.0000001"},
      {"run -q -t 0.2 -r {T}/crouch_1.yaml", 2, "presets.qp-step.crouch: must be in [0, 1), got 1"},
      {"run -q -t 0.2 -p qp-step -r {T}/crouch_0.yaml --summary /dev/null", 0, ""},  // no crouch
      {"run -q -t 0.2 -r {T}/max_steps_0.yaml", 2, "presets.qp-step.max_steps: must be a whole number in [1, 100000], got 0"},
      {"run -q -t 0.2 -r {T}/max_steps_2p5.yaml", 2, "presets.qp-step.max_steps: must be a whole number in [1, 100000], got 2.5"},
      {"run -q -t 0.2 -r {T}/swing_nan.yaml", 2, "presets.qp-step.swing_time: must be finite"},
      {"run -q -t 0.2 -r {T}/height_negative.yaml", 2, "presets.qp-step.step_height: must be finite and > 0, got -0.03"},
      {"presets -r {T}/height_no_stepping.yaml", 2, "presets.qp.step_height: stepping is off in this preset"},
      {"run -q -r {R} -t 1 --fault torque-scale=1e-300", 2, "torque-scale = 1e-300: must be in [0.01, 10]"},
      {"run -q -t 0.2 -r {T}/contact_off.yaml", 2, "<flag contact=\"disable\"/>"},
      {"robot check {T}/contact_off.yaml", 2, "<flag contact=\"disable\"/>"},
      {"robot init {T}/contact_off.xml", 2, "<flag contact=\"disable\"/>"},
      {"run -q -t 0.2 -r {T}/floor_low.yaml", 2, "floor plane 'floor' lies at z = -1 m"},
      {"robot check {T}/floor_low.yaml", 2, "floor plane 'floor' lies at z = -1 m"},
      {"robot init {T}/motor_on_free.xml -o {T}/motor_on_free_init.yaml", 0, "wrote"},
      {"robot init {T}/servos_only.xml -o {T}/servos_only.yaml", 1, "which does not load as written"},
      {"robot init {T}/cycle.urdf -o {T}/cycle", 2, "0 root links (a cycle)"},
      {"robot init {T}/ghost_link.urdf -o {T}/ghost", 2, "joint 'ax' names link 'x', which does not exist"},
      {"robot init {T}/nan_inertia.urdf -o {T}/nan_inertia", 2, "no collision geometry below the base"},
      {"robot init {T}/mesh_nowhere.urdf -o {T}/mesh_nowhere", 2, "package://nopkg/x.stl (looked for"},
      {"robot init {T}/no_feet.urdf -o {T}/no_feet", 2, "no collision geometry below the base"},
      {"robot init {T}/no_feet.urdf -o {T}/no_feet --package-path {T}/none --armature nan", 2, "--armature"},
      {"run -q -r {R} -t 0x10", 2, "'0x10' is not a decimal number"},
      {"run -q -r {R} -t 0.3 --log-every 5", 2, "give --log FILE"},
      {"push-limit -r {R} -T 0.0015", 2, "not a whole number of physics steps"},
      {"fault-matrix -r {R} --stand 1e6", 2, "--stand"},
      {"push-sweep -r {R} -j -1", 2, "--jobs"},
      {"report-table -r {R} -j 1000", 2, "--jobs"},
      // an empty item of a list option is a typo, not an item less
      {"push-sweep -r {R} --directions 1 --durations 0.1,", 2, "--durations '0.1,': an empty item"},
      {"push-sweep -r {R} --directions 1 --presets qp,", 2, "--presets 'qp,': an empty item"},
      {"report-table -r {R} --presets ,qp", 2, "--presets ',qp': an empty item"},
      {"report-table -r {R} --durations 0.1,,1", 2, "--durations '0.1,,1': an empty item"},
      {"record -q -r {R} -t 0.2 --fps 5 --hide com, --frames-dir {T}/hide", 2,
       "--hide 'com,': an empty item"},
      // a script line's key given twice: the last value would win (a 997 N pull)
      {"view -r {R} --script {T}/drag_twice.txt", 2, "drag_twice.txt:2: drag: 'dx' given twice"},
      // one-foot phases shorter than a physics step: the foot never rose, or the COM jumped
      {"run -q -r {R} -t 3 --one-foot left,shift=1e-9,ramp=1e-9,lift-time=1e-9,hold=0", 2,
       "shift 1e-09 s is shorter than one physics step"},
      {"run -q -r {R} -t 3 --one-foot left,lift-time=0.0005", 2,
       "lift-time 0.0005 s is shorter than one physics step"},
      {"push-limit -r {R} -T 0.1 --one-foot left,ramp=1e-6", 2,
       "ramp 1e-06 s is shorter than one physics step"},
      // far below the keys' 1/8 a frame simulated the whole hour at once
      {"view -r {R} --frames 3 --slow-motion 1e-300", 2,
       "--slow-motion 1e-300: must be in [1/8, 64]"},
      {"view -r {R} --frames 3 --slow-motion 1000", 2, "--slow-motion 1000: must be in [1/8, 64]"},
      // outputs: a symlink loop, a pipe without a reader (opening it would wait for one), a
      // device or pipe where files are named after it (/dev/null.csv), a missing folder
      {"run -q -r {R} -t 0.2 --log {T}/loop_a", 5, "loop_a': Too many levels of symbolic links"},
      {"run -q -r {R} -t 0.2 --summary {T}/fifo.yaml", 5, "fifo.yaml': no reader on the pipe"},
      {"push-limit -r {R} -T 0.1 --step 1 --resolution 1 --max-factor 2 --json {T}/fifo.yaml", 5,
       "fifo.yaml': no reader on the pipe"},
      {"push-sweep -r {R} --durations 0.1,0.1 -o /dev/null", 2,
       "--out '/dev/null' is a device, pipe or socket"},
      {"push-sweep -r {R} --durations 0.1,0.1 -o {T}/fifo.yaml", 2, "is a device, pipe or socket"},
      {"report-table -r {R} --presets qp -o {T}/fifo.yaml", 2, "is a device, pipe or socket"},
      {"fault-matrix -r {R} -o {T}/fifo.yaml", 2, "is a device, pipe or socket"},
      {"record -r {R} -t 0.2 --fps 5 -o {T}/no_folder/v.mp4 --frames-dir {T}/no_folder", 5,
       "no_folder/v.mp4"},
      // a robot that never stands: no capacity, as push-limit says
      {"report-table -r {R} --durations 0.1 --presets qp --step 1 --resolution 1 --max-factor 2 "
       "-j 1 --fault floor-tilt=44", 1, "| DOES NOT STAND |"},
      {"push-sweep -r {R} --directions 1 --durations 0.1 --presets qp --step 1 --resolution 1 "
       "--max-factor 2 -j 1 --fault floor-tilt=44 --no-plot -o {T}/tilted", 1,
       "qp           0.1        DOES NOT STAND"},
      // commands
      {"fly", 2, "fly"},
      {"run -q -r {R} --no-such-option", 2, "--no-such-option"},
  };
  return cases;
}

// Commands that open OpenGL (record, view) run without LeakSanitizer under the sanitizers:
// Mesa's software driver leaves 112 bytes from code it has unloaded, which no suppression
// can name (docs/robustness.md); the other sanitizer checks stay on.
std::string LeakCheckFor(const std::string& args) {
  const bool gl = args.rfind("record", 0) == 0 || args.rfind("view", 0) == 0;
  return gl ? "ASAN_OPTIONS=detect_leaks=0 " : "";
}

class Hostile : public ::testing::TestWithParam<size_t> {};

TEST_P(Hostile, RefusedWithTheRightCodeAndAMessageNamingTheInput) {
  const Case& c = Cases()[GetParam()];
  const std::string args = Expand(c.args);
  // a hang is a failure too: no case may need more than a minute; in a subshell, so that a
  // case may send its stdout elsewhere (a full device) and its messages still come back
  const Outcome o =
      poise::testing::Shell("(" + LeakCheckFor(args) + "timeout 60 " + std::string(POISE_BINARY) +
                            " " + args + ")");
  EXPECT_EQ(o.code, c.code) << args << "\n" << o.output;
  EXPECT_NE(o.output.find(c.needle), std::string::npos) << args << "\n" << o.output;
}

INSTANTIATE_TEST_SUITE_P(Table, Hostile, ::testing::Range<size_t>(0, Cases().size()));

TEST(Hostile, TheTableHasAtLeastSixtyCases) { EXPECT_GE(Cases().size(), 60u); }

// The outputs are checked before the simulations, not after them: a folder, a folder that
// cannot be made; fault-matrix makes its output's folder as push-sweep does. With these
// coarse searches the nominal +y capacity is 0 N (the first step, the bound, fails), so a
// fault's share of it is none, not 0%.
TEST(Hostile, OutputsAreCheckedBeforeAnySimulation) {
  const std::string search = " --step 1 --resolution 1 --max-factor 2";
  const std::string dir = Files().dir();
  struct Check {
    std::string args;
    std::string file;   // the message names it
    std::string after;  // what the command prints once it simulates
  };
  for (const Check& c : std::vector<Check>{
           {"push-limit -r {R} --json {T}", dir + "': it is a directory", "capacity"},
           {"push-sweep -r {R} --directions 1 --durations 0.1 --presets qp -j 1 -o /proc/no-such/sw",
            "cannot create the folder of '/proc/no-such/sw.csv'", "searches"},
           {"report-table -r {R} --durations 0.1 --presets qp -j 1 -o /proc/no-such/t.md",
            "cannot create the folder of '/proc/no-such/t.md'", "searches"},
           {"fault-matrix -r {R} --stand 0.5 -j 1 -o /proc/no-such/m.md",
            "cannot create the folder of '/proc/no-such/m.md'", "faults,"}}) {
    const Outcome o = poise::testing::Shell("timeout 60 " + std::string(POISE_BINARY) + " " +
                                            Expand(c.args + search));
    EXPECT_EQ(o.code, 5) << c.args << "\n" << o.output;
    EXPECT_NE(o.output.find(c.file), std::string::npos) << c.args << "\n" << o.output;
    EXPECT_EQ(o.output.find(c.after), std::string::npos) << c.args << " simulated first\n" << o.output;
  }
  const std::string out = dir + "/matrix/made/m.md";
  const Outcome o = poise::testing::Shell(std::string(POISE_BINARY) + " fault-matrix -r " +
                                          poise::testing::DodoConfig() + " --stand 0.2 -T 0.1 -j 1" +
                                          search + " -o " + out);
  EXPECT_EQ(o.code, 0) << o.output;
  EXPECT_TRUE(fs::exists(out)) << o.output;
  EXPECT_TRUE(fs::exists(out + ".json")) << o.output;
  EXPECT_NE(o.output.find("| none (nominal) | yes"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find(" 0.0 N (0% of bound) |"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find(" 24.2 N (n/a: nominal 0) |"), std::string::npos) << o.output;
  EXPECT_EQ(o.output.find(" 24.2 N (0%) |"), std::string::npos) << o.output;
}

// A run stopped by SIGINT or SIGTERM leaves the outputs of an earlier run as they were (no
// truncated log beside a stale summary under their names), and its own log only as
// '.incomplete'.
TEST(Hostile, AnInterruptedRunLeavesNoCompleteLookingOutput) {
  for (const char* signal : {"INT", "TERM"}) {
    const std::string log = Files().dir() + "/interrupted_" + signal + ".csv";
    const std::string summary = Files().dir() + "/interrupted_" + signal + ".json";
    std::ofstream(log) << "old log\n";
    std::ofstream(summary) << "old summary\n";
    const Outcome o = poise::testing::Shell("timeout -s " + std::string(signal) + " 2 " +
                                            std::string(POISE_BINARY) + " run -q -t 600 -r " +
                                            poise::testing::DodoConfig() + " --log " + log +
                                            " --summary " + summary);
    EXPECT_EQ(o.code, 124) << signal << ": " << o.output;  // timeout's code: it was stopped
    EXPECT_EQ(poise::testing::ReadTextFile(log), "old log\n") << signal;
    EXPECT_EQ(poise::testing::ReadTextFile(summary), "old summary\n") << signal;
    EXPECT_TRUE(fs::exists(log + ".incomplete")) << signal;
  }
}

}  // namespace
