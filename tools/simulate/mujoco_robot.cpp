#include "kleg/tools/simulate/mujoco_robot.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <set>

#include "kleg/core/input/error.h"
#include "kleg/core/input/package_uri.h"
#include "kleg/tools/simulate/simulate_options.h"
#include "kleg/tools/simulate/simulation_plan.h"

#ifndef KLEG_CMEEL_SHARE
#define KLEG_CMEEL_SHARE ""
#endif

namespace kleg::simulate {

namespace fs = std::filesystem;

namespace {

/// Owns a spec until the model is compiled from it.
struct SpecHandle {
  mjSpec* spec = nullptr;
  ~SpecHandle() {
    if (spec) mj_deleteSpec(spec);
  }
};

/// Every element of one type, collected before any is deleted.
template <typename Element, typename Cast>
std::vector<Element*> elementsOf(mjSpec* spec, mjtObj type, Cast cast) {
  std::vector<Element*> out;
  for (mjsElement* e = mjs_firstElement(spec, type); e; e = mjs_nextElement(spec, e)) out.push_back(cast(e));
  return out;
}

std::string nameOf(mjsElement* element) { return mjs_getString(mjs_getName(element)); }

/// A collision mesh's file as MuJoCo should open it, or empty (with `why`)
/// when MuJoCo cannot: not found, or a format it does not read (COLLADA).
std::string meshFile(const std::string& written, const fs::path& urdf_folder, std::string& why) {
  std::string path = written;
  if (isPackageUri(written)) {
    path = resolvePackageUri(written, KLEG_CMEEL_SHARE, why);
    if (path.empty()) return "";
  } else if (written.rfind("file://", 0) == 0) {
    path = written.substr(7);
  } else if (fs::path(written).is_relative()) {
    path = (urdf_folder / written).string();
  }
  std::string extension = fs::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension != ".stl" && extension != ".obj" && extension != ".msh") {
    why = "MuJoCo reads STL, OBJ and MSH meshes, not " + (extension.empty() ? std::string("this") : extension);
    return "";
  }
  std::error_code error;
  if (!fs::is_regular_file(path, error)) {
    why = path + " does not exist";
    return "";
  }
  return path;
}

/// A link's full inertia that is not positive definite (ANYmal C's hatch,
/// 0.142 kg, writes 0.001 kg m² in all six entries: rank one) keeps its
/// diagonal, which MuJoCo can compile; Pinocchio takes the URDF's as it is.
void keepPositiveInertia(mjsBody* body) {
  const double* I = body->fullinertia;  // xx yy zz xy xz yz
  if (std::isnan(I[0])) return;        // diagonal already
  const double minor2 = I[0] * I[1] - I[3] * I[3];
  const double det = I[0] * (I[1] * I[2] - I[5] * I[5]) - I[3] * (I[3] * I[2] - I[5] * I[4]) +
                     I[4] * (I[3] * I[5] - I[1] * I[4]);
  if (I[0] > 0.0 && minor2 > 0.0 && det > 0.0) return;
  for (int x = 0; x < 3; ++x) body->inertia[x] = I[x];
  body->fullinertia[0] = std::nan("");
}

void setContact(mjsGeom* geom, int contype, int conaffinity, double friction) {
  geom->contype = contype;
  geom->conaffinity = conaffinity;
  geom->condim = 3;  // sliding friction; no torsional or rolling friction
  geom->friction[0] = friction;
  geom->friction[1] = 0.0;
  geom->friction[2] = 0.0;
}

// Contact bits: the ground touches robot geometry, robot geometry never itself.
constexpr int kFloorBit = 1;
constexpr int kRobotBit = 2;
constexpr const char* kFloorName = "kleg_floor";
/// [m] the half-extent of a tread's box across y, and along x where the piece is unbounded.
constexpr double kGroundExtent = 100.0;

/// The plan's ground: a plane at the lowest piece's height and a box under
/// every higher piece, from that plane to its height, its sides at the
/// piece's edges. The planner smooths each edge over 5 mm; here it is sharp.
void addGround(mjsBody* world, const LevelPieces& ground, double mu) {
  const double lowest = *std::min_element(ground.heights.begin(), ground.heights.end());
  mjsGeom* floor = mjs_addGeom(world, nullptr);
  floor->type = mjGEOM_PLANE;
  floor->size[0] = floor->size[1] = 0.0;  // infinite
  floor->size[2] = 1.0;
  floor->pos[2] = lowest;
  mjs_setName(floor->element, kFloorName);
  setContact(floor, kFloorBit, kRobotBit, mu);
  for (std::size_t k = 0; k < ground.heights.size(); ++k) {
    const double top = ground.heights[k];
    if (!(top > lowest)) continue;
    const double from = k == 0 ? ground.edges.front() - kGroundExtent : ground.edges[k - 1];
    const double to = k == ground.edges.size() ? ground.edges.back() + kGroundExtent : ground.edges[k];
    mjsGeom* tread = mjs_addGeom(world, nullptr);
    tread->type = mjGEOM_BOX;
    tread->size[0] = 0.5 * (to - from);
    tread->size[1] = kGroundExtent;
    tread->size[2] = 0.5 * (top - lowest);
    tread->pos[0] = 0.5 * (from + to);
    tread->pos[2] = 0.5 * (top + lowest);
    setContact(tread, kFloorBit, kRobotBit, mu);
  }
}

}  // namespace

