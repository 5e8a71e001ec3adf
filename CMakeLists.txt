cmake_minimum_required(VERSION 3.20)
project(meshpro VERSION 0.1 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "Release flags" FORCE)
# GCC 12's SLP vectorizer (on at -O2) folds double -> float -> double into a plain copy, so
# Vec3{float(x), float(y), float(z)} keeps x and y unrounded (caught by the STL round-trip test).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-fno-tree-slp-vectorize)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(MESHPRO_BUILD_TESTS "Build the tests" ON)
option(MESHPRO_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(MESHPRO_BUILD_VIEWER "Build meshview (GLFW, OpenGL, ImGui)" ON)
option(MESHPRO_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

set(MESHPRO_WARNINGS -Wall -Wextra -Wpedantic -Wshadow=local -Wno-sign-compare)
option(MESHPRO_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
if(MESHPRO_FUZZ)
  # Coverage instrumentation for everything the targets reach, not only the targets themselves.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(MESHPRO_SANITIZE)
  # UBSan without the checks AddressSanitizer already makes (null, object-size, pointer-overflow)
  # or that x86 and this code do not need (alignment, vptr: no polymorphic downcasts of ours):
  # with them, GCC took more than twice as long on the exact-kernel files, and CI went past its time.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr,alignment,null,object-size,pointer-overflow
                      -fno-omit-frame-pointer)
  add_compile_definitions(MESHPRO_SANITIZED=1)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(CGAL REQUIRED)
# Debian ships OpenVDB's find module, not a config package.
list(APPEND CMAKE_MODULE_PATH "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/OpenVDB")
find_package(OpenVDB REQUIRED)
find_package(TBB REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)  # CGAL's hole fairing and Garland-Heckbert policies solve with Eigen
include(CGAL_Eigen3_support)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

include(GNUInstallDirs)
add_subdirectory(approx)
add_subdirectory(exact)
add_subdirectory(voxel)
add_subdirectory(cli)
if(MESHPRO_BUILD_VIEWER)
  add_subdirectory(viewer)
endif()

if(MESHPRO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MESHPRO_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

# The documentation beside the programs: README, licence and the pages it links to.
install(FILES README.md LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs)

if(MESHPRO_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
