#include "flapsim/io/output.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "flapsim/core/error.hpp"
#include "flapsim/io/interrupt.hpp"

namespace fs = std::filesystem;

namespace flapsim::io {

Output::Output(std::string dir) : dir_(std::move(dir)) {
  std::error_code ec;
  fs::create_directories(fs::path(dir_) / "fields", ec);
  if (ec) throw RunError(-1, "I/O", "cannot create output folder " + dir_ + ": " + ec.message());
}

std::string Output::path(const std::string& relative) const {
  return (fs::path(dir_) / relative).string();
}

void Output::write_summary() const {
  const std::string p = path("summary.json"), tmp = p + ".tmp";
  {
    std::ofstream f(tmp);
    if (!f) throw RunError(-1, "I/O", "cannot open " + tmp + " for writing");
    f << summary_.dump(2) << "\n";
    if (!f) throw RunError(-1, "I/O", "failed writing " + tmp);
  }
  fs::rename(tmp, p);
}

CsvWriter& Output::timeseries(std::vector<std::string> columns, const std::string& name) {
  auto& slot = csv_[name];
  FLAPSIM_CHECK(!slot, "time series '" + name + "' opened twice");
  slot = std::make_unique<CsvWriter>(path(name + ".csv"), std::move(columns));
  return *slot;
}

namespace {
std::string numbered(const std::string& name, long step, const char* ext) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "_%06ld", step);
  return name + buf + ext;
}
}  // namespace

void Output::field(const std::string& name, long step, double t, const ImageData& img,
                   Precision prec) {
  const std::string file = numbered(name, step, ".vti");
  write_vti(path("fields/" + file), img, prec);
  auto& c = pvd_[name];
  if (!c) c = std::make_unique<Collection>(path("fields/" + name + ".pvd"));
  c->add(t, file);
}

void Output::poly(const std::string& name, long step, double t, const PolyData& p) {
  const std::string file = numbered(name, step, ".vtp");
  write_vtp(path("fields/" + file), p);
  auto& c = pvd_[name];
  if (!c) c = std::make_unique<Collection>(path("fields/" + name + ".pvd"));
  c->add(t, file);
}

// ---------------------------------------------------------------------------------------------

namespace {
double now_s() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}
}  // namespace

Progress::Progress(bool enabled) : enabled_(enabled && isatty(STDERR_FILENO)) {}

void Progress::start(const std::string& label, long total_steps) {
  label_ = label;
  total_ = total_steps;
  t0_ = now_s();
  last_ = -1;
  last_step_ = -1;
  started_ = true;
}

void Progress::update(long step, double t_s) {
  last_step_ = step, last_t_ = t_s;
  check_interrupt(step, t_s);  // a run stops here, between steps, after SIGINT/SIGTERM
  if (!enabled_) return;
  const double now = now_s();
  if (last_ >= 0 && now - last_ < 0.25 && step != total_) return;
  last_ = now;
  const double elapsed = now - t0_;
  const double rate = elapsed > 0 ? step / elapsed : 0.0;
  char buf[200];
  if (total_ > 0) {
    const double eta = rate > 0 ? (total_ - step) / rate : 0.0;
    std::snprintf(buf, sizeof buf, "\r%s step %ld/%ld  t=%.4g s  %.3g steps/s  ETA %.0f s   ",
                  label_.c_str(), step, total_, t_s, rate, eta);
  } else {
    std::snprintf(buf, sizeof buf, "\r%s step %ld  t=%.4g s  %.3g steps/s   ", label_.c_str(), step,
                  t_s, rate);
  }
  std::fputs(buf, stderr);
  open_ = true;
}

void Progress::finish() {
  if (enabled_ && open_) std::fputs("\n", stderr);
  open_ = false;
}

}  // namespace flapsim::io
