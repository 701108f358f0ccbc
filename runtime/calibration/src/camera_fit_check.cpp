// check_camera_fit (camera_arm.hpp): a camera fit against its noise model.
#include <fmt/format.h>

#include "kinegen/calibration/camera_arm.hpp"

namespace kinegen {

CameraFitCheck check_camera_fit(const CameraViews& views, const CameraArmCalibration& c, const std::string& unit) {
  CameraFitCheck out;
  out.pixel_sigma = views.pixel_sigma;
  out.touch_sigma = views.touch_sigma;
  out.pixel_ratio = c.rms_after_px / views.pixel_sigma;
  out.touch_ratio = views.touches.empty() ? 0 : c.touch_rms / views.touch_sigma;
  const std::size_t all = c.observations + c.rejected;
  out.rejected_fraction = all > 0 ? static_cast<double>(c.rejected) / static_cast<double>(all) : 0;
  std::string why;
  auto add = [&](const std::string& text) { why += (why.empty() ? "" : "; ") + text; };
  if (out.pixel_ratio > kFarOutsideNoise) {
    add(fmt::format(
        "the reprojection RMS is {:.3g} px where the detector's noise is {:.3g} px ({:.0f} times; expected at most {:g})",
        c.rms_after_px, views.pixel_sigma, out.pixel_ratio, kFarOutsideNoise));
  }
  if (out.touch_ratio > kFarOutsideNoise) {
    add(
        fmt::format("the touches are {:.3g} {} from their corners (RMS) where their play is {:.3g} {} ({:.0f} times; expected at "
                    "most {:g})",
                    c.touch_rms, unit, views.touch_sigma, unit, out.touch_ratio, kFarOutsideNoise));
  }
  if (out.rejected_fraction > 0.5) {
    add(fmt::format("{} of the {} observations disagree with the fit by more than 5 robust sigmas (expected at most half)",
                    c.rejected, all));
  }
  out.far_outside = !why.empty();
  out.why = why;
  return out;
}

}  // namespace kinegen
