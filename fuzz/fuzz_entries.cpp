#include "fuzz_entries.hpp"

#include <zlib.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "flapsim/core/error.hpp"
#include "flapsim/coupling/checkpoint.hpp"
#include "flapsim/coupling/step.hpp"
#include "flapsim/io/checkpoint.hpp"
#include "flapsim/io/output.hpp"
#include "flapsim/polar/tabulated.hpp"
#include "flapsim/polar/xfoil_file.hpp"
#include "flapsim/scenario/parse.hpp"

namespace flapsim::fuzz {

void bug(const char* what) {
  std::fprintf(stderr, "fuzz property failed: %s\n", what);
  std::abort();
}

void scenario_input(const std::uint8_t* data, std::size_t size) {
  const std::string all(reinterpret_cast<const char*>(data), size);
  std::string text = all;
  std::vector<std::string> overrides;
  const std::size_t sep = all.find("\n%%\n");
  if (sep != std::string::npos) {
    text = all.substr(0, sep + 1);
    std::size_t b = sep + 4;
    while (b <= all.size()) {
      std::size_t e = all.find('\n', b);
      if (e == std::string::npos) e = all.size();
      if (e > b) overrides.push_back(all.substr(b, e - b));
      b = e + 1;
    }
  }
  scenario::Scenario sc;
  try {
    sc = scenario::parse_scenario(text, "fuzz.toml", overrides);
  } catch (const InputError&) {
    return;  // refused with a message: the intended path
  }
  if (sc.kind == nullptr) bug("accepted scenario without a kind");
  const std::string resolved = scenario::resolved_toml(*sc.kind, sc.params);
  scenario::Scenario back;
  try {
    back = scenario::parse_scenario(resolved, "fuzz.toml");  // (the name is in its header)
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n--- resolved text:\n%s\n", e.what(), resolved.c_str());
    bug("the resolved TOML of an accepted scenario is refused");
  }
  if (back.kind != sc.kind) bug("the resolved TOML names another kind");
  const std::string again = scenario::resolved_toml(*back.kind, back.params);
  if (again != resolved) {
    std::size_t i = 0;
    while (i < again.size() && i < resolved.size() && again[i] == resolved[i]) ++i;
    const std::size_t b =
        resolved.rfind('\n', i) == std::string::npos ? 0 : resolved.rfind('\n', i) + 1;
    std::fprintf(stderr, "first difference in line:\n  %s\nparsed back:\n  %s\n",
                 resolved.substr(b, resolved.find('\n', i) - b).c_str(),
                 again.substr(b, again.find('\n', i) - b).c_str());
    bug("the resolved TOML does not parse back to the same scenario");
  }
}

void polar_input(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  polar::XfoilPolar p;
  try {
    p = polar::parse_xfoil_polar(text, "fuzz.pol");
  } catch (const InputError&) {
    return;
  }
  if (!(p.alpha.size() == p.cl.size() && p.cl.size() == p.cd.size() && p.cd.size() == p.cm.size()))
    bug("columns of different lengths");
  for (std::size_t i = 0; i < p.alpha.size(); ++i) {
    if (!std::isfinite(p.alpha[i]) || !std::isfinite(p.cl[i]) || !std::isfinite(p.cd[i]) ||
        !std::isfinite(p.cm[i]))
      bug("non-finite value in an accepted polar");
    if (i > 0 && !(p.alpha[i] > p.alpha[i - 1])) bug("alpha not strictly increasing");
  }
  if (!(std::isfinite(p.re) && p.re > 0)) bug("accepted polar without a positive finite Re");
  std::unique_ptr<polar::TabulatedPolar> tab;
  try {
    tab = std::make_unique<polar::TabulatedPolar>(std::vector<polar::XfoilPolar>{p});
  } catch (const InputError&) {
    return;
  }
  for (double a_deg = -180.0; a_deg <= 180.0; a_deg += 7.5)
    for (double re : {1e3, p.re, 1e7}) {
      const polar::Coefficients c = tab->at(a_deg * 3.14159265358979323846 / 180.0, re);
      if (!std::isfinite(c.cl) || !std::isfinite(c.cd) || !std::isfinite(c.cm))
        bug("non-finite coefficient from a tabulated polar");
    }
}

namespace {

/// Each value list of r read as each of the coupled run's small objects (Archive visits).
void read_value_lists(const io::CheckpointReader& r) {
  using coupling::Archive;
  for (const std::string& name : r.names()) {
    if (r.type(name) != 'f') continue;
    auto each = [&](auto&& read) {
      try {
        Archive a(r, name);
        read(a);
        a.done();
      } catch (const InputError&) {
      }
    };
    each([](Archive& a) {
      std::vector<liftingline::Line> lines;
      a.list(lines);
    });
    each([](Archive& a) {
      bird::Gait::State g;
      coupling::visit(a, g);
      multibody::Loads l;
      coupling::visit(a, l);
    });
    each([](Archive& a) {
      control::PeriodAverage p(0.25);
      coupling::visit(a, p);
      coupling::StepReport sr;
      coupling::visit(a, sr);
    });
    each([](Archive& a) {  // the free flight's loops (cases/flight.cpp)
      control::Pid::State pid;
      coupling::visit(a, pid);
      control::LongitudinalController::State lc;
      coupling::visit(a, lc);
      control::TrimController::State tc;
      coupling::visit(a, tc);
    });
    each([](Archive& a) {
      control::PidGains g;
      coupling::visit(a, g);
      control::LongitudinalModel m;
      coupling::visit(a, m);
      control::LongitudinalState st;
      coupling::visit(a, st);
    });
    each([](Archive& a) {
      std::vector<geometry::LiftingLine> l;
      a.list(l);
      geometry::WingContour c;
      coupling::visit(a, c);
      MatX m;
      a(m);
    });
  }
}

}  // namespace

void checkpoint_input(const std::uint8_t* data, std::size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    io::CheckpointReader::parse(bytes, "fuzz.bin");  // almost always refused: the checksum
  } catch (const InputError&) {
  }
  // The same bytes with a right size field (offset 12) and checksum (the last 4 bytes).
  if (bytes.size() < 24) return;
  const std::uint64_t n = bytes.size();
  std::memcpy(&bytes[12], &n, 8);
  const std::uint32_t c = static_cast<std::uint32_t>(
      crc32(0, reinterpret_cast<const Bytef*>(bytes.data()), uInt(bytes.size() - 4)));
  std::memcpy(&bytes[bytes.size() - 4], &c, 4);
  std::unique_ptr<io::CheckpointReader> r;
  try {
    r = std::make_unique<io::CheckpointReader>(io::CheckpointReader::parse(bytes, "fuzz.bin"));
  } catch (const InputError&) {
    return;
  }
  for (const std::string& name : r->names()) {
    const std::size_t k = r->count(name);
    const char t = r->type(name);
    const std::size_t got = t == 'f'   ? r->f64(name).size()
                            : t == 'i' ? r->i64(name).size()
                                       : r->str(name).size();
    if (got != k) bug("a block reads back with another count");
  }
  read_value_lists(*r);
  try {
    coupling::load_vpm(*r, "run/flow/");
  } catch (const InputError&) {
  }
  try {  // the frozen wake of a small grid
    vpm::Grid g;
    g.h = 0.1, g.n = {8, 4, 4};
    wake::FrozenWake f(g, 0.25, 0.1, 15.0);
    coupling::load(*r, "run/frozen/", f);
  } catch (const InputError&) {
  }
  try {  // the output records, restored into a scratch folder
    static const std::string dir =
        (std::filesystem::temp_directory_path() / "flapsim_fuzz_checkpoint").string();
    io::Output out(dir);
    out.restore(*r);
  } catch (const InputError&) {
  }
}

}  // namespace flapsim::fuzz
