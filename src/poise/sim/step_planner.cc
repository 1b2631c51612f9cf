#include "poise/sim/step_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace poise::sim {

SwingPoint EvaluateSwing(const SwingPlan& plan, double t) {
  const double s = std::clamp((t - plan.lift_off) / plan.duration, 0.0, 1.0);
  const double T = plan.duration;
  // horizontal (and the start-to-target line): the quintic 10 s^3 - 15 s^4 + 6 s^5
  const double q = s * s * s * (10 + s * (-15 + 6 * s));
  const double dq = 30 * s * s * (1 - s) * (1 - s) / T;
  const double ddq = 60 * s * (1 - s) * (1 - 2 * s) / (T * T);
  // the rise: h 16 s^2 (1 - s)^2
  const double b = SwingRiseShare(s);
  const double db = 32 * s * (1 - s) * (1 - 2 * s) / T;
  const double ddb = 32 * (1 - 6 * s + 6 * s * s) / (T * T);
  const Eigen::Vector3d d = plan.target - plan.start;
  SwingPoint p;
  p.position = plan.start + q * d + Eigen::Vector3d(0, 0, plan.height * b);
  if (s > 0 && s < 1) {
    p.velocity = dq * d + Eigen::Vector3d(0, 0, plan.height * db);
    p.acceleration = ddq * d + Eigen::Vector3d(0, 0, plan.height * ddb);
  }
  return p;
}

double SwingTime(double travel, double reach, double nominal) {
  const double share = reach > 0 ? std::sqrt(std::max(travel, 0.0) / reach) : 1.0;
  return nominal * std::clamp(share, kMinSwingShare, 1.0);
}

void SmoothFollower::Step(double goal, double dt, double max_accel, double max_speed) {
  if (!(dt > 0)) return;
  const double e = goal - value;
  const double s = e >= 0 ? 1.0 : -1.0;
  // the speed at the end of this tick from which braking at max_accel stops on the goal: with
  // the trapezoid step, the distance left after the tick, s e - (v + v') dt / 2, is v'^2 / 2a
  const double a = max_accel;
  const double left = s * e - 0.5 * s * speed * dt;
  double want = left > 0 ? -0.5 * a * dt + std::sqrt(0.25 * a * a * dt * dt + 2 * a * left) : 0.0;
  want = s * std::min(want, max_speed);
  acceleration = std::clamp((want - speed) / dt, -a, a);
  const double next = speed + acceleration * dt;
  value += 0.5 * (speed + next) * dt;
  speed = next;
  // arrived (or passed it at a crawl): at rest on the goal
  if ((goal - value) * e <= 0 && std::abs(speed) <= a * dt) {
    value = goal;
    speed = 0;
  }
}

Eigen::Vector2d PredictCapturePoint(const Eigen::Vector2d& xi, const Eigen::Vector2d& cop,
                                    const Eigen::Vector2d& push_offset, double w, double dt) {
  const double e = std::exp(w * std::max(dt, 0.0));
  return cop + (xi - cop) * e + push_offset * (e - 1);
}

SoleRect SoleRectOf(const control::ContactState& contact, const math::SoleLimits& sole,
                    double margin) {
  SoleRect s;
  s.centre = contact.p_WC.head<2>();
  const Eigen::Vector2d x(contact.R_WC(0, 0), contact.R_WC(1, 0));
  s.axis = x.norm() > 1e-9 ? Eigen::Vector2d(x.normalized()) : Eigen::Vector2d::UnitX();
  s.half_length = margin * sole.half_length;
  s.half_width = margin * sole.half_width;
  return s;
}

void AppendCorners(const SoleRect& sole, std::vector<Eigen::Vector2d>* corners) {
  const Eigen::Vector2d side(-sole.axis.y(), sole.axis.x());
  for (const double a : {1.0, -1.0}) {
    for (const double b : {1.0, -1.0}) {
      corners->push_back(sole.centre + a * sole.half_length * sole.axis + b * sole.half_width * side);
    }
  }
}

Eigen::Vector2d NearestPointOnSole(const SoleRect& sole, const Eigen::Vector2d& p) {
  const Eigen::Vector2d side(-sole.axis.y(), sole.axis.x());
  const Eigen::Vector2d r = p - sole.centre;
  const double u = std::clamp(r.dot(sole.axis), -sole.half_length, sole.half_length);
  const double v = std::clamp(r.dot(side), -sole.half_width, sole.half_width);
  return sole.centre + u * sole.axis + v * side;
}

Eigen::Vector2d StepTarget(const Eigen::Vector2d& aim, const Eigen::Vector2d& stance,
                           const Eigen::Vector2d& outward, double min_separation, double reach) {
  Eigen::Vector2d r = aim - stance;
  // at least the standing separation out to the swing side: never towards the stance leg
  const double out = r.dot(outward);
  if (out < min_separation) r += (min_separation - out) * outward;
  if (r.norm() <= reach) return stance + r;
  // beyond reach: back along the line to the nearest allowed point, the standing
  // separation straight out (or to the reach's edge out there, if the separation exceeds it)
  const Eigen::Vector2d base = std::min(min_separation, reach) * outward;
  const Eigen::Vector2d d = r - base;
  // |base + l d| = reach for the largest l in [0, 1]
  const double a = d.squaredNorm(), b = 2 * base.dot(d), c = base.squaredNorm() - reach * reach;
  const double l = a > 0 ? std::clamp((-b + std::sqrt(std::max(0.0, b * b - 4 * a * c))) / (2 * a), 0.0, 1.0) : 0.0;
  return stance + base + l * d;
}

