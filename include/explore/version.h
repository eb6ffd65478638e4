#pragma once
// The library's version, the one place it is written (CMakeLists.txt reads it for the project, the
// package version file and the SOVERSION). Compare the header's macros with explore::library_version()
// to catch an application built against one version and run against another. The stability rule of
// each number is in docs/API.md, "Versions and stability".
#define EXPLORE_VERSION_MAJOR 0
#define EXPLORE_VERSION_MINOR 4
#define EXPLORE_VERSION_PATCH 0
#define EXPLORE_VERSION_STRING "0.4.0"

namespace explore {

/// The version of the library the program runs against ("MAJOR.MINOR.PATCH"), which a shared
/// library may have changed since the program was built.
const char* library_version();

}  // namespace explore
