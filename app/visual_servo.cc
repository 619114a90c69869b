#include "app/visual_servo.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "telemetry/plots.h"
#include "walker/mpc/reference_limits.h"
#include "walker/robot/robot_model.h"

namespace walksim {
namespace {

using Clock = std::chrono::steady_clock;

double wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }

constexpr double kNear = 0.1;  // [m] from the goal: the error from where the feet will stop
constexpr double kRecheck = 1.5;  // [tolerances] standing, a goal further than this is walked to again
constexpr double kSettle = 0.5;   // [s] standing this long first (the CoM settled over the feet)
constexpr double kAccel = 0.5, kYawAccel = 1.0;  // the command's ramp [m/s^2], [rad/s^2], the teleop's

vision::Intrinsics intrinsicsOf(const walker::CameraParams& c) {
  return vision::Intrinsics::fromHorizontalFov(c.width, c.height, c.hfov_deg * M_PI / 180.0);
}

}  // namespace

telemetry::ViewOptions headCameraView(const walker::CameraParams& c, bool physics) {
  telemetry::ViewOptions v;
  v.width = c.width;
  v.height = c.height;
  v.fov_deg = intrinsicsOf(c).verticalFov() * 180.0 / M_PI;
  v.camera = physics ? "camera" : "fixed";
  v.overlays = false;
  v.samples = 4;  // a camera integrates each pixel: edges grey in proportion, corners to a fraction of a pixel
  return v;
}

void drawServoState(cv::Mat& image, double t, int marker, const ServoRecord& s) {
  const cv::Scalar green(60, 200, 60), red(40, 40, 230);
  char line[160];
  std::snprintf(line, sizeof line, "t %.2f s  marker %d %s", t, marker, s.visible ? "seen" : "NOT SEEN");
  cv::putText(image, line, {10, 24}, cv::FONT_HERSHEY_SIMPLEX, 0.6, s.visible ? green : red, 2, cv::LINE_AA);
  std::snprintf(line, sizeof line, "goal %+.3f %+.3f m %+.1f deg%s", s.error.x(), s.error.y(), s.error.z() * 180 / M_PI,
                s.reached ? "  REACHED" : "");
  cv::putText(image, line, {10, 48}, cv::FONT_HERSHEY_SIMPLEX, 0.6, green, 2, cv::LINE_AA);
  std::snprintf(line, sizeof line, "cmd vx %+.3f vy %+.3f wz %+.3f", s.command.x(), s.command.y(), s.command.z());
  cv::putText(image, line, {10, 72}, cv::FONT_HERSHEY_SIMPLEX, 0.6, green, 2, cv::LINE_AA);
}

namespace {

const RobotDescription& robotOf(const Session& s, const RobotDescription& r) {
  if (r.camera.empty())
    throw SessionError(s.path, s.servo->line, "servo: the robot (" + r.path + ") has no camera: its description names no 'camera:' link");
  return r;
}

const Marker& markerOf(const Session& s) {
  for (const Marker& m : s.world.markers)
    if (m.id == s.servo->marker) return m;
  throw SessionError(s.path, s.servo->line, "servo: no marker " + std::to_string(s.servo->marker) + " in world.markers");
}

Eigen::Isometry3d planar(double x, double y, double yaw) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, 0);
  return T;
}

double mid(double a, double b) { return std::atan2(std::sin(a) + std::sin(b), std::cos(a) + std::cos(b)); }

}  // namespace

// Where the feet's middle ends if the walker stops now: beside the last foot landed, where the
// walker puts the other one.
Eigen::Isometry3d stopFrame(const Simulation& sim) {
  const walker::Footstep& stance = sim.walker().footsteps().back();
  Eigen::Isometry3d T = planar(stance.x, stance.y, stance.yaw);
  T.translate(Eigen::Vector3d(0, (stance.foot == walker::Foot::Left ? -0.5 : 0.5) * sim.params().feet_distance, 0));
  return T;
}

