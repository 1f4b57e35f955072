// The memory a VPM run will need, estimated before anything is allocated, and what the machine
// has: a run that cannot fit is refused at once as bad input (exit 2, naming the estimate, what
// is available and the keys that change it) instead of failing late, or thrashing.
//
// Estimate per grid node (vpm/solver_impl.hpp, poisson.hpp, interp.hpp):
//   Poisson solver   the FFT buffer and the folded Green's spectra: 24 M0 M1 n2 + 4 M0 M1 M2
//                    bytes for the transform lengths M (poisson.hpp, PoissonSolver::bytes());
//   nodal fields     wake and bound vorticity and velocity, their sum, the right-hand side,
//                    the interleaved stage fields, the P2M target and the reprojection's
//                    scalars: 31 doubles;
//   particles        at most one per node after remeshing (the wake rarely fills the grid):
//                    position, strength, volume and the RK3 registers, 19 doubles, and the
//                    node and block indices, 21 bytes.
//   checkpoints      when the run writes them: the copy of the flow state a checkpoint is
//                    written from (VpmSolver::save_state: per particle its position, strength,
//                    volume and node, per node the wake and bound vorticity: 14 values), and
//                    on resume the file read whole beside the state read from it: two copies,
//                    2 x 14 x 8 bytes per node;
// plus the program itself (a fixed 64 MiB). The coupled run's own buffers (lines, bird, the
// control-volume sub-grid) are small beside these. The default ibis run (112 406 nodes) is
// estimated at 0.12 GiB, 0.145 GiB with its checkpoints; its measured peak resident size is in
// docs/PERFORMANCE.md.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "flapsim/vpm/options.hpp"

namespace flapsim::vpm {

struct MemoryEstimate {
  double nodes = 0;  ///< grid nodes (a double: a bad grid can overflow any integer)
  double poisson_bytes = 0, field_bytes = 0, particle_bytes = 0, program_bytes = 0;
  double checkpoint_bytes = 0;  ///< 0 without checkpoints
  double total() const {
    return poisson_bytes + field_bytes + particle_bytes + program_bytes + checkpoint_bytes;
  }
};

/// The peak memory of a VpmSolver with these options (see above); checkpoints: the run writes
/// checkpoints of its flow.
MemoryEstimate estimate_memory(const VpmOptions& o, bool checkpoints = false);

/// Memory available to this process [B]: MemAvailable of /proc/meminfo, or the cgroup's
/// limit minus its usage when that is smaller; nothing if neither can be read.
std::optional<double> available_memory_bytes();

/// Throws InputError(where, ...) when the estimate exceeds the available memory: the message
/// names the estimate, the grid, what is available and `advice` (the keys to change).
void check_memory(const VpmOptions& o, const std::string& where, const std::string& advice,
                  bool checkpoints = false);

/// "1.23 GiB" (binary units, 3 significant digits).
std::string format_bytes(double bytes);

}  // namespace flapsim::vpm
