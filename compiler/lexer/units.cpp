#include "lexer/units.h"

#include <cctype>

namespace rcl {

namespace {

constexpr double kDegreesPerRadian = 57.29577951308232;
constexpr std::string_view kDistance = "distances are plain numbers in metres";
constexpr std::string_view kAngle = "angles are plain numbers in degrees";
constexpr std::string_view kTime = "times are plain numbers in seconds";

constexpr NumberUnit kUnits[] = {
    {"m", 1.0, kDistance, false},
    {"meter", 1.0, kDistance, false},
    {"meters", 1.0, kDistance, false},
    {"metre", 1.0, kDistance, false},
    {"metres", 1.0, kDistance, false},
    {"cm", 0.01, kDistance, false},
    {"centimeter", 0.01, kDistance, false},
    {"centimeters", 0.01, kDistance, false},
    {"centimetre", 0.01, kDistance, false},
    {"centimetres", 0.01, kDistance, false},
    {"mm", 0.001, kDistance, false},
    {"millimeters", 0.001, kDistance, false},
    {"millimetres", 0.001, kDistance, false},
    {"deg", 1.0, kAngle, false},
    {"degree", 1.0, kAngle, false},
    {"degrees", 1.0, kAngle, false},
    {"rad", kDegreesPerRadian, kAngle, true},
    {"radian", kDegreesPerRadian, kAngle, true},
    {"radians", kDegreesPerRadian, kAngle, true},
    {"s", 1.0, kTime, false},
    {"sec", 1.0, kTime, false},
    {"secs", 1.0, kTime, false},
    {"second", 1.0, kTime, false},
    {"seconds", 1.0, kTime, false},
    {"ms", 0.001, kTime, false},
    {"milliseconds", 0.001, kTime, false},
};

bool sameIgnoringCase(std::string_view a, std::string_view lower) {
  if (a.size() != lower.size()) {
    return false;
  }
  for (size_t i = 0; i < a.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(a[i])) != lower[i]) {
      return false;
    }
  }
  return true;
}

} // namespace

const NumberUnit* numberUnit(std::string_view word) {
  for (const NumberUnit& unit : kUnits) {
    // "1M" may mean a million and "2S" nothing: the short units only in lower case.
    if (unit.name.size() <= 2 ? word == unit.name : sameIgnoringCase(word, unit.name)) {
      return &unit;
    }
  }
  return nullptr;
}

std::string unitWord(std::string_view unit) {
  if (unit == "m") {
    return "metres";
  }
  if (unit == "deg") {
    return "degrees";
  }
  if (unit == "s") {
    return "seconds";
  }
  return std::string(unit);
}

} // namespace rcl
