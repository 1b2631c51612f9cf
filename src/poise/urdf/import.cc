#include "poise/urdf/import.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>

#include <Eigen/Geometry>
#include <fmt/format.h>
#include <mujoco/mujoco.h>
#include <tinyxml2.h>

#include "poise/io/files.h"
#include "poise/mujoco/foot_geometry.h"
#include "poise/mujoco/model.h"
#include "poise/mujoco/robot_check.h"
#include "poise/urdf/inertia.h"
#include "poise/urdf/meshes.h"

namespace poise::urdf {

namespace fs = std::filesystem;
using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

namespace {

// The largest URDF read: a description with meshes inline is still a few megabytes.
constexpr std::uintmax_t kMaxUrdfBytes = 64u << 20;
// A moving link without mass gets a sphere of this share of the robot's mass and this
// radius (m): enough for MuJoCo to integrate it, too little to change the robot.
constexpr double kStandInMassShare = 1e-3;
constexpr double kStandInRadius = 0.01;
// Collision bits: the floor touches every link; a leg's links touch the other leg's.
constexpr int kFloorBit = 1, kLeftLegBit = 2, kRightLegBit = 4;

std::string Attr(const XMLElement* e, const char* name) {
  const char* v = e->Attribute(name);
  return v != nullptr ? v : "";
}

std::vector<XMLElement*> Children(XMLElement* parent, const char* name) {
  std::vector<XMLElement*> out;
  for (XMLElement* c = parent->FirstChildElement(name); c != nullptr; c = c->NextSiblingElement(name)) {
    out.push_back(c);
  }
  return out;
}

void ParseXml(const std::string& path, const std::string& what, XMLDocument* doc) {
  io::RequireRegularFile(path, what);
  const std::string text = io::ReadTextFile(path, what, kMaxUrdfBytes);
  if (doc->Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) {
    throw std::runtime_error(fmt::format("{} '{}': not XML (line {}: {})", what, path,
                                         doc->ErrorLineNum(), doc->ErrorStr()));
  }
}

struct Joint {
  XMLElement* e = nullptr;
  std::string name, type, parent, child;
  double effort = 0;
  bool mimic = false;
};

// The URDF's tree: links by name, joints, the root.
struct Tree {
  std::map<std::string, XMLElement*> links;
  std::vector<Joint> joints;
  std::map<std::string, const Joint*> parent_joint;  // by child link
  std::string root;
};

Tree ReadTree(XMLElement* robot, const std::string& path) {
  Tree t;
  for (XMLElement* l : Children(robot, "link")) {
    const std::string name = Attr(l, "name");
    if (name.empty()) throw std::runtime_error("URDF '" + path + "': a <link> without a name");
    if (!t.links.emplace(name, l).second) {
      throw std::runtime_error("URDF '" + path + "': two links named '" + name + "'");
    }
  }
  for (XMLElement* j : Children(robot, "joint")) {
    Joint joint;
    joint.e = j;
    joint.name = Attr(j, "name");
    joint.type = Attr(j, "type");
    const XMLElement* p = j->FirstChildElement("parent");
    const XMLElement* c = j->FirstChildElement("child");
    joint.parent = p != nullptr ? Attr(p, "link") : "";
    joint.child = c != nullptr ? Attr(c, "link") : "";
    const std::string where = "URDF '" + path + "': joint '" + joint.name + "'";
    if (joint.parent.empty() || joint.child.empty()) {
      throw std::runtime_error(where + " lacks a parent or child link");
    }
    for (const std::string& l : {joint.parent, joint.child}) {
      if (t.links.count(l) == 0) throw std::runtime_error(where + " names link '" + l + "', which does not exist");
    }
    if (const XMLElement* limit = j->FirstChildElement("limit")) {
      joint.effort = limit->DoubleAttribute("effort", 0);
    }
    joint.mimic = j->FirstChildElement("mimic") != nullptr;
    t.joints.push_back(joint);
  }
  for (const Joint& j : t.joints) {
    if (t.parent_joint.count(j.child) != 0) {
      throw std::runtime_error("URDF '" + path + "': link '" + j.child + "' is the child of two joints");
    }
    t.parent_joint[j.child] = &j;
  }
  std::vector<std::string> roots;
  for (const auto& [name, e] : t.links) {
    if (t.parent_joint.count(name) == 0) roots.push_back(name);
  }
  if (roots.size() != 1) {
    std::string list;
    for (const std::string& r : roots) list += (list.empty() ? "" : ", ") + r;
    throw std::runtime_error(fmt::format("URDF '{}': {} root links ({}): the links must form one tree",
                                         path, roots.size(), list.empty() ? "a cycle" : list));
  }
  t.root = roots.front();
  return t;
}

// The robot's base: the root link, or the one child of a `world` root. Makes its joint to
// the world a floating one (adding it when there is none).
std::string MakeFloatingBase(XMLDocument* doc, XMLElement* robot, Tree* t, ImportReport* r) {
  if (t->root == "world") {
    std::vector<Joint*> from_world;
    for (Joint& j : t->joints) {
      if (j.parent == "world") from_world.push_back(&j);
    }
    if (from_world.size() != 1) {
      throw std::runtime_error(fmt::format("the URDF's root link 'world' has {} children; a "
                                           "floating base needs exactly one",
                                           from_world.size()));
    }
    Joint& j = *from_world.front();
    if (j.type != "floating") {
      r->notes.push_back(fmt::format("the {} joint '{}' from 'world' to '{}' is made floating (a "
                                     "free joint): poise balances a free robot",
                                     j.type, j.name, j.child));
      j.e->SetAttribute("type", "floating");
      j.type = "floating";
    }
    return j.child;
  }
  std::string name = "floating_base";
  while (std::any_of(t->joints.begin(), t->joints.end(), [&](const Joint& j) { return j.name == name; })) {
    name += "_";
  }
  XMLElement* world = doc->NewElement("link");
  world->SetAttribute("name", "world");
  robot->InsertFirstChild(world);
  XMLElement* joint = doc->NewElement("joint");
  joint->SetAttribute("name", name.c_str());
  joint->SetAttribute("type", "floating");
  joint->InsertNewChildElement("parent")->SetAttribute("link", "world");
  joint->InsertNewChildElement("child")->SetAttribute("link", t->root.c_str());
  robot->InsertAfterChild(world, joint);
  r->notes.push_back("the root link '" + t->root + "' gets a floating base (free joint '" + name +
                     "'): the URDF has none, and MuJoCo would weld it to the world");
  return t->root;
}

Inertial ReadInertial(XMLElement* inertial) {
  Inertial in;
  if (const XMLElement* mass = inertial->FirstChildElement("mass")) {
    in.mass = mass->DoubleAttribute("value", 0);
  }
  if (const XMLElement* i = inertial->FirstChildElement("inertia")) {
    const double ixx = i->DoubleAttribute("ixx", 0), iyy = i->DoubleAttribute("iyy", 0),
                 izz = i->DoubleAttribute("izz", 0), ixy = i->DoubleAttribute("ixy", 0),
                 ixz = i->DoubleAttribute("ixz", 0), iyz = i->DoubleAttribute("iyz", 0);
    in.inertia << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
  }
  return in;
}

void WriteInertial(XMLElement* inertial, const Inertial& in) {
  XMLElement* mass = inertial->FirstChildElement("mass");
  if (mass == nullptr) mass = inertial->InsertNewChildElement("mass");
  mass->SetAttribute("value", fmt::format("{:.9g}", in.mass).c_str());
  XMLElement* i = inertial->FirstChildElement("inertia");
  if (i == nullptr) i = inertial->InsertNewChildElement("inertia");
  const Eigen::Matrix3d& I = in.inertia;
  const std::pair<const char*, double> entries[] = {{"ixx", I(0, 0)}, {"iyy", I(1, 1)},
                                                    {"izz", I(2, 2)}, {"ixy", I(0, 1)},
                                                    {"ixz", I(0, 2)}, {"iyz", I(1, 2)}};
  for (const auto& [key, value] : entries) i->SetAttribute(key, fmt::format("{:.9g}", value).c_str());
}

// Repairs what MuJoCo refuses in the links' inertials (inertia.h), one note per link.
void RepairInertials(const Tree& t, const std::string& base, ImportReport* r) {
  double total = 0;
  for (const auto& [name, link] : t.links) {
    if (XMLElement* in = link->FirstChildElement("inertial")) {
      const double m = ReadInertial(in).mass;
      if (std::isfinite(m) && m > 0) total += m;
    }
  }
  const double stand_in_mass = std::max(kStandInMassShare * total, 1e-4);
  const Inertial stand_in = SphereInertial(stand_in_mass, kStandInRadius);
  for (const auto& [name, link] : t.links) {
    if (name == "world") continue;
    const auto pj = t.parent_joint.find(name);
    const bool moving = name == base || (pj != t.parent_joint.end() && pj->second->type != "fixed");
    XMLElement* inertial = link->FirstChildElement("inertial");
    if (inertial == nullptr) {
      if (!moving) continue;  // a frame on a fixed joint: a massless body is fine
      inertial = link->InsertNewChildElement("inertial");
      WriteInertial(inertial, stand_in);
      r->notes.push_back(fmt::format("link '{}' moves but has no <inertial>: given {:.3g} kg (a "
                                     "sphere of {:g} cm) so that MuJoCo can integrate it",
                                     name, stand_in_mass, 100 * kStandInRadius));
      continue;
    }
    const Inertial in = ReadInertial(inertial);
    if (!moving && (in.mass == 0 && in.inertia.isZero())) continue;  // a massless fixed frame
    if (const auto fix = RepairInertial(in, stand_in)) {
      WriteInertial(inertial, fix->fixed);
      r->notes.push_back(fmt::format("link '{}': {}; repaired (mass {:.4g} kg) because MuJoCo "
                                     "refuses it", name, fix->what, fix->fixed.mass));
    }
  }
}

bool HasMesh(XMLElement* shape, std::string* uri) {
  XMLElement* g = shape->FirstChildElement("geometry");
  XMLElement* mesh = g != nullptr ? g->FirstChildElement("mesh") : nullptr;
  if (mesh == nullptr) return false;
  *uri = Attr(mesh, "filename");
  return true;
}

// Collision geometry only: the visual elements go (unless the URDF has no collision
// element at all: then they become the collision geometry). Mesh files are found, copied (or
// converted) into meshes_dir, and their references set to the copies.
void PrepareGeometry(const Tree& t, const ImportOptions& o, const fs::path& urdf_dir,
                     const fs::path& meshes_dir, ImportReport* r) {
  std::vector<std::string> missing;
  std::map<std::string, std::string> copies;  // source -> copy
  std::set<std::string> used_names;
  // a URDF with no collision element at all (some describe only the looks) collides with
  // its visual geometry; otherwise a link without one was meant not to collide
  bool any_collision = false;
  for (const auto& [name, link] : t.links) any_collision |= link->FirstChildElement("collision") != nullptr;
  if (!any_collision) {
    r->notes.push_back("the URDF has no collision geometry: its visual geometry collides instead");
  }
  for (const auto& [name, link] : t.links) {
    std::vector<XMLElement*> visuals = Children(link, "visual");
    if (!any_collision) {
      for (XMLElement* v : visuals) {
        v->SetName("collision");
        if (XMLElement* m = v->FirstChildElement("material")) v->DeleteChild(m);
      }
      visuals.clear();
    }
    for (XMLElement* v : visuals) link->DeleteChild(v);
    int kept = 0, dropped = 0;
    for (XMLElement* c : Children(link, "collision")) {
      std::string uri;
      if (!HasMesh(c, &uri)) {
        ++kept;
        continue;
      }
      const MeshLookup found = FindMesh(uri, urdf_dir.string(), o.package_paths);
      if (found.found.empty()) {
        std::string tried;
        for (const std::string& p : found.tried) tried += (tried.empty() ? "" : ", ") + p;
        const std::string line = "link '" + name + "': " + uri + " (looked for " + tried + ")";
        if (!o.skip_missing_meshes) {
          missing.push_back(line);
          continue;
        }
        r->missing_meshes.push_back("link '" + name + "': " + uri + " (not found: " +
                                    std::to_string(found.tried.size()) + " places looked at)");
        link->DeleteChild(c);
        ++dropped;
        continue;
      }
      ++kept;
      auto copy = copies.find(found.found);
      if (copy == copies.end()) {
        const bool readable = MujocoReadsMesh(found.found);
        const fs::path src(found.found);
        std::string file = src.stem().string() + (readable ? src.extension().string() : ".stl");
        for (int k = 2; used_names.count(file) != 0; ++k) {
          file = src.stem().string() + "_" + std::to_string(k) + (readable ? src.extension().string() : ".stl");
        }
        used_names.insert(file);
        const fs::path to = meshes_dir / file;
        if (readable) {
          std::error_code ec;
          fs::copy_file(src, to, fs::copy_options::overwrite_existing, ec);
          if (ec) throw io::FileError("cannot copy mesh '" + src.string() + "' to '" + to.string() + "': " + ec.message());
        } else {
          ConvertMeshToStl(src.string(), to.string());
          r->notes.push_back("mesh '" + uri + "' converted to binary STL (" + MeshConverter() +
                             "): MuJoCo 2.2.2 reads binary STL and OBJ");
        }
        copy = copies.emplace(found.found, fs::absolute(to).string()).first;
      }
      c->FirstChildElement("geometry")->FirstChildElement("mesh")->SetAttribute("filename", copy->second.c_str());
    }
    if (dropped > 0 && kept == 0) r->links_without_collision.push_back(name);
  }
  if (!missing.empty()) {
    std::string list;
    for (const std::string& m : missing) list += "\n  " + m;
    throw std::runtime_error(fmt::format("{} of the URDF's mesh files {} missing (poise robot init "
                                         "--skip-missing-meshes goes on without those geoms):{}",
                                         missing.size(), missing.size() == 1 ? "is" : "are", list));
  }
  if (!r->missing_meshes.empty()) {
    r->notes.push_back(fmt::format("{} collision geom{} left out for missing mesh files (the links "
                                   "keep their inertials)",
                                   r->missing_meshes.size(), r->missing_meshes.size() == 1 ? "" : "s"));
  }
}

// A temporary file beside the output, removed when done.
class TempFile {
 public:
  explicit TempFile(fs::path p) : path_(std::move(p)) {}
  ~TempFile() {
    std::error_code ec;
    fs::remove(path_, ec);
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

mujoco::ModelPtr Compile(const fs::path& file, const std::string& what) {
  char error[1024] = "";
  mjModel* m = mj_loadXML(file.c_str(), nullptr, error, sizeof(error));
  if (m == nullptr) throw std::runtime_error(what + " does not compile in MuJoCo: " + error);
  return mujoco::ModelPtr(m);
}

std::string SaveCompiled(const mjModel* m, const fs::path& file) {
  char error[1024] = "";
  if (mj_saveLastXML(file.c_str(), m, error, sizeof(error)) == 0) {
    throw io::FileError("cannot write '" + file.string() + "': " + error);
  }
  return io::ReadTextFile(file.string(), "compiled scene", kMaxUrdfBytes);
}

// A box under the sole of a foot whose lowest collision geometry is a mesh: the mesh
// vertices within kSoleBand of the lowest (at d, W's z up) span the box's rectangle (along
// W's x and y), kSoleBoxThickness thick with its bottom at the lowest vertex; in the foot
// body's frame. geoms: the foot's mesh geoms it stands in for (empty: no box needed).
constexpr double kSoleBand = 0.002;
constexpr double kSoleBoxThickness = 0.004;
struct SoleBox {
  std::vector<int> geoms;
  Eigen::Vector3d half_size = Eigen::Vector3d::Zero(), pos = Eigen::Vector3d::Zero();
  Eigen::Quaterniond quat = Eigen::Quaterniond::Identity();
};

SoleBox MeshSoleBox(const mjModel* m, const mjData* d, int foot) {
  SoleBox box;
  const auto in_foot = [&](int b) {
    for (; b > 0; b = m->body_parentid[b]) {
      if (b == foot) return true;
    }
    return false;
  };
  // the lowest point of each collision geom of the foot; a mesh's from its vertices
  std::vector<Eigen::Vector3d> points;
  double lowest_mesh = std::numeric_limits<double>::infinity();
  double lowest_other = std::numeric_limits<double>::infinity();
  for (int g = 0; g < m->ngeom; ++g) {
    if (!in_foot(m->geom_bodyid[g]) || !mujoco::IsCollisionGeom(m, g)) continue;
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(d->geom_xmat + 9 * g);
    const Eigen::Map<const Eigen::Vector3d> p(d->geom_xpos + 3 * g);
    if (m->geom_type[g] != mjGEOM_MESH) {
      lowest_other = std::min(lowest_other, p.z() - m->geom_rbound[g]);
      continue;
    }
    box.geoms.push_back(g);
    const int mesh = m->geom_dataid[g];
    for (int v = 0; v < m->mesh_vertnum[mesh]; ++v) {
      const float* x = m->mesh_vert + 3 * (m->mesh_vertadr[mesh] + v);
      points.push_back(p + R * Eigen::Vector3d(x[0], x[1], x[2]));
      lowest_mesh = std::min(lowest_mesh, points.back().z());
    }
  }
  // another shape reaches (about) as low: the foot does not stand on its mesh
  if (box.geoms.empty() || lowest_other <= lowest_mesh + kSoleBand) return {};
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  for (const Eigen::Vector3d& x : points) {
    if (x.z() > lowest_mesh + kSoleBand) continue;
    lo = lo.cwiseMin(x.head<2>());
    hi = hi.cwiseMax(x.head<2>());
  }
  const Eigen::Vector3d centre_W((lo.x() + hi.x()) / 2, (lo.y() + hi.y()) / 2,
                                 lowest_mesh + kSoleBoxThickness / 2);
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_WB(d->xmat + 9 * foot);
  const Eigen::Map<const Eigen::Vector3d> p_WB(d->xpos + 3 * foot);
  box.half_size = Eigen::Vector3d((hi.x() - lo.x()) / 2, (hi.y() - lo.y()) / 2, kSoleBoxThickness / 2);
  box.pos = R_WB.transpose() * (centre_W - p_WB);
  box.quat = Eigen::Quaterniond(Eigen::Matrix3d(R_WB.transpose()));
  return box;
}

// Visits every <body> element below e, depth first.
template <typename F>
void ForEachBody(XMLElement* e, const F& f) {
  for (XMLElement* b = e->FirstChildElement("body"); b != nullptr; b = b->NextSiblingElement("body")) {
    f(b);
    ForEachBody(b, f);
  }
}

std::string Joined(const std::vector<double>& v) {
  std::string s;
  for (double x : v) s += (s.empty() ? "" : " ") + fmt::format("{:.9g}", x);
  return s;
}

}  // namespace

bool IsUrdf(const std::string& path) {
  XMLDocument doc;
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS) return false;
  const XMLElement* root = doc.RootElement();
  return root != nullptr && std::string(root->Name()) == "robot";
}

ImportReport ImportUrdf(const ImportOptions& o) {
  if (std::isnan(o.armature)) throw std::invalid_argument("the armature is not a number");
  ImportReport r;
  XMLDocument doc;
  ParseXml(o.urdf, "URDF", &doc);
  XMLElement* robot = doc.RootElement();
  if (robot == nullptr || std::string(robot->Name()) != "robot") {
    throw std::runtime_error("URDF '" + o.urdf + "': the root element is not <robot>");
  }
  r.name = Attr(robot, "name");
  const fs::path out = fs::absolute(o.output_dir.empty() ? (r.name.empty() ? "robot" : r.name)
                                                         : o.output_dir).lexically_normal();
  const fs::path scene_path = out / (out.filename().string() + ".xml");
  r.config = (out / (out.filename().string() + ".yaml")).string();
  for (const fs::path& f : {scene_path, fs::path(r.config)}) {
    if (fs::exists(f) && !o.force) {
      throw std::runtime_error("'" + f.string() + "' exists (use --force to overwrite)");
    }
  }
  const fs::path urdf_dir = fs::absolute(o.urdf).parent_path();
  std::error_code ec;
  fs::create_directories(out / "meshes", ec);
  if (ec) throw io::FileError("cannot create '" + (out / "meshes").string() + "': " + ec.message());

  // the URDF's own MuJoCo settings give way to the import's
  for (XMLElement* m : Children(robot, "mujoco")) robot->DeleteChild(m);
  Tree tree = ReadTree(robot, o.urdf);
  const std::string base = MakeFloatingBase(&doc, robot, &tree, &r);
  RepairInertials(tree, base, &r);
  PrepareGeometry(tree, o, urdf_dir, out / "meshes", &r);
  XMLElement* mj = doc.NewElement("mujoco");
  XMLElement* compiler = mj->InsertNewChildElement("compiler");
  compiler->SetAttribute("fusestatic", "false");
  compiler->SetAttribute("discardvisual", "true");
  compiler->SetAttribute("strippath", "false");
  compiler->SetAttribute("angle", "radian");
  robot->InsertFirstChild(mj);

  // MuJoCo compiles the URDF; its own MJCF of it is what the scene is built on
  const TempFile urdf_copy(out / (".import-" + std::to_string(getpid()) + ".urdf"));
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  io::WriteTextFile(urdf_copy.path().string(), printer.CStr());
  mujoco::ModelPtr compiled = Compile(urdf_copy.path(), "URDF '" + o.urdf + "'");
  const TempFile saved(out / (".import-" + std::to_string(getpid()) + ".xml"));
  const std::string mjcf = SaveCompiled(compiled.get(), saved.path());

  XMLDocument scene;
  if (scene.Parse(mjcf.c_str(), mjcf.size()) != tinyxml2::XML_SUCCESS) {
    throw std::runtime_error(std::string("MuJoCo's MJCF of the URDF does not parse: ") + scene.ErrorStr());
  }
  XMLElement* root = scene.RootElement();
  XMLElement* worldbody = root->FirstChildElement("worldbody");
  if (worldbody == nullptr) throw std::runtime_error("URDF '" + o.urdf + "' compiles to no bodies");
  // meshes beside the scene, by relative path
  if (XMLElement* asset = root->FirstChildElement("asset")) {
    for (XMLElement* mesh : Children(asset, "mesh")) {
      const fs::path file = Attr(mesh, "file");
      mesh->SetAttribute("file", ("meshes/" + file.filename().string()).c_str());
    }
  }
  // stiff friction: elliptic cones with impratio 10 (`poise robot check` measures how far
  // MuJoCo's soft contacts let feet creep: with the default pyramid a foot loaded sideways
  // in single support creeps centimetres a second)
  XMLElement* option = root->FirstChildElement("option");
  if (option == nullptr) {
    option = scene.NewElement("option");
    root->InsertAfterChild(root->FirstChildElement("compiler"), option);
  }
  option->SetAttribute("cone", "elliptic");
  option->SetAttribute("impratio", 10);
  if (XMLElement* size = root->FirstChildElement("size")) {
    // room for the contacts of feet with mesh or several sphere collision shapes
    size->SetAttribute("njmax", 2000);
    size->SetAttribute("nconmax", 400);
  }

  // the feet, as `poise robot init` will pick them, and the legs above them
  const mjModel* m = compiled.get();
  mujoco::DataPtr data = mujoco::MakeData(m);
  mj_forward(m, data.get());
  const int base_id = mj_name2id(m, mjOBJ_BODY, base.c_str());
  if (base_id < 0 || m->njnt < 1 || m->jnt_type[0] != mjJNT_FREE) {
    throw std::runtime_error("URDF '" + o.urdf + "': MuJoCo made no free joint of the floating base");
  }
  const mujoco::LegFeet feet = mujoco::FindFeet(m, data.get(), base_id, "URDF '" + o.urdf + "'");
  r.left_foot = mj_id2name(m, mjOBJ_BODY, feet.left);
  r.right_foot = mj_id2name(m, mjOBJ_BODY, feet.right);
  // a link that lost its collision geometry at the end of a chain (below it at most
  // massless frames, and no collision geometry): a foot, perhaps
  for (const std::string& l : r.links_without_collision) {
    const int b = mj_name2id(m, mjOBJ_BODY, l.c_str());
    if (b <= 0) continue;
    bool end = true;
    for (int c = b + 1; c < m->nbody && end; ++c) {
      bool below = false;
      for (int a = m->body_parentid[c]; a > 0 && !below; a = m->body_parentid[a]) below = a == b;
      if (below) end = m->body_mass[c] == 0 && m->body_geomnum[c] == 0;
    }
    if (end) r.leg_ends_without_collision.push_back(l);
  }
  std::vector<int> leg(m->nbody, 0);  // 1 left, 2 right
  {
    std::set<int> above_left;
    for (int b = feet.left; b > 0; b = m->body_parentid[b]) above_left.insert(b);
    int common = 0;
    for (int b = feet.right; b > 0; b = m->body_parentid[b]) {
      if (above_left.count(b) != 0) {
        common = b;
        break;
      }
    }
    for (int b = feet.left; b > 0 && b != common; b = m->body_parentid[b]) leg[b] = 1;
    for (int b = feet.right; b > 0 && b != common; b = m->body_parentid[b]) leg[b] = 2;
    // the bodies below a leg's body (toes, sole frames) are the leg's too
    for (int b = 1; b < m->nbody; ++b) {
      if (leg[b] == 0 && leg[m->body_parentid[b]] != 0) leg[b] = leg[m->body_parentid[b]];
    }
  }
  // the joints' armature where the URDF gives none
  double armature = o.armature;
  if (armature < 0) {
    double sum = 0;
    int n = 0;
    for (int j = 0; j < m->njnt; ++j) {
      if (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE) continue;
      if (leg[m->jnt_bodyid[j]] == 0) continue;
      sum += data->qM[m->dof_Madr[m->jnt_dofadr[j]]];
      ++n;
    }
    armature = n > 0 ? kArmatureShare * sum / n : 0;
  }
  if (!std::isfinite(armature)) throw std::invalid_argument("the armature is not finite");
  int given = 0;
  ForEachBody(worldbody, [&](XMLElement* body) {
    for (XMLElement* j : Children(body, "joint")) {
      const std::string type = Attr(j, "type");
      if (type == "free" || type == "ball" || j->DoubleAttribute("armature", 0) > 0) continue;
      if (armature > 0) j->SetAttribute("armature", fmt::format("{:.4g}", armature).c_str());
      ++given;
    }
  });
  if (given > 0 && armature > 0) {
    r.notes.push_back(fmt::format("{} joints get an armature of {:.4g} kg m^2 (the rotor's inertia "
                                  "through the gearbox, which a URDF cannot give; {}): without it "
                                  "light links such as the feet chatter against the ground",
                                  given, armature,
                                  o.armature < 0 ? fmt::format("{:g} of the legs' mean joint inertia", kArmatureShare)
                                                 : std::string("--armature")));
  }
  std::map<std::string, XMLElement*> body_elements;
  ForEachBody(worldbody, [&](XMLElement* body) { body_elements[Attr(body, "name")] = body; });
  // a foot that stands on a mesh gets a box under its sole instead (the mesh keeps its
  // collisions with the other leg)
  std::vector<bool> off_floor(m->ngeom, false);
  for (const int foot : {feet.left, feet.right}) {
    const auto e = body_elements.find(mj_id2name(m, mjOBJ_BODY, foot));
    const SoleBox box = MeshSoleBox(m, data.get(), foot);
    if (box.geoms.empty() || e == body_elements.end()) continue;
    for (int g : box.geoms) off_floor[g] = true;
    XMLElement* geom = scene.NewElement("geom");
    geom->SetAttribute("name", (std::string(mj_id2name(m, mjOBJ_BODY, foot)) + "_sole").c_str());
    geom->SetAttribute("type", "box");
    geom->SetAttribute("size", Joined({box.half_size.x(), box.half_size.y(), box.half_size.z()}).c_str());
    geom->SetAttribute("pos", Joined({box.pos.x(), box.pos.y(), box.pos.z()}).c_str());
    geom->SetAttribute("quat", Joined({box.quat.w(), box.quat.x(), box.quat.y(), box.quat.z()}).c_str());
    geom->SetAttribute("rgba", "0.5 0.5 0.5 0.4");
    // after the body's own geoms, so that their ids stay as compiled
    XMLElement* last = nullptr;
    for (XMLElement* g : Children(e->second, "geom")) last = g;
    if (last != nullptr) {
      e->second->InsertAfterChild(last, geom);
    } else {
      e->second->InsertFirstChild(geom);
    }
    r.notes.push_back(fmt::format("foot '{}' stands on a mesh: a {:.3g} x {:.3g} m box under its "
                                  "sole touches the floor instead (MuJoCo finds only a few, "
                                  "shifting contact points between a mesh and a plane)",
                                  mj_id2name(m, mjOBJ_BODY, foot), 2 * box.half_size.x(),
                                  2 * box.half_size.y()));
  }
  ForEachBody(worldbody, [&](XMLElement* body) {
    const int id = mj_name2id(m, mjOBJ_BODY, Attr(body, "name").c_str());
    const int side = id >= 0 ? leg[id] : 0;
    const int contype = side == 1 ? kLeftLegBit : side == 2 ? kRightLegBit : 0;
    const int other_leg = side == 1 ? kRightLegBit : side == 2 ? kLeftLegBit : 0;
    int k = 0;
    for (XMLElement* g : Children(body, "geom")) {
      const int gid = id >= 0 && k < m->body_geomnum[id] ? m->body_geomadr[id] + k : -1;
      ++k;
      const bool floor = gid < 0 ? true : !off_floor[gid];
      g->SetAttribute("contype", contype);
      g->SetAttribute("conaffinity", (floor ? kFloorBit : 0) | other_leg);
    }
  });

  // the floor and a light
  XMLElement* asset = root->FirstChildElement("asset");
  if (asset == nullptr) {
    asset = scene.NewElement("asset");
    root->InsertAfterChild(root->FirstChildElement("compiler"), asset);
  }
  XMLElement* tex = asset->InsertNewChildElement("texture");
  tex->SetAttribute("name", "poise_floor");
  tex->SetAttribute("type", "2d");
  tex->SetAttribute("builtin", "checker");
  tex->SetAttribute("rgb1", "0.25 0.27 0.3");
  tex->SetAttribute("rgb2", "0.32 0.34 0.37");
  tex->SetAttribute("width", 512);
  tex->SetAttribute("height", 512);
  XMLElement* mat = asset->InsertNewChildElement("material");
  mat->SetAttribute("name", "poise_floor");
  mat->SetAttribute("texture", "poise_floor");
  mat->SetAttribute("texrepeat", "8 8");
  mat->SetAttribute("texuniform", "true");
  XMLElement* light = scene.NewElement("light");
  light->SetAttribute("name", "poise_light");
  light->SetAttribute("pos", "0 0 4");
  light->SetAttribute("dir", "0 0 -1");
  light->SetAttribute("directional", "true");
  worldbody->InsertFirstChild(light);
  XMLElement* floor = scene.NewElement("geom");
  floor->SetAttribute("name", "floor");
  floor->SetAttribute("type", "plane");
  floor->SetAttribute("size", "0 0 0.05");
  floor->SetAttribute("material", "poise_floor");
  floor->SetAttribute("contype", kFloorBit);
  floor->SetAttribute("conaffinity", kFloorBit);
  worldbody->InsertAfterChild(light, floor);

  // a torque motor per joint, its range the effort limit
  std::map<std::string, const Joint*> joints;
  for (const Joint& j : tree.joints) joints[j.name] = &j;
  XMLElement* actuator = scene.NewElement("actuator");
  std::vector<std::string> unlimited, mimics;
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE) continue;
    const std::string name = mj_id2name(m, mjOBJ_JOINT, j);
    const auto it = joints.find(name);
    if (it != joints.end() && it->second->mimic) {
      mimics.push_back(name);
      continue;
    }
    XMLElement* motor = actuator->InsertNewChildElement("motor");
    motor->SetAttribute("name", name.c_str());
    motor->SetAttribute("joint", name.c_str());
    const double effort = it != joints.end() ? it->second->effort : 0;
    if (std::isfinite(effort) && effort > 0) {
      motor->SetAttribute("ctrlrange", fmt::format("{:g} {:g}", -effort, effort).c_str());
    } else {
      unlimited.push_back(name);
    }
  }
  root->InsertEndChild(actuator);
  if (!unlimited.empty()) {
    std::string list;
    for (const std::string& u : unlimited) list += (list.empty() ? "" : ", ") + u;
    r.notes.push_back(fmt::format("{} joint{} without an effort limit: {} motor{} unlimited ({}); "
                                  "give them a ctrlrange in the scene",
                                  unlimited.size(), unlimited.size() == 1 ? "" : "s",
                                  unlimited.size() == 1 ? "its" : "their",
                                  unlimited.size() == 1 ? " is" : "s are", list));
  }
  if (!mimics.empty()) {
    std::string list;
    for (const std::string& u : mimics) list += (list.empty() ? "" : ", ") + u;
    r.notes.push_back("mimic joints get no motor (" + list + ")");
  }

