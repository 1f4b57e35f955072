#include "flapsim/polar/xfoil_file.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "flapsim/core/error.hpp"
#include "flapsim/core/types.hpp"

namespace flapsim::polar {
namespace {

std::vector<std::string> split(const std::string& s) {
  std::istringstream is(s);
  std::vector<std::string> out;
  std::string t;
  while (is >> t) out.push_back(t);
  return out;
}

bool parse_number(const std::string& tok, double& v) {
  const char* b = tok.data();
  const char* e = b + tok.size();
  if (b != e && *b == '+') ++b;
  auto [p, ec] = std::from_chars(b, e, v);
  return ec == std::errc() && p == e && std::isfinite(v);
}

/// Index of token `key` followed by "=", or -1.
int key_index(const std::vector<std::string>& t, const std::string& key) {
  for (std::size_t i = 0; i + 1 < t.size(); ++i)
    if (t[i] == key && t[i + 1] == "=") return static_cast<int>(i);
  return -1;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

}  // namespace

XfoilPolar parse_xfoil_polar(const std::string& text, const std::string& name) {
  XfoilPolar p;
  p.file = name;
  auto where = [&](int line) { return name + ":" + std::to_string(line); };

  std::istringstream in(text);
  std::string ln;
  int n = 0;
  enum class Stage { Header, Columns, Dashes, Rows } stage = Stage::Header;
  bool have_re = false, have_type = false;
  int re_line = 0;
  std::vector<std::string> cols;
  int ia = -1, icl = -1, icd = -1, icm = -1;
  std::vector<double> a_deg;

  while (std::getline(in, ln)) {
    ++n;
    if (!ln.empty() && ln.back() == '\r') ln.pop_back();
    const auto toks = split(ln);
    if (toks.empty()) continue;
    const std::string low = lower(ln);
    if (stage == Stage::Rows || stage == Stage::Dashes) {
      // A second header inside the file: two polars (two Re values) mixed in one file.
      if (low.find("xfoil") != std::string::npos || low.find("re =") != std::string::npos ||
          low.find("calculated polar") != std::string::npos)
        throw InputError(where(n),
                         "a second polar header in the same file (mixed polars or Re "
                         "values); one file must hold one polar");
    }
    switch (stage) {
      case Stage::Header: {
        if (low.find("calculated polar for:") != std::string::npos) {
          const auto k = ln.find(':');
          std::string s = ln.substr(k + 1);
          s.erase(0, s.find_first_not_of(' '));
          s.erase(s.find_last_not_of(' ') + 1);
          p.airfoil = s;
        } else if (low.find("reynolds number") != std::string::npos) {
          have_type = true;
          if (low.find("reynolds number fixed") == std::string::npos)
            throw InputError(where(n),
                             "only fixed-Reynolds-number polars (XFOIL polar type 1) "
                             "are supported, got: '" +
                                 ln + "'");
        } else if (key_index(toks, "Re") >= 0) {
          // " Mach =   0.000     Re =     0.100 e 6     Ncrit =   9.000  9.000"
          const int i = key_index(toks, "Re");
          double mant = 0, ex = 0;
          if (i + 4 >= static_cast<int>(toks.size()) || toks[i + 3] != "e" ||
              !parse_number(toks[i + 2], mant) || !parse_number(toks[i + 4], ex))
            throw InputError(where(n),
                             "cannot read the Reynolds number (expected 'Re = 0.100 e 6')");
          p.re = mant * std::pow(10.0, ex);
          if (!(p.re > 0)) throw InputError(where(n), "Reynolds number must be > 0");
          const int im = key_index(toks, "Mach"), in = key_index(toks, "Ncrit");
          if (im >= 0 &&
              (im + 2 >= static_cast<int>(toks.size()) || !parse_number(toks[im + 2], p.mach)))
            throw InputError(where(n), "bad Mach number");
          if (in >= 0 &&
              (in + 2 >= static_cast<int>(toks.size()) || !parse_number(toks[in + 2], p.ncrit)))
            throw InputError(where(n), "bad Ncrit");
          have_re = true;
          re_line = n;
        } else if (lower(toks[0]) == "alpha") {
          if (!have_re)
            throw InputError(where(n),
                             "column header before the 'Mach = ... Re = ...' line: "
                             "not an XFOIL polar header");
          cols = toks;
          for (int i = 0; i < static_cast<int>(cols.size()); ++i) {
            const std::string c = lower(cols[i]);
            if (c == "alpha") ia = i;
            if (c == "cl") icl = i;
            if (c == "cd") icd = i;
            if (c == "cm") icm = i;
          }
          if (icl < 0 || icd < 0 || icm < 0)
            throw InputError(where(n),
                             "column header must name alpha, CL, CD and CM, got '" + ln + "'");
          stage = Stage::Dashes;
        } else {
          double v;
          if (parse_number(toks[0], v))
            throw InputError(where(n),
                             "numbers before the polar header (no 'Re =' line and "
                             "column names): not an XFOIL polar file");
        }
        break;
      }
      case Stage::Dashes:
      case Stage::Columns:
        if (toks[0].find_first_not_of('-') == std::string::npos) {
          stage = Stage::Rows;
          break;
        }
        [[fallthrough]];
      case Stage::Rows: {
        stage = Stage::Rows;
        if (toks.size() != cols.size())
          throw InputError(where(n), "row has " + std::to_string(toks.size()) +
                                         " columns, the header names " +
                                         std::to_string(cols.size()));
        std::vector<double> v(toks.size());
        for (std::size_t i = 0; i < toks.size(); ++i)
          if (!parse_number(toks[i], v[i]))
            throw InputError(where(n), "bad number '" + toks[i] + "' in column " + cols[i]);
        if (!(v[icd] > 0)) throw InputError(where(n), "CD must be positive, got " + toks[icd]);
        if (!a_deg.empty()) {
          const double d = v[ia] - a_deg.back();
          const double d0 = a_deg.size() >= 2 ? a_deg[1] - a_deg[0] : d;
          if (d == 0) throw InputError(where(n), "alpha " + toks[ia] + " repeats the previous row");
          if ((d > 0) != (d0 > 0))
            throw InputError(where(n), "alpha is not monotonic: " + toks[ia] + " after " +
                                           std::to_string(a_deg.back()));
        }
        a_deg.push_back(v[ia]);
        p.cl.push_back(v[icl]);
        p.cd.push_back(v[icd]);
        p.cm.push_back(v[icm]);
        p.line.push_back(n);
        break;
      }
    }
  }
  (void)re_line;
  if (!have_re)
    throw InputError(
        where(std::max(n, 1)),
        "no polar header: missing the 'Mach = ... Re = ...' line (not an XFOIL polar)");
  if (!have_type)
    throw InputError(where(std::max(n, 1)),
                     "no polar header: missing the 'Reynolds number fixed' line");
  if (cols.empty())
    throw InputError(where(std::max(n, 1)), "no column header line ('alpha CL CD ...')");
  if (a_deg.empty()) throw InputError(where(std::max(n, 1)), "empty table: no data rows");
  if (a_deg.size() < 2)
    throw InputError(where(p.line.back()), "table has a single row; at least 2 are needed");
  if (a_deg.back() < a_deg.front()) {
    std::reverse(a_deg.begin(), a_deg.end());
    std::reverse(p.cl.begin(), p.cl.end());
    std::reverse(p.cd.begin(), p.cd.end());
    std::reverse(p.cm.begin(), p.cm.end());
    std::reverse(p.line.begin(), p.line.end());
  }
  if (a_deg.front() < -180 || a_deg.back() > 180)
    throw InputError(where(p.line.front()), "alpha outside [-180, 180] deg");
  p.alpha.resize(a_deg.size());
  for (std::size_t i = 0; i < a_deg.size(); ++i) p.alpha[i] = a_deg[i] * kDegToRad;
  return p;
}

XfoilPolar read_xfoil_polar(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw InputError(path, "cannot open polar file");
  std::stringstream ss;
  ss << f.rdbuf();
  return parse_xfoil_polar(ss.str(), path);
}

}  // namespace flapsim::polar
