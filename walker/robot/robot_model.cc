#include "walker/robot/robot_model.h"

#include <cmath>
#include <fstream>
#include <cstdlib>
#include <map>
#include <regex>
#include <sstream>

#include <Eigen/Eigenvalues>
#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

namespace walker {
namespace {

// urdfdom reports through console_bridge and returns null: collect its messages.
struct Capture : console_bridge::OutputHandler {
  std::string text;
  void log(const std::string& t, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) text += (text.empty() ? "" : "; ") + t;
  }
};

Eigen::Isometry3d toIso(const urdf::Pose& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  T.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  return T;
}

Geometry toGeometry(const urdf::GeometrySharedPtr& g, const urdf::Pose& origin, const std::string& where) {
  Geometry out;
  out.origin = toIso(origin);
  if (!g) throw RobotModelError(where + ": geometry without a shape");
  switch (g->type) {
    case urdf::Geometry::BOX: {
      auto b = std::static_pointer_cast<urdf::Box>(g);
      out.kind = Geometry::Kind::Box;
      out.size = {b->dim.x, b->dim.y, b->dim.z};
      break;
    }
    case urdf::Geometry::CYLINDER: {
      auto c = std::static_pointer_cast<urdf::Cylinder>(g);
      out.kind = Geometry::Kind::Cylinder;
      out.radius = c->radius;
      out.length = c->length;
      break;
    }
    case urdf::Geometry::SPHERE: {
      out.kind = Geometry::Kind::Sphere;
      out.radius = std::static_pointer_cast<urdf::Sphere>(g)->radius;
      break;
    }
    case urdf::Geometry::MESH: {
      out.kind = Geometry::Kind::Mesh;
      const auto m = std::static_pointer_cast<urdf::Mesh>(g);
      out.mesh = m->filename;
      out.scale = {m->scale.x, m->scale.y, m->scale.z};
      break;
    }
  }
  return out;
}

// The text of link `name`'s <mass value=...> in the URDF's XML ("" if not found).
std::string massText(const std::string& xml, const std::string& name) {
  const std::regex link("<link\\s+name\\s*=\\s*[\"']" + std::regex_replace(name, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)") +
                        "[\"'][\\s\\S]*?<mass\\s+value\\s*=\\s*[\"']([^\"']*)[\"']");
  std::smatch m;
  return std::regex_search(xml, m, link) ? m[1].str() : std::string();
}
}  // namespace

RobotModel RobotModel::fromUrdfFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw RobotModelError(path, 0, "cannot open the URDF file");
  std::stringstream ss;
  ss << in.rdbuf();
  return fromUrdfString(ss.str(), path);
}

