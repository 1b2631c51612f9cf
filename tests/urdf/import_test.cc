// URDF import (poise/urdf/import.h) on synthetic URDFs, one for each thing published
// descriptions leave to their user, and on the shared public ones.

#include "poise/urdf/import.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include <Eigen/Eigenvalues>
#include <mujoco/mujoco.h>

#include "poise/config/robot_config.h"
#include "poise/mujoco/foot_geometry.h"
#include "poise/mujoco/model.h"
#include "poise/mujoco/robot.h"
#include "poise/mujoco/robot_check.h"
#include "poise/sim/push.h"
#include "poise/sim/push_limit.h"
#include "poise/sim/robot_presets.h"
#include "poise/sim/runner.h"
#include "poise/urdf/inertia.h"
#include "poise/urdf/meshes.h"
#include "support/paths.h"
#include "urdf/biped_urdf.h"

namespace poise::urdf {
namespace {

namespace fs = std::filesystem;

// A fresh folder for one test.
fs::path Scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() /
                       ("poise-urdf-" + std::to_string(getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

bool HasNote(const ImportReport& r, const std::string& part) {
  for (const std::string& n : r.notes) {
    if (n.find(part) != std::string::npos) return true;
  }
  return false;
}

// Imports the URDF text written to dir/urdf/robot.urdf into dir/out.
ImportReport Import(const fs::path& dir, const std::string& urdf, ImportOptions o = {}) {
  const fs::path file = dir / "urdf" / "robot.urdf";
  testing::WriteFile(file, urdf);
  o.urdf = file.string();
  o.output_dir = (dir / "out").string();
  return ImportUrdf(o);
}

// The config `poise robot init` writes beside an imported scene.
config::RobotConfig ConfigOf(const ImportReport& r) {
  const std::string yaml = mujoco::InitialConfig(r.scene, fs::path(r.scene).filename().string());
  return config::ParseRobotConfig(yaml, r.config);
}

// The imported robot passes `robot check` (no problem), its legs can collide with each
// other, it stands `seconds` with qp, and it recovers from 0.1 s pushes at 60% of its ankle
// bound along +-x and +-y (issue 17's floor for imported robots).
void ExpectChecksStandsAndTakesSixtyPercent(const ImportReport& r, double seconds) {
  const config::RobotConfig config = ConfigOf(r);
  const mujoco::RobotReport report = mujoco::CheckRobot(config);
  for (const mujoco::Finding& p : report.problems) ADD_FAILURE() << p.message;
  const mujoco::Robot robot(config);
  EXPECT_TRUE(robot.LegsCanCollide());
  sim::RunOptions stand;
  stand.duration = seconds;
  sim::Runner still(robot, sim::FindPreset(robot, "qp"), stand);
  still.Run();
  EXPECT_FALSE(still.Summary().fell);
  sim::PushLimitOptions sixty;
  sixty.step_fraction = sixty.resolution_fraction = sixty.max_factor = 0.6;
  for (const Eigen::Vector3d& dir : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(-1, 0, 0),
                                    Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, -1, 0)}) {
    sim::PushTrial trial;
    trial.direction = dir;
    const sim::PushLimitResult limit =
        sim::MeasurePushLimit(robot, sim::FindPreset(robot, "qp"), trial, sixty);
    EXPECT_GE(limit.share, 0.6 - 1e-9) << dir.transpose() << ": " << limit.limited_by;
  }
}

TEST(UrdfImport, ABipedWithoutAFloatingBaseBecomesAFreeStandingScene) {
  const ImportReport r = Import(Scratch("plain"), testing::MakeBipedUrdf({}));
  const mujoco::ModelPtr model = mujoco::LoadModel(r.scene);
  const mjModel* m = model.get();
  // a free joint on the root link, first
  ASSERT_GE(m->njnt, 1);
  EXPECT_EQ(m->jnt_type[0], mjJNT_FREE);
  EXPECT_STREQ(mj_id2name(m, mjOBJ_BODY, m->jnt_bodyid[0]), "pelvis");
  EXPECT_TRUE(HasNote(r, "floating base"));
  // the sole frames on fixed joints are bodies still
  EXPECT_GE(mj_name2id(m, mjOBJ_BODY, "left_sole"), 0);
  EXPECT_GE(mj_name2id(m, mjOBJ_BODY, "right_sole"), 0);
  // the whole mass: 6 + 2 x (0.3 + 0.3 + 1.5 + 1.0 + 0.3 + 0.4) kg
  double mass = 0;
  for (int b = 0; b < m->nbody; ++b) mass += m->body_mass[b];
  EXPECT_NEAR(mass, 13.6, 1e-9);
  // a motor per joint with the effort limit as its range, and the URDF's damping
  ASSERT_EQ(m->nu, 12);
  for (int a = 0; a < m->nu; ++a) {
    EXPECT_EQ(m->actuator_ctrllimited[a], 1);
    EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[2 * a + 1], 60);
    const int dof = m->jnt_dofadr[m->actuator_trnid[2 * a]];
    EXPECT_DOUBLE_EQ(m->dof_damping[dof], 0.05);
    EXPECT_DOUBLE_EQ(m->dof_frictionloss[dof], 0.02);
    EXPECT_GT(m->dof_armature[dof], 0);
  }
  // a floor, a light, elliptic cones; the keyframe on the floor
  EXPECT_GE(mj_name2id(m, mjOBJ_GEOM, "floor"), 0);
  EXPECT_EQ(m->nlight, 1);
  EXPECT_EQ(m->opt.cone, mjCONE_ELLIPTIC);
  ASSERT_EQ(m->nkey, 1);
  mujoco::DataPtr data = mujoco::MakeData(m);
  mj_resetDataKeyframe(m, data.get(), 0);
  mj_forward(m, data.get());
  EXPECT_NEAR(mujoco::LowestCollisionPoint(m, data.get()), 0.0, 1e-9);
  EXPECT_EQ(r.left_foot, "left_foot");
  EXPECT_EQ(r.right_foot, "right_foot");
}

TEST(UrdfImport, TheImportedBipedBalancesAndTakesAPush) {
  const ImportReport r = Import(Scratch("balance"), testing::MakeBipedUrdf({}));
  const mujoco::Robot robot(ConfigOf(r));
  // the legs can hit each other, not themselves or the trunk
  EXPECT_TRUE(robot.LegsCanCollide());
  const mujoco::RobotReport report = mujoco::CheckRobot(ConfigOf(r));
  for (const mujoco::Finding& p : report.problems) ADD_FAILURE() << p.message;
  // 20 s standing, then a push of 60% of the ankle bound along x for 0.1 s (the figure
  // issue 17 asks of imported robots)
  sim::RunOptions stand;
  stand.duration = 20;
  sim::Runner still(robot, sim::FindPreset(robot, "qp"), stand);
  still.Run();
  EXPECT_FALSE(still.Summary().fell);
  EXPECT_LT(still.Summary().max_foot_slip, 0.002);
  // a coarse search (0.3, 0.6, 0.9 of the bound) along x and y
  sim::PushLimitOptions coarse;
  coarse.step_fraction = 0.3;
  coarse.resolution_fraction = 0.3;
  coarse.max_factor = 0.95;
  for (const Eigen::Vector3d& dir : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0)}) {
    sim::PushTrial trial;
    trial.direction = dir;
    const sim::PushLimitResult limit = sim::MeasurePushLimit(robot, sim::FindPreset(robot, "qp"), trial, coarse);
    EXPECT_GE(limit.share, 0.6 - 1e-9) << dir.transpose() << ": " << limit.limited_by;
  }
}

