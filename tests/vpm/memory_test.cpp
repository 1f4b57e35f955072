// The memory pre-check (vpm/memory.hpp): the estimate follows its formula, and a grid that cannot
// fit is an InputError naming the estimate, the memory available and the advice, raised before
// anything is allocated.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "flapsim/core/error.hpp"
#include "flapsim/vpm/memory.hpp"
#include "flapsim/vpm/poisson.hpp"
#include "flapsim/vpm/solver.hpp"

using namespace flapsim;
using namespace flapsim::vpm;
using ::testing::HasSubstr;

TEST(VpmMemory, EstimateFollowsTheSolversBuffers) {
  VpmOptions o;
  o.grid.n = {98, 37, 31};
  o.grid.h = 0.05;
  const MemoryEstimate e = estimate_memory(o);
  EXPECT_EQ(e.nodes, 98.0 * 37 * 31);
  const double M0 = fft_length(98), M1 = fft_length(37), M2 = fft_length(31);
  EXPECT_EQ(e.poisson_bytes, 24 * M0 * M1 * 31 + 4 * M0 * M1 * M2);
  EXPECT_EQ(e.field_bytes, 31 * 8 * e.nodes);
  EXPECT_EQ(e.particle_bytes, 173 * e.nodes);
  // A periodic axis is not doubled: less Poisson memory for the same nodes.
  VpmOptions q = o;
  q.bc[2] = Boundary::Periodic;
  EXPECT_LT(estimate_memory(q).poisson_bytes, e.poisson_bytes);
  // Checkpoints: two copies of the flow state, 14 values per node each.
  EXPECT_EQ(e.checkpoint_bytes, 0.0);
  const MemoryEstimate c = estimate_memory(o, true);
  EXPECT_EQ(c.checkpoint_bytes, 2 * 14 * 8 * e.nodes);
  EXPECT_EQ(c.total(), e.total() + c.checkpoint_bytes);
}

TEST(VpmMemory, AGridThatCannotFitIsRefusedBeforeAllocating) {
  VpmOptions o;
  o.grid.n = {20000, 20000, 20000};  // 8e12 nodes: petabytes
  o.grid.h = 1e-3;
  try {
    check_memory(o, "resolution.h", "raise resolution.h");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "resolution.h");
    EXPECT_THAT(e.what(), HasSubstr("20000 x 20000 x 20000"));
    EXPECT_THAT(e.what(), HasSubstr("PiB"));
    EXPECT_THAT(e.what(), HasSubstr("raise resolution.h"));
  }
  EXPECT_THROW(VpmSolver{o}, InputError);  // the solver checks too, before its buffers
}

TEST(VpmMemory, FormatsBinaryUnits) {
  EXPECT_EQ(format_bytes(512), "512 B");
  EXPECT_EQ(format_bytes(1.5 * 1024 * 1024 * 1024), "1.5 GiB");
}
