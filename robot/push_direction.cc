#include "robot/push_direction.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace supportbench {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kStep_deg = 360.0 / kPushDirectionCount;

// The axes in the task list's order, with their azimuths.
struct Axis {
  const char* name;
  double azimuth_deg;
  Eigen::Vector3d d_W;
};
const std::array<Axis, 4>& Axes() {
  static const std::array<Axis, 4> kAxes = {{{"+x", 0.0, Eigen::Vector3d::UnitX()},
                                             {"-x", 180.0, -Eigen::Vector3d::UnitX()},
                                             {"+y", 90.0, Eigen::Vector3d::UnitY()},
                                             {"-y", 270.0, -Eigen::Vector3d::UnitY()}}};
  return kAxes;
}

// An angle in [0, 360).
double Wrap360(double deg) {
  double a = std::fmod(deg, 360.0);
  if (a < 0) a += 360.0;
  return a >= 360.0 ? 0.0 : a;
}

// The horizontal unit vector of an azimuth (exact on the axes).
Eigen::Vector3d FromAzimuth(double azimuth_deg) {
  for (const Axis& axis : Axes()) {
    if (std::abs(axis.azimuth_deg - azimuth_deg) < 1e-9) return axis.d_W;
  }
  const double a = azimuth_deg * kPi / 180.0;
  return Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
}

}  // namespace

std::vector<PushDirection> PushDirectionsFrom(int first_axis) {
  if (first_axis < 0 || first_axis > 3) {
    throw std::invalid_argument("PushDirectionsFrom: first_axis must be in 0..3, got " +
                                std::to_string(first_axis));
  }
  std::vector<PushDirection> out;
  for (int k = 0; k < 4; ++k) {
    const Axis& axis = Axes()[(first_axis + k) % 4];
    out.push_back({axis.name, axis.d_W});
  }
  // The non-axis directions by signed angle from the first axis: |angle| first, then
  // counter-clockwise (positive) before clockwise.
  const double a0 = Axes()[first_axis].azimuth_deg;
  std::vector<int> steps;  // signed multiples of kStep_deg from a0, axes left out
  for (int s = -(kPushDirectionCount / 2) + 1; s <= kPushDirectionCount / 2; ++s) {
    if (s % (kPushDirectionCount / 4) != 0) steps.push_back(s);
  }
  std::stable_sort(steps.begin(), steps.end(), [](int a, int b) {
    return std::abs(a) != std::abs(b) ? std::abs(a) < std::abs(b) : a > b;
  });
  for (int s : steps) {
    const double azimuth = Wrap360(a0 + s * kStep_deg);
    out.push_back({PushDirectionName(azimuth), FromAzimuth(azimuth)});
  }
  return out;
}

std::string PushDirectionName(double azimuth_deg) {
  if (!std::isfinite(azimuth_deg)) {
    throw std::invalid_argument("PushDirectionName: the azimuth must be finite");
  }
  const double a = Wrap360(azimuth_deg);
  for (const Axis& axis : Axes()) {
    if (std::abs(axis.azimuth_deg - a) < 1e-9 || (axis.azimuth_deg == 0.0 && 360.0 - a < 1e-9)) {
      return axis.name;
    }
  }
  char text[40];
  std::snprintf(text, sizeof(text), "az%.10g", a);
  return text;
}

Eigen::Vector3d ParsePushDirection(const std::string& name) {
  for (const Axis& axis : Axes()) {
    if (name == axis.name) return axis.d_W;
  }
  const auto fail = [&]() -> Eigen::Vector3d {
    throw std::invalid_argument("push direction \"" + name.substr(0, 80) +
                                "\": expected +x, -x, +y, -y or az<degrees> with the azimuth "
                                "in [0, 360), counter-clockwise from +x (e.g. az22.5)");
  };
  if (name.size() < 3 || name.compare(0, 2, "az") != 0) return fail();
  const std::string number = name.substr(2);
  // Digits and one point only: no signs, exponents, spaces, hex or "inf".
  if (number.find_first_not_of("0123456789.") != std::string::npos ||
      std::count(number.begin(), number.end(), '.') > 1 || number == ".") {
    return fail();
  }
  errno = 0;
  char* end = nullptr;
  const double a = std::strtod(number.c_str(), &end);
  if (errno != 0 || end != number.c_str() + number.size() || !(a >= 0.0 && a < 360.0)) {
    return fail();
  }
  return FromAzimuth(a);
}

}  // namespace supportbench