// Joints without an effort limit get unlimited motors, which the import and `robot check`
// both say.
TEST(UrdfImport, JointsWithoutAnEffortLimitAreSaidToBeUnlimited) {
  testing::BipedUrdf b;
  b.effort = 0;
  const ImportReport r = Import(Scratch("effort"), testing::MakeBipedUrdf(b));
  EXPECT_TRUE(HasNote(r, "12 joints without an effort limit"));
  const mujoco::RobotReport report = mujoco::CheckRobot(ConfigOf(r));
  bool said = false;
  for (const mujoco::Finding& n : report.notes) said |= n.item == mujoco::CheckItem::kUnlimitedTorque;
  EXPECT_TRUE(said);
}

// A visual mesh that is not shipped does not matter: the scene has collision geometry only.
TEST(UrdfImport, MissingVisualMeshesAreNoError) {
  testing::BipedUrdf b;
  b.pelvis_visual_mesh = "package://biped_pkg/meshes/not_shipped.stl";
  const ImportReport r = Import(Scratch("visual"), testing::MakeBipedUrdf(b));
  EXPECT_TRUE(r.missing_meshes.empty());
  EXPECT_EQ(mujoco::LoadModel(r.scene)->nmesh, 0);
}

// A given pose instead of the zero pose: the knees bent, lowered onto the floor; a joint
// that does not exist or a value out of its range is refused, naming it.
TEST(UrdfImport, AGivenPoseIsTheKeyframeOnTheFloor) {
  ImportOptions o;
  o.pose = {{"left_knee", 0.4}, {"right_knee", 0.4}, {"left_hip_pitch", -0.2},
            {"right_hip_pitch", -0.2}, {"left_ankle_pitch", -0.2}, {"right_ankle_pitch", -0.2}};
  const ImportReport r = Import(Scratch("pose"), testing::MakeBipedUrdf({}), o);
  EXPECT_TRUE(HasNote(r, "the keyframe sets 6 joints as --pose gives"));
  const mujoco::ModelPtr model = mujoco::LoadModel(r.scene);
  const mjModel* m = model.get();
  mujoco::DataPtr data = mujoco::MakeData(m);
  mj_resetDataKeyframe(m, data.get(), 0);
  EXPECT_DOUBLE_EQ(data->qpos[m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "left_knee")]], 0.4);
  mj_forward(m, data.get());
  EXPECT_NEAR(mujoco::LowestCollisionPoint(m, data.get()), 0.0, 1e-9);
  o.force = true;
  o.pose = {{"left_elbow", 0.1}};
  EXPECT_THROW(
      {
        try {
          Import(Scratch("pose"), testing::MakeBipedUrdf({}), o);
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("no revolute or prismatic joint 'left_elbow'"), std::string::npos);
          throw;
        }
      },
      std::invalid_argument);
  o.pose = {{"left_knee", -0.5}};
  EXPECT_THROW(Import(Scratch("pose"), testing::MakeBipedUrdf({}), o), std::invalid_argument);
}

