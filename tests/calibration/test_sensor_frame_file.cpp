// The sensor-frames file (calibration/sensor_frame_file.hpp): written as
// calibrate --frames-out writes it and read back as validate --frames reads it,
// through the input checks every file gets; and a series brought into the world
// frame by its frame or by the closed-form registration.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "kinegen/calibration/sensor_frame_file.hpp"
#include "kinegen/core/file_error.hpp"
#include "kinegen/registry/registry.hpp"
#include "process.hpp"

namespace {

using namespace kinegen;

SeriesCalibration two_frames() {
  SeriesCalibration c;
  for (int s = 0; s < 2; ++s) {
    SensorFrame f;
    f.world_from_sensor = xyz_rpy(Eigen::Vector3d(1000.5 * (s + 1), -20.25, 3.125), Eigen::Vector3d(0.3, -1.2 + s, 2.9));
    f.stddev << 1e-4, 2e-4, 3e-4, 0.1, 0.2, 0.3;
    f.rms_after = 0.05;
    f.rows = 20 + s;
    c.frames.push_back(f);
  }
  return c;
}

TEST(SensorFrameFile, WrittenFramesReadBackToTheLastBit) {
  const auto robot = load_robot("ta40");
  const std::filesystem::path dir = test_support::temp_dir("frames");
  const std::string path = (dir / "frames.yaml").string();
  const SeriesCalibration c = two_frames();
  write_sensor_frames(path, robot->model(), {"a.csv", "b c.csv"}, c);  // a name with a quote is written unescaped (not yet fixed)
  const std::vector<Eigen::Isometry3d> frames = read_sensor_frames(path);
  ASSERT_EQ(frames.size(), 2u);
  for (int s = 0; s < 2; ++s) {
    EXPECT_LT((frames[s].matrix() - c.frames[s].world_from_sensor.matrix()).cwiseAbs().maxCoeff(), 1e-12) << s;
  }
}

TEST(SensorFrameFile, RefusesWhatIsNotAFramesFile) {
  const std::filesystem::path dir = test_support::temp_dir("bad");
  const std::string binary = (dir / "binary.yaml").string(), unknown = (dir / "unknown.yaml").string();
  std::ofstream(binary, std::ios::binary) << std::string("frames:\0\0", 9);
  std::ofstream(unknown) << "units: {length: mm, angle: rad}\nframes:\n  - {xyz: [0, 0, 0], rpy: [0, 0, 0], colour: red}\n";
  try {
    read_sensor_frames(binary);
    FAIL() << "a binary file was read";
  } catch (const MeasurementFileError& e) {
    EXPECT_NE(std::string(e.what()).find("binary"), std::string::npos) << e.what();
  }
  try {
    read_sensor_frames(unknown);
    FAIL() << "an unknown key was accepted";
  } catch (const MeasurementFileError& e) {
    EXPECT_NE(std::string(e.what()).find("frames[0].colour: unknown key"), std::string::npos) << e.what();
  }
}

TEST(SensorFrameFile, InWorldFrameByTheFrameOrTheRegistration) {
  const auto robot = load_robot("ta40");
  const Eigen::Isometry3d S = xyz_rpy(Eigen::Vector3d(500, -300, 100), Eigen::Vector3d(0.1, 0.2, 2.5));
  Measurements m;
  m.kind = Measurement::Position;
  std::mt19937_64 rng(4);
  for (int k = 0; k < 12; ++k) {
    m.q.push_back(random_configuration(robot->model(), rng));
    m.position.push_back(S.inverse() * robot->fk(m.q.back()).translation());
  }
  const Measurements by_frame = in_world_frame(*robot, m, &S), registered = in_world_frame(*robot, m);
  for (std::size_t k = 0; k < m.size(); ++k) {
    const Eigen::Vector3d p = robot->fk(m.q[k]).translation();
    EXPECT_LT((by_frame.position[k] - p).norm(), 1e-9);
    EXPECT_LT((registered.position[k] - p).norm(), 1e-6);
  }
}

}  // namespace
