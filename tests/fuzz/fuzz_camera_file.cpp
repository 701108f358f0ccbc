// Camera files (stereo rig YAML): read, or refused with a FileError.
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "kinegen/vision/camera.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = kinegen::fuzz::input_file(data, size, ".yaml");
  try {
    const kinegen::vision::StereoRig rig = kinegen::vision::read_camera_file(path);
    (void)rig;
  } catch (const kinegen::FileError&) {
  }
  return 0;
}
