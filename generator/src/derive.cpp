#include "kinegen/generator/derive.hpp"

#include "chain_walk.hpp"

#include <fmt/format.h>

#include <optional>

namespace kinegen::gen {

using GiNaC::ex;

// Symbols of every joint, and how their trigonometry is evaluated. An offset
// that is a multiple of 90 degrees is folded into exact +-sin/+-cos of q.
std::vector<JointSymbols> joint_symbols(const ChainModel& model, std::vector<double>& angle_offset) {
  std::vector<JointSymbols> result;
  for (int i = 0; i < model.dof(); ++i) {
    const Joint& joint = model.joints[i];
    JointSymbols js;
    js.q = GiNaC::symbol(fmt::format("q[{}]", i));
    if (joint.type == JointType::Revolute) {
      const GiNaC::symbol s(fmt::format("s{}", i + 1)), c(fmt::format("c{}", i + 1));
      const SinCos offset = exact_sincos(joint.offset);
      angle_offset.push_back(0);
      if (offset.quadrantal) {
        // sin(q + k pi/2), cos(q + k pi/2) from sin q, cos q
        static constexpr int kSinSign[4] = {1, 1, -1, -1};
        const bool swap = offset.quadrant % 2 == 1;
        js.s = kSinSign[offset.quadrant] * (swap ? ex(c) : ex(s));
        js.c = (offset.quadrant == 0 || offset.quadrant == 3 ? 1 : -1) * (swap ? ex(s) : ex(c));
      } else {
        angle_offset.back() = joint.offset;
        js.s = s;
        js.c = c;
      }
    } else {
      angle_offset.push_back(0);
    }
    result.push_back(js);
  }
  return result;
}

namespace {

SymTransform motion(const Joint& joint, const JointSymbols& js) {
  SymTransform m = SymTransform::identity();
  const ex a[3] = {exact(joint.axis.x()), exact(joint.axis.y()), exact(joint.axis.z())};
  if (joint.type == JointType::Revolute) {
    // Rodrigues: R = c I + s [a]x + (1 - c) a a^T
    const ex cross[3][3] = {{0, -a[2], a[1]}, {a[2], 0, -a[0]}, {-a[1], a[0], 0}};
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        m.R[i][j] = (i == j ? js.c : ex(0)) + js.s * cross[i][j] + (1 - js.c) * a[i] * a[j];
        m.R[i][j] = m.R[i][j].expand();
      }
    }
  } else {
    const ex travel = js.q + exact(joint.offset);
    for (int i = 0; i < 3; ++i) m.p[i] = (travel * a[i]).expand();
  }
  return m;
}

bool is_identity(const Eigen::Isometry3d& t) { return t.matrix() == Eigen::Matrix4d::Identity(); }

}  // namespace

ChainWalk walk(Program& program, const ChainModel& model, const std::vector<JointSymbols>& symbols, bool link_frames) {
  ChainWalk w;
  // `moving` is the product up to the last joint motion; `pending` the constant
  // transform accumulated since, multiplied in only where a frame is needed.
  std::optional<SymTransform> moving;
  Eigen::Isometry3d pending = model.base;
  auto apply = [&](const Eigen::Isometry3d& constant) {
    return moving ? compose(program, *moving, exact(constant)) : exact(constant);
  };
  if (link_frames) w.link_frames.push_back(exact(model.base));
  for (int i = 0; i < model.dof(); ++i) {
    const Joint& joint = model.joints[i];
    SymTransform joint_frame;
    if (link_frames && i > 0) {
      joint_frame = is_identity(joint.before) ? w.link_frames.back() : compose(program, w.link_frames.back(), exact(joint.before));
    } else {
      joint_frame = apply(pending * joint.before);
    }
    w.joint_frames.push_back(joint_frame);
    moving = compose(program, joint_frame, motion(joint, symbols[i]));
    pending = joint.after;
    if (link_frames) w.link_frames.push_back(is_identity(pending) ? *moving : apply(pending));
  }
  w.tool = apply(pending * model.tool);
  return w;
}

namespace {

void output_pose(Program& program, const std::string& name, const SymTransform& t, int index = -1) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) program.output(Place::pose(name, i, j, index), t.R[i][j]);
  }
  for (int i = 0; i < 3; ++i) program.output(Place::pose(name, i, 3, index), t.p[i]);
}

// Columns of d(tool pose)/d eps at eps = 0 from the link frames: a twist of
// error frame k moves the tool point by v + w x (p - o_k).
struct ErrorColumns {
  ex linear[3];
  ex angular[3];
};
std::vector<ErrorColumns> error_columns(Program& p, const ChainWalk& w) {
  std::vector<ErrorColumns> columns;
  for (const SymTransform& f : w.link_frames) {
    ex lever[3];
    for (int r = 0; r < 3; ++r) lever[r] = p.name(w.tool.p[r] - f.p[r]);
    ErrorColumns translation[3], rotation[3];
    for (int axis = 0; axis < 3; ++axis) {
      const ex e[3] = {f.R[0][axis], f.R[1][axis], f.R[2][axis]};
      for (int r = 0; r < 3; ++r) {
        translation[axis].linear[r] = e[r];
        translation[axis].angular[r] = 0;
        rotation[axis].angular[r] = e[r];
      }
      rotation[axis].linear[0] = e[1] * lever[2] - e[2] * lever[1];
      rotation[axis].linear[1] = e[2] * lever[0] - e[0] * lever[2];
      rotation[axis].linear[2] = e[0] * lever[1] - e[1] * lever[0];
    }
    // Parameter order x, y, z, p (about x), r (about z), s (about y).
    for (const ErrorColumns& c : {translation[0], translation[1], translation[2], rotation[0], rotation[2], rotation[1]}) {
      columns.push_back(c);
    }
  }
  return columns;
}

