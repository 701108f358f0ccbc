// The tree commands' workflow (tree_result.hpp: calibrate_tree, validate_tree).
#include <stdexcept>

#include "kinegen/io/urdf_file.hpp"
#include "kinegen/report/tree_result.hpp"

namespace kinegen::report {

namespace {

struct TreeData {
  TreeModel tree;
  std::string base;
  TreePointsFormat format;  // markers
  std::vector<Measurements> points;
  TreeContacts contacts;  // or contacts
  std::vector<TreeChain> chains;
  std::vector<std::string> names, notes;
};

TreeData read_tree_data(const TreeInputs& in) {
  if (in.points.empty() == in.contacts.empty())
    throw std::invalid_argument("give --tree-points (with --format) or --tree-contacts");
  if (!in.points.empty() && in.format.empty())
    throw std::invalid_argument("--tree-points: give its --format (the points' links and columns)");
  if (!in.contacts.empty() && (!in.format.empty() || in.sensor))
    throw std::invalid_argument("--tree-contacts: no --format or --frame sensor");
  TreeData d{load_urdf_tree(in.robot), in.base, {}, {}, {}, {}, {}, {}};
  if (d.base.empty()) d.base = d.tree.links[d.tree.root()].name;
  if (!in.points.empty()) {
    d.format = read_tree_points_format(in.format, d.tree, d.base);
    d.points = read_tree_points(in.points, d.tree, d.format, in.held, &d.notes);
    for (const TreePointColumns& p : d.format.points) d.chains.push_back(p.chain), d.names.push_back(p.name);
  } else {
    d.contacts = read_tree_contacts(in.contacts, d.tree, d.base, in.held);
    d.chains = d.contacts.chains;
    d.names = d.contacts.tools;
  }
  return d;
}

}  // namespace

TreeOutput calibrate_tree(const TreeInputs& in, const std::string& out, const std::string& report) {
  const TreeData d = read_tree_data(in);
  check_tree_outputs(out, report);  // before the solve
  const bool contacts = !in.contacts.empty();
  const TreeFrame frame = contacts ? TreeFrame::FixedPoints : in.sensor ? TreeFrame::Sensor : TreeFrame::World;
  const std::vector<ChainRows> rows = contacts ? tree_contact_rows(d.contacts) : tree_point_rows(d.points);
  CalibrationOptions options;
  options.prior = in.prior;
  const TreeCalibration c = calibrate_chains(d.tree, d.chains, rows, frame, options);
  TreeRun run{d.tree, d.chains, rows,  c, frame, d.names, d.contacts.names, {}, contacts ? in.contacts : in.points,
              out,    d.notes,  report};
  if (!contacts) run.link_points = identified_points(d.format, c);
  if (!contacts) run.registration_points = tree_points_registration(d.format, d.points, in.sensor);
  std::vector<std::string> notes = d.notes;
  for (const std::string& n : write_tree_outputs(run)) notes.push_back("report: " + n);
  return {tree_calibration_json(run), tree_calibration_text(run), notes};
}

TreeOutput validate_tree(const TreeInputs& in, const std::string& calibration) {
  const TreeData d = read_tree_data(in);
  const TreeModel calibrated = load_urdf_tree(calibration);
  if (!in.contacts.empty()) {
    const TreeContactsValidation v = validate_tree_contacts(calibrated, d.contacts);
    return {tree_contacts_validation_json(d.tree, d.contacts, v), tree_contacts_validation_text(d.tree, d.contacts, v), d.notes};
  }
  const TreePointsValidation v = validate_tree_points(calibrated, d.format, d.points, in.sensor);
  return {tree_points_validation_json(d.tree, d.format, v), tree_points_validation_text(d.tree, d.format, v), d.notes};
}

}  // namespace kinegen::report