TEST(UrdfImport, AWorldLinkWeldedToTheRootIsMadeFloating) {
  testing::BipedUrdf b;
  b.world_link = true;
  const ImportReport r = Import(Scratch("world"), testing::MakeBipedUrdf(b));
  const mujoco::ModelPtr model = mujoco::LoadModel(r.scene);
  EXPECT_EQ(model->jnt_type[0], mjJNT_FREE);
  EXPECT_STREQ(mj_id2name(model.get(), mjOBJ_JOINT, 0), "weld");
  EXPECT_TRUE(HasNote(r, "fixed joint 'weld' from 'world' to 'pelvis' is made floating"));
}

TEST(UrdfImport, InertialsMuJoCoRefusesAreRepairedAndReportedByLink) {
  testing::BipedUrdf b;
  b.zero_mass_link = b.negative_moment = b.triangle_violated = b.no_inertial_link = true;
  const ImportReport r = Import(Scratch("inertia"), testing::MakeBipedUrdf(b));
  EXPECT_TRUE(HasNote(r, "link 'left_hip_yaw_link': mass 0 kg"));
  EXPECT_TRUE(HasNote(r, "link 'left_shin': principal moments"));
  EXPECT_TRUE(HasNote(r, "not all positive"));
  EXPECT_TRUE(HasNote(r, "link 'right_shin': principal moments"));
  EXPECT_TRUE(HasNote(r, "break A + B >= C"));
  EXPECT_TRUE(HasNote(r, "link 'right_hip_yaw_link' moves but has no <inertial>"));
  // and MuJoCo takes it (the shins' masses kept)
  const mujoco::ModelPtr model = mujoco::LoadModel(r.scene);
  EXPECT_DOUBLE_EQ(model->body_mass[mj_name2id(model.get(), mjOBJ_BODY, "left_shin")], 1.0);
}

