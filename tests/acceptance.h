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

#include "walker/mpc/polygon.h"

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
  double cop_inside = 1.0;                          // fraction of single-support ticks
  double cop_outside = 0;                           // farthest the CoP went out of the stance sole [m]
  double cop_outside_support = 0;  // farthest it went out of the soles in contact, every tick [m]
  double worst_ik_residual = 0;
  double worst_com = 0;                             // measured CoM off the planned one [m]
  int single_ticks = 0;
  int airborne_ticks = 0;  // no sole carried a load: no CoP (the robot's reports its CoM's projection)
  int longest_airborne = 0;  // the most such ticks in a row (a hop, where it is more than a few)
  int landings = 0;
};
inline Acceptance measure(const std::filesystem::path& out) {
  const auto j = nlohmann::json::parse(slurp(out / "run.json"));
  const double half_l = j["params"]["foot_length"].get<double>() / 2, half_w = j["params"]["foot_width"].get<double>() / 2;
  Acceptance a;
  const auto steps = readCsv(out / "footsteps.csv");
  for (size_t k = 3; k < steps.size(); ++k) {  // rows 1 and 2: the initial stances
    const double dx = std::stod(steps[k][7]) - std::stod(steps[k][4]), dy = std::stod(steps[k][8]) - std::stod(steps[k][5]);
    a.worst_landing = std::max(a.worst_landing, std::hypot(dx, dy));
    a.worst_landing_yaw =
        std::max(a.worst_landing_yaw, std::abs(std::remainder(std::stod(steps[k][9]) - std::stod(steps[k][6]), 2 * M_PI)));
  }
  a.landings = static_cast<int>(steps.size()) - 3;
  const Trace tr(out / "trace.csv");
  int inside = 0, in_air = 0;
  for (size_t r = 1; r < tr.rows.size(); ++r) {
    a.worst_ik_residual = std::max(a.worst_ik_residual, tr.at(r, "ik_residual"));
    a.worst_com = std::max(a.worst_com, std::hypot(tr.at(r, "meas_com_x") - tr.at(r, "com_x"), tr.at(r, "meas_com_y") - tr.at(r, "com_y")));
    // the soles that carry a load, as their measured rectangles
    std::vector<Eigen::Vector2d> corners;
    for (const std::string f : {"meas_lfoot_", "meas_rfoot_"}) {
      if (tr.at(r, f == "meas_lfoot_" ? "lcontact_fz" : "rcontact_fz") < 1.0) continue;
      for (const double sx : {-half_l, half_l})
        for (const double sy : {-half_w, half_w})
          corners.push_back(Eigen::Vector2d(tr.at(r, f + "x"), tr.at(r, f + "y")) +
                            Eigen::Rotation2Dd(tr.at(r, f + "yaw")) * Eigen::Vector2d(sx, sy));
    }
    const Eigen::Vector2d cop(tr.at(r, "meas_cop_x"), tr.at(r, "meas_cop_y"));
    if (corners.empty()) {
      ++a.airborne_ticks;
      a.longest_airborne = std::max(a.longest_airborne, ++in_air);
      continue;
    }
    in_air = 0;
    a.cop_outside_support = std::max(a.cop_outside_support, walker::convexHull(corners).violation(cop));
    const std::string& phase = tr.rows[r][tr.col("phase")];
    if (phase != "left" && phase != "right") continue;
    const std::string f = phase == "left" ? "meas_lfoot_" : "meas_rfoot_";
    const Eigen::Vector2d p = Eigen::Rotation2Dd(-tr.at(r, f + "yaw")) *
                              Eigen::Vector2d(tr.at(r, "meas_cop_x") - tr.at(r, f + "x"), tr.at(r, "meas_cop_y") - tr.at(r, f + "y"));
    // inside the sole; a CoP on its edge (the robot on one edge of its sole) up to 0.1 mm of rounding
    inside += std::abs(p.x()) <= half_l + 1e-4 && std::abs(p.y()) <= half_w + 1e-4;
    a.cop_outside = std::max(a.cop_outside, std::hypot(std::max(std::abs(p.x()) - half_l, 0.0),
                                                       std::max(std::abs(p.y()) - half_w, 0.0)));
    ++a.single_ticks;
  }
  if (a.single_ticks > 0) a.cop_inside = static_cast<double>(inside) / a.single_ticks;
  return a;
}

}  // namespace walksim_test
