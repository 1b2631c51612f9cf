#include "poise/mujoco/foot_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Geometry>

#include "poise/mujoco/model.h"

namespace poise::mujoco {

namespace {

// Support points within this height of the lowest one belong to the sole: 2 mm, or 2% of
// the foot's extent along the sole if more (a flat sole of several geoms, one of them
// misaligned by 0.01 rad, spreads by 2 mm over 0.2 m); a rounded heel or a toe clearly
// above it is excluded.
constexpr double kSoleTolerance = 0.002;       // m
constexpr double kSoleToleranceShare = 0.02;   // of the foot's extent

// The sole's height tolerance for support points whose horizontal extent (in the sole
// frame's x and y) spans lo..hi.
double SoleTolerance(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  return std::max(kSoleTolerance, kSoleToleranceShare * (hi - lo).maxCoeff());
}
// The sole band of a foot's support points seen from a frame (origin o, axes R): the
// points within the sole tolerance of the lowest along R's z, their bounding rectangle in
// R's x and y (about o), the band's height h_min above o, the lowest world z and the count.
// With around_origin the rectangles (the tolerance's and the band's) also hold o itself.
struct SoleBand {
  double h_min = std::numeric_limits<double>::infinity();
  Eigen::Vector2d lo, hi;
  double z_min = std::numeric_limits<double>::infinity();
  int points = 0;
};

SoleBand LowestBand(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& o,
                    const Eigen::Matrix3d& R, bool around_origin) {
  const Eigen::Vector2d seed =
      Eigen::Vector2d::Constant(around_origin ? 0.0 : std::numeric_limits<double>::infinity());
  SoleBand b;
  b.lo = seed;
  b.hi = -seed;
  for (const Eigen::Vector3d& p : points) {
    b.h_min = std::min(b.h_min, R.col(2).dot(p - o));
    const Eigen::Vector2d xy(R.col(0).dot(p - o), R.col(1).dot(p - o));
    b.lo = b.lo.cwiseMin(xy);
    b.hi = b.hi.cwiseMax(xy);
  }
  const double tolerance = SoleTolerance(b.lo, b.hi);
  b.lo = seed;
  b.hi = -seed;
  for (const Eigen::Vector3d& p : points) {
    if (R.col(2).dot(p - o) > b.h_min + tolerance) continue;
    const Eigen::Vector2d xy(R.col(0).dot(p - o), R.col(1).dot(p - o));
    b.lo = b.lo.cwiseMin(xy);
    b.hi = b.hi.cwiseMax(xy);
    b.z_min = std::min(b.z_min, p.z());
    ++b.points;
  }
  return b;
}

// Rim points sampled per cylinder end.
constexpr int kRimPoints = 16;

using RowMajor3d = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

bool InSubtree(const mjModel* m, int body, int root) {
  for (int b = body; b > 0; b = m->body_parentid[b]) {
    if (b == root) return true;
  }
  return root == 0;
}

bool Collides(const mjModel* m, int g) { return IsCollisionGeom(m, g); }

// Points of geom g (in W) that bound it from below; appended to *out.
void SupportPoints(const mjModel* m, const mjData* d, int g, std::vector<Eigen::Vector3d>* out) {
  const Eigen::Vector3d c = Eigen::Map<const Eigen::Vector3d>(d->geom_xpos + 3 * g);
  const Eigen::Matrix3d R = Eigen::Map<const RowMajor3d>(d->geom_xmat + 9 * g);
  const double* size = m->geom_size + 3 * g;
  const Eigen::Vector3d down(0, 0, -1);
  switch (m->geom_type[g]) {
    case mjGEOM_BOX:
      for (int i = 0; i < 8; ++i) {
        const Eigen::Vector3d corner((i & 1 ? 1 : -1) * size[0], (i & 2 ? 1 : -1) * size[1],
                                     (i & 4 ? 1 : -1) * size[2]);
        out->push_back(c + R * corner);
      }
      break;
    case mjGEOM_SPHERE:
      out->push_back(c + size[0] * down);
      break;
    case mjGEOM_ELLIPSOID:
      // the lowest point of the bounding sphere of its largest semi-axis
      out->push_back(c + std::max({size[0], size[1], size[2]}) * down);
      break;
    case mjGEOM_CAPSULE:
      for (int s : {-1, 1}) out->push_back(c + s * size[1] * R.col(2) + size[0] * down);
      break;
    case mjGEOM_CYLINDER:
      for (int s : {-1, 1}) {
        for (int k = 0; k < kRimPoints; ++k) {
          const double a = 2 * M_PI * k / kRimPoints;
          out->push_back(c + s * size[1] * R.col(2) +
                         size[0] * (std::cos(a) * R.col(0) + std::sin(a) * R.col(1)));
        }
      }
      break;
    case mjGEOM_MESH: {
      const int mesh = m->geom_dataid[g];
      const float* v = m->mesh_vert + 3 * m->mesh_vertadr[mesh];
      for (int k = 0; k < m->mesh_vertnum[mesh]; ++k) {
        out->push_back(c + R * Eigen::Vector3d(v[3 * k], v[3 * k + 1], v[3 * k + 2]));
      }
      break;
    }
    default:
      break;  // planes and height fields are not foot geometry
  }
}

struct FootPoints {
  std::vector<Eigen::Vector3d> points;
  int lowest_geom = -1;
};

FootPoints CollectPoints(const mjModel* m, const mjData* d, int foot_body) {
  FootPoints f;
  double lowest = std::numeric_limits<double>::infinity();
  for (int g = 0; g < m->ngeom; ++g) {
    if (!Collides(m, g) || !InSubtree(m, m->geom_bodyid[g], foot_body)) continue;
    const size_t first = f.points.size();
    SupportPoints(m, d, g, &f.points);
    for (size_t k = first; k < f.points.size(); ++k) {
      if (f.points[k].z() < lowest) {
        lowest = f.points[k].z();
        f.lowest_geom = g;
      }
    }
  }
  return f;
}

// The column of R nearest to v (largest |dot|), and the sign that points it along v.
int NearestAxis(const Eigen::Matrix3d& R, const Eigen::Vector3d& v, int skip, double* sign) {
  int best = -1;
  double best_dot = -1;
  for (int i = 0; i < 3; ++i) {
    if (i == skip) continue;
    const double dot = R.col(i).dot(v);
    if (std::abs(dot) > best_dot) {
      best_dot = std::abs(dot);
      best = i;
      *sign = dot >= 0 ? 1.0 : -1.0;
    }
  }
  return best;
}

}  // namespace

SoleGeometry DeriveSole(const mjModel* m, const mjData* d, int foot_body,
                        const Eigen::Vector3d& heading) {
  SoleGeometry s;
  const FootPoints f = CollectPoints(m, d, foot_body);
  if (f.points.empty()) return s;
  // reference frame: the lowest geom's if a box, else the foot body's
  const Eigen::Matrix3d R_WF = Eigen::Map<const RowMajor3d>(d->xmat + 9 * foot_body);
  const Eigen::Vector3d x_WF = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * foot_body);
  const Eigen::Matrix3d R_ref =
      m->geom_type[f.lowest_geom] == mjGEOM_BOX
          ? Eigen::Matrix3d(Eigen::Map<const RowMajor3d>(d->geom_xmat + 9 * f.lowest_geom))
          : R_WF;
  // z: the reference axis nearest to W's z; x: the remaining one nearest to the heading
  double sz = 1, sx = 1;
  const int iz = NearestAxis(R_ref, Eigen::Vector3d::UnitZ(), -1, &sz);
  const int ix = NearestAxis(R_ref, heading, iz, &sx);
  Eigen::Matrix3d R_WC;
  R_WC.col(2) = sz * R_ref.col(iz);
  R_WC.col(0) = sx * R_ref.col(ix);
  R_WC.col(1) = R_WC.col(2).cross(R_WC.col(0));
  // the lowest points along the normal, and their bounding rectangle
  const SoleBand b = LowestBand(f.points, Eigen::Vector3d::Zero(), R_WC, false);
  s.points = b.points;
  const Eigen::Vector2d mid = 0.5 * (b.lo + b.hi);
  const Eigen::Vector3d p_WC = mid.x() * R_WC.col(0) + mid.y() * R_WC.col(1) + b.h_min * R_WC.col(2);
  s.p_FC = R_WF.transpose() * (p_WC - x_WF);
  s.R_FC = R_WF.transpose() * R_WC;
  s.length = b.hi.x() - b.lo.x();
  s.width = b.hi.y() - b.lo.y();
  s.lowest_z = b.z_min;
  s.tilt_deg = std::acos(std::clamp(R_WC(2, 2), -1.0, 1.0)) * 180.0 / M_PI;
  return s;
}