double PlannedStepReach(const control::SteppingParams& params, const control::LegGeometry& leg,
                        double com_height) {
  return kReachShare * control::StepReach(leg, params.crouch * com_height);
}

double PlannedLegLength(const control::LegGeometry& leg, double reach, double drop) {
  return std::hypot(0.5 * reach, leg.hip_height - drop);
}

double RestDrop(double hip_height, double length, double span, double max_drop) {
  if (!(span < length)) return max_drop;
  return std::clamp(hip_height - std::sqrt(length * length - span * span), 0.0, max_drop);
}

namespace {

// The sole's extent along u from its centre.
double Extent(const SoleRect& sole, const Eigen::Vector2d& u) {
  const Eigen::Vector2d side(-sole.axis.y(), sole.axis.x());
  return sole.half_length * std::abs(sole.axis.dot(u)) + sole.half_width * std::abs(side.dot(u));
}

}  // namespace

double SwingEdgeGain(const SoleRect& stance, const SoleRect& swing, double reach,
                     const Eigen::Vector2d& u) {
  const double before = std::max(stance.centre.dot(u) + Extent(stance, u),
                                 swing.centre.dot(u) + Extent(swing, u));
  // the stance sole's side axis, towards the swing foot; their distance along it
  Eigen::Vector2d out(-stance.axis.y(), stance.axis.x());
  if ((swing.centre - stance.centre).dot(out) < 0) out = -out;
  const double separation = std::min(std::max(0.0, (swing.centre - stance.centre).dot(out)), reach);
  // the farthest the swing sole's centre goes along u: the whole reach along u, or, where
  // that is not out far enough, on the separation's line at the reach
  Eigen::Vector2d r = reach * u;
  if (r.dot(out) < separation) {
    Eigen::Vector2d along = u - u.dot(out) * out;
    along = along.norm() > 1e-12 ? Eigen::Vector2d(along.normalized()) : Eigen::Vector2d::Zero();
    r = separation * out + std::sqrt(reach * reach - separation * separation) * along;
  }
  SoleRect landed = swing;
  landed.centre = stance.centre + r;
  const double after = std::max(stance.centre.dot(u) + Extent(stance, u),
                                landed.centre.dot(u) + Extent(landed, u));
  return std::max(0.0, after - before);
}

double StanceEdgeLoss(const SoleRect& stance, const SoleRect& swing, const Eigen::Vector2d& u) {
  return std::max(0.0, swing.centre.dot(u) + Extent(swing, u) -
                           (stance.centre.dot(u) + Extent(stance, u)));
}

double StepEdgeGain(const SoleRect& foot0, const SoleRect& foot1, double reach,
                    const Eigen::Vector2d& u) {
  return std::max(SwingEdgeGain(foot0, foot1, reach, u), SwingEdgeGain(foot1, foot0, reach, u));
}

double DistanceOutside(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p) {
  const size_t n = polygon.size();
  if (n < 3) {
    double best = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector2d& v : polygon) best = std::min(best, (p - v).norm());
    return n == 0 ? 0.0 : best;
  }
  double worst = -std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d a = polygon[i], b = polygon[(i + 1) % n];
    const Eigen::Vector2d e = (b - a).normalized();
    // counter-clockwise: the outward normal is the edge turned clockwise
    const Eigen::Vector2d out(e.y(), -e.x());
    worst = std::max(worst, (p - a).dot(out));
  }
  return worst;
}

int ChooseSwingFoot(const Eigen::Vector2d& foot0, const Eigen::Vector2d& foot1,
                    const Eigen::Vector2d& lateral, double half_width, const Eigen::Vector2d& xi) {
  const double l0 = foot0.dot(lateral), l1 = foot1.dot(lateral), lx = xi.dot(lateral);
  const int outer = l0 >= l1 ? 0 : 1, inner = 1 - outer;
  if (lx > std::max(l0, l1) + half_width) return outer;
  if (lx < std::min(l0, l1) - half_width) return inner;
  const int side = lx >= 0.5 * (l0 + l1) ? outer : inner;
  // the capture point mostly off to a side of the feet's midpoint: the foot on its side
  const Eigen::Vector2d mid = 0.5 * (foot0 + foot1);
  const Eigen::Vector2d ahead = xi - mid;
  const Eigen::Vector2d forward(lateral.y(), -lateral.x());
  if (std::abs(ahead.dot(lateral)) > std::abs(ahead.dot(forward))) return side;
  // otherwise along its direction: the foot farther behind
  const double s0 = (foot0 - mid).dot(ahead), s1 = (foot1 - mid).dot(ahead);
  if (std::abs(s0 - s1) < 1e-3 * ahead.norm() || ahead.norm() < 1e-9) return side;
  return s0 < s1 ? 0 : 1;
}

}  // namespace poise::sim