namespace {

// The URDF's links, parents before children and each limb's chain together (depth-first from
// the root). Throws unless they make a tree.
std::vector<urdf::LinkConstSharedPtr> treeOrder(const urdf::ModelInterface& urdf_model, const std::string& src) {
  const auto* u = &urdf_model;
  // a tree: no link is the child of two joints (urdfdom accepts a diamond or an inner cycle,
  // and the walk below would list a link twice or never end)
  std::map<std::string, std::string> parent_of;  // child link -> the joint it hangs from
  for (const auto& [name, j] : u->joints_)
    if (const auto [it, fresh] = parent_of.emplace(j->child_link_name, name); !fresh)
      throw RobotModelError(src, 0, std::string("link '") + j->child_link_name + "' is the child of two joints ('" + it->second +
                            "' and '" + name + "'): a URDF must be a tree, every link hanging from one joint");
  // parents before children, each limb's chain together: depth-first from the root
  std::vector<urdf::LinkConstSharedPtr> order, stack{u->getRoot()};
  while (!stack.empty()) {
    const urdf::LinkConstSharedPtr l = stack.back();
    stack.pop_back();
    order.push_back(l);
    for (auto c = l->child_links.rbegin(); c != l->child_links.rend(); ++c) stack.push_back(*c);
  }
  if (order.size() != u->links_.size())
    throw RobotModelError(src, 0, std::to_string(u->links_.size() - order.size()) +
                          " link(s) not connected to the root '" + u->getRoot()->name + "'");
  return order;
}

// A link: its mass, CoM and inertia (checked: a rigid body's), its visual and collision geometry.
RobotLink toLink(const urdf::Link& urdf_link, const std::string& xml, const std::string& src) {
  const urdf::Link* l = &urdf_link;
  RobotLink rl;
  rl.name = l->name;
  const std::string where = src + ": link '" + l->name + "'";
  if (l->inertial) {
    const auto& in = *l->inertial;
    if (!(in.mass > 0) || !std::isfinite(in.mass)) {
      const std::string text = massText(xml, l->name);  // as written: urdfdom reads 'nan' as 0
      throw RobotModelError(where + ": mass must be positive, got " +
                            (text.empty() || std::strtod(text.c_str(), nullptr) == in.mass ? std::to_string(in.mass)
                                                                                            : "'" + text + "'"));
    }
    const Eigen::Isometry3d o = toIso(in.origin);
    Eigen::Matrix3d I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
    if (!(ev.minCoeff() > 0))
      throw RobotModelError(where + ": inertia is not positive definite (eigenvalues " + std::to_string(ev[0]) +
                            ", " + std::to_string(ev[1]) + ", " + std::to_string(ev[2]) + ")");
    if (ev[0] + ev[1] < ev[2] * (1 - 1e-9))
      throw RobotModelError(where + ": inertia violates the triangle inequality (no rigid body has it)");
    rl.mass = in.mass;
    rl.com = o.translation();
    rl.inertia = o.linear() * I * o.linear().transpose();
  }
  for (const auto& v : l->visual_array) {
    Geometry g = toGeometry(v->geometry, v->origin, where);
    if (v->material) g.rgba = {v->material->color.r, v->material->color.g, v->material->color.b, v->material->color.a};
    rl.visuals.push_back(g);
  }
  for (const auto& c : l->collision_array) rl.collisions.push_back(toGeometry(c->geometry, c->origin, where));
  return rl;
}

// A joint, between the links of `index`. A mimic joint is held fixed (see below); q is left to
// the caller to number.
RobotJoint toJoint(const urdf::Joint& urdf_joint, const std::map<std::string, int>& index, const std::string& src) {
  const urdf::Joint* uj = &urdf_joint;
  RobotJoint j;
  j.name = uj->name;
  const std::string where = src + ": joint '" + uj->name + "'";
  j.parent = index.at(uj->parent_link_name);
  j.child = index.at(uj->child_link_name);
  j.origin = toIso(uj->parent_to_joint_origin_transform);
  switch (uj->type) {
    case urdf::Joint::REVOLUTE: j.type = RobotJoint::Type::Revolute; break;
    case urdf::Joint::CONTINUOUS: j.type = RobotJoint::Type::Continuous; break;
    case urdf::Joint::PRISMATIC: j.type = RobotJoint::Type::Prismatic; break;
    case urdf::Joint::FIXED: j.type = RobotJoint::Type::Fixed; break;
    default:
      throw RobotModelError(where + ": unsupported joint type (expected revolute, continuous, prismatic or fixed)");
  }
  if (j.type != RobotJoint::Type::Fixed && uj->mimic) {
    // a mimic joint (a finger following another) is held, not actuated: fixed at its value
    // for the master at zero, so that it neither counts as a degree of freedom nor needs a servo
    Eigen::Vector3d a(uj->axis.x, uj->axis.y, uj->axis.z);
    if (!(a.norm() > 0)) throw RobotModelError(where + ": zero axis");
    j.mimic_of = uj->mimic->joint_name;
    j.mimic_offset = uj->mimic->offset;
    if (j.type == RobotJoint::Type::Prismatic)
      j.origin.translation() += j.origin.linear() * (a.normalized() * j.mimic_offset);
    else
      j.origin.linear() = j.origin.linear() * Eigen::AngleAxisd(j.mimic_offset, a.normalized()).toRotationMatrix();
    j.axis = a.normalized();
    j.type = RobotJoint::Type::Fixed;
  }
  if (j.type != RobotJoint::Type::Fixed) {
    Eigen::Vector3d a(uj->axis.x, uj->axis.y, uj->axis.z);
    if (!(a.norm() > 0)) throw RobotModelError(where + ": zero axis");
    j.axis = a.normalized();
    if (uj->limits && j.type != RobotJoint::Type::Continuous) {
      j.lower = uj->limits->lower;
      j.upper = uj->limits->upper;
      if (!(j.lower <= j.upper)) throw RobotModelError(where + ": lower limit above upper limit");
    }
    if (uj->limits) {
      j.effort = uj->limits->effort;
      j.velocity = uj->limits->velocity;
    }
  }
  return j;
}

}  // namespace

