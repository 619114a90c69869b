// The renderer against its camera model, and the video as a user gets it: a known box lands on
// the pixels the pinhole model projects it to, the CoM marker where the camera puts the CoM, a
// video reads back with its frames, size and duration, and a run re-rendered from its files
// gives the live run's frames.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include "telemetry/png.h"
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "telemetry/render/camera.h"
#include "telemetry/render/frame_renderer.h"
#include "telemetry/render/gl_context.h"
#include "telemetry/render/overlay.h"
#include "telemetry/render/scene.h"

#include "tests/cli_helpers.h"

namespace telemetry {
namespace {

namespace fs = std::filesystem;
using walksim_test::kSrc;
using walksim_test::run;
using walksim_test::tempDir;

TEST(PinholeCamera, ItsOpenGlMatricesPutAPointWhereProjectDoes) {
  PinholeCamera cam;
  cam.width = 640;
  cam.height = 480;
  cam.pose = lookAt({2.0, -3.0, 1.5}, {0.2, 0.1, 0.6});
  const Eigen::Matrix4f PV = cam.projectionMatrix() * cam.viewMatrix();
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0.2, 0.1, 0.6), Eigen::Vector3d(-0.5, 0.7, 0.0),
                                  Eigen::Vector3d(1.0, 1.0, 2.0)}) {
    const Eigen::Vector4f clip = PV * Eigen::Vector4f(p.x(), p.y(), p.z(), 1.0f);
    const Eigen::Vector2d ndc(clip.x() / clip.w(), clip.y() / clip.w());
    const auto px = cam.project(p);
    ASSERT_TRUE(px);
    // x_ndc = 2u/w - 1, y_ndc = 2v/h - 1 (the image's top row first in memory)
    EXPECT_NEAR((ndc.x() + 1) / 2 * cam.width, px->x(), 1e-3);
    EXPECT_NEAR((ndc.y() + 1) / 2 * cam.height, px->y(), 1e-3);
    const double z = (cam.pose.inverse() * p).z();
    EXPECT_NEAR(clip.z() / clip.w(), (cam.far + cam.near) / (cam.far - cam.near) - 2 * cam.far * cam.near / ((cam.far - cam.near) * z), 1e-5);
  }
  // the point looked at is the image's centre, a point behind the camera has no pixel
  EXPECT_NEAR(cam.project({0.2, 0.1, 0.6})->x(), 320.0, 1e-9);
  EXPECT_NEAR(cam.project({0.2, 0.1, 0.6})->y(), 240.0, 1e-9);
  EXPECT_FALSE(cam.project({4.0, -6.0, 2.5}));
  // up in the world is up in the image
  EXPECT_LT(cam.project({0.2, 0.1, 1.0})->y(), 240.0);
}

// A red box whose pixels are where its corners project, and nothing red elsewhere.
TEST(SceneRenderer, AKnownBoxLandsWhereThePinholeModelProjectsIt) {
  GlContext gl(640, 480);
  SceneRenderer scene;
  PinholeCamera cam;
  cam.width = 640;
  cam.height = 480;
  cam.fov_y = 45.0 * M_PI / 180.0;
  cam.pose = lookAt({2.5, -2.0, 1.6}, {0.0, 0.0, 0.6});
  SceneItem box;
  box.pose.translation() = Eigen::Vector3d(0.1, -0.05, 0.6);
  box.pose.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  box.scale = Eigen::Vector3d(0.4, 0.3, 0.5);
  box.rgba = Eigen::Vector4f(0.9f, 0.05f, 0.05f, 1.0f);
  gl.begin();
  scene.draw(cam, {}, {box});
  cv::Mat img;
  gl.readBack(img);
  ASSERT_EQ(img.cols, 640);
  ASSERT_EQ(img.rows, 480);
  // the box's silhouette: the hull of its projected corners
  std::vector<cv::Point2f> corners;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d c((k & 1 ? 0.5 : -0.5) * 0.4, (k & 2 ? 0.5 : -0.5) * 0.3, (k & 4 ? 0.5 : -0.5) * 0.5);
    corners.emplace_back(cam.project(box.pose * c)->x(), cam.project(box.pose * c)->y());
  }
  std::vector<cv::Point2f> hull;
  cv::convexHull(corners, hull);
  int inside = 0, wrong_inside = 0, wrong_outside = 0;
  for (int v = 0; v < img.rows; ++v)
    for (int u = 0; u < img.cols; ++u) {
      const cv::Vec3b p = img.at<cv::Vec3b>(v, u);  // BGR
      const bool red = p[2] > 2 * p[1] + 20 && p[2] > 2 * p[0] + 20;
      const double d = cv::pointPolygonTest(hull, cv::Point2f(u + 0.5f, v + 0.5f), true);
      if (d > 1.5) {  // well inside: the box
        ++inside;
        wrong_inside += !red;
      } else if (d < -1.5) {  // well outside: sky, ground or shadow
        wrong_outside += red;
      }
    }
  EXPECT_GT(inside, 2000);
  EXPECT_EQ(wrong_inside, 0);
  EXPECT_EQ(wrong_outside, 0);
  // the sky above the horizon, the ground below: neither is red, both fill the rest
  const cv::Vec3b sky = img.at<cv::Vec3b>(5, 5), ground = img.at<cv::Vec3b>(470, 5);
  EXPECT_GT(sky[0], sky[2]);      // blue
  EXPECT_LT(std::abs(ground[0] - ground[2]), 30);  // grey
}