// The robot's place without its sway: the middle of the two feet it stands on, moving
// straight to the middle of the next two over the step (the stance foot and the landing the
// MPC previews), as the walker plans it.
Eigen::Isometry3d walkingFrame(const Simulation& sim) {
  const auto& fs = sim.walker().footsteps();
  const walker::Footstep &a = fs[fs.size() - 2], &b = fs.back();
  const Eigen::Vector3d from(0.5 * (a.x + b.x), 0.5 * (a.y + b.y), mid(a.yaw, b.yaw));
  const auto& next = sim.walker().previewedSteps();
  const bool standing = sim.command().vx == 0 && sim.command().vy == 0 && sim.command().wz == 0 &&
                        sim.reference().phase == walker::Phase::Double;
  if (next.empty() || standing)
    return planar(from.x(), from.y(), from.z());
  const Eigen::Vector3d to(0.5 * (b.x + next[0].x), 0.5 * (b.y + next[0].y), mid(b.yaw, next[0].yaw));
  const double s = std::clamp((sim.nextTime() - b.t_touchdown) / sim.params().step_period, 0.0, 1.0);
  return planar(from.x() + s * (to.x() - from.x()), from.y() + s * (to.y() - from.y()),
                from.z() + s * wrap(to.z() - from.z()));
}

VisualServo::VisualServo(const Session& s, const Simulation& sim, const RobotDescription& robot, const std::string& servo_csv,
                         const std::string& camera_video, const std::string& figures_dir)
    : session_(s),
      figures_dir_(figures_dir),
      robot_(robotOf(s, robot)),
      p_(*s.servo),
      marker_(markerOf(s)),
      player_(s, sim.params().control_dt),
      k_(intrinsicsOf(robot_.camera_params)),
      camera_(headCameraView(robot_.camera_params, sim.physics()), sim.physics() ? &robot_ : nullptr,
              sim.params().foot_length, sim.params().foot_width),
      data_(std::make_unique<walker::RobotData>(robot_.model)),
      noise_rng_(robot_.sensors.seed),
      period_(1.0 / robot_.camera_params.rate) {
  // open loop: the camera where half-sitting puts it, from the CoM's point on the ground
  const walker::RobotModel& m = robot_.model;
  walker::forwardKinematics(m, Eigen::Isometry3d::Identity(), robot_.half_sitting, *data_);
  const Eigen::Vector3d com = walker::centerOfMass(m, *data_);
  const double sole_z = (data_->pose[robot_.feet[0].link_index] * robot_.feet[0].center).z();
  ground_T_camera_ = telemetry::opticalFromLink(data_->pose[m.linkIndex(robot_.camera)]);
  ground_T_camera_.translation() -= Eigen::Vector3d(com.x(), com.y(), sole_z);
  camera_.setWorld(&s.world);
  if (!camera_video.empty())
    video_ = std::make_unique<telemetry::AsyncVideoWriter>(camera_video, 1.0 / period_, cv::Size(k_.width, k_.height));
  csv_.open(servo_csv, {"t", "visible", "err_x", "err_y", "err_yaw", "cmd_vx", "cmd_vy", "cmd_wz", "reached",
                        "true_err_x", "true_err_y", "true_err_yaw", "blind_err_x", "blind_err_y", "blind_err_yaw"});
}

VisualServo::~VisualServo() {
  if (video_) video_->close();
}

