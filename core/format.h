// Numbers in messages that name a bad value: quoted so that they read back exactly.
#pragma once

#include <cstdio>
#include <string>

namespace supportbench {

// `v` with 17 significant digits (%.17g), which parses back to the same double.
inline std::string ExactNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

}  // namespace supportbench
