// Clean interruption of a run (SIGINT: Ctrl-C; SIGTERM: kill, a batch system's time limit).
//
// The first signal only raises a flag; the run stops at the end of the step it is computing:
// every loop of a scenario kind reports its steps through Progress::update (output.hpp), which
// throws Interrupted there. The app then records "status": "interrupted" with the step and
// time reached in summary.json and exits with 128 + the signal's number (130, 143). The time
// series and VTK collections are complete up to that step (they are written row by row and
// file by file). A second signal ends the process at once (exit 128 + signal, nothing written).
#pragma once

#include <stdexcept>
#include <string>

namespace flapsim::io {

/// Installs the handlers of SIGINT and SIGTERM (idempotent).
void install_interrupt_handlers();
/// True once a signal has arrived.
bool interrupt_requested();
/// The signal that arrived (0: none).
int interrupt_signal();
/// Clears the flag (tests; a run that has handled its interruption).
void clear_interrupt();
/// For tests: behave as if signal sig had arrived.
void request_interrupt(int sig);

/// Thrown between steps after a signal: the completed step and its time (s).
class Interrupted : public std::runtime_error {
 public:
  Interrupted(int signal, long step, double t_s);
  int signal() const { return signal_; }
  long step() const { return step_; }
  double t() const { return t_; }

 private:
  int signal_;
  long step_;
  double t_;
};

/// Throws Interrupted(step, t_s) if a signal has arrived.
void check_interrupt(long step, double t_s);

}  // namespace flapsim::io