// A unit cube as an OBJ file, and as an ASCII STL scaled to millimetres' worth of metres.
void writeCube(const fs::path& obj) {
  std::ofstream f(obj);
  for (int k = 0; k < 8; ++k) f << "v " << (k & 1 ? 0.5 : -0.5) << " " << (k & 2 ? 0.5 : -0.5) << " " << (k & 4 ? 0.5 : -0.5) << "\n";
  const int faces[6][4] = {{1, 3, 4, 2}, {5, 6, 8, 7}, {1, 2, 6, 5}, {3, 7, 8, 4}, {1, 5, 7, 3}, {2, 4, 8, 6}};
  for (const auto& q : faces) f << "f " << q[0] << " " << q[1] << " " << q[2] << " " << q[3] << "\n";
}

TEST(Meshes, AnObjLoadsAsTrianglesAndPackageUrisResolve) {
  const fs::path dir = tempDir("meshes");
  fs::create_directories(dir / "my_robot" / "meshes");
  fs::create_directories(dir / "my_robot" / "urdf");
  std::ofstream(dir / "my_robot" / "package.xml") << "<package><name>my_robot</name></package>";
  writeCube(dir / "my_robot" / "meshes" / "cube.obj");
  const std::string urdf = (dir / "my_robot" / "urdf" / "r.urdf").string();
  // a folder named like the package above the URDF; relative names against the URDF's folder
  EXPECT_EQ(resolveMeshPath("package://my_robot/meshes/cube.obj", urdf), (dir / "my_robot" / "meshes" / "cube.obj").string());
  EXPECT_EQ(resolveMeshPath("../meshes/cube.obj", urdf), (dir / "my_robot" / "urdf" / "../meshes/cube.obj").string());
  EXPECT_EQ(resolveMeshPath("file:///abs/cube.stl", urdf), "/abs/cube.stl");
  try {
    resolveMeshPath("package://elsewhere/m.stl", urdf);
    FAIL();
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("no package 'elsewhere'"), std::string::npos);
  }
  const MeshData m = loadMesh(resolveMeshPath("package://my_robot/meshes/cube.obj", urdf));
  ASSERT_EQ(m.vertices.size(), 12u * 3 * 6);  // 6 quads as 12 triangles, 3 vertices of 6 floats
  float lo = 1e9, hi = -1e9;
  for (size_t k = 0; k < m.vertices.size(); k += 6)
    for (int a = 0; a < 3; ++a) lo = std::min(lo, m.vertices[k + a]), hi = std::max(hi, m.vertices[k + a]);
  EXPECT_FLOAT_EQ(lo, -0.5f);
  EXPECT_FLOAT_EQ(hi, 0.5f);
  for (size_t k = 0; k < m.vertices.size(); k += 6)  // unit normals
    EXPECT_NEAR(std::hypot(m.vertices[k + 3], m.vertices[k + 4], m.vertices[k + 5]), 1.0, 1e-5);
  try {
    loadMesh((dir / "missing.stl").string());
    FAIL();
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.stl: cannot read the mesh"), std::string::npos);
  }
  // drawn like a box of the same size
  GlContext gl(320, 240);
  SceneRenderer scene;
  PinholeCamera cam;
  cam.width = 320;
  cam.height = 240;
  cam.pose = lookAt({2.0, -1.5, 1.4}, {0.0, 0.0, 0.5});
  SceneItem box, mesh;
  box.pose.translation() = mesh.pose.translation() = Eigen::Vector3d(0, 0, 0.5);
  box.scale = Eigen::Vector3d::Constant(0.6);
  mesh.scale = box.scale;
  mesh.shape = scene.addMesh(m);
  cv::Mat a, b;
  gl.begin();
  scene.draw(cam, {}, {box});
  gl.readBack(a);
  gl.begin();
  scene.draw(cam, {}, {mesh});
  gl.readBack(b);
  cv::Mat diff;
  cv::absdiff(a, b, diff);
  EXPECT_LT(cv::countNonZero(diff.reshape(1) > 40), 60);  // the same silhouette, to an edge pixel or so
  fs::remove_all(dir);
}

