#include "kinegen/io/measurement_series.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <optional>
#include <stdexcept>

#include "kinegen/io/tracker_file.hpp"

namespace kinegen {

void check_distinct_files(const std::vector<std::string>& files, const std::string& name) {
  for (std::size_t i = 0; i < files.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      std::error_code ec;
      if (files[i] == files[j] || std::filesystem::equivalent(files[i], files[j], ec)) {
        throw std::invalid_argument(
            fmt::format("{} '{}' and '{}' are the same file: its rows would count twice (and shrink the "
                        "standard deviations)",
                        name, files[j], files[i]));
      }
    }
  }
}

std::vector<Measurements> read_measurement_series(const ChainModel& model, const std::vector<std::string>& files,
                                                  const std::string& format, ReadMessages* messages, const std::string& name) {
  check_distinct_files(files, name);
  std::vector<Measurements> series;
  const std::optional<TrackerFormat> f = format.empty() ? std::nullopt : std::optional(read_tracker_format(format, model));
  for (const std::string& file : files) {
    series.push_back(f ? read_tracker_measurements(file, model, *f, messages ? &messages->notes : nullptr)
                       : read_measurements(file, model, messages ? &messages->warnings : nullptr));
  }
  if (const std::string problem = repeated_series_problem(series, files); !problem.empty()) {
    throw std::invalid_argument(name + ": " + problem);
  }
  return series;
}

PointSeries read_point_series(const ChainModel& model, const std::vector<std::string>& files, const TrackerFormat& f,
                              ReadMessages* messages, const std::string& name) {
  check_distinct_files(files, name);
  PointSeries series;
  for (const std::string& file : files)
    series.push_back(read_tracker_points(file, model, f, messages ? &messages->notes : nullptr));
  for (std::size_t p = 0; p < f.positions.size(); ++p) {
    std::vector<Measurements> same;
    for (const auto& s : series) same.push_back(s[p]);
    if (const std::string problem = repeated_series_problem(same, files); !problem.empty()) {
      const auto& c = f.positions[p];
      throw std::invalid_argument(fmt::format("{}: point {},{},{}: {}", name, c[0], c[1], c[2], problem));
    }
  }
  return series;
}

Measurements joined_series(const std::vector<Measurements>& series, const std::string& name) {
  Measurements all = series.front();
  for (std::size_t s = 1; s < series.size(); ++s) {
    if (series[s].kind != all.kind) throw std::invalid_argument(name + ": every file must measure the same (positions or poses)");
    all.q.insert(all.q.end(), series[s].q.begin(), series[s].q.end());
    all.position.insert(all.position.end(), series[s].position.begin(), series[s].position.end());
    all.rotation.insert(all.rotation.end(), series[s].rotation.begin(), series[s].rotation.end());
    if (series[s].position_sigma.empty() != all.position_sigma.empty() ||
        series[s].rotation_sigma.empty() != all.rotation_sigma.empty()) {
      throw std::invalid_argument(name + ": either every file gives standard deviations or none does");
    }
    all.position_sigma.insert(all.position_sigma.end(), series[s].position_sigma.begin(), series[s].position_sigma.end());
    all.rotation_sigma.insert(all.rotation_sigma.end(), series[s].rotation_sigma.begin(), series[s].rotation_sigma.end());
  }
  return all;
}

std::string joined_names(const std::vector<std::string>& files) {
  std::string out;
  for (const auto& f : files) out += (out.empty() ? "" : ", ") + f;
  return out;
}

}  // namespace kinegen