RobotModel RobotModel::fromUrdfString(const std::string& xml, const std::string& src) {
  Capture cap;
  console_bridge::useOutputHandler(&cap);
  urdf::ModelInterfaceSharedPtr u = urdf::parseURDF(xml);
  console_bridge::restorePreviousOutputHandler();
  if (!u) throw RobotModelError(src, 0, std::string("not a valid URDF: ") + (cap.text.empty() ? "parse failed" : cap.text));
  if (!u->getRoot()) throw RobotModelError(src, 0, "the URDF has no root link");

  RobotModel m;
  m.name_ = u->getName();
  std::map<std::string, int> index;
  const std::vector<urdf::LinkConstSharedPtr> order = treeOrder(*u, src);
  for (const auto& l : order) {
    index[l->name] = static_cast<int>(m.links_.size());
    m.links_.push_back(toLink(*l, xml, src));
    m.mass_ += m.links_.back().mass;
  }
  for (size_t k = 1; k < order.size(); ++k) {
    RobotJoint j = toJoint(*order[k]->parent_joint, index, src);
    if (j.type != RobotJoint::Type::Fixed) j.q = m.nq_++;
    m.links_[j.child].parent_joint = static_cast<int>(m.joints_.size());
    m.joints_.push_back(j);
  }
  for (const RobotJoint& j : m.joints_)
    if (!j.mimic_of.empty() && m.jointIndex(j.mimic_of) < 0)
      throw RobotModelError(src, 0, std::string("joint '") + j.name + "': mimics '" + j.mimic_of + "', which is no joint");
  m.qjoint_.assign(m.nq_, -1);
  for (size_t k = 0; k < m.joints_.size(); ++k)
    if (m.joints_[k].q >= 0) m.qjoint_[m.joints_[k].q] = static_cast<int>(k);
  if (!(m.mass_ > 0)) throw RobotModelError(src, 0, "the robot has no mass (no link has an <inertial>)");
  m.subtree_mass_.resize(m.links_.size());
  for (size_t k = 0; k < m.links_.size(); ++k) m.subtree_mass_[k] = m.links_[k].mass;
  for (size_t k = m.links_.size() - 1; k > 0; --k) m.subtree_mass_[m.parentLink(static_cast<int>(k))] += m.subtree_mass_[k];
  return m;
}

int RobotModel::linkIndex(const std::string& n) const {
  for (size_t k = 0; k < links_.size(); ++k)
    if (links_[k].name == n) return static_cast<int>(k);
  return -1;
}
int RobotModel::jointIndex(const std::string& n) const {
  for (size_t k = 0; k < joints_.size(); ++k)
    if (joints_[k].name == n) return static_cast<int>(k);
  return -1;
}

RobotData::RobotData(const RobotModel& m)
    : pose(m.links().size(), Eigen::Isometry3d::Identity()),
      axis(m.joints().size(), Eigen::Vector3d::UnitX()),
      Jcom(3, m.nv()),
      J(6, m.nv()),
      v(m.links().size(), Eigen::Vector3d::Zero()),
      w(m.links().size(), Eigen::Vector3d::Zero()),
      sub_moment(m.links().size(), Eigen::Vector3d::Zero()) {}

void forwardKinematics(const RobotModel& m, const Eigen::Isometry3d& base, const Eigen::VectorXd& q, RobotData& d) {
  d.pose[0] = base;
  const auto& joints = m.joints();
  for (size_t k = 1; k < m.links().size(); ++k) {
    const RobotJoint& j = joints[m.links()[k].parent_joint];
    Eigen::Isometry3d T = d.pose[j.parent] * j.origin;
    if (j.type == RobotJoint::Type::Revolute || j.type == RobotJoint::Type::Continuous)
      T.linear() = T.linear() * Eigen::AngleAxisd(q[j.q], j.axis).toRotationMatrix();
    else if (j.type == RobotJoint::Type::Prismatic)
      T.translation() += T.linear() * (j.axis * q[j.q]);
    d.pose[k] = T;
    d.axis[m.links()[k].parent_joint] = T.linear() * j.axis;
  }
}

const Eigen::Vector3d& centerOfMass(const RobotModel& m, RobotData& d) {
  d.com.setZero();
  for (size_t k = 0; k < m.links().size(); ++k) d.com += m.links()[k].mass * (d.pose[k] * m.links()[k].com);
  d.com /= m.mass();
  return d.com;
}

namespace {
// -[r]x: the base's angular columns of a point's Jacobian, r from the base (v = v_base + w x r)
Eigen::Matrix3d minusCross(const Eigen::Vector3d& r) {
  Eigen::Matrix3d S;
  S << 0, r.z(), -r.y(), -r.z(), 0, r.x(), r.y(), -r.x(), 0;
  return S;
}
}  // namespace

