#include <fftw3.h>
#include <omp.h>

#include <cstdlib>

#include <Eigen/Core>
#include <sstream>
#include <thread>

#include <toml++/toml.h>
#include <CLI/Version.hpp>
#include <nlohmann/json.hpp>
#ifdef FLAPSIM_HAVE_MPI
#include <mpi.h>
#endif

#include "flapsim/app/cli.hpp"

namespace flapsim::app {

int resolve_threads(int n) {
  if (n > 0) return n;
  const int procs = omp_get_num_procs();
  return procs > 0 ? procs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

std::string home_dir() {
  if (const char* h = std::getenv("FLAPSIM_HOME")) return h;
  return FLAPSIM_SOURCE_DIR;
}

std::string info_text(int threads) {
  std::ostringstream os;
  os << "flapsim " << FLAPSIM_VERSION << " (" << FLAPSIM_BUILD_TYPE << " build, " << __VERSION__
     << ", C++" << __cplusplus / 100 % 100 << ")\n";
  os << "  Eigen        " << EIGEN_WORLD_VERSION << "." << EIGEN_MAJOR_VERSION << "."
     << EIGEN_MINOR_VERSION << "\n";
  os << "  FFTW         " << fftw_version << "\n";
#ifdef FLAPSIM_HAVE_MPI
#ifdef OMPI_MAJOR_VERSION
  os << "  MPI          Open MPI " << OMPI_MAJOR_VERSION << "." << OMPI_MINOR_VERSION << "."
     << OMPI_RELEASE_VERSION << " (MPI " << MPI_VERSION << "." << MPI_SUBVERSION << ")\n";
#else
  os << "  MPI          MPI " << MPI_VERSION << "." << MPI_SUBVERSION << "\n";
#endif
#else
  os << "  MPI          not found at build time\n";
#endif
  os << "  OpenMP       " << _OPENMP << ", " << omp_get_num_procs() << " processors, running with "
     << threads << " threads, OMP_WAIT_POLICY="
     << (std::getenv("OMP_WAIT_POLICY") ? std::getenv("OMP_WAIT_POLICY") : "(unset)") << "\n";
  os << "  toml++       " << TOML_LIB_MAJOR << "." << TOML_LIB_MINOR << "." << TOML_LIB_PATCH
     << "\n";
  os << "  CLI11        " << CLI11_VERSION << "\n";
  os << "  nlohmann     " << NLOHMANN_JSON_VERSION_MAJOR << "." << NLOHMANN_JSON_VERSION_MINOR
     << "." << NLOHMANN_JSON_VERSION_PATCH << "\n";
  os << "  home         " << home_dir() << " (tools/, scenarios/, data/)\n";
  return os.str();
}

}  // namespace flapsim::app
