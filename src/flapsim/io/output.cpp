#include "flapsim/io/output.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "flapsim/core/error.hpp"
#include "flapsim/io/checkpoint.hpp"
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
  const auto c = continue_csv_.find(name);
  if (c != continue_csv_.end()) {
    slot = std::make_unique<CsvWriter>(path(name + ".csv"), std::move(columns), c->second.first,
                                       c->second.second);
    continue_csv_.erase(c);
  } else {
    slot = std::make_unique<CsvWriter>(path(name + ".csv"), std::move(columns));
  }
  return *slot;
}

namespace {
std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += x + "\n";
  return s;
}
std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> v;
  std::size_t a = 0;
  for (std::size_t b; (b = s.find('\n', a)) != std::string::npos; a = b + 1)
    v.push_back(s.substr(a, b - a));
  return v;
}
}  // namespace

void Output::save(CheckpointWriter& w) const {
  std::vector<std::string> names;
  for (const auto& [name, csv] : csv_) {
    names.push_back(name);
    w.i64("output/csv/" + name, {std::int64_t(csv->rows()), std::int64_t(csv->bytes())});
  }
  w.str("output/csv", joined(names));
  names.clear();
  for (const auto& [name, c] : pvd_) {
    names.push_back(name);
    std::vector<double> t;
    std::vector<std::int64_t> part;
    std::vector<std::string> files;
    for (const auto& e : c->entries())
      t.push_back(e.time), part.push_back(e.part), files.push_back(e.file);
    w.f64("output/pvd/" + name + "/t", t);
    w.i64("output/pvd/" + name + "/part", part);
    w.str("output/pvd/" + name + "/files", joined(files));
  }
  w.str("output/pvd", joined(names));
}

void Output::restore(const CheckpointReader& r) {
  for (const std::string& name : lines_of(r.str("output/csv"))) {
    const std::vector<std::int64_t> v = r.i64("output/csv/" + name);
    if (v.size() != 2 || v[0] < 0 || v[1] < 0)
      throw InputError(r.where(), "checkpoint: bad time-series record '" + name + "'");
    continue_csv_[name] = {std::size_t(v[0]), std::size_t(v[1])};
  }
  for (const std::string& name : lines_of(r.str("output/pvd"))) {
    const std::vector<double> t = r.f64("output/pvd/" + name + "/t");
    const std::vector<std::int64_t> part = r.i64("output/pvd/" + name + "/part");
    const std::vector<std::string> files = lines_of(r.str("output/pvd/" + name + "/files"));
    const bool plain_name =
        !name.empty() && name.find_first_not_of(
                             "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                             "0123456789_-") == std::string::npos;
    if (part.size() != t.size() || files.size() != t.size() || !plain_name)
      throw InputError(r.where(), "checkpoint: bad collection record '" + name + "'");
    std::vector<Collection::Entry> e;
    for (std::size_t k = 0; k < t.size(); ++k) e.push_back({t[k], int(part[k]), files[k]});
    pvd_[name] = std::make_unique<Collection>(path("fields/" + name + ".pvd"), std::move(e));
  }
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
