// The contact creep `robot check` measures: Dodo as shipped (elliptic friction cones,
// impratio 10, hard solimp) against Dodo with MuJoCo's default contacts (pyramidal cones,
// impratio 1, default solimp, solref time constant 0.04 s, as many published models have).

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include <unistd.h>

#include "poise/config/robot_config.h"
#include "poise/mujoco/robot.h"
#include "poise/mujoco/robot_check.h"
#include "poise/sim/contact_creep.h"
#include "poise/sim/robot_presets.h"
#include "support/dodo.h"
#include "support/paths.h"

namespace poise::sim {
namespace {

// Dodo's model with the contact options of a model that was never tuned for friction.
const mujoco::Robot& SoftDodo() {
  static const mujoco::Robot robot = [] {
    std::string xml = testing::ReadTextFile(testing::SourcePath("models/dodo/dodo.xml"));
    const auto replace = [&xml](const std::string& from, const std::string& to) {
      const size_t at = xml.find(from);
      if (at == std::string::npos) throw std::runtime_error("dodo.xml has no '" + from + "'");
      xml.replace(at, from.size(), to);
    };
    replace("cone=\"elliptic\" impratio=\"10\"", "cone=\"pyramidal\" impratio=\"1\"");
    replace("tolerance=\"1e-10\"/>",
            "tolerance=\"1e-10\" o_solref=\"0.04 1\"><flag override=\"enable\"/></option>");
    config::RobotConfig config = config::LoadRobotConfig(testing::DodoConfig());
    // one file per test process: ctest runs this file's tests side by side
    config.model_path =
        testing::WriteTempFile("soft_dodo_" + std::to_string(getpid()) + ".xml", xml);
    return mujoco::Robot(config);
  }();
  return robot;
}

double CreepPerNewton(const mujoco::Robot& robot, double share) {
  return MeasureCreep(robot, FindPreset(robot, "qp"), share).per_newton;
}

TEST(ContactCreep, FrictionSoftnessComesFromTheModelsCone) {
  // pyramidal cones: friction as soft as the normal contact; elliptic: 1 / impratio
  EXPECT_EQ(SoftDodo().info().friction_softness, 1.0);
  EXPECT_DOUBLE_EQ(testing::Dodo().info().friction_softness, 0.1);
}

TEST(ContactCreep, IsLinearInTheLoad) {
  // MuJoCo's soft friction: the sliding speed is the tangential force times the contact's
  // regularisation over its damping, so doubling the load doubles the speed. The note
  // extrapolates with this from 5% of the weight to the bound; 10% covers the transient
  // the 1 s window still holds.
  const double half = CreepPerNewton(SoftDodo(), 0.025);
  const double full = CreepPerNewton(SoftDodo(), 0.05);
  ASSERT_GT(full, 0);
  EXPECT_NEAR(half / full, 1.0, 0.1);
}

TEST(ContactCreep, EllipticConesWithImpratioTenCreepTenTimesLess) {
  // impratio scales the friction rows' regularisation down by that factor (and Dodo's
  // harder solimp shrinks it further): at least the factor 10 the note's advice claims
  const double soft = CreepPerNewton(SoftDodo(), 0.05);
  const double hard = CreepPerNewton(testing::Dodo(), 0.05);
  EXPECT_GT(soft, 10 * hard) << "soft " << soft << " m/s/N, Dodo " << hard << " m/s/N";
}

bool HasCreepNote(const mujoco::Robot& robot) {
  mujoco::RobotReport report;
  ReportCreep(robot, &report);
  EXPECT_EQ(report.derived.size(), 1u);
  for (const mujoco::Finding& n : report.notes) {
    if (n.item == mujoco::CheckItem::kContactCreep) return true;
  }
  return false;
}

TEST(ContactCreep, RobotCheckNotesCreepOnlyWhereItEatsIntoTheSlipCriterion) {
  // soft Dodo slides about 5 mm in 1 s at its sustained bound, Dodo well under 0.1 mm
  EXPECT_TRUE(HasCreepNote(SoftDodo()));
  EXPECT_FALSE(HasCreepNote(testing::Dodo()));
}

TEST(ContactCreep, RefusesALoadShareOutsideItsRange) {
  const control::Preset preset = FindPreset(testing::Dodo(), "qp");
  EXPECT_THROW(MeasureCreep(testing::Dodo(), preset, 0.0), std::invalid_argument);
  EXPECT_THROW(MeasureCreep(testing::Dodo(), preset, 0.6), std::invalid_argument);
  EXPECT_THROW(MeasureCreep(testing::Dodo(), preset, std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace poise::sim
