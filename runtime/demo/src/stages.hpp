// The demo's stages (internal to runtime/demo): the hidden world, then one
// function per stage, each returning what later stages and the report use.
// run_demo (demo.cpp) calls them in order; report.cpp writes the pictures and
// the HTML page from their results.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <chrono>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "kinegen/calibration/calibrate.hpp"
#include "kinegen/demo/demo.hpp"
#include "kinegen/ik/ik.hpp"
#include "kinegen/sim/scene.hpp"
#include "kinegen/vision/camera_calibration.hpp"
#include "kinegen/vision/correspondence.hpp"
#include "kinegen/vision/triangulation.hpp"

namespace kinegen::demo {

using json = nlohmann::ordered_json;
inline constexpr double kDeg = M_PI / 180;
inline const vision::Board kBoard{9, 6, 20.0};  // the lab's and the site's calibration board (mm)

class Stopwatch {
 public:
  double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  void restart() { start_ = std::chrono::steady_clock::now(); }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

// The hidden truth (arm errors, the sag of a hydraulic arm under its own
// weight, the real rig and its mount) and the site.
struct World {
  std::unique_ptr<Robot> robot;  // the nominal arm
  Eigen::VectorXd eps_true;
  JointTerms sag_true;  // joint compliance under gravity (kinematics/joint_terms.hpp)
  sim::StereoRig rig_true, rig_design;
  Eigen::VectorXd q_work;
  Eigen::Isometry3d camera_work = Eigen::Isometry3d::Identity();      // the true left camera at the work pose
  Eigen::Isometry3d world_from_site = Eigen::Isometry3d::Identity();  // the panel, 1 m ahead, upright
  sim::Scene site;
  sim::RenderOptions look;  // underwater: noise, haze, light

