// A calibration from a small measurement set (kinegen/calibration.hpp alone):
//   calibrate ROBOT_FILE WORK_DIR
// simulates an arm with hidden errors measured at 30 planned poses (no noise),
// writes them as WORK_DIR/measurements.csv, reads them back, identifies the
// errors, writes the calibrated robot file WORK_DIR/calibrated.<ext>, loads it
// and prints
//   rms <before> <after>                     (position residuals, the file's length unit)
//   held_out <largest |p_calibrated(q) - p_true(q)|> <reach>   over 20 other configurations
#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <random>
#include <stdexcept>

#include "kinegen/calibration.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: calibrate ROBOT_FILE WORK_DIR\n");
    return 2;
  }
  try {
    const std::string file = argv[1], dir = argv[2];
    const std::unique_ptr<kinegen::Robot> arm = kinegen::load_robot(file);
    const kinegen::ChainModel& model = arm->model();
    std::mt19937_64 rng(7);
    const double reach = model.reach();
    const Eigen::VectorXd truth = kinegen::draw_errors(model, 1e-3 * reach, 1e-3, rng);
    const std::vector<Eigen::VectorXd> poses =
        kinegen::plan_poses(model, kinegen::Measurement::Position, 30, kinegen::ObservabilityIndex::O1, 1);
    const kinegen::Measurements simulated = kinegen::simulate_measurements(*arm, truth, poses, kinegen::SimulationOptions{}, rng);
    const std::string measurements = dir + "/measurements.csv";
    kinegen::write_measurements(measurements, model, simulated);

    std::vector<std::string> warnings;
    const kinegen::Measurements m = kinegen::read_measurements(measurements, model, &warnings);
    const kinegen::CalibrationOptions options;
    std::string why;
    if (!options.validate(&why)) throw std::invalid_argument(why);
    const kinegen::CalibrationResult result = kinegen::calibrate(*arm, m, options);
    std::printf("rms %.6g %.6g\n", result.rms_before, result.rms_after);

    const std::string calibrated = dir + "/calibrated" + std::filesystem::path(file).extension().string();
    kinegen::write_file_atomically(calibrated, kinegen::calibrated_robot_text(model, result.errors, "example"));
    const std::unique_ptr<kinegen::Robot> fitted = kinegen::load_robot(calibrated);
    double largest = 0;
    for (int k = 0; k < 20; ++k) {
      const Eigen::VectorXd q = kinegen::random_configuration(model, rng);
      const Eigen::Vector3d error = fitted->fk(q).translation() - arm->fk_errors(q, truth).translation();
      largest = std::max(largest, error.norm());
    }
    std::printf("held_out %.6g %.6g\n", largest, reach);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "calibrate: %s\n", e.what());
    return 2;
  }
  return 0;
}
