// flapsim's entry point. OpenMP threads wait passively (sleep between parallel regions) unless
// OMP_WAIT_POLICY says otherwise: a VPM step runs hundreds of short parallel regions, and
// threads that spin between them lose badly as soon as anything else wants a core (the default
// coupled run took 2.6 x longer with spinning threads beside one other busy process on 2
// cores; docs/PERFORMANCE.md). The OpenMP runtime reads its environment when it is loaded,
// before main, so the policy is set by running the program again with it.
#include <unistd.h>

#include <cstdlib>

#include "flapsim/app/cli.hpp"

int main(int argc, char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") == nullptr) {
    setenv("OMP_WAIT_POLICY", "passive", 1);
    execv("/proc/self/exe", argv);  // returns only if it failed: then go on as we are
  }
  return flapsim::app::main(argc, argv);
}
