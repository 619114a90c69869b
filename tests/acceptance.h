#pragma once
// What the end-to-end tests read back from a run's folder: its CSV files, its trace's columns by
// name, and the walking acceptance measured on it.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sim/tick_record.h"
#include "walker/mpc/polygon.h"
#include "walker/mpc/types.h"

namespace walksim_test {

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Rows of a CSV file as strings.
inline std::vector<std::vector<std::string>> readCsv(const std::filesystem::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(p);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) f.push_back(cell);
    if (!line.empty() && line.back() == ',') f.push_back("");
    rows.push_back(f);
  }
  return rows;
}

// Reads a trace's columns by name.
struct Trace {
  std::vector<std::vector<std::string>> rows;
  std::unordered_map<std::string, size_t> index;  // column name -> position (a 1 kHz trace is read by name a lot)
  explicit Trace(const std::filesystem::path& p) : rows(readCsv(p)) {
    if (!rows.empty())
      for (size_t c = 0; c < rows[0].size(); ++c) index.emplace(rows[0][c], c);
  }
  size_t col(const std::string& name) const {
    const auto it = index.find(name);
    EXPECT_NE(it, index.end()) << name;
    return it == index.end() ? rows[0].size() : it->second;
  }
  double at(size_t r, const std::string& name) const { return std::stod(rows[r].at(col(name))); }
};

// The walking acceptance, measured on one run: landings against their plan, and the measured
// CoP against the stance sole over the ticks the plan has in single support.
struct Acceptance {
  double worst_landing = 0, worst_landing_yaw = 0;  // [m], [rad]
  // the same landings as the robot's own state estimator put them (the frame of a plan made on
  // the estimate: how well the foot went where it was meant to, less the odometry's drift) [m]
  double worst_estimated_landing = 0;
  double cop_inside = 1.0;                          // fraction of single-support ticks
  // the same over the single-support ticks where the stance sole alone carries a load (not a
  // swing sole still unloading or already touching down), within Bullet's contact scatter
  double cop_inside_alone = 1.0;
  int alone_ticks = 0;
  double cop_outside = 0;                           // farthest the CoP went out of the stance sole [m]
  double cop_outside_alone = 0;  // the same where that sole alone carries a load [m] (where the
                                 // swing sole still touches, the CoP lies between both soles)
  double cop_outside_support = 0;  // farthest it went out of the soles in contact, every tick [m]
  double worst_ik_residual = 0;
  double worst_com = 0;                             // measured CoM off the planned one [m]
  double worst_estimate = 0, worst_estimate_vel = 0;  // the state estimator's CoM off the truth [m], [m/s]
  // the measured CoP off the measured CoM's ground projection after the first second, in double
  // support [m] (standing, it holds the CoM over its CoP)
  double worst_standing_cop = 0;
  int single_ticks = 0;
  int airborne_ticks = 0;  // no sole carried a load: no CoP (the robot's reports its CoM's projection)
  int longest_airborne = 0;  // the most such ticks in a row (a hop, where it is more than a few)
  int landings = 0;
};
// One tick as the acceptance reads it: the measured soles (x, y, z, yaw) and their loads, the
// measured CoP, the planned phase, the IK's residual, the measured CoM off the planned one.
struct AcceptanceTick {
  Eigen::Vector4d sole[2];
  double fz[2] = {0, 0};
  Eigen::Vector2d cop{0, 0};
  walker::Phase phase = walker::Phase::Double;
  double ik_residual = 0, com_error = 0;
  double estimate_error = 0, estimate_vel_error = 0;
  double t = 0;
  Eigen::Vector2d meas_com{0, 0};  // the measured CoM's ground projection
};

inline AcceptanceTick acceptanceTick(const walksim::FrameState& f) {
  AcceptanceTick t;
  for (int k = 0; k < 2; ++k) {
    t.sole[k] = f.meas_sole[k];
    t.fz[k] = f.contact_fz[k];
  }
  t.cop = f.meas_cop;
  t.phase = f.phase;
  t.ik_residual = f.ik_residual;
  t.com_error = (f.meas_com.head<2>() - f.com.head<2>()).norm();
  t.estimate_error = f.est_com_error;
  t.estimate_vel_error = f.est_com_vel_error;
  t.t = f.t;
  t.meas_com = f.meas_com.head<2>();
  return t;
}

// The acceptance, tick by tick and landing by landing: the same measure for a finished run's
// files and for a run watched in-process.
class AcceptanceMeter {
 public:
  // How far a CoP on the edge of a sole that alone carries the robot (rolling on that edge) is
  // measured beyond the sole's nominal rectangle: Bullet's contact points lie up to the colliders'
  // margin (1 mm, physics/humanoid.cc) outside a convex hull, a box's points on a plane are found
  // by tilting the box slightly (btConvexPlaneCollisionAlgorithm's perturbation), and a sole
  // tilted on its edge projects a shorter rectangle. Measured: at 0.1 mm the small robot's CoP
  // was outside on 5% of those ticks, at 1 mm on none of any robot's.
  static constexpr double kContactScatter = 1e-3;
  AcceptanceMeter(double foot_length, double foot_width) : half_l_(foot_length / 2), half_w_(foot_width / 2) {}

  // a landing, the measured sole less its plan
  void landing(double dx, double dy, double dyaw) {
    a_.worst_landing = std::max(a_.worst_landing, std::hypot(dx, dy));
    a_.worst_landing_yaw = std::max(a_.worst_landing_yaw, std::abs(std::remainder(dyaw, 2 * M_PI)));
    ++a_.landings;
  }
  // the same landing where the state estimator put it, less its plan
  void estimatedLanding(double dx, double dy) {
    a_.worst_estimated_landing = std::max(a_.worst_estimated_landing, std::hypot(dx, dy));
  }

