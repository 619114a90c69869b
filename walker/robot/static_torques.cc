#include "walker/robot/static_torques.h"

#include <algorithm>
#include <cmath>

namespace walker {

StaticTorques::StaticTorques(const RobotModel& m, double g)
    : m_(m), g_(g), f_(m.links().size()), n_(m.links().size()), tau_(Eigen::VectorXd::Zero(m.nq())) {}

const Eigen::VectorXd& StaticTorques::compute(const RobotData& d, const ContactForce* contacts, int n) {
  const auto& links = m_.links();
  const Eigen::Vector3d gv(0, 0, -g_);
  // each link's external wrench about the world origin: its weight, and the ground's push
  for (size_t b = 0; b < links.size(); ++b) {
    f_[b] = links[b].mass * gv;
    n_[b] = (d.pose[b] * links[b].com).cross(f_[b]);
  }
  for (int c = 0; c < n; ++c) {
    f_[contacts[c].link] += contacts[c].force;
    n_[contacts[c].link] += contacts[c].point.cross(contacts[c].force);
  }
  // children come after their parents: a reverse sweep gathers each subtree into its root
  for (size_t b = links.size(); b-- > 1;) {
    const int parent = m_.joints()[links[b].parent_joint].parent;
    f_[parent] += f_[b];
    n_[parent] += n_[b];
  }
  // the motor balances what acts on the subtree beyond it, about (along) its axis
  for (int k = 0; k < m_.nq(); ++k) {
    const RobotJoint& j = m_.qJoint(k);
    const Eigen::Vector3d& a = d.axis[links[j.child].parent_joint];
    if (j.type == RobotJoint::Type::Prismatic) {
      tau_[k] = -a.dot(f_[j.child]);
    } else {
      const Eigen::Vector3d p = d.pose[j.child].translation();
      tau_[k] = -a.dot(n_[j.child] - p.cross(f_[j.child]));
    }
  }
  return tau_;
}

double SoleOnGround::distance(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d d = p - pose.translation().head<2>();
  const Eigen::Vector2d u = pose.linear().topLeftCorner<2, 2>().transpose() * d;  // in the sole's axes
  return std::hypot(std::max(std::abs(u.x()) - half_length, 0.0), std::max(std::abs(u.y()) - half_width, 0.0));
}

int groundReaction(double mass, double g, const Eigen::Vector3d& com_acc, const Eigen::Vector2d& cop,
                   const SoleOnGround sole[2], const bool in_contact[2], ContactForce out[2]) {
  const Eigen::Vector3d F = mass * (com_acc + Eigen::Vector3d(0, 0, g));
  if (in_contact[0] != in_contact[1]) {
    const SoleOnGround& s = sole[in_contact[0] ? 0 : 1];
    out[0] = {s.link, Eigen::Vector3d(cop.x(), cop.y(), s.pose.translation().z()), F};
    return 1;
  }
  if (!in_contact[0]) return 0;
  const double dl = sole[0].distance(cop), dr = sole[1].distance(cop);
  const double w = dl + dr > 0 ? dr / (dl + dr) : 0.5;  // the left sole's share
  // each share acts at its sole centre plus the CoP's offset from the point between the
  // centres where the shares balance, so that together they act at the CoP
  const Eigen::Vector2d cl = sole[0].pose.translation().head<2>(), cr = sole[1].pose.translation().head<2>();
  const Eigen::Vector2d off = cop - (cr + w * (cl - cr));
  for (int f = 0; f < 2; ++f) {
    const Eigen::Vector3d c = sole[f].pose.translation();
    out[f] = {sole[f].link, Eigen::Vector3d(c.x() + off.x(), c.y() + off.y(), c.z()), (f == 0 ? w : 1.0 - w) * F};
  }
  return 2;
}

}  // namespace walker