TEST(FrameRenderer, TheComMarkerIsWhereTheCameraProjectsTheCom) {
  ViewOptions o;
  o.width = 640;
  o.height = 360;
  FrameRenderer r(o, nullptr, 0.22, 0.14);
  FrameState f;
  f.com = Eigen::Vector3d(0.3, -0.1, 0.8);
  f.foot[0] = {0.3, 0.0, 0.0, 0.0, true};
  f.foot[1] = {0.3, -0.2, 0.0, 0.0, true};
  f.cop = Eigen::Vector2d(0.3, -0.1);
  FrameHistory h;
  h.add(f);
  cv::Mat img;
  r.draw(f, h, {}, img);
  const auto px = r.camera().project({0.3, -0.1, 0.0});
  ASSERT_TRUE(px);
  // the filled planned-CoM disc (radius 7 px) around that pixel, in its colour
  const cv::Scalar c = colors::kPlannedCom;
  for (int dv = -3; dv <= 3; ++dv)
    for (int du = -3; du <= 3; ++du) {
      const cv::Vec3b p = img.at<cv::Vec3b>(static_cast<int>(px->y()) + dv, static_cast<int>(px->x()) + du);
      EXPECT_EQ(p, cv::Vec3b(c[0], c[1], c[2])) << du << "," << dv;
    }
  // and 30 px away it is not
  const cv::Vec3b away = img.at<cv::Vec3b>(static_cast<int>(px->y()) - 30, static_cast<int>(px->x()));
  EXPECT_NE(away, cv::Vec3b(c[0], c[1], c[2]));
}

TEST(Hud, ACommandShortOnAverageIsSaidInAmberOnItsAxes) {
  // the HUD's velocity line turns amber and names the axes short of the command; white otherwise
  const auto amber = [](const FrameState& f) {  // the amber pixels' bounding box
    cv::Mat img(720, 1280, CV_8UC3, cv::Scalar(90, 90, 90));
    drawHud(img, f);
    cv::Mat mask;
    cv::inRange(img, cv::Scalar(0, 120, 180), cv::Scalar(140, 230, 255), mask);  // BGR
    return cv::boundingRect(mask);
  };
  FrameState f;
  const cv::Rect none = amber(f);
  f.short_y = true;
  const cv::Rect vy = amber(f);
  f.short_x = true;
  const cv::Rect both = amber(f);
  EXPECT_EQ(none.area(), 0);
  EXPECT_GT(vy.width, 300) << "the whole line";
  EXPECT_LT(vy.height, 40) << "one line";
  EXPECT_GT(both.br().x, vy.br().x + 20) << "'short: vx vy' is longer than 'short: vy'";
}