TEST(UrdfInertia, ARepairMakesMomentsPositiveAndTriangularAndLeavesValidOnesAlone) {
  const Inertial stand_in = SphereInertial(0.01, 0.01);
  Inertial box;
  box.mass = 2;
  box.inertia = Eigen::Vector3d(0.02, 0.03, 0.04).asDiagonal();
  EXPECT_FALSE(RepairInertial(box, stand_in).has_value());
  // a rotated matrix with one negative moment
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  Inertial bad = box;
  bad.inertia = R * Eigen::Vector3d(-0.01, 0.03, 0.04).asDiagonal() * R.transpose();
  const auto fixed = RepairInertial(bad, stand_in);
  ASSERT_TRUE(fixed.has_value());
  const Eigen::Vector3d moments =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(fixed->fixed.inertia).eigenvalues();
  EXPECT_GT(moments(0), 0);
  EXPECT_GE(moments(0) + moments(1), moments(2) * (1 - 1e-9));
  // the principal axes kept: the largest moment's axis is the original's
  EXPECT_NEAR(std::abs((fixed->fixed.inertia * R.col(2)).normalized().dot(R.col(2))), 1.0, 1e-9);
  EXPECT_EQ(fixed->fixed.mass, 2);
  // mass 0 or NaN: the stand-in
  Inertial none = box;
  none.mass = 0;
  EXPECT_EQ(RepairInertial(none, stand_in)->fixed.mass, 0.01);
  none.mass = std::nan("");
  EXPECT_EQ(RepairInertial(none, stand_in)->fixed.mass, 0.01);
}

// The feet's meshes by `package://biped_pkg/meshes/foot.stl`.
testing::BipedUrdf PackageFeet() {
  testing::BipedUrdf b;
  b.foot_mesh = "package://biped_pkg/meshes/foot.stl";
  return b;
}

TEST(UrdfImport, PackageMeshesAreFoundByTheRosConventionOrAPackagePath) {
  // ROS's layout: the URDF in biped_pkg/urdf, the mesh in biped_pkg/meshes
  const fs::path ros = Scratch("ros") / "biped_pkg";
  testing::WriteFile(ros / "meshes" / "foot.stl", testing::BoxStlBinary(0.18, 0.09, 0.03));
  const ImportReport r = Import(ros, testing::MakeBipedUrdf(PackageFeet()));
  EXPECT_FALSE(HasNote(r, "converted"));
  EXPECT_TRUE(fs::exists(fs::path(r.scene).parent_path() / "meshes" / "foot.stl"));
  // the scene's meshes are beside it, by relative path
  const mujoco::ModelPtr model = mujoco::LoadModel(r.scene);
  EXPECT_EQ(model->nmesh, 1);

  // elsewhere: named with where it looked, then found through --package-path
  const fs::path away = Scratch("away");
  try {
    Import(away, testing::MakeBipedUrdf(PackageFeet()));
    ADD_FAILURE() << "a missing mesh was not an error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("package://biped_pkg/meshes/foot.stl"), std::string::npos) << what;
    EXPECT_NE(what.find((away / "urdf" / "biped_pkg" / "meshes" / "foot.stl").string()), std::string::npos) << what;
    EXPECT_NE(what.find("--skip-missing-meshes"), std::string::npos) << what;
  }
  ImportOptions o;
  o.package_paths = {(ros.parent_path()).string()};
  o.force = true;
  const ImportReport found = Import(away, testing::MakeBipedUrdf(PackageFeet()), o);
  EXPECT_EQ(found.left_foot, "left_foot");
}

TEST(UrdfImport, AFootOnAMeshStandsOnABoxUnderItsSole) {
  const fs::path ros = Scratch("meshfoot") / "biped_pkg";
  testing::WriteFile(ros / "meshes" / "foot.stl", testing::BoxStlBinary(0.18, 0.09, 0.03));
  const ImportReport r = Import(ros, testing::MakeBipedUrdf(PackageFeet()));
  EXPECT_TRUE(HasNote(r, "foot 'left_foot' stands on a mesh: a 0.18 x 0.09 m box"));
  const mujoco::ModelPtr model = mujoco::LoadModel(r.scene);
  const mjModel* m = model.get();
  const int box = mj_name2id(m, mjOBJ_GEOM, "left_foot_sole");
  ASSERT_GE(box, 0);
  EXPECT_TRUE(mujoco::TouchesFloor(m, box));
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_type[g] == mjGEOM_MESH) {
      EXPECT_FALSE(mujoco::TouchesFloor(m, g)) << g;
    }
  }
  // the sole poise derives is the mesh's: 0.18 x 0.09 m
  const mujoco::Robot robot(ConfigOf(r));
  EXPECT_NEAR(2 * robot.info().contacts[0].sole.half_length, 0.18, 1e-6);
  EXPECT_NEAR(2 * robot.info().contacts[0].sole.half_width, 0.09, 1e-6);
}