void output_error_columns(Program& p, const std::vector<ErrorColumns>& columns, const std::vector<int>& selected, int rows,
                          const char* target) {
  for (std::size_t c = 0; c < selected.size(); ++c) {
    const ErrorColumns& column = columns[selected[c]];
    for (int r = 0; r < rows; ++r) {
      p.output(Place::matrix(target, r, static_cast<int>(c), static_cast<int>(selected.size())),
               r < 3 ? column.linear[r] : column.angular[r - 3]);
    }
  }
}

// Outputs frame[k] for every link frame (and the tool pose as the last one, with_tool).
Program frames_program(const ChainModel& model, const std::vector<JointSymbols>& symbols, bool with_tool) {
  Program program;
  const ChainWalk w = walk(program, model, symbols, true);
  std::vector<const SymTransform*> frames;
  for (const SymTransform& f : w.link_frames) frames.push_back(&f);
  if (with_tool) frames.push_back(&w.tool);
  for (std::size_t k = 0; k < frames.size(); ++k) output_pose(program, "frame", *frames[k], static_cast<int>(k));
  program.finish();
  return program;
}

}  // namespace

DerivedFrames derive_frames(const ChainModel& model) {
  DerivedFrames result;
  const std::vector<JointSymbols> symbols = joint_symbols(model, result.angle_offset);
  result.program = frames_program(model, symbols, true);
  return result;
}

DerivedKinematics derive(const ChainModel& model, const IdentifiabilityReport& position, const IdentifiabilityReport& pose) {
  DerivedKinematics result;
  const std::vector<JointSymbols> symbols = joint_symbols(model, result.angle_offset);

  {
    const ChainWalk w = walk(result.fk, model, symbols, false);
    output_pose(result.fk, "pose", w.tool);
    result.fk.finish();
  }
  result.frames = frames_program(model, symbols, false);
  {
    Program& p = result.jacobian;
    const ChainWalk w = walk(p, model, symbols, false);
    for (int i = 0; i < model.dof(); ++i) {
      const Joint& joint = model.joints[i];
      const SymTransform& f = w.joint_frames[i];
      ex axis[3];
      for (int r = 0; r < 3; ++r) {
        axis[r] = p.name(f.R[r][0] * exact(joint.axis.x()) + f.R[r][1] * exact(joint.axis.y()) + f.R[r][2] * exact(joint.axis.z()));
      }
      ex linear[3], angular[3];
      if (joint.type == JointType::Revolute) {
        ex lever[3];
        for (int r = 0; r < 3; ++r) lever[r] = p.name(w.tool.p[r] - f.p[r]);
        linear[0] = axis[1] * lever[2] - axis[2] * lever[1];
        linear[1] = axis[2] * lever[0] - axis[0] * lever[2];
        linear[2] = axis[0] * lever[1] - axis[1] * lever[0];
        for (int r = 0; r < 3; ++r) angular[r] = axis[r];
      } else {
        for (int r = 0; r < 3; ++r) linear[r] = axis[r], angular[r] = 0;
      }
      for (int r = 0; r < 3; ++r) {
        p.output(Place::matrix("J", r, i, model.dof()), linear[r]);
        p.output(Place::matrix("J", r + 3, i, model.dof()), angular[r]);
      }
    }
    p.finish();
  }
  for (int i = 0; i < model.dof(); ++i) {
    const Joint& joint = model.joints[i];
    const SymTransform a =
        compose(result.links, compose(result.links, exact(joint.before), motion(joint, symbols[i])), exact(joint.after));
    output_pose(result.links, "link", a, i);
  }
  result.links.finish();
  output_pose(result.base, "pose", exact(model.base));
  result.base.finish();
  output_pose(result.tool, "pose", exact(model.tool));
  result.tool.finish();

  std::vector<int> all(error_parameter_count(model.dof()));
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  struct ErrorFunction {
    Program* program;
    const std::vector<int>* columns;
    int rows;
    const char* target;
  };
  for (const ErrorFunction& f : {ErrorFunction{&result.error_jacobian_pose, &all, 6, "J"},
                                 ErrorFunction{&result.identification_matrix_position, &position.kept, 3, "G"},
                                 ErrorFunction{&result.identification_matrix_pose, &pose.kept, 6, "G"}}) {
    const ChainWalk w = walk(*f.program, model, symbols, true);
    output_error_columns(*f.program, error_columns(*f.program, w), *f.columns, f.rows, f.target);
    f.program->finish();
  }
  return result;
}

}  // namespace kinegen::gen