MujocoRobot::MujocoRobot(const SimulationPlan& plan, const std::string& urdf_path, const SimulateOptions& options) {
  const SourceLocation solution{plan.path, 0};
  if (plan.ground.heights.empty())
    throw InputError(solution, "terrain.type",
                     "the simulated ground is built of level pieces between edges across x (flat, step and stairs "
                     "terrain): a plan on " + plan.terrain + " terrain cannot be simulated");
  char error[1024] = "";
  SpecHandle handle{mj_parseXML(urdf_path.c_str(), nullptr, error, sizeof error)};
  if (!handle.spec) throw InputError(solution, "robot.urdf", urdf_path + ": MuJoCo cannot read it: " + error);
  mjSpec* spec = handle.spec;
  spec->compiler.fusestatic = 0;     // keep the foot frames' links as bodies
  spec->compiler.discardvisual = 1;  // visuals draw nothing here (and are often COLLADA)
  spec->strippath = 0;               // mesh files by the paths resolved below
  // An inertia that breaks A + B ≥ C (ANYmal C's camera links, 0.16 kg each)
  // is made the nearest one that does; no other link's is touched.
  spec->compiler.balanceinertia = 1;
  // The masses are the URDF's inertials alone, as the plan's: a link
  // without one weighs nothing, rather than its collision geometry at
  // 1000 kg/m³ (ANYmal C's would weigh 30 kg more).
  spec->compiler.inertiafromgeom = mjINERTIAFROMGEOM_FALSE;
  for (mjsBody* body : elementsOf<mjsBody>(spec, mjOBJ_BODY, mjs_asBody)) keepPositiveInertia(body);

  const double mu = options.friction.value_or(plan.friction);
  const fs::path urdf_folder = fs::path(urdf_path).parent_path();
  std::set<std::string> dropped;
  for (mjsMesh* mesh : elementsOf<mjsMesh>(spec, mjOBJ_MESH, mjs_asMesh)) {
    std::string why;
    const std::string file = meshFile(mjs_getString(mesh->file), urdf_folder, why);
    if (file.empty()) {
      dropped.insert(nameOf(mesh->element));
      dropped_meshes.push_back(std::string(mjs_getString(mesh->file)) + ": " + why);
      mjs_delete(spec, mesh->element);
    } else {
      mjs_setString(mesh->file, file.c_str());
    }
  }
  for (mjsGeom* geom : elementsOf<mjsGeom>(spec, mjOBJ_GEOM, mjs_asGeom))
    if (geom->type == mjGEOM_MESH && dropped.count(mjs_getString(geom->meshname))) mjs_delete(spec, geom->element);

  std::vector<std::string> foot_names;
  for (std::size_t k = 0; k < plan.legs.size(); ++k) {
    const SimulatedLeg& leg = plan.legs[k];
    mjsBody* foot = mjs_findBody(spec, leg.frame.c_str());
    if (!foot)
      throw InputError(solution, "robot.legs[" + std::to_string(k) + "].frame",
                       "no link " + leg.frame + " in " + urdf_path + " as MuJoCo reads it");
    std::vector<mjsElement*> own;
    for (mjsElement* e = mjs_firstChild(foot, mjOBJ_GEOM, 0); e; e = mjs_nextChild(foot, e, 0)) own.push_back(e);
    for (mjsElement* e : own) mjs_delete(spec, e);
    mjsGeom* sphere = mjs_addGeom(foot, nullptr);
    sphere->type = mjGEOM_SPHERE;
    const double radius = leg.foot_radius > 0.0 ? leg.foot_radius : ContactModel::kPointFootRadius;
    sphere->size[0] = radius;
    foot_radius.push_back(radius);
    foot_names.push_back("kleg_foot_" + leg.name);
    mjs_setName(sphere->element, foot_names.back().c_str());
  }
  for (mjsGeom* geom : elementsOf<mjsGeom>(spec, mjOBJ_GEOM, mjs_asGeom)) setContact(geom, kRobotBit, kFloorBit, mu);
  // The link a foot frame is fixed to reaches the ground beside the foot
  // sphere in a normal stance (Solo's lower leg ends at its foot point): its
  // geometry touches nothing, so that only the sphere carries the foot.
  collision_geoms = static_cast<int>(elementsOf<mjsGeom>(spec, mjOBJ_GEOM, mjs_asGeom).size() - plan.legs.size());
  for (const SimulatedLeg& leg : plan.legs) {
    mjsBody* foot = mjs_findBody(spec, leg.frame.c_str());
    if (mjs_firstChild(foot, mjOBJ_JOINT, 0)) continue;  // the foot frame moves on a joint of its own
    mjsBody* shank = mjs_getParent(foot->element);
    for (mjsElement* e = mjs_firstChild(shank, mjOBJ_GEOM, 0); e; e = mjs_nextChild(shank, e, 0)) {
      mjsGeom* geom = mjs_asGeom(e);
      geom->contype = geom->conaffinity = 0;
      --collision_geoms;
      ++shank_geoms;
    }
  }
  for (mjsJoint* joint : elementsOf<mjsJoint>(spec, mjOBJ_JOINT, mjs_asJoint)) joint->armature = ContactModel::kArmature;

  mjsBody* world = mjs_findBody(spec, "world");
  mjsElement* root = world ? mjs_firstChild(world, mjOBJ_BODY, 0) : nullptr;
  if (!root) throw InputError(solution, "robot.urdf", urdf_path + ": MuJoCo finds no link below the world");
  mjsBody* root_body = mjs_asBody(root);
  const std::string root_name = nameOf(root);
  mjs_addFreeJoint(root_body);
  addGround(world, plan.ground, mu);

  spec->option.timestep = options.timestep();
  std::copy(plan.gravity.begin(), plan.gravity.end(), spec->option.gravity);
  spec->option.cone = ContactModel::kCone;
  spec->option.impratio = ContactModel::kImpratio;

  model = mj_compile(spec, nullptr);
  if (!model)
    throw InputError(solution, "robot.urdf", urdf_path + ": MuJoCo cannot compile it: " + mjs_getError(spec));
  data = mj_makeData(model);
  try {
    resolveIndices(plan, urdf_path, root_name, foot_names);
  } catch (...) {
    mj_deleteData(data);
    mj_deleteModel(model);
    throw;
  }
}

