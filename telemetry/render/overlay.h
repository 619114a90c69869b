#pragma once
// What is drawn on a rendered frame with OpenCV, through the camera that rendered it: the
// support polygon, the CoM's ground projection (planned, measured), the CoP (planned,
// measured, with its trail), the velocity command as an arrow from the CoM, the trunk
// heading, the measured footprints; the HUD; the picture-in-picture top view.
#include <vector>

#include <opencv2/core.hpp>

#include "telemetry/render/camera.h"
#include "telemetry/render/frame.h"

namespace telemetry {

// Overlay colours (BGR), shared with the README's legend.
namespace colors {
const cv::Scalar kPlannedCom(40, 40, 220), kMeasuredCom(0, 150, 255), kPlannedCop(20, 20, 20),
    kMeasuredCop(200, 40, 200), kSupport(200, 160, 0), kCommand(40, 170, 40), kHeading(180, 90, 20);
}

void drawGroundOverlay(cv::Mat& img, const PinholeCamera& cam, const FrameState& f, const FrameHistory& h,
                       const std::vector<FrameStep>& steps, double foot_length, double foot_width);
void drawHud(cv::Mat& img, const FrameState& f);
// The top view in a corner, scaled to all that the run has covered so far.
void drawTopView(cv::Mat& img, const FrameState& f, const FrameHistory& h, const std::vector<FrameStep>& steps,
                 double foot_length, double foot_width);

}  // namespace telemetry
