#include "telemetry/fall_leads.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace telemetry {

void FallLeads::watch(const walksim::Simulation& sim) {
  if (!sim.physics()) return;
  const double t = sim.last().t;
  const walksim::Measurement& m = sim.measured();
  const walker::WalkingReference& r = sim.reference();
  const walker::WalkerParams& p = sim.params();
  // single support as planned: the stance sole alone carries the robot
  const bool single = r.foot[0].contact != r.foot[1].contact;
  const walker::RobotModel& model = sim.robot()->description().model;
  const size_t nq = static_cast<size_t>(model.nq()), kJoints = 8, kTrunk = kJoints + 2 * nq;
  if (leads_.empty()) leads_.resize(kTrunk + 1);
  if (single) {
    const int f = r.foot[0].contact ? 0 : 1;
    const std::string name = f == 0 ? "left" : "right";
    if (m.sole[f][2] > kSoleUp) held(f, t, [&] { return "the stance sole (" + name + ") off the ground"; });
    const double c = std::cos(m.sole[f][3]), s = std::sin(m.sole[f][3]);
    const Eigen::Vector2d d = m.cop - m.sole[f].head<2>();
    const double ex = p.foot_length / 2 - std::abs(c * d.x() + s * d.y());
    const double ey = p.foot_width / 2 - std::abs(-s * d.x() + c * d.y());
    if (std::min(ex, ey) < kCopEdge) {
      const int edge = ex < kCopEdge && ey < kCopEdge ? 2 : ey < ex ? 0 : 1;
      static const char* const kEdge[3] = {"side edge", "toe or heel edge", "corner"};
      held(2 + 3 * f + edge, t, [&] {
        return std::string("the measured CoP at the ") + kEdge[edge] + " of the stance sole (" + name + ")";
      });
    }
  }
  const Eigen::VectorXd& q = sim.robot()->humanoid().q();
  for (size_t k = 0; k < nq; ++k) {
    const walker::RobotJoint& j = model.qJoint(static_cast<int>(k));
    if (q[k] < j.lower + kJointMargin) held(kJoints + 2 * k, t, [&] { return "joint " + j.name + " at its lower limit"; });
    else if (q[k] > j.upper - kJointMargin)
      held(kJoints + 2 * k + 1, t, [&] { return "joint " + j.name + " at its upper limit"; });
  }
  const Eigen::Vector3d up = m.trunk.linear().col(2);
  if (std::acos(std::clamp(up.z(), -1.0, 1.0)) > kTrunkTilt) held(kTrunk, t, [] { return std::string("the trunk tilted past 0.2 rad"); });
}

nlohmann::json FallLeads::leads(double fall) const {
  std::vector<const Lead*> in;
  for (const Lead& l : leads_)
    if (!l.what.empty() && l.last >= fall - kWindow) in.push_back(&l);
  std::sort(in.begin(), in.end(), [](const Lead* a, const Lead* b) { return a->since < b->since; });
  nlohmann::json a = nlohmann::json::array();
  for (const Lead* l : in) a.push_back({{"t", l->since}, {"what", l->what}});
  return a;
}

std::string FallLeads::words(const nlohmann::json& leads) {
  std::string s;
  for (const auto& l : leads) {
    char b[48];
    std::snprintf(b, sizeof b, " from %.3f s", l["t"].get<double>());
    s += (s.empty() ? "" : "; ") + l["what"].get<std::string>() + b;
  }
  return s;
}

}  // namespace telemetry
