// threepoint: the single source of the version. CMake and the Python package read it from here.
#pragma once

#define THREEPOINT_VERSION_MAJOR 0
#define THREEPOINT_VERSION_MINOR 1
#define THREEPOINT_VERSION_PATCH 0
#define THREEPOINT_VERSION_STRING "0.1.0"

namespace threepoint {
inline constexpr int version_major = THREEPOINT_VERSION_MAJOR;
inline constexpr int version_minor = THREEPOINT_VERSION_MINOR;
inline constexpr int version_patch = THREEPOINT_VERSION_PATCH;
inline constexpr const char* version_string = THREEPOINT_VERSION_STRING;
}  // namespace threepoint
