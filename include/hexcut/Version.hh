#pragma once
/// \file Version.hh
/// The library's version. CMakeLists.txt checks that it equals project(... VERSION ...).
#define HEXCUT_VERSION_MAJOR 0
#define HEXCUT_VERSION_MINOR 1
#define HEXCUT_VERSION_PATCH 0
#define HEXCUT_VERSION_STRING "0.1.0"