  const ChainModel& model() const { return robot->model(); }
  // The true tool at commanded joints q: errors and sag.
  Eigen::Isometry3d true_tool(const Eigen::VectorXd& q) const;
  // The true left camera at q.
  Eigen::Isometry3d true_left_pose(const Eigen::VectorXd& q) const;
  // Joint angles that put the left camera at a wanted pose (as far as the
  // designed mount tells): the operator drives the arm by camera poses.
  std::optional<Eigen::VectorXd> joints_for_camera(const Eigen::Isometry3d& camera) const;
};
World make_world(const DemoOptions& o, std::mt19937_64& rng);

// One line of the stage table and of the progress output.
struct Stage {
  std::string name;
  double seconds;
  std::string figure;
};

// What every stage shares: options, output folder, the random stream, the report.
struct Run {
  const DemoOptions& options;
  std::filesystem::path out;
  std::mt19937_64 rng;
  json report;
  std::vector<Stage> stages;
  std::function<void(const std::string&)> progress;
  Stopwatch total;
  // Records a finished stage and prints "[k/6] label  seconds  figure".
  void finish(const std::string& name, const std::string& label, const Stopwatch& watch, const std::string& figure);
};

struct JointCalibration {
  std::unique_ptr<Robot> arm;  // the nominal arm with the identified joint terms; with eps_hat, the calibrated arm
  Eigen::VectorXd eps_hat;
  CalibrationResult identified;
  std::size_t poses = 0, held_out = 0;
  double noise = 0;
  ErrorStatistics nominal, calibrated;
  json parameters;                     // identified against true, per parameter
  std::string instrument = "tracker";  // or "cameras": the arm's own cameras and a board on the site
  // Where the calibrated model's frame sits in the true world: identity with
  // the tracker (it measures in the world frame); with the cameras, the board's
  // unknown pose absorbs the base error, so the model's frame is the true one
  // moved by it (known to the simulator only, for judging).
  Eigen::Isometry3d model_from_world = Eigen::Isometry3d::Identity();
  double reprojection_before_px = 0, reprojection_after_px = 0;
  std::size_t views = 0, touches = 0;
};
JointCalibration calibrate_joints(Run& run, const World& world);

struct CameraCalibration {
  vision::StereoCalibration cameras;
  vision::StereoRig rig_hat;  // identified intrinsics, stereo extrinsics and A_C
  vision::HandEyeResult hand_eye;
  double mount_error_mm = 0, mount_error_deg = 0, design_error_mm = 0, design_error_deg = 0;
};
CameraCalibration calibrate_cameras(Run& run, const World& world, const JointCalibration& joints);
// Before the mission: the rig in front of a board at several attitudes (intrinsics and baseline).
vision::StereoCalibration lab_calibration(Run& run, const World& world);
json camera_json(const vision::Camera& est, const vision::Camera& truth, const vision::CameraCalibration& c);

// Stages 1 and 2 with the arm's own cameras (self_calibration.cpp): the lab
// calibration of the rig, then at the site a board seen by both cameras from
// planned arm poses and touched by the tool at three corners; the arm's errors
// and sag, the mount A_C and the board's pose from the pixels together.
struct SelfCalibration {
  JointCalibration joints;
  CameraCalibration cameras;
};
SelfCalibration calibrate_from_own_cameras(Run& run, const World& world);
void report_cameras(Run& run, const World& world, const CameraCalibration& c);

struct StereoPair {
  Eigen::Isometry3d true_left = Eigen::Isometry3d::Identity();
  sim::Rendering left, right;
  vision::Features left_features, right_features;
  vision::MatchOptions match;  // calibrated epipolar
  vision::MatchResult stereo;
  double pixel_sigma = 0;
};
StereoPair match_stereo_pair(Run& run, const World& world, const CameraCalibration& cameras);

struct BaseFramePoints {
  std::vector<vision::View> pair_views;
  std::vector<Eigen::Vector2d> pixels;  // left image
  std::vector<Eigen::Vector3d> stereo_points, truths;
  std::vector<vision::TriangulatedPoint> stereo, multi;
  std::vector<vision::Track> tracks;
  int used_poses = 0;
  double residual_sigma = 0;
  double residual_sigma_cut = 0;  // the pair's pixel sigma: a track reprojecting beyond 3x it is inconsistent
  // Accuracy against the ground truth (consistent tracks only).
  int count = 0, rejected = 0, stereo_within = 0, multi_within = 0, views_sum = 0;
  double stereo_rms = 0, multi_rms = 0, stereo_median = 0, multi_median = 0, stereo_mean_sigma = 0;
  bool consistent(std::size_t p) const;
};
BaseFramePoints locate_base_frame_points(Run& run, const World& world, const JointCalibration& joints,
                                         const CameraCalibration& cameras, const StereoPair& pair);

struct TargetAndIk {
  Eigen::Vector2d pick = Eigen::Vector2d::Zero();
  std::string target_name;
  Eigen::Vector3d truth_point = Eigen::Vector3d::Zero(), target_point = Eigen::Vector3d::Zero();
  Eigen::Vector3d truth_in_model = Eigen::Vector3d::Zero();  // the true point in the calibrated model's frame
  Eigen::Vector3d approach = Eigen::Vector3d::UnitX();
  IkResult ik;
  int chosen = -1;
  Eigen::VectorXd q_command;
};
TargetAndIk reach_target(Run& run, const World& world, const JointCalibration& joints, const StereoPair& pair,
                         const BaseFramePoints& points);

struct Execution {
  Eigen::Vector3d reached = Eigen::Vector3d::Zero();
  double calibrated_miss = 0, nominal_miss = 0;
  std::string nominal_status = "ok";
  Eigen::Vector3d nominal_point = Eigen::Vector3d::Zero();
};
Execution execute(Run& run, const World& world, const StereoPair& pair, const TargetAndIk& target);

// report.cpp: the plots (gnuplot), the marked target image, report.json and report.html.
struct Results {
  const JointCalibration& joints;
  const CameraCalibration& cameras;
  const StereoPair& pair;
  const BaseFramePoints& points;
  const TargetAndIk& target;
  const Execution& execution;
};
void write_report(Run& run, const World& world, const Results& results);

// Small helpers shared by the stages and the report.
json pose_json(const Eigen::Isometry3d& p);
json vec_json(const Eigen::VectorXd& v);
double pose_angle_deg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b);

}  // namespace kinegen::demo