SoleGeometry SoleAroundFrame(const mjModel* m, const mjData* d, int foot_body,
                             const Eigen::Vector3d& p_WC, const Eigen::Matrix3d& R_WC) {
  SoleGeometry s;
  const FootPoints f = CollectPoints(m, d, foot_body);
  if (f.points.empty()) return s;
  const Eigen::Matrix3d R_WF = Eigen::Map<const RowMajor3d>(d->xmat + 9 * foot_body);
  const Eigen::Vector3d x_WF = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * foot_body);
  const SoleBand b = LowestBand(f.points, p_WC, R_WC, true);
  s.points = b.points;
  s.p_FC = R_WF.transpose() * (p_WC - x_WF);
  s.R_FC = R_WF.transpose() * R_WC;
  s.length = 2 * std::min(-b.lo.x(), b.hi.x());
  s.width = 2 * std::min(-b.lo.y(), b.hi.y());
  s.lowest_z = b.z_min;
  s.tilt_deg = std::acos(std::clamp(R_WC(2, 2), -1.0, 1.0)) * 180.0 / M_PI;
  return s;
}

std::string FootCollisionGeoms(const mjModel* m, int foot_body, int geom_type, bool floor_only) {
  std::string names;
  for (int g = 0; g < m->ngeom; ++g) {
    if (!Collides(m, g) || !InSubtree(m, m->geom_bodyid[g], foot_body)) continue;
    if (geom_type >= 0 && m->geom_type[g] != geom_type) continue;
    if (floor_only && !TouchesFloor(m, g)) continue;
    const char* name = mj_id2name(m, mjOBJ_GEOM, g);
    names += (names.empty() ? "'" : ", '") +
             (name && *name ? std::string(name) : "#" + std::to_string(g)) + "'";
  }
  return names;
}

