#include "flapsim/core/fault.hpp"

#include <cstdlib>
#include <map>
#include <string>

namespace flapsim::fault {

namespace {

struct Request {
  std::string site;
  long call = 0;  // 0: no fault requested
};

Request parse_request() {
  Request r;
  const char* v = std::getenv("FLAPSIM_FAULT");
  if (!v) return r;
  const std::string s(v);
  const auto at = s.find('@');
  if (at == std::string::npos || at == 0) return r;
  char* end = nullptr;
  const long n = std::strtol(s.c_str() + at + 1, &end, 10);
  if (*end != '\0' || n < 1) return r;
  r.site = s.substr(0, at);
  r.call = n;
  return r;
}

}  // namespace

bool inject(const char* site) {
  static const Request request = parse_request();
  if (request.call == 0 || request.site != site) return false;
  static long calls = 0;
  return ++calls == request.call;
}

}  // namespace flapsim::fault