TEST(UrdfImport, MissingMeshesCanBeLeftOutAndTheFeetThatLostThemAreSaid) {
  testing::BipedUrdf b;
  b.foot_mesh = "meshes/absent_foot.stl";
  ImportOptions o;
  o.skip_missing_meshes = true;
  // without its feet's shapes the biped has no collision geometry low enough: found feet
  // would be the shins, and that is said
  const ImportReport r = Import(Scratch("missing"), testing::MakeBipedUrdf(b), o);
  ASSERT_EQ(r.missing_meshes.size(), 2u);
  EXPECT_NE(r.missing_meshes[0].find("meshes/absent_foot.stl"), std::string::npos);
  EXPECT_EQ(r.links_without_collision, (std::vector<std::string>{"left_foot", "right_foot"}));
  // below them only the sole frames: the ends of the legs
  EXPECT_EQ(r.leg_ends_without_collision, r.links_without_collision);
  EXPECT_NE(r.left_foot, "left_foot");
}

// What MuJoCo 2.2.2 does not read, COLLADA and ASCII STL, is converted to binary STL.
TEST(UrdfImport, ColladaAndAsciiStlMeshesAreConvertedOrTheMissingConverterIsNamed) {
  const fs::path ros = Scratch("dae") / "biped_pkg";
  testing::WriteFile(ros / "meshes" / "foot.stl", testing::BoxStl(0.18, 0.09, 0.03));
  // a COLLADA file made by the converter itself
  const std::string make = MeshConverter() + " export " + (ros / "meshes" / "foot.stl").string() +
                           " " + (ros / "meshes" / "foot.dae").string() + " > /dev/null 2>&1";
  if (std::system(make.c_str()) != 0) GTEST_SKIP() << "no mesh converter (assimp-utils) to make a .dae";
  {
    const ImportReport ascii = Import(ros, testing::MakeBipedUrdf(PackageFeet()));
    EXPECT_TRUE(HasNote(ascii, "'package://biped_pkg/meshes/foot.stl' converted to binary STL"));
    EXPECT_TRUE(MujocoReadsMesh((fs::path(ascii.scene).parent_path() / "meshes" / "foot.stl").string()));
    fs::remove_all(fs::path(ascii.scene).parent_path());
  }
  testing::BipedUrdf b;
  b.foot_mesh = "package://biped_pkg/meshes/foot.dae";
  const ImportReport r = Import(ros, testing::MakeBipedUrdf(b));
  EXPECT_TRUE(HasNote(r, "'package://biped_pkg/meshes/foot.dae' converted to binary STL"));
  EXPECT_TRUE(fs::exists(fs::path(r.scene).parent_path() / "meshes" / "foot.stl"));
  const mujoco::Robot robot(ConfigOf(r));
  EXPECT_NEAR(2 * robot.info().contacts[0].sole.half_length, 0.18, 1e-4);

  // without the converter: a message that says what to install
  setenv("POISE_ASSIMP", "/nonexistent/assimp", 1);
  ImportOptions o;
  o.force = true;
  try {
    Import(ros, testing::MakeBipedUrdf(b), o);
    ADD_FAILURE() << "a .dae without a converter was not an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("assimp-utils"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("foot.dae"), std::string::npos) << e.what();
  }
  unsetenv("POISE_ASSIMP");
}