std::string JointsBelowFoot(const mjModel* m, int foot_body) {
  // the joints of every body between a collision geom's body and the foot body
  std::vector<bool> between(m->njnt, false);
  for (int g = 0; g < m->ngeom; ++g) {
    if (!Collides(m, g) || !InSubtree(m, m->geom_bodyid[g], foot_body)) continue;
    for (int b = m->geom_bodyid[g]; b != foot_body && b > 0; b = m->body_parentid[b]) {
      for (int j = 0; j < m->body_jntnum[b]; ++j) between[m->body_jntadr[b] + j] = true;
    }
  }
  std::string names;
  for (int j = 0; j < m->njnt; ++j) {
    if (!between[j]) continue;
    const char* name = mj_id2name(m, mjOBJ_JOINT, j);
    names += (names.empty() ? "'" : ", '") +
             (name && *name ? std::string(name) : "#" + std::to_string(j)) + "'";
  }
  return names;
}

bool IsCollisionGeom(const mjModel* m, int g) {
  if (m->geom_contype[g] != 0 || m->geom_conaffinity[g] != 0) return true;
  for (int p = 0; p < m->npair; ++p) {
    if (m->pair_geom1[p] == g || m->pair_geom2[p] == g) return true;
  }
  return false;
}

double GeomFriction(const mjModel* m, int g) {
  double mu = -1;
  for (int p = 0; p < m->npair; ++p) {
    if (m->pair_geom1[p] == g || m->pair_geom2[p] == g) mu = std::max(mu, m->pair_friction[5 * p]);
  }
  return mu >= 0 ? mu : m->geom_friction[3 * g];
}

Eigen::Vector3d BaseHeading(const mjData* d, int base_body) {
  const Eigen::Matrix3d R = Eigen::Map<const RowMajor3d>(d->xmat + 9 * base_body);
  // below this horizontal length the axis is taken as vertical
  constexpr double kMinHorizontal = 0.1;
  Eigen::Vector3d x(R(0, 0), R(1, 0), 0.0);
  if (x.norm() >= kMinHorizontal) return x.normalized();
  const Eigen::Vector3d y(R(0, 1), R(1, 1), 0.0);
  if (y.norm() >= kMinHorizontal) return Eigen::Vector3d(y.y(), -y.x(), 0.0).normalized();
  return Eigen::Vector3d::UnitX();
}

double LowestCollisionPoint(const mjModel* m, const mjData* d) {
  std::vector<Eigen::Vector3d> points;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] == 0 || !Collides(m, g)) continue;
    SupportPoints(m, d, g, &points);
  }
  double z = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& p : points) z = std::min(z, p.z());
  return z;
}

}  // namespace poise::mujoco
