#include "kinegen/report/tree_result.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "kinegen/core/atomic_file.hpp"
#include "kinegen/core/error_model.hpp"
#include "kinegen/io/robot_file.hpp"
#include "kinegen/report/tree_report.hpp"

namespace kinegen::report {

namespace {

using json = nlohmann::ordered_json;

// An eliminated unknown's rule, from its reason (calibrate_chains' words).
std::string rule_of(const std::string& why) {
  if (why.rfind("the rows do not see it", 0) == 0) return "no-effect";
  if (why.find("instrument's frame") != std::string::npos) return "sensor-frame";
  if (why.find("contacts") != std::string::npos) return "fixed-points";
  return "numeric-dependency";
}

// What tree frame f is, with the chains that have it.
std::string frame_words(const TreeRun& run, int f) {
  const TreeUnknown& u = run.result.unknowns[kErrorsPerFrame * f];
  std::string chains;
  for (std::size_t c : u.chains) chains += (chains.empty() ? "" : ", ") + run.chain_names[c];
  return u.frame + " (" + (u.chains.size() > 1 ? "shared by " : "chain ") + chains + ")";
}

// Each fixed point's (or chain's) rows and residual RMS before and after, from the rows entries'.
struct Tally {
  std::size_t rows = 0;
  double before = 0, after = 0;  // sums of squares
  void add(std::size_t n, double b, double a) { rows += n, before += b * b * n, after += a * a * n; }
  double rms(double sum) const { return rows ? std::sqrt(sum / static_cast<double>(rows)) : 0; }
};

std::vector<Tally> tallies(const TreeRun& run, bool by_point) {
  std::vector<Tally> out(by_point ? run.fixed_points.size() : run.chains.size());
  for (std::size_t i = 0; i < run.rows.size(); ++i) {
    const ChainRows& r = run.rows[i];
    out[by_point ? static_cast<std::size_t>(r.point) : r.chain].add(r.rows.size(), run.result.rms_before[i],
                                                                    run.result.rms_after[i]);
  }
  return out;
}

json tree_section(const TreeRun& run) {
  json chains = json::array();
  const std::vector<Tally> t = tallies(run, false);
  for (std::size_t c = 0; c < run.chains.size(); ++c) {
    chains.push_back({{"name", run.chain_names[c]},
                      {"link", run.chains[c].chain.urdf_tip},
                      {"way", describe_way(run.tree, run.chains[c])},
                      {"rows", t[c].rows},
                      {"rms_before", t[c].rms(t[c].before)},
                      {"rms_after", t[c].rms(t[c].after)}});
  }
  json shared = json::array();
  for (std::size_t u = 0; u < run.result.unknowns.size(); u += kErrorsPerFrame) {
    if (run.result.unknowns[u].chains.size() > 1) shared.push_back(run.result.unknowns[u].frame);
  }
  return {{"base", run.tree.links[run.chains.front().a].name}, {"chains", chains}, {"shared_frames", shared}};
}

void add_points(const TreeRun& run, CalibrationSummary& s) {
  const std::vector<Tally> t = tallies(run, run.frame == TreeFrame::FixedPoints);
  for (std::size_t p = 0; p < run.link_points.size(); ++p) {
    const LinkPoint& lp = run.link_points[p];
    // The end frame's translation deviations (the point's, up to the tool's rotation: exact for an untwisted link).
    Eigen::Vector3d sd = Eigen::Vector3d::Zero();
    for (std::size_t u = 0; u < run.result.unknowns.size(); ++u) {
      const TreeUnknown& k = run.result.unknowns[u];
      // The chain's own frames, in its order: its end (the point) last.
      if (k.chains == std::vector<std::size_t>{p} && !is_rotation_parameter(static_cast<int>(u % kErrorsPerFrame))) {
        sd[u % kErrorsPerFrame] = k.stddev;
      }
    }
    s.points.push_back({lp.name, lp.xyz, sd, t[p].rows, -1, lp.link, t[p].rms(t[p].before), t[p].rms(t[p].after), 0});
  }
  for (std::size_t p = 0; p < run.fixed_points.size(); ++p) {
    s.points.push_back({run.fixed_points[p], run.result.points[p], run.result.point_stddev[p], t[p].rows, t[p].rms(t[p].after),
                        "world", t[p].rms(t[p].before), t[p].rms(t[p].after), 0});
  }
}

CalibrationSummary tree_summary(const TreeRun& run, const CalibrationResult& r) {
  CalibrationSummary s;
  s.result = &r;
  s.robot = run.tree.robot_name;
  s.mode = run.frame == TreeFrame::World    ? CalibrationKind::Instrument
           : run.frame == TreeFrame::Sensor ? CalibrationKind::SensorFrames
                                            : CalibrationKind::FixedPoints;
  s.measurement = run.frame == TreeFrame::FixedPoints ? "contacts" : "position";
  for (const ChainRows& rows : run.rows) s.measurements += rows.rows.size();
  s.sources = {run.source};
  s.residual = run.frame == TreeFrame::FixedPoints ? "contact spread RMS" : "position residual RMS";
  s.residual_note = "the nominal tree first";
  s.residual_unit = "m";
  s.rms_before = r.rms_before;
  s.rms_after = r.rms_after;
  s.describe_frame = [&run](int f) { return frame_words(run, f); };
  s.notes = run.notes;
  if (run.frame == TreeFrame::Sensor)
    s.mounts.push_back({"sensor-frame", run.source, run.tree.links[run.chains.front().a].name, run.result.world_from_sensor,
                        run.result.frame_stddev});
  add_points(run, s);
  set_output(s, "calibrated_robot", run.out);
  set_output(s, "report", run.report);
  if (run.frame == TreeFrame::FixedPoints) {  // the fixed-point mode's own section: each point's spread at the solution
    const std::vector<Tally> t = tallies(run, true);
    json points = json::object();
    for (std::size_t p = 0; p < run.fixed_points.size(); ++p)
      points[run.fixed_points[p]] = {{"spread_rms", t[p].rms(t[p].after)}, {"count", t[p].rows}};
    s.sections.emplace_back("fixed_points",
                            json{{"contacts", s.measurements},
                                 {"points", run.fixed_points.size()},
                                 {"known_distances", 0},
                                 {"after", {{"points", points}, {"distances", json::array()}, {"spread_rms", r.rms_after}}}});
  }
  s.sections.emplace_back("tree", tree_section(run));
  s.header =
      fmt::format("{}: {} chains from {} calibrated together, {} rows, {} identifiable parameters\n", run.tree.robot_name,
                  run.chains.size(), run.tree.links[run.chains.front().a].name, s.measurements, r.identifiability.kept.size());
  const std::vector<Tally> t = tallies(run, false);
  for (std::size_t c = 0; c < run.chains.size(); ++c) {
    s.details_text +=
        fmt::format("  chain {} ({} rows): {} RMS {:.4g} -> {:.4g} m\n", run.chain_names[c], t[c].rows,
                    run.frame == TreeFrame::FixedPoints ? "spread" : "position", t[c].rms(t[c].before), t[c].rms(t[c].after));
  }
  return s;
}

}  // namespace

CalibrationResult tree_result(const TreeRun& run) {
  const TreeCalibration& c = run.result;
  CalibrationResult r;
  const Eigen::Index count = static_cast<Eigen::Index>(c.unknowns.size());
  r.errors = r.stddev = Eigen::VectorXd::Zero(count);
  r.identifiability.robot = run.tree.robot_name;
  r.identifiability.measurement = Measurement::Position;
  for (int u = 0; u < count; ++u) {
    const TreeUnknown& k = c.unknowns[u];
    ErrorParameter p{u, error_parameter_name(u), u / kErrorsPerFrame, u % kErrorsPerFrame, k.kept, "", "", "", {}, {}};
    if (k.kept) {
      r.identifiability.kept.push_back(u);
      r.errors[u] = k.value, r.stddev[u] = k.stddev;
    } else {
      p.rule = rule_of(k.why), p.explanation = k.why;
    }
    r.identifiability.parameters.push_back(p);
  }
  r.choice.identifiable_in_full = static_cast<int>(r.identifiability.kept.size());
  r.sigma = c.sigma, r.iterations = c.iterations, r.termination = c.termination, r.termination_message = c.termination_message;
  r.prior = c.prior, r.prior_parameters = c.prior_parameters, r.effective_parameters = c.effective_parameters,
  r.held_by_prior = c.held_by_prior;
  Tally all;
  for (std::size_t i = 0; i < run.rows.size(); ++i) all.add(run.rows[i].rows.size(), c.rms_before[i], c.rms_after[i]);
  r.rms_before = all.rms(all.before), r.rms_after = all.rms(all.after);
  return r;
}

json tree_calibration_json(const TreeRun& run) {
  const CalibrationResult r = tree_result(run);
  return calibration_json(tree_summary(run, r));
}

std::string tree_calibration_text(const TreeRun& run) {
  const CalibrationResult r = tree_result(run);
  return calibration_text(tree_summary(run, r));
}

void check_tree_outputs(const std::string& out, const std::string& report) {
  if (!out.empty() && !is_urdf_path(out)) {
    throw std::invalid_argument("--out: a tree's calibration is the whole tree's URDF: name it *.urdf, not '" + out + "'");
  }
  check_writable({out});
  if (!report.empty()) check_output_directory(report);
}

std::vector<std::string> write_tree_outputs(const TreeRun& run) {
  if (run.result.termination != Termination::Converged) {
    throw std::runtime_error("the tree's Levenberg-Marquardt solve did not converge (" + run.result.termination_message +
                             "); nothing written");
  }
  std::string urdf;  // made (and checked to read back) before anything is written
  if (!run.out.empty()) {
    const CalibrationResult r = tree_result(run);
    const std::string comment = fmt::format(
        "{} chains from {} in {}, {} RMS {:.4g} -> {:.4g} m", run.chains.size(), run.tree.links[run.chains.front().a].name,
        run.source, run.frame == TreeFrame::FixedPoints ? "contact spread" : "position", r.rms_before, r.rms_after);
    const std::optional<Eigen::Isometry3d> frame =
        run.frame == TreeFrame::Sensor ? std::optional(run.result.world_from_sensor) : std::nullopt;
    urdf = calibrated_tree_urdf_text(run.tree, run.chains, run.result.errors, run.frame == TreeFrame::FixedPoints,
                                     run.link_points, comment, frame, run.registration_points);
  }
  std::vector<std::string> missing;
  if (!run.report.empty()) missing = write_tree_report(run.report, run);
  if (!run.out.empty()) write_file_atomically(run.out, urdf);
  return missing;
}

namespace {

json fit_json(const TreePointFit& f, std::size_t p) { return {{"rms", f.rms[p]}, {"rows", f.rows[p]}}; }
json fit_json(const std::optional<TreePointFit>& f, std::size_t p) { return f ? fit_json(*f, p) : json(nullptr); }

}  // namespace

json tree_points_validation_json(const TreeModel& tree, const TreePointsFormat& format, const TreePointsValidation& v) {
  json points = json::array();
  for (std::size_t p = 0; p < format.points.size(); ++p) {
    points.push_back({{"name", format.points[p].name},
                      {"link", format.points[p].link},
                      {"nominal", fit_json(v.nominal, p)},
                      {"registration", fit_json(v.registration, p)},
                      {"calibrated", fit_json(v.calibrated, p)},
                      {"stored_frame", fit_json(v.stored_frame, p)}});
  }
  return {{"robot", tree.robot_name},
          {"units", {{"length", "m"}, {"angle", "rad"}}},
          {"base", format.base},
          {"points", points},
          {"nominal", {{"rms", v.nominal.rms_all}}},
          {"registration", v.registration ? json{{"rms", v.registration->rms_all}} : json(nullptr)},
          {"calibrated", {{"rms", v.calibrated.rms_all}}},
          {"stored_frame", v.stored_frame ? json{{"rms", v.stored_frame->rms_all}} : json(nullptr)}};
}

std::string tree_points_validation_text(const TreeModel& tree, const TreePointsFormat& format, const TreePointsValidation& v) {
  std::string out = fmt::format(
      "{}: points on {} links from {}, position RMS (m; nominal: its points{} fitted on these rows{}{})\n", tree.robot_name,
      format.points.size(), format.base, v.sensor ? " and frame" : "", v.sensor ? "; calibrated: its frame fitted on them" : "",
      v.stored_frame ? "; in the stored frame: the calibration's, nothing fitted" : "");
  auto stored = [&](double rms) { return v.stored_frame ? fmt::format("  in the stored frame {:>10.4g}", rms) : std::string(); };
  // The registration the calibration fitted on its own rows, scored on these.
  auto registered = [&](double rms) { return v.registration ? fmt::format("  registration {:>10.4g}", rms) : std::string(); };
  for (std::size_t p = 0; p < format.points.size(); ++p) {
    out += fmt::format("  {:<16} on {:<20} {:>5} rows  nominal {:>10.4g}{}  calibrated {:>10.4g}{}\n", format.points[p].name,
                       format.points[p].link, v.nominal.rows[p], v.nominal.rms[p],
                       registered(v.registration ? v.registration->rms[p] : 0), v.calibrated.rms[p],
                       stored(v.stored_frame ? v.stored_frame->rms[p] : 0));
  }
  out += fmt::format("  all{:>50} nominal {:>10.4g}{}  calibrated {:>10.4g}{}\n", "", v.nominal.rms_all,
                     registered(v.registration ? v.registration->rms_all : 0), v.calibrated.rms_all,
                     stored(v.stored_frame ? v.stored_frame->rms_all : 0));
  if (!v.registration) out += "  (no registration row: the calibrated file stores no registration points)\n";
  return out;
}

json tree_contacts_validation_json(const TreeModel& tree, const TreeContacts& contacts, const TreeContactsValidation& v) {
  json points = json::array();
  for (std::size_t p = 0; p < contacts.names.size(); ++p) {
    points.push_back({{"name", contacts.names[p]},
                      {"nominal", {{"spread_rms", v.nominal[p]}}},
                      {"calibrated", {{"spread_rms", v.calibrated[p]}}}});
  }
  return {{"robot", tree.robot_name},
          {"units", {{"length", "m"}, {"angle", "rad"}}},
          {"tools", contacts.tools},
          {"contacts", contacts.size()},
          {"points", points},
          {"nominal", {{"spread_rms", v.nominal_all}}},
          {"calibrated", {{"spread_rms", v.calibrated_all}}}};
}

std::string tree_contacts_validation_text(const TreeModel& tree, const TreeContacts& contacts, const TreeContactsValidation& v) {
  std::string out = fmt::format("{}: {} contacts of {} tools at {} fixed points, spread RMS (m)\n", tree.robot_name,
                                contacts.size(), contacts.tools.size(), contacts.names.size());
  for (std::size_t p = 0; p < contacts.names.size(); ++p) {
    out += fmt::format("  {:<16} nominal {:>10.4g}  calibrated {:>10.4g}\n", contacts.names[p], v.nominal[p], v.calibrated[p]);
  }
  return out + fmt::format("  {:<16} nominal {:>10.4g}  calibrated {:>10.4g}\n", "all", v.nominal_all, v.calibrated_all);
}

}  // namespace kinegen::report
