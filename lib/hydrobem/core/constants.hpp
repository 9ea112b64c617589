#pragma once
#include <numbers>

namespace hydrobem {

inline constexpr double pi = std::numbers::pi;
inline constexpr double deg = pi / 180.0;  // multiply degrees by this to get radians (io layer only)

}  // namespace hydrobem