void frameJacobian(const RobotModel& m, RobotData& d, int link, const Eigen::Vector3d& p_local) {
  d.J.setZero();
  const Eigen::Vector3d p = d.pose[link] * p_local;
  const Eigen::Vector3d r = p - d.pose[0].translation();
  d.J.block<3, 3>(0, 0).setIdentity();
  d.J.block<3, 3>(0, 3) = minusCross(r);
  d.J.block<3, 3>(3, 3).setIdentity();
  for (int l = link; m.links()[l].parent_joint >= 0;) {
    const int ji = m.links()[l].parent_joint;
    const RobotJoint& j = m.joints()[ji];
    if (j.q >= 0) {
      const Eigen::Vector3d& a = d.axis[ji];
      if (j.type == RobotJoint::Type::Prismatic) {
        d.J.block<3, 1>(0, 6 + j.q) = a;
      } else {
        d.J.block<3, 1>(0, 6 + j.q) = a.cross(p - d.pose[j.child].translation());
        d.J.block<3, 1>(3, 6 + j.q) = a;
      }
    }
    l = j.parent;
  }
}

void comJacobian(const RobotModel& m, RobotData& d) {
  const auto& links = m.links();
  for (size_t k = 0; k < links.size(); ++k) d.sub_moment[k] = links[k].mass * (d.pose[k] * links[k].com);
  for (size_t k = links.size() - 1; k > 0; --k)  // children come after their parents (forwardKinematics)
    d.sub_moment[m.parentLink(static_cast<int>(k))] += d.sub_moment[k];
  const double M = m.mass();
  d.Jcom.setZero();
  d.Jcom.leftCols<3>().setIdentity();
  d.Jcom.block<3, 3>(0, 3) = minusCross(d.sub_moment[0] / M - d.pose[0].translation());  // the CoM from the base
  for (size_t ji = 0; ji < m.joints().size(); ++ji) {
    const RobotJoint& j = m.joints()[ji];
    if (j.q < 0) continue;
    const Eigen::Vector3d& a = d.axis[ji];
    const double ms = m.subtreeMass(j.child);
    if (j.type == RobotJoint::Type::Prismatic) d.Jcom.col(6 + j.q) = a * (ms / M);
    else d.Jcom.col(6 + j.q) = a.cross(d.sub_moment[j.child] - ms * d.pose[j.child].translation()) / M;
  }
}

Eigen::Vector3d comVelocity(const RobotModel& m, RobotData& d, const Eigen::Vector3d& v, const Eigen::Vector3d& w,
                            const Eigen::VectorXd& dq) {
  d.v[0] = v;
  d.w[0] = w;
  Eigen::Vector3d sum = m.links()[0].mass * (v + w.cross(d.pose[0].linear() * m.links()[0].com));
  for (size_t k = 1; k < m.links().size(); ++k) {  // parents come first (forwardKinematics)
    const int ji = m.links()[k].parent_joint;
    const RobotJoint& j = m.joints()[ji];
    const int p = j.parent;
    d.w[k] = d.w[p];
    d.v[k] = d.v[p] + d.w[p].cross(d.pose[k].translation() - d.pose[p].translation());
    if (j.q >= 0) {  // the joint turns (or slides) at the child frame's origin
      if (j.type == RobotJoint::Type::Prismatic) d.v[k] += d.axis[ji] * dq[j.q];
      else d.w[k] += d.axis[ji] * dq[j.q];
    }
    const RobotLink& l = m.links()[k];
    if (l.mass > 0) sum += l.mass * (d.v[k] + d.w[k].cross(d.pose[k].linear() * l.com));
  }
  return sum / m.mass();
}

Eigen::MatrixXd massMatrix(const RobotModel& m, RobotData& d) {
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(m.nv(), m.nv());
  for (size_t k = 0; k < m.links().size(); ++k) {
    const RobotLink& l = m.links()[k];
    if (l.mass <= 0.0) continue;
    frameJacobian(m, d, static_cast<int>(k), l.com);
    const Eigen::Matrix3d& R = d.pose[k].linear();
    M.noalias() += l.mass * d.J.topRows<3>().transpose() * d.J.topRows<3>();
    M.noalias() += d.J.bottomRows<3>().transpose() * (R * l.inertia * R.transpose()) * d.J.bottomRows<3>();
  }
  return M;
}

}  // namespace walker
