// Measurement and configuration CSV, and the same bytes as a tracker export
// with a fixed format: read, or refused with a MeasurementFileError.
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "kinegen/io/measurement_file.hpp"
#include "kinegen/io/robot_file.hpp"
#include "kinegen/io/tracker_file.hpp"

namespace {

const kinegen::ChainModel& arm() {
  static const kinegen::ChainModel model = kinegen::load_robot_file(KINEGEN_FUZZ_ROBOT);
  return model;
}

const kinegen::TrackerFormat& tracker_format() {
  static const kinegen::TrackerFormat format = kinegen::read_tracker_format(KINEGEN_FUZZ_TRACKER_FORMAT, arm());
  return format;
}

template <class Read>
void expect_read_or_refused(Read read) {
  try {
    read();
  } catch (const kinegen::MeasurementFileError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = kinegen::fuzz::input_file(data, size, ".csv");
  std::vector<std::string> notes;
  expect_read_or_refused([&] { kinegen::read_measurements(path, arm(), &notes); });
  expect_read_or_refused([&] { kinegen::read_configurations(path, arm()); });
  expect_read_or_refused([&] { kinegen::read_tracker_measurements(path, arm(), tracker_format(), &notes); });
  return 0;
}