  // the standing keyframe: the zero pose, each joint within its range, on the floor
  {
    tinyxml2::XMLPrinter p;
    scene.Print(&p);
    io::WriteTextFile(scene_path.string(), p.CStr());
  }
  mujoco::ModelPtr stand_model = Compile(scene_path, "the scene '" + scene_path.string() + "'");
  const mjModel* sm = stand_model.get();
  mujoco::DataPtr sd = mujoco::MakeData(sm);
  std::vector<std::string> clamped;
  for (int j = 0; j < sm->njnt; ++j) {
    if (!sm->jnt_limited[j] || (sm->jnt_type[j] != mjJNT_HINGE && sm->jnt_type[j] != mjJNT_SLIDE)) continue;
    double& q = sd->qpos[sm->jnt_qposadr[j]];
    const double lo = sm->jnt_range[2 * j], hi = sm->jnt_range[2 * j + 1];
    if (q < lo || q > hi) {
      q = std::clamp(q, lo, hi);
      clamped.push_back(mj_id2name(sm, mjOBJ_JOINT, j));
    }
  }
  for (const auto& [name, value] : o.pose) {
    const int j = mj_name2id(sm, mjOBJ_JOINT, name.c_str());
    if (j < 0 || (sm->jnt_type[j] != mjJNT_HINGE && sm->jnt_type[j] != mjJNT_SLIDE)) {
      throw std::invalid_argument("--pose: the URDF has no revolute or prismatic joint '" + name + "'");
    }
    const double lo = sm->jnt_range[2 * j], hi = sm->jnt_range[2 * j + 1];
    if (!std::isfinite(value) || (sm->jnt_limited[j] && (value < lo || value > hi))) {
      throw std::invalid_argument(fmt::format("--pose: {}={:g} is outside its range [{:g}, {:g}]",
                                              name, value, lo, hi));
    }
    sd->qpos[sm->jnt_qposadr[j]] = value;
  }
  if (!o.pose.empty()) {
    r.notes.push_back(fmt::format("the keyframe sets {} joint{} as --pose gives", o.pose.size(),
                                  o.pose.size() == 1 ? "" : "s"));
  }
  mj_forward(sm, sd.get());
  const double lowest = mujoco::LowestCollisionPoint(sm, sd.get());
  sd->qpos[2] -= lowest;
  if (!clamped.empty()) {
    std::string list;
    for (const std::string& c : clamped) list += (list.empty() ? "" : ", ") + c;
    r.notes.push_back("the keyframe's joints whose ranges exclude zero are at their nearest limit: " + list);
  }
  XMLElement* keyframe = scene.NewElement("keyframe");
  XMLElement* key = keyframe->InsertNewChildElement("key");
  key->SetAttribute("name", "stand");
  key->SetAttribute("qpos", Joined(std::vector<double>(sd->qpos, sd->qpos + sm->nq)).c_str());
  root->InsertEndChild(keyframe);
  root->SetAttribute("model", r.name.empty() ? out.filename().c_str() : r.name.c_str());
  root->InsertFirstChild(scene.NewComment(
      (" written by `poise robot init` from " + fs::absolute(o.urdf).lexically_normal().string() + " ").c_str()));
  tinyxml2::XMLPrinter p;
  scene.Print(&p);
  io::WriteTextFile(scene_path.string(), p.CStr());
  // what every command will load
  mujoco::LoadModel(scene_path.string());
  r.scene = scene_path.string();
  return r;
}

}  // namespace poise::urdf
