#include "kdl_lma.hpp"

#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/jntarray.hpp>

namespace kinegen::bench {

namespace {

KDL::Chain scaled(const KDL::Chain& chain, double scale) {
  KDL::Chain out;
  for (unsigned i = 0; i < chain.getNrOfSegments(); ++i) {
    const KDL::Segment& s = chain.getSegment(i);
    const KDL::Joint& j = s.getJoint();
    // Only axis joints carry an origin; the others (RotZ, None, ...) sit at the segment's start.
    const bool axis_joint = j.getType() == KDL::Joint::RotAxis || j.getType() == KDL::Joint::TransAxis;
    const KDL::Joint joint = axis_joint ? KDL::Joint(j.getName(), j.JointOrigin() * scale, j.JointAxis(), j.getType())
                                        : KDL::Joint(j.getName(), j.getType());
    const KDL::Frame tip = s.getFrameToTip();
    out.addSegment(KDL::Segment(s.getName(), joint, KDL::Frame(tip.M, tip.p * scale)));
  }
  return out;
}

}  // namespace

struct KdlLma::Impl {
  double scale;
  KDL::Chain chain;
  KDL::ChainIkSolverPos_LMA solver;
  KDL::JntArray q_init, q_out;
  // Tolerance 1e-10 on KDL's weighted error (its default 1e-5 stops millimetres
  // from the target), KDL's default weights (rotation x 0.01).
  Impl(const KDL::Chain& c, double s)
      : scale(s), chain(scaled(c, s)), solver(chain, 1e-10, 500, 1e-15), q_init(c.getNrOfJoints()), q_out(c.getNrOfJoints()) {}
};

KdlLma::KdlLma(const KDL::Chain& chain, double scale) : impl_(std::make_unique<Impl>(chain, scale)) {}
KdlLma::~KdlLma() = default;

int KdlLma::solve(const double* q_init, const double* target, double* q_out) {
  const unsigned n = impl_->chain.getNrOfJoints();
  for (unsigned i = 0; i < n; ++i) impl_->q_init(i) = q_init[i];
  const KDL::Frame frame(
      KDL::Rotation(target[0], target[1], target[2], target[4], target[5], target[6], target[8], target[9], target[10]),
      KDL::Vector(target[3], target[7], target[11]) * impl_->scale);
  const int code = impl_->solver.CartToJnt(impl_->q_init, frame, impl_->q_out);
  for (unsigned i = 0; i < n; ++i) q_out[i] = impl_->q_out(i);
  return code;
}

}  // namespace kinegen::bench