// The run's servo figures: its error against time with the sway cancelled (what it servoed) and
// as a servo blind to the sway would have taken it, on the same frames; and the top view with
// the marker, the goal, and the feet's path and landings.
void VisualServo::onEnd(const Simulation& sim) {
  if (figures_dir_.empty()) return;
  const char* names[3] = {"forward", "sideways", "heading"};
  const unsigned char colour[3][3] = {{200, 80, 20}, {40, 140, 40}, {30, 30, 200}};  // BGR
  std::vector<telemetry::Series> lines;
  for (int c = 0; c < 3; ++c) {
    telemetry::Series with = plot_[c], blind = plot_[3 + c];
    with.b = colour[c][0], with.g = colour[c][1], with.r = colour[c][2];
    with.label = std::string(names[c]) + ", sway cancelled";
    blind.b = static_cast<unsigned char>(155 + colour[c][0] / 3), blind.g = static_cast<unsigned char>(155 + colour[c][1] / 3),
    blind.r = static_cast<unsigned char>(155 + colour[c][2] / 3);
    blind.label = std::string(names[c]) + ", blind to sway";
    blind.thickness = 1;
    lines.push_back(blind);
    lines.push_back(with);
  }
  telemetry::Series truth = truth_;
  truth.label = "distance, the truth";
  truth.thickness = 3;
  lines.push_back(truth);
  telemetry::plotLines(figures_dir_ + "/servo-error.png", session_.name + ": the goal's error as the servo sees it", "t [s]",
                       "cm / deg", lines);
  // top view
  std::vector<telemetry::Series> top;
  telemetry::Series path = path_;
  path.r = 220, path.label = "the feet's middle";
  top.push_back(path);
  const Eigen::Isometry3d M = marker_.pose();
  const Eigen::Vector3d a = M * Eigen::Vector3d(-marker_.size, 0, 0), b = M * Eigen::Vector3d(marker_.size, 0, 0);
  const Eigen::Vector3d n = M.linear().col(2);
  telemetry::Series board, facing, goal;
  board.x = {a.x(), b.x()}, board.y = {a.y(), b.y()}, board.thickness = 5, board.label = "marker " + std::to_string(marker_.id);
  facing.x = {M.translation().x(), M.translation().x() + p_.distance * n.x()};
  facing.y = {M.translation().y(), M.translation().y() + p_.distance * n.y()};
  facing.b = 160, facing.g = 160, facing.r = 160, facing.thickness = 1, facing.label = "where it looks";
  const Eigen::Vector2d g = M.translation().head<2>() + p_.distance * n.head<2>().normalized();
  goal.x = {g.x() - 0.05, g.x() + 0.05, g.x(), g.x(), g.x()};
  goal.y = {g.y(), g.y(), g.y(), g.y() - 0.05, g.y() + 0.05};
  goal.g = 150, goal.label = "the goal";
  top.push_back(board), top.push_back(facing), top.push_back(goal);
  std::vector<telemetry::FootRect> feet;
  for (const FrameStep& st : steps_) feet.push_back({st.measured ? st.meas_x : st.x, st.measured ? st.meas_y : st.y,
                                                     st.measured ? st.meas_yaw : st.yaw, st.left, false});
  telemetry::plotTopView(figures_dir_ + "/servo-topview.png", session_.name + ": to the marker by the camera", top, feet,
                         sim.params().foot_length, sim.params().foot_width);
}

void VisualServo::event(double t, const std::string& what) {
  events_.push_back({{"t", t}, {"event", what}});
  std::fprintf(stderr, "walksim: servo at %.2f s: %s\n", t, what.c_str());
}

// What the head camera sees now, into image; returns the camera's pose open loop (where it
// rides the planned trunk; in physics it is the head's, where physics has it).
Eigen::Isometry3d VisualServo::view(const Simulation& sim, cv::Mat& image) {
  static const std::vector<FrameStep> none;
  const FrameState& f = sim.record();
  const Eigen::Isometry3d planned_camera = planar(f.com.x(), f.com.y(), f.trunk_yaw) * ground_T_camera_;
  if (!sim.physics()) camera_.setFixedPose(planned_camera);
  camera_.draw(f, telemetry::FrameHistory{}, none, image);
  return planned_camera;
}

// A render added to the blurred frame's sum.
void VisualServo::expose(const cv::Mat& image) {
  if (exposed_.empty()) exposed_ = cv::Mat::zeros(image.rows, image.cols, CV_32FC3);
  image.convertTo(sample_, CV_32FC3);
  exposed_ += sample_;
  ++exposure_k_;
}