TEST(FrameRenderer, EveryCameraFramesARobotAtItsSize) {
  // a robot whose CoM is 0.3 m up is seen from 0.3 / 0.81 of the distance ours is, at the same angle
  for (const char* camera : {"follow", "side", "top"}) {
    Eigen::Vector3d eye[2], focus[2];
    for (int k = 0; k < 2; ++k) {
      ViewOptions o;
      o.width = 320;
      o.height = 180;
      o.camera = camera;
      FrameRenderer r(o, nullptr, 0.22, 0.14);
      FrameState f;
      f.com = Eigen::Vector3d(0.3, -0.1, k == 0 ? 0.81 : 0.3);
      f.foot[0] = {0.3, 0.0, 0.0, 0.0, true};
      f.foot[1] = {0.3, -0.2, 0.0, 0.0, true};
      FrameHistory h;
      h.add(f);
      cv::Mat img;
      r.draw(f, h, {}, img);
      eye[k] = r.camera().pose.translation();
      focus[k] = Eigen::Vector3d(0.3, -0.1, 0.0);
    }
    EXPECT_NEAR((eye[1] - focus[1]).norm() / (eye[0] - focus[0]).norm(), 0.3 / 0.81, 0.02) << camera;
  }
}

TEST(Video, AFallsVideoHoldsItsLastFrameASecondAndRunJsonCountsThemAll) {
  // a shove no step catches: the run ends at the fall, whose frame stays a second on screen;
  // run.json's frame count is the file's
  const fs::path dir = tempDir("fall-video");
  const fs::path session = dir / "shove.yaml";
  std::ofstream(session) << "duration: 4.0\nevents:\n  - {t: 0.0, set: {vx: 0.2}}\n"
                            "  - {t: 1.0, push: {force: [400, 0, 0], duration: 0.2}}\n";
  ASSERT_EQ(run("run " + session.string() + " --out " + (dir / "run").string() + " --video " + (dir / "fall.mp4").string() +
                " --video-size 160x120 --fps 10 --no-plots"),
            3);
  cv::VideoCapture cap((dir / "fall.mp4").string());
  ASSERT_TRUE(cap.isOpened());
  int frames = 0;
  for (cv::Mat m; cap.read(m);) ++frames;
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(dir / "run" / "run.json"));
  EXPECT_EQ(j["summary"]["video"]["frames"].get<int>(), frames);
  const double fall = j["summary"]["fall_time_s"].get<double>();
  EXPECT_EQ(frames, static_cast<int>(std::floor(fall * 10 + 1e-9)) + 1 + 10);  // 0, 0.1, ... up to the fall, then 1 s
  fs::remove_all(dir);
}

TEST(Video, ReadsBackWithItsFramesSizeAndDurationAndReRendersToTheLiveFrames) {
  const fs::path dir = tempDir("video");
  const fs::path session = dir / "walk.yaml";
  std::ofstream(session) << "duration: 2.0\nevents:\n  - {t: 0.2, set: {vx: 0.2}}\n";
  ASSERT_EQ(run("run " + session.string() + " --out " + (dir / "run").string() + " --video " +
                (dir / "live.mp4").string() + " --video-size 320x240 --fps 25 --snapshot 1.5 --no-plots"),
            0);
  cv::VideoCapture cap((dir / "live.mp4").string());
  ASSERT_TRUE(cap.isOpened());
  EXPECT_EQ(cap.get(cv::CAP_PROP_FRAME_WIDTH), 320);
  EXPECT_EQ(cap.get(cv::CAP_PROP_FRAME_HEIGHT), 240);
  EXPECT_NEAR(cap.get(cv::CAP_PROP_FPS), 25.0, 1e-6);
  int frames = 0;
  std::vector<cv::Mat> live;
  for (cv::Mat m; cap.read(m); ++frames) live.push_back(m.clone());
  EXPECT_EQ(frames, 51);  // 0, 0.04, ..., 2.0 s
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(dir / "run" / "run.json"));
  EXPECT_EQ(j["summary"]["video"]["frames"], 51);
  // re-rendered from the run's files: the same still to the pixel, the same video frames
  const cv::Mat live_still = telemetry::readPng((dir / "run" / "snapshot-1.5.png").string());
  ASSERT_FALSE(live_still.empty());
  fs::rename(dir / "run" / "snapshot-1.5.png", dir / "live-still.png");
  ASSERT_EQ(run("render " + (dir / "run").string() + " --video " + (dir / "again.mp4").string() +
                " --video-size 320x240 --fps 25 --snapshot 1.5"),
            0);
  const cv::Mat again_still = telemetry::readPng((dir / "run" / "snapshot-1.5.png").string());
  ASSERT_EQ(again_still.size(), live_still.size());
  EXPECT_EQ(cv::norm(again_still, live_still, cv::NORM_INF), 0.0);
  cv::VideoCapture cap2((dir / "again.mp4").string());
  int k = 0;
  double worst = 0;
  for (cv::Mat m; cap2.read(m); ++k)
    if (k < static_cast<int>(live.size())) worst = std::max(worst, cv::norm(m, live[k], cv::NORM_INF));
  EXPECT_EQ(k, 51);
  EXPECT_EQ(worst, 0.0);  // the same frames, encoded the same way
  fs::remove_all(dir);
}