void MujocoRobot::resolveIndices(const SimulationPlan& plan, const std::string& urdf_path, const std::string& root_name,
                                 const std::vector<std::string>& foot_names) {
  base_body = mj_name2id(model, mjOBJ_BODY, root_name.c_str());
  floor_geom = mj_name2id(model, mjOBJ_GEOM, kFloorName);
  for (int g = 0; g < model->ngeom; ++g)
    if (model->geom_contype[g] & kFloorBit) ground_geoms.push_back(g);
  for (const std::string& name : foot_names) foot_geom.push_back(mj_name2id(model, mjOBJ_GEOM, name.c_str()));
  for (std::size_t j = 0; j < plan.joints.size(); ++j) {
    const int id = mj_name2id(model, mjOBJ_JOINT, plan.joints[j].c_str());
    if (id < 0 || (model->jnt_type[id] != mjJNT_HINGE && model->jnt_type[id] != mjJNT_SLIDE))
      throw InputError(SourceLocation{plan.path, 0}, "joints.names[" + std::to_string(j) + "]",
                       "no hinge or slide joint " + plan.joints[j] + " in " + urdf_path + " as MuJoCo reads it");
    qpos.push_back(model->jnt_qposadr[id]);
    dof.push_back(model->jnt_dofadr[id]);
  }
}

bool MujocoRobot::isGround(int geom) const {
  return std::find(ground_geoms.begin(), ground_geoms.end(), geom) != ground_geoms.end();
}

MujocoRobot::~MujocoRobot() {
  if (data) mj_deleteData(data);
  if (model) mj_deleteModel(model);
}

}  // namespace kleg::simulate