// One of a blurred frame's renders before its last.
void VisualServo::exposeSample(const Simulation& sim) {
  const auto t0 = Clock::now();
  view(sim, sample_image_);
  expose(sample_image_);
  render_ms_ += std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// A frame of the head camera as it is in physics, and what the robot knows of where it was.
void VisualServo::capture(const Simulation& sim, double t) {
  const auto t0 = Clock::now();
  const FrameState& f = sim.record();
  Frame fr;
  fr.t = t;
  const Eigen::Isometry3d planned_camera = view(sim, fr.image);
  const walker::CameraParams& c = robot_.camera_params;
  if (c.exposure > 0) {  // motion blur: the mean of the exposure's renders, this one the last
    fr.image.copyTo(sharp_);
    expose(fr.image);
    exposed_.convertTo(fr.image, CV_8UC3, 1.0 / exposure_k_);
    exposed_.setTo(0);
    exposure_k_ = 0;
  }
  if (c.noise > 0) {  // the same noise on the three channels: a grey level's
    noise_.create(fr.image.rows, fr.image.cols, CV_16SC1);
    noise_rng_.fill(noise_, cv::RNG::NORMAL, 0.0, c.noise);
    cv::Mat grey_noise;
    cv::merge(std::vector<cv::Mat>{noise_, noise_, noise_}, grey_noise);
    cv::Mat img;
    fr.image.convertTo(img, CV_16SC3);
    img += grey_noise;
    img.convertTo(fr.image, CV_8UC3);  // saturated to 0..255
  }
  // the camera by the robot's own knowledge: its joints' forward kinematics from its estimated trunk
  if (sim.physics()) {
    walker::forwardKinematics(robot_.model, Eigen::Isometry3d::Identity(), f.q, *data_);
    const Eigen::Isometry3d base_T_camera = telemetry::opticalFromLink(data_->pose[robot_.model.linkIndex(robot_.camera)]);
    fr.world_T_camera = sim.estimate().base * base_T_camera;
  } else {
    fr.world_T_camera = planned_camera;
  }
  fr.world_T_feet = walkingFrame(sim);
  fr.world_T_stop = stopFrame(sim);
  if (!have_start_) {
    feet_T_camera_start_ = fr.world_T_feet.inverse() * fr.world_T_camera;
    have_start_ = true;
  }
  render_ms_ += std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  last_capture_ = fr.image;
  pipeline_.push_back(std::move(fr));
}

// The delivered frame: the marker, the goal's error and the command.
void VisualServo::perceive(const Frame& f, const Simulation& sim) {
  const auto t0 = Clock::now();
  bool found = false;
  vision::MarkerSighting s;
  detector_.detect(f.image, k_, marker_.size, sightings_);
  found = vision::pick(sightings_, marker_.id, s);
  detect_ms_ += std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  const walker::ReferenceLimits lim = walker::ReferenceLimits::of(sim.params());
  walker::VelocityCommand& cmd = state_.command;
  const double t = sim.nextTime();
  if (found && !seen_once_ && gave_up_) found = false;  // it gave up looking: it stands
  if (found) {
    if (!seen_once_) event(t, "marker " + std::to_string(marker_.id) + " found");
    else if (!state_.visible) event(t, "marker " + std::to_string(marker_.id) + " seen again");
    seen_once_ = true;
    last_seen_t_ = t;
    // the marker in the sway-less frame of the planned feet
    // of IPPE's two poses, the one whose face looks where the marker's did (it does not turn),
    // unless it fits the corners much worse
    if (have_normal_ && s.alternative_reprojection_px < 3 * s.reprojection_px + 0.5) {
      const Eigen::Vector3d a = (f.world_T_camera * s.camera_T_marker).linear().col(2);
      const Eigen::Vector3d b = (f.world_T_camera * s.alternative).linear().col(2);
      if (b.dot(world_normal_) > a.dot(world_normal_)) std::swap(s.camera_T_marker, s.alternative);
    }
    world_normal_ = (f.world_T_camera * s.camera_T_marker).linear().col(2);
    have_normal_ = true;
    const Eigen::Isometry3d feet_T_camera =
        p_.sway_cancel ? f.world_T_feet.inverse() * f.world_T_camera : feet_T_camera_start_;
    Eigen::Isometry3d m = feet_T_camera * s.camera_T_marker;
    // near the goal, where the feet will stop counts: the error from there (the steps are small
    // by then, and the two frames all but the same)
    if (p_.sway_cancel && state_.error.head<2>().norm() < kNear && seen_once_) m = f.world_T_stop.inverse() * f.world_T_camera * s.camera_T_marker;
    // the goal (x, y, heading) from the marker's pose in a frame on the ground
    const auto goalFrom = [&](const Eigen::Isometry3d& marker) {
      Eigen::Vector3d n = marker.linear().col(2);
      n.z() = 0;
      n.normalize();
      const Eigen::Vector2d g = marker.translation().head<2>() + p_.distance * n.head<2>();
      return Eigen::Vector3d(g.x(), g.y(), std::atan2(-n.y(), -n.x()));
    };
    const Eigen::Vector3d e = goalFrom(m);
    const Eigen::Vector2d goal = e.head<2>();
    const double goal_yaw = e.z();
    const double bearing = std::atan2(m.translation().y(), m.translation().x());
    state_.error = e;
    // what a servo blind to the sway would take the error for, from the same frame: the camera
    // fixed where it was at the start
    blind_error_ = goalFrom(feet_T_camera_start_ * s.camera_T_marker);
    last_bearing_ = bearing;
    yaw_at_seen_ = sim.record().trunk_yaw;
    const double dist = goal.norm(), yaw_err = std::abs(goal_yaw);
    const auto beyond = [&](double tolerances) {
      return dist > tolerances * p_.tolerance || yaw_err > tolerances * p_.yaw_tolerance * M_PI / 180.0;
    };
    if (state_.reached && beyond(3)) state_.reached = false;
    // the stopping steps carry the feet on past where the stop was called (a centimetre or so):
    // once it stands still, a goal left beyond kRecheck tolerances is walked to again
    if (!sim.walker().support().standing()) standing_since_ = -1;
    else if (standing_since_ < 0) standing_since_ = t;
    if (state_.reached && standing_since_ >= 0 && t - standing_since_ >= kSettle && beyond(kRecheck)) {
      state_.reached = false;
      event(t, "standing " + std::to_string(dist) + " m from the goal by the camera: walks on to it");
    }
    if (!state_.reached && dist < p_.tolerance && yaw_err < p_.yaw_tolerance * M_PI / 180.0) {
      state_.reached = true;
      event(t, "goal reached: the feet within " + std::to_string(dist) + " m of it by the camera");
    }
    if (state_.reached) {
      cmd = {};
    } else {
      // on the way, face the goal as far as the marker stays 20 degrees inside the view (walking
      // forward is faster than sideways); nearing it, turn to face the marker along -n, as the goal wants
      constexpr double kKeepInView = 20.0 * M_PI / 180.0;
      const double towards = bearing + std::clamp(wrap(std::atan2(goal.y(), goal.x()) - bearing), -kKeepInView, kKeepInView);
      const double w = std::clamp((dist - 0.3) / 0.7, 0.0, 1.0);  // from a metre on, turn to the goal's heading
      const double heading = goal_yaw + w * wrap(towards - goal_yaw);
      cmd.vx = std::clamp(p_.gain * goal.x(), -std::min(p_.max_vx, lim.vx_backward), std::min(p_.max_vx, lim.vx_forward));
      cmd.vy = std::clamp(p_.gain * goal.y(), -std::min(p_.max_vy, lim.vy), std::min(p_.max_vy, lim.vy));
      cmd.wz = std::clamp(p_.yaw_gain * heading, -std::min(p_.max_wz, lim.wz), std::min(p_.max_wz, lim.wz));
    }
    gave_up_ = false;
  } else {
    if (state_.visible) event(t, "marker " + std::to_string(marker_.id) + " lost");
    const double since = last_seen_t_ < 0 ? t : t - last_seen_t_;
    // never seen yet: look about in place, 45 degrees to the left, then to the right, then stand
    const double rate = std::min(p_.search_rate, lim.wz), sweep = (M_PI / 4) / rate;
    if (!seen_once_) {
      if (t < 3 * sweep) {
        cmd = {0.0, 0.0, t < sweep ? rate : -rate};
      } else {
        if (!gave_up_) event(t, "marker " + std::to_string(marker_.id) + " never seen (looked 45 degrees either way): standing");
        gave_up_ = true;
        cmd = {};
      }
    } else if (since > p_.lost_timeout) {
      if (!gave_up_) event(t, "marker not seen again within " + std::to_string(p_.lost_timeout) + " s: stopped");
      gave_up_ = true;
      cmd = {};
    } else if (!state_.reached) {  // turn towards where it was, at most search_rate
      const double left = wrap(last_bearing_ - (sim.record().trunk_yaw - yaw_at_seen_));
      cmd = {0.0, 0.0, std::clamp(p_.yaw_gain * left, -rate, rate)};
    }
  }
  state_.visible = found;
  {  // what it saw: the marker's outline and the goal's error, as it knows them (the videos')
    f.image.copyTo(shown_);
    const cv::Scalar green(60, 200, 60), red(40, 40, 230);
    if (found) {
      std::vector<cv::Point> poly;
      for (const auto& c : s.corners) poly.emplace_back(static_cast<int>(std::lround(c.x())), static_cast<int>(std::lround(c.y())));
      cv::polylines(shown_, poly, true, green, 2, cv::LINE_AA);
      cv::circle(shown_, poly[0], 4, red, -1, cv::LINE_AA);
    }
    drawServoState(shown_, f.t, marker_.id, record());
    if (video_) video_->write(shown_);
  }
  // the ground truth, for the telemetry only: the goal from the real feet
  const FrameState& rec = sim.record();
  const Eigen::Isometry3d truth = marker_.pose();
  Eigen::Vector3d nt = truth.linear().col(2);
  const Eigen::Vector2d goal_w = truth.translation().head<2>() + p_.distance * nt.head<2>().normalized();
  Eigen::Vector4d sole[2];  // the real soles in physics, the planned ones open loop
  for (int k = 0; k < 2; ++k)
    sole[k] = rec.measured ? rec.meas_sole[k] : Eigen::Vector4d(rec.foot[k].x, rec.foot[k].y, rec.foot[k].z, rec.foot[k].yaw);
  const Eigen::Vector2d mid = 0.5 * (sole[0].head<2>() + sole[1].head<2>());
  const double yaw = std::atan2(std::sin(sole[0][3]) + std::sin(sole[1][3]), std::cos(sole[0][3]) + std::cos(sole[1][3]));
  const Eigen::Vector2d et = Eigen::Rotation2Dd(-yaw) * (goal_w - mid);
  csv_.num(f.t).integer(found).num(state_.error.x()).num(state_.error.y()).num(state_.error.z());
  csv_.num(cmd.vx).num(cmd.vy).num(cmd.wz).integer(state_.reached);
  const double true_yaw = wrap(std::atan2(-nt.y(), -nt.x()) - yaw);
  csv_.num(et.x()).num(et.y()).num(true_yaw);
  csv_.num(blind_error_.x()).num(blind_error_.y()).num(blind_error_.z());
  csv_.endRow();
  if (found) {
    const double k[3] = {100, 100, 180 / M_PI};  // cm, cm, degrees
    for (int c = 0; c < 3; ++c) {
      plot_[c].x.push_back(f.t), plot_[c].y.push_back(k[c] * state_.error[c]);
      plot_[3 + c].x.push_back(f.t), plot_[3 + c].y.push_back(k[c] * blind_error_[c]);
    }
  }
  truth_.x.push_back(f.t), truth_.y.push_back(100 * et.norm());
  path_.x.push_back(mid.x()), path_.y.push_back(mid.y());
}

void VisualServo::onTick(const Simulation& sim, const Tick& tick) {
  if (tick.landed > 0) stepsOf(sim, steps_);
}

void VisualServo::next(double t, const Simulation& sim, TickCommand& out) {
  player_.next(t, sim, out);  // the session's pushes
  // motion blur: the exposure's renders before the frame's own, evenly from its opening
  const walker::CameraParams& c = robot_.camera_params;
  if (c.exposure > 0 && sim.nextTick() > 0)
    while (exposure_k_ < c.exposure_samples - 1 &&
           t >= next_frame_ - c.exposure * (1.0 - static_cast<double>(exposure_k_) / (c.exposure_samples - 1)) - 1e-9)
      exposeSample(sim);
  if (sim.nextTick() > 0 && t >= next_frame_ - 1e-9) {
    capture(sim, t);
    next_frame_ += period_;
    const size_t latency = static_cast<size_t>(robot_.camera_params.latency_frames);
    if (pipeline_.size() > latency) {
      perceive(pipeline_.front(), sim);
      pipeline_.pop_front();
    }
    ++frames_;
  }
  // the servo's command ramped as a joystick's is (sim/teleop.h's accelerations): a marker lost
  // or found changes it at once, the walker's reference should not
  const double dt = sim.params().control_dt;
  const auto towards = [](double v, double to, double step) { return v + std::clamp(to - v, -step, step); };
  ramped_.vx = towards(ramped_.vx, state_.command.vx, kAccel * dt);
  ramped_.vy = towards(ramped_.vy, state_.command.vy, kAccel * dt);
  ramped_.wz = towards(ramped_.wz, state_.command.wz, kYawAccel * dt);
  out.velocity = ramped_;
  out.servo = record();
}

ServoRecord VisualServo::record() const {
  return {true, state_.visible, state_.reached, state_.error, {state_.command.vx, state_.command.vy, state_.command.wz}};
}

void VisualServo::report(nlohmann::json& summary) const {
  summary["servo"] = {{"events", events_},
          {"frames", frames_},
          {"render_ms_per_frame", frames_ ? render_ms_ / frames_ : NAN},
          {"detect_ms_per_frame", frames_ ? detect_ms_ / frames_ : NAN},
          {"reached", state_.reached},
          {"ever_seen", seen_once_}};
}

}  // namespace walksim
