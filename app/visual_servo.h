#pragma once
// A visual servo as the command source of a run (a session's `servo:`): the robot's head
// camera renders what it sees in physics at its rate (the walking sway included), OpenCV finds
// the marker and its pose (vision/marker_detector.h), and a position-based servo law turns the
// goal's error into (vx, vy, wz) for the walker, within its limits:
//   the goal: the feet's middle `distance` in front of the marker, along the direction its face
//   looks, the trunk facing it; the error in the walking frame
//   v = gain * (position error), wz = yaw_gain * (the marker's bearing), both saturated, and
//   zero once within tolerance (the walker stops in double support); walked on past three
//   tolerances, or past 1.5 once it has stood still (its stopping steps carry the feet on).
// Sway cancellation (Dune et al., IROS 2010, the paper's ref. [5]): the servo works with a
// virtual camera fixed to the walking frame (walkingFrame: the feet's middle, moving on to the
// next two's as the step goes), which does not sway: the marker seen by
// the real camera is carried into that frame by the robot's own kinematics (its encoders and
// its estimated trunk), so the camera's sway at the step frequency does not reach the error.
// Without it, the camera is taken as fixed to that frame where it was at the start, and its
// sway and tilt become the error's.
// The marker lost: the servo turns towards where it last saw it at `search_rate`, and stops
// after `lost_timeout` without it; not seen at the start, it looks about in place (45 degrees to
// the left, then to the right) as long, then stands and says so. Each is an event.
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "app/session.h"
#include "sim/driver.h"
#include "sim/sink.h"
#include "walker/robot/robot_model.h"
#include "telemetry/csv_writer.h"
#include "telemetry/plots.h"
#include "telemetry/render/frame_renderer.h"
#include "telemetry/video.h"
#include "vision/marker_detector.h"

namespace walksim {

// What the servo knew at its last frame.
struct ServoState {
  bool visible = false;
  Eigen::Vector3d error{0, 0, 0};   // the goal's estimated position and heading error, feet frame [m, m, rad]
  walker::VelocityCommand command;
  bool reached = false;
};

// The robot's place without its sway (z up, x its heading): the middle of the feet it stands
// on, moving straight to the middle of the next two as the step goes (the landing the MPC previews).
Eigen::Isometry3d walkingFrame(const Simulation& sim);
// Where the feet's middle ends if the walker stops now: beside the last foot landed (near the
// goal the error is taken from there, so that the robot stops where it meant to).
Eigen::Isometry3d stopFrame(const Simulation& sim);

// The head camera's view for the renderer: its intrinsics, from the robot's camera link in
// physics (open loop: a fixed pose, set frame by frame), without the overlays.
telemetry::ViewOptions headCameraView(const walker::CameraParams& c, bool physics);
// What the servo knew at time t, written on a camera frame (the videos' lines): the marker seen
// or not, the goal's estimated error, reached, and the command.
void drawServoState(cv::Mat& image, double t, int marker, const ServoRecord& s);

class VisualServo : public CommandSource, public Sink {
 public:
  // robot: the one the walker plans for (simulated in physics; open loop, its camera rides the
  // planned trunk at its half-sitting place). Throws SessionError (at the servo's line) when
  // it has no camera. camera_video: an MP4 of the frames the servo got, what it found and the
  // goal drawn (empty: none).
  // figures_dir: where servo-error.png and servo-topview.png go at the end (empty: none).
  VisualServo(const Session& s, const Simulation& sim, const RobotDescription& robot, const std::string& servo_csv,
              const std::string& camera_video = "", const std::string& figures_dir = "");
  ~VisualServo() override;
  void next(double t, const Simulation& sim, TickCommand& out) override;
  const ServoState& state() const { return state_; }
  // The same as the trace has it (sim/tick_record.h).
  ServoRecord record() const;
  // run.json's summary.servo: the events (found, lost, reached, stopped) and the perception's
  // cost per frame.
  void onTick(const Simulation& sim, const Tick& tick) override;
  void onEnd(const Simulation& sim) override;
  void report(nlohmann::json& summary) const override;
  // The last frame the servo got, as --camera-video draws it (empty before the first).
  const cv::Mat* lastFrame() const { return &shown_; }
  // The frames taken so far; the last one as the camera gave it (its blur and noise), and, with
  // motion blur, the sharp render at its instant (the exposure's last).
  int64_t frames() const { return frames_; }
  const cv::Mat& lastCapture() const { return last_capture_; }
  const cv::Mat& lastSharp() const { return sharp_; }

 private:
  struct Frame {
    cv::Mat image;
    Eigen::Isometry3d world_T_camera;    // by the robot's own kinematics and estimate (what the servo may know)
    Eigen::Isometry3d world_T_feet;      // the walking frame at capture
    Eigen::Isometry3d world_T_stop;      // where the feet's middle ends if the walker stops now
    double t = 0;
  };
  Eigen::Isometry3d view(const Simulation& sim, cv::Mat& image);
  void expose(const cv::Mat& image);
  void exposeSample(const Simulation& sim);
  void capture(const Simulation& sim, double t);
  void perceive(const Frame& f, const Simulation& sim);
  void event(double t, const std::string& what);

  const Session& session_;
  const std::string figures_dir_;
  const RobotDescription& robot_;
  const ServoParams p_;
  const Marker marker_;
  SessionPlayer player_;  // the session's pushes
  vision::Intrinsics k_;
  telemetry::FrameRenderer camera_;
  vision::MarkerDetector detector_;
  std::unique_ptr<walker::RobotData> data_;  // the servo's own forward kinematics
  std::vector<vision::MarkerSighting> sightings_;
  std::deque<Frame> pipeline_;  // frames taken, delivered latency_frames later
  cv::RNG noise_rng_;  // the pixels' noise, seeded from the robot's sensors: a run stays a pure function of its inputs
  cv::Mat noise_;
  cv::Mat exposed_, sample_, sharp_;  // motion blur: the exposure's renders summed, one as floats, the last
  cv::Mat sample_image_;              // an earlier render of the exposure (reused)
  int exposure_k_ = 0;        // renders summed for the next frame
  cv::Mat last_capture_;      // the last frame taken (shares its pixels with the pipeline's)
  double period_, next_frame_ = 0;
  int64_t frames_ = 0;
  Eigen::Isometry3d feet_T_camera_start_ = Eigen::Isometry3d::Identity();  // without sway cancellation
  Eigen::Isometry3d ground_T_camera_;  // open loop: the camera from the CoM's ground point, half-sitting
  bool have_start_ = false, seen_once_ = false;
  double last_seen_t_ = -1, last_bearing_ = 0, yaw_at_seen_ = 0;  // the marker's bearing then, and the trunk's yaw
  ServoState state_;
  walker::VelocityCommand ramped_;  // the command handed to the walker, ramped to state_.command
  Eigen::Vector3d world_normal_{0, 0, 0};  // where the marker's face looked at the last sighting
  bool have_normal_ = false;
  Eigen::Vector3d blind_error_{0, 0, 0};  // the error as a servo blind to the sway takes it
  telemetry::Series plot_[6], truth_, path_;  // the figures' lines
  std::vector<FrameStep> steps_;
  bool gave_up_ = false;
  double standing_since_ = -1;  // when the walker last came to stand (-1: walking)
  nlohmann::json events_ = nlohmann::json::array();
  double render_ms_ = 0, detect_ms_ = 0;
  telemetry::CsvWriter csv_;
  std::unique_ptr<telemetry::AsyncVideoWriter> video_;
  cv::Mat shown_;
};

}  // namespace walksim
