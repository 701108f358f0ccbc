// Vision and demo commands of the CLI (vision_commands.cpp).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace kinegen::cli {

int run_demo(const std::string& robot, const std::string& out_dir, std::uint64_t seed, const std::string& pixel, bool quick,
             bool as_json);
int run_calibrate_cameras(const std::string& left_glob, const std::string& right_glob, const std::string& board,
                          double square, const std::string& unit, const std::string& out, bool as_json);
int run_match(const std::string& first, const std::string& second, const std::string& model, const std::string& cameras,
              const std::string& draw, bool as_json);
int run_locate(const std::string& robot, const std::string& left, const std::string& right, const std::string& q,
               const std::string& cameras, const std::string& calibration, bool as_json);

int run_reach(const std::string& robot, const std::string& pixel, const std::string& left, const std::string& right,
              const std::string& q, const std::string& cameras, const std::string& calibration, bool as_json);

int run_hand_eye(const std::string& robot, const std::string& images, const std::string& poses, const std::string& cameras,
                 const std::string& board, double square, const std::string& calibration, const std::string& out,
                 bool as_json);

}  // namespace kinegen::cli