  void tick(const AcceptanceTick& t) {
    a_.worst_ik_residual = std::max(a_.worst_ik_residual, t.ik_residual);
    a_.worst_com = std::max(a_.worst_com, t.com_error);
    a_.worst_estimate = std::max(a_.worst_estimate, t.estimate_error);
    a_.worst_estimate_vel = std::max(a_.worst_estimate_vel, t.estimate_vel_error);
    // the soles that carry a load, as their measured rectangles
    std::vector<Eigen::Vector2d> corners;
    for (int f = 0; f < 2; ++f) {
      if (t.fz[f] < 1.0) continue;
      for (const double sx : {-half_l_, half_l_})
        for (const double sy : {-half_w_, half_w_})
          corners.push_back(t.sole[f].head<2>() + Eigen::Rotation2Dd(t.sole[f][3]) * Eigen::Vector2d(sx, sy));
    }
    if (corners.empty()) {
      ++a_.airborne_ticks;
      a_.longest_airborne = std::max(a_.longest_airborne, ++in_air_);
      return;
    }
    in_air_ = 0;
    if (t.t >= 1.0 && t.phase == walker::Phase::Double)
      a_.worst_standing_cop = std::max(a_.worst_standing_cop, (t.cop - t.meas_com).norm());
    a_.cop_outside_support = std::max(a_.cop_outside_support, walker::convexHull(corners).violation(t.cop));
    if (t.phase == walker::Phase::Double) return;
    const Eigen::Vector4d& s = t.sole[t.phase == walker::Phase::Left ? 0 : 1];
    const Eigen::Vector2d p = Eigen::Rotation2Dd(-s[3]) * (t.cop - s.head<2>());
    // inside the sole; a CoP on its edge (the robot on one edge of its sole) up to 0.1 mm of rounding
    inside_ += std::abs(p.x()) <= half_l_ + 1e-4 && std::abs(p.y()) <= half_w_ + 1e-4;
    const double outside = std::hypot(std::max(std::abs(p.x()) - half_l_, 0.0), std::max(std::abs(p.y()) - half_w_, 0.0));
    a_.cop_outside = std::max(a_.cop_outside, outside);
    ++a_.single_ticks;
    if (t.fz[t.phase == walker::Phase::Left ? 1 : 0] < 1.0) {
      a_.cop_outside_alone = std::max(a_.cop_outside_alone, outside);
      inside_alone_ += std::abs(p.x()) <= half_l_ + kContactScatter && std::abs(p.y()) <= half_w_ + kContactScatter;
      ++a_.alone_ticks;
    }
  }

  Acceptance result() const {
    Acceptance a = a_;
    if (a.single_ticks > 0) a.cop_inside = static_cast<double>(inside_) / a.single_ticks;
    if (a.alone_ticks > 0) a.cop_inside_alone = static_cast<double>(inside_alone_) / a.alone_ticks;
    return a;
  }

 private:
  double half_l_, half_w_;
  Acceptance a_;
  int inside_ = 0, inside_alone_ = 0, in_air_ = 0;
};

// The acceptance of a finished run, from its files (its trace at 1 kHz for every tick).
inline Acceptance measure(const std::filesystem::path& out) {
  const auto j = nlohmann::json::parse(slurp(out / "run.json"));
  AcceptanceMeter meter(j["params"]["foot_length"].get<double>(), j["params"]["foot_width"].get<double>());
  const auto steps = readCsv(out / "footsteps.csv");
  for (size_t k = 3; k < steps.size(); ++k) {  // rows 1 and 2: the initial stances
    meter.landing(std::stod(steps[k][7]) - std::stod(steps[k][4]), std::stod(steps[k][8]) - std::stod(steps[k][5]),
                  std::stod(steps[k][9]) - std::stod(steps[k][6]));
    meter.estimatedLanding(std::stod(steps[k][10]) - std::stod(steps[k][4]), std::stod(steps[k][11]) - std::stod(steps[k][5]));
  }
  const Trace tr(out / "trace.csv");
  for (size_t r = 1; r < tr.rows.size(); ++r) {
    AcceptanceTick t;
    int k = 0;
    for (const std::string f : {"meas_lfoot_", "meas_rfoot_"}) {
      t.sole[k] = {tr.at(r, f + "x"), tr.at(r, f + "y"), 0.0, tr.at(r, f + "yaw")};
      t.fz[k] = tr.at(r, k == 0 ? "lcontact_fz" : "rcontact_fz");
      ++k;
    }
    t.cop = {tr.at(r, "meas_cop_x"), tr.at(r, "meas_cop_y")};
    const std::string& phase = tr.rows[r][tr.col("phase")];
    t.phase = phase == "left" ? walker::Phase::Left : phase == "right" ? walker::Phase::Right : walker::Phase::Double;
    t.ik_residual = tr.at(r, "ik_residual");
    t.com_error = std::hypot(tr.at(r, "meas_com_x") - tr.at(r, "com_x"), tr.at(r, "meas_com_y") - tr.at(r, "com_y"));
    t.estimate_error = tr.at(r, "est_com_error");
    t.estimate_vel_error = tr.at(r, "est_com_vel_error");
    t.t = tr.at(r, "t");
    t.meas_com = {tr.at(r, "meas_com_x"), tr.at(r, "meas_com_y")};
    meter.tick(t);
  }
  return meter.result();
}

}  // namespace walksim_test