// A servo's run re-rendered: its world drawn as in the run (the marker's board in view), and its
// camera in the corner drawn again from the traced robot, with what the servo knew (the run's
// trace columns): the same still outside that corner, to the pixel, and within it close to the
// frame the servo got (which has the detection's outline drawn on it besides).
TEST(Video, AServosRunReRendersWithItsWorldAndItsCameraInTheCorner) {
  const fs::path dir = tempDir("video-servo");
  const fs::path session = dir / "servo.yaml";
  std::ofstream(session) << "duration: 1.5\nworld:\n  markers:\n    - {id: 7, size: 0.3, pose: [2.0, 0.4, 1.4, 180]}\n"
                            "  boxes:\n    - {size: [0.3, 0.3, 0.6], pose: [1.2, -0.8, 0.3, 20]}\n"
                            "servo: {marker: 7, goal: {distance: 1.0}}\n";
  ASSERT_EQ(run("run " + session.string() + " --out " + (dir / "run").string() + " --video-size 640x360 --snapshot 1.0 --no-plots --quiet"), 0);
  const cv::Mat live = telemetry::readPng((dir / "run" / "snapshot-1.png").string());
  ASSERT_FALSE(live.empty());
  fs::rename(dir / "run" / "snapshot-1.png", dir / "live.png");
  ASSERT_EQ(run("render " + (dir / "run").string() + " --video-size 640x360 --snapshot 1.0"), 0);
  const cv::Mat again = telemetry::readPng((dir / "run" / "snapshot-1.png").string());
  ASSERT_EQ(again.size(), live.size());
  // the corner: a quarter of the width, 10 px in, with its rim (telemetry/video.cc)
  const int w = live.cols / 4, h = w * 480 / 640;
  const cv::Rect corner(live.cols - w - 10 - 2, 10 - 2, w + 4, h + 4);
  cv::Mat outside_live = live.clone(), outside_again = again.clone();
  outside_live(corner).setTo(0);
  outside_again(corner).setTo(0);
  EXPECT_EQ(cv::norm(outside_live, outside_again, cv::NORM_INF), 0.0) << "the main view differs from the run's";
  const cv::Rect inner(corner.x + 4, corner.y + 4, corner.width - 8, corner.height - 8);
  const double mean_diff = cv::norm(live(inner), again(inner), cv::NORM_L1) / (inner.area() * 3.0);
  EXPECT_LT(mean_diff, 6.0) << "the camera's corner far from the frame the servo got";
  EXPECT_GT(cv::norm(again(inner), again(cv::Rect(inner.x - inner.width - 20, inner.y, inner.width, inner.height)), cv::NORM_L1) /
                (inner.area() * 3.0),
            6.0) << "no camera drawn in the corner";
  fs::remove_all(dir);
}

TEST(Video, OntoAFullDiskItIsAnErrorNotATruncatedFile) {
  // a 64 KiB file system (tmpfs, as root) that the video outgrows (a small one: 130 KiB at
  // 320x180): exit 1 naming the file, for the live video and for render (the encoder's failure
  // was silent: exit 0, no 'moov' index)
  const fs::path dir = tempDir("full"), small = dir / "small";
  fs::create_directories(small);
  if (std::system(("mount -t tmpfs -o size=64k tmpfs " + small.string() + " > /dev/null 2>&1").c_str()) != 0)
    GTEST_SKIP() << "cannot mount a small tmpfs here (needs root)";
  struct Unmount {
    fs::path p;
    ~Unmount() { std::system(("umount " + p.string() + " > /dev/null 2>&1").c_str()); }
  } unmount{small};
  const std::string s = kSrc + "/assets/sessions/stand.yaml --no-physics --no-plots --out ";
  ASSERT_EQ(run("run " + s + (dir / "out").string()), 0);
  const auto [rc, err] = walksim_test::runCapturing("render " + (dir / "out").string() + " --video-size 320x180 --video " + (small / "r.mp4").string());
  EXPECT_EQ(rc, 1);
  EXPECT_NE(err.find((small / "r.mp4").string() + ": the video could not be written whole"), std::string::npos) << err;
  fs::remove(small / "r.mp4");
  const auto [rc2, err2] = walksim_test::runCapturing("run " + s + (dir / "live").string() + " --video-size 320x180 --video " + (small / "v.mp4").string());
  EXPECT_EQ(rc2, 1);
  EXPECT_NE(err2.find((small / "v.mp4").string() + ": the video could not be written whole"), std::string::npos) << err2;
}

