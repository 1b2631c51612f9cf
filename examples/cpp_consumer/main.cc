// The smallest program on poise's library facade: load a robot config, build its default
// controller and run it for one second of ticks on the robot standing still in its keyframe
// (the loop a real robot's thread would run, with the state held fixed). It checks what
// the facade promises: every tick computes, the controller is balancing once its settle
// phase is over, the torques are finite, and at rest the
// planned ground forces carry the robot's weight (to 1%). Exit 0 when all hold.

#include <cmath>
#include <cstdio>
#include <exception>

#include <poise/api/controller.h>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s ROBOT_CONFIG.yaml\n", argv[0]);
    return 2;
  }
  try {
    const poise::Robot robot(argv[1]);
    poise::Controller controller(robot);
    const Eigen::VectorXd q = robot.standing_q();
    const Eigen::VectorXd v = Eigen::VectorXd::Zero(robot.nv());
    Eigen::VectorXd tau(robot.nu());
    const int ticks = static_cast<int>(std::lround(1.0 / robot.timestep()));
    for (int k = 0; k < ticks; ++k) {
      const poise::Status s = controller.Compute(k * robot.timestep(), q, v, tau);
      if (s != poise::Status::kOk) {
        std::fprintf(stderr, "tick %d: %s\n", k, poise::ToString(s));
        return 1;
      }
      if (!tau.allFinite()) {
        std::fprintf(stderr, "tick %d: a torque is not finite\n", k);
        return 1;
      }
    }
    if (!controller.balancing()) {
      std::fprintf(stderr, "not balancing after 1 s\n");
      return 1;
    }
    double fz = 0;
    for (size_t i = 0; i < robot.contact_names().size(); ++i) {
      fz += controller.planned_wrenches()(6 * static_cast<Eigen::Index>(i) + 2);
    }
    const double weight = robot.mass() * 9.81;
    std::printf("%s, preset %s: %d ticks, planned vertical force %.3f N for a weight of %.3f N, "
                "largest torque %.3f N m\n",
                robot.name().c_str(), controller.preset().c_str(), ticks, fz, weight,
                tau.cwiseAbs().maxCoeff());
    if (std::abs(fz - weight) > 0.01 * weight) {
      std::fprintf(stderr, "the planned forces do not carry the weight\n");
      return 1;
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}