TEST(UrdfImport, BadUrdfsAreErrorsThatNameWhatIsWrong) {
  const fs::path dir = Scratch("bad");
  const auto error = [&](const std::string& urdf) {
    try {
      Import(dir, urdf);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("<robot name='x'><link name='a'/").find("not XML"), std::string::npos);
  EXPECT_NE(error("<mujoco/>").find("not <robot>"), std::string::npos);
  EXPECT_NE(error("<robot><link name='a'/><link name='b'/></robot>").find("2 root links (a, b)"),
            std::string::npos);
  EXPECT_NE(error("<robot><link name='a'/><joint name='j' type='fixed'><parent link='a'/>"
                  "<child link='c'/></joint></robot>")
                .find("joint 'j' names link 'c', which does not exist"),
            std::string::npos);
  EXPECT_NE(error("<robot><link name='a'/><link name='a'/></robot>").find("two links named 'a'"),
            std::string::npos);
  // a second import into the same folder needs force
  ImportOptions o;
  Import(dir, testing::MakeBipedUrdf({}), o);
  EXPECT_NE(error(testing::MakeBipedUrdf({})).find("exists (use --force"), std::string::npos);
  o.urdf = (dir / "none.urdf").string();
  o.output_dir = (dir / "none").string();
  try {
    ImportUrdf(o);
    ADD_FAILURE();
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("none.urdf"), std::string::npos) << e.what();
  }
}

// Classes of robots the import must serve, generated: a small one and a large one (half
// and twice the biped's size), a heavy one, one whose legs hang from a pelvis below a
// trunk on a waist joint with arms (the legs then meet below the base), and one on mesh
// feet scaled by the URDF. Each imports, passes `robot check`, stands 5 s and recovers
// from 0.1 s pushes at 60% of its ankle bound along +-x and +-y.
TEST(UrdfImport, GeneratedRobotClassesImportStandAndTakePushes) {
  struct Variant {
    std::string name;
    testing::BipedUrdf urdf;
  };
  std::vector<Variant> variants;
  variants.push_back({"small", {}});
  variants.back().urdf.scale = 0.5;
  variants.push_back({"large", {}});
  variants.back().urdf.scale = 2.0;
  variants.push_back({"heavy", {}});
  variants.back().urdf.mass_scale = 2.5;
  variants.push_back({"waist_and_arms", {}});
  variants.back().urdf.waist = variants.back().urdf.arms = true;
  variants.push_back({"mesh_feet", {}});
  variants.back().urdf.scale = 1.5;
  variants.back().urdf.foot_mesh = "package://biped_pkg/meshes/foot.stl";
  for (const Variant& v : variants) {
    SCOPED_TRACE(v.name);
    const fs::path dir = Scratch("class_" + v.name) / "biped_pkg";
    testing::WriteFile(dir / "meshes" / "foot.stl", testing::BoxStlBinary(0.18, 0.09, 0.03));
    const ImportReport r = Import(dir, testing::MakeBipedUrdf(v.urdf));
    EXPECT_EQ(r.left_foot, "left_foot");
    ExpectChecksStandsAndTakesSixtyPercent(r, 5);
  }
}

// The public URDFs of ../shared/robots_urdf, as users bring them: each imports (the OP3 going
// on without the five meshes its snapshot lacks), passes `robot check`, stands 20 s and
// recovers from a 0.1 s push at 60% of its ankle bound along +-x and +-y (the README's
// robot table has the full searches).
TEST(SharedUrdfs, EachImportsChecksStandsAndTakesPushesOfSixtyPercentOfItsBound) {
  const fs::path shared = fs::path(testing::SharedDir()) / "robots_urdf";
  if (!fs::exists(shared)) GTEST_SKIP() << "shared URDFs absent: " << shared;
  struct Case {
    std::string name, urdf;
    bool skip_missing;
  };
  const Case cases[] = {
      {"booster_t1", "booster_t1/T1/T1_serial.urdf", false},
      {"unitree_g1", "unitree_g1/g1_description/g1_29dof_rev_1_0.urdf", false},
      {"robotis_op3", "robotis_op3/op3_description/urdf/robotis_op3.urdf", true},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    ImportOptions o;
    o.urdf = (shared / c.urdf).string();
    o.output_dir = (Scratch("shared") / c.name).string();
    o.skip_missing_meshes = c.skip_missing;
    const ImportReport r = ImportUrdf(o);
    EXPECT_TRUE(r.leg_ends_without_collision.empty());
    ExpectChecksStandsAndTakesSixtyPercent(r, 20);
  }
}

}  // namespace
}  // namespace poise::urdf
