// The robots of this build, chosen at run time: a compiled-in robot's name
// gives its generated code; any robot file gives generated code when it is
// byte-for-byte the source of a compiled-in robot, otherwise the numeric
// reference. The CLI, the demo, the tests and the benchmarks load robots here.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "kinegen/kinematics/batch_kernels.hpp"
#include "kinegen/kinematics/robot.hpp"

namespace kinegen {

// Raised for a robot name that is neither compiled in nor an existing file.
class UnknownRobot : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Names of the robots compiled into this build.
std::vector<std::string> compiled_robot_names();

// A compiled-in name, or a robot file (same content hash: generated code).
// For a URDF, `base` and `tip` name the chain (empty: the file's <kinegen>
// element); a chain named that way is evaluated by the numeric reference,
// since the compiled-in code was generated for the element's chain.
// With `loop`, the loop base -> tip of a URDF tree (io's load_chain).
// A loop is generated code when this build compiled in that loop of that file
// (kinegen_add_robot's LOOP; a tree robot's loop in the main group).
// Throws UnknownRobot or RobotFileError.
std::unique_ptr<Robot> load_robot(const std::string& name_or_file, const std::string& base = "", const std::string& tip = "",
                                  bool loop = false);

// The robot of a chain model already read (a loop's chain from tree_chain):
// the compiled-in code generated for exactly this chain of this file, else
// the numeric reference; a file's joint terms applied either way.
std::unique_ptr<Robot> robot_for(ChainModel model);

// The batch kernels of compiled-in robot `name` built for `level`, or nullptr
// (no such robot, a level this build has no kernels for, or a CPU without it).
// Baseline has none: a GeneratedRobot without kernels uses its own baseline
// instantiation. load_robot hands generated robots the kernels of
// batch_isa_level() (isa.hpp).
const BatchKernels* compiled_batch_kernels(std::string_view name, IsaLevel level);

}  // namespace kinegen