TEST(Video, BadOptionsAndAnUnwritableFileFailBeforeTheRun) {
  const fs::path dir = tempDir("bad");
  const std::string s = kSrc + "/assets/sessions/stand.yaml --no-physics --out " + (dir / "out").string();
  EXPECT_EQ(run("run " + s + " --video /nonexistent-folder/v.mp4"), 2);
  EXPECT_FALSE(fs::exists(dir / "out" / "trace.csv"));  // nothing was simulated
  EXPECT_EQ(run("run " + s + " --video " + (dir / "v.mp4").string() + " --video-size 1280by720"), 2);
  EXPECT_EQ(run("run " + s + " --video " + (dir / "v.mp4").string() + " --camera drone"), 2);
  EXPECT_EQ(run("run " + s + " --video " + (dir / "v.mp4").string() + " --fps 0"), 2);
  // not an MP4 by name (here the next flag taken for the file): a clear error, not a missing encoder
  const auto [rc, err] = walksim_test::runCapturing("run " + s + " --video --no-plots");
  EXPECT_EQ(rc, 2);
  EXPECT_NE(err.find("--video --no-plots: expected a file name ending in .mp4"), std::string::npos) << err;
  EXPECT_EQ(run("run " + s + " --snapshot 99"), 2);  // after the session's end
  EXPECT_EQ(run("render " + dir.string()), 2);        // not a run's folder
  // a run's folder whose trace has its header only: nothing to draw, said so (it wrote a 0-frame MP4)
  ASSERT_EQ(run("run " + s + " --no-plots"), 0);
  {
    std::ifstream in(dir / "out" / "trace.csv");
    std::string header;
    std::getline(in, header);
    in.close();
    std::ofstream(dir / "out" / "trace.csv") << header << "\n";
  }
  const auto [rc2, err2] = walksim_test::runCapturing("render " + (dir / "out").string());
  EXPECT_EQ(rc2, 2);
  EXPECT_NE(err2.find("trace.csv: no rows after its header"), std::string::npos) << err2;
  EXPECT_FALSE(fs::exists(dir / "out" / "video.mp4"));
  fs::remove_all(dir);
}

TEST(FrameHistory, StaysBoundedOverAnHourOfFramesAndKeepsItsStartAndItsLastSecondsWhole) {
  FrameHistory h;
  FrameState f;
  f.measured = true;
  const int frames = 3600 * 30;  // an hour at 30 frames a second
  for (int k = 0; k < frames; ++k) {
    f.t = k / 30.0;
    f.com = Eigen::Vector3d(f.t, 0.0, 0.8);
    f.cop = f.meas_cop = Eigen::Vector2d(f.t, 1.0);
    f.meas_com = f.com;
    h.add(f);
    ASSERT_LE(h.t.size(), FrameHistory::kMax);
  }
  ASSERT_EQ(h.com.size(), h.t.size());
  ASSERT_EQ(h.meas_cop.size(), h.t.size());
  EXPECT_EQ(h.t.front(), 0.0);
  for (size_t k = 1; k < h.t.size(); ++k) {
    ASSERT_LT(h.t[k - 1], h.t[k]);
    ASSERT_EQ(h.com[k].x(), h.t[k]);  // the arrays stay parallel
    ASSERT_EQ(h.meas_cop[k].x(), h.t[k]);
  }
  // the last kRecent frames as they came (the CoP trail's half second and more)
  for (size_t k = 0; k < FrameHistory::kRecent; ++k)
    EXPECT_DOUBLE_EQ(h.t[h.t.size() - 1 - k], (frames - 1 - static_cast<int>(k)) / 30.0);
}

}  // namespace
}  // namespace telemetry
