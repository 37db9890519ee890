# SPDX-License-Identifier: MIT
# Copyright (c) 2026 the aeroframe authors
cmake_minimum_required(VERSION 3.25)
project(aeroframe VERSION 0.1.0 DESCRIPTION "Flight-mechanics reference frames" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(AEROFRAME_WERROR "Treat warnings as errors (CI)" OFF)
option(AEROFRAME_LIBRARY_ONLY "Build and install the library alone: no tool, no row engine, no CLI11, fmt or simdjson" OFF)
if(AEROFRAME_LIBRARY_ONLY)
  option(AEROFRAME_TESTS "Build the tests" OFF)
else()
  option(AEROFRAME_TESTS "Build the tests" ON)
endif()
option(AEROFRAME_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(AEROFRAME_TSAN "Build with -fsanitize=thread (the threaded tests)" OFF)

include(GNUInstallDirs)

# Dependencies: Debian packages, found through their CMake packages.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# MPFR (libmpfr-dev): the third tier of the correctly rounded evaluation
# (src/aeroframe/extended/multi.hpp), through its pkg-config file
find_package(PkgConfig REQUIRED)
pkg_check_modules(MPFR REQUIRED IMPORTED_TARGET mpfr)
if(NOT AEROFRAME_LIBRARY_ONLY)
  find_package(fmt 9 REQUIRED)
  find_package(CLI11 2 REQUIRED)
  find_package(simdjson REQUIRED)
endif()

# Warnings on every target of ours (a function, not an interface target, so
# that nothing of it reaches the exported package).
function(aeroframe_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
    # g++ 12 reports false -Wrestrict positives inside std::string (GCC bug 105329)
    -Wno-restrict
    # the extended evaluation's four-lane vectors (src/aeroframe/extended/
    # lanes.hpp) are always inlined, never passed between functions: the
    # note that AVX would pass them differently does not apply
    -Wno-psabi
    # the error-free transformations of the extended evaluation
    # (src/aeroframe/extended/) need each product rounded as written, also
    # where a -march with FMA lets the compiler fuse them
    -ffp-contract=off
    # nothing reads errno after a math function; without it sqrt is one
    # instruction instead of a call
    -fno-math-errno
    $<$<BOOL:${AEROFRAME_WERROR}>:-Werror>)
endfunction()
if(AEROFRAME_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(AEROFRAME_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

configure_file(cmake/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/aeroframe/version.hpp @ONLY)

# The library: the mathematics, no text, no streams.
add_library(aeroframe
  src/aeroframe/rotation.cpp
  src/aeroframe/representations.cpp
  src/aeroframe/given_rotation.cpp
  src/aeroframe/frames.cpp
  src/aeroframe/conversions.cpp
  src/aeroframe/rates.cpp
  src/aeroframe/quaternion_rates.cpp
  src/aeroframe/forces.cpp
  src/aeroframe/symbolic.cpp
  src/aeroframe/validate.cpp)
add_library(aeroframe::aeroframe ALIAS aeroframe)
target_include_directories(aeroframe PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(aeroframe PUBLIC Eigen3::Eigen PRIVATE PkgConfig::MPFR)
aeroframe_warnings(aeroframe)
target_compile_features(aeroframe PUBLIC cxx_std_20)
set_target_properties(aeroframe PROPERTIES POSITION_INDEPENDENT_CODE ON
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})

if(NOT AEROFRAME_LIBRARY_ONLY)
  # The row engine: parsing rows, formatting records (testable without the CLI).
  add_library(aeroframe_io STATIC
    src/aeroframe/io/number.cpp
    src/aeroframe/io/sweep.cpp
    src/aeroframe/io/spec.cpp
    src/aeroframe/io/format.cpp
    src/aeroframe/io/names.cpp
    src/aeroframe/io/map.cpp
    src/aeroframe/io/buffer.cpp
    src/aeroframe/io/delimited.cpp
    src/aeroframe/io/json_object.cpp
    src/aeroframe/io/json_array.cpp
    src/aeroframe/io/input.cpp
    src/aeroframe/io/compute.cpp
    src/aeroframe/io/sink.cpp
    src/aeroframe/io/worker.cpp
    src/aeroframe/io/pipeline.cpp
    src/aeroframe/io/plan.cpp
    src/aeroframe/io/engine.cpp
    src/aeroframe/io/drawing.cpp)
  find_package(Threads REQUIRED)
  # fmt from its headers (FMT_HEADER_ONLY): Dragonbox, a seventh of a row's
  # work, is then compiled into the formatting of numbers instead of called
  # through libfmt.so, and the tool loads one shared library fewer at start
  # (bench/README.md, issue 18).
  target_link_libraries(aeroframe_io PUBLIC aeroframe fmt::fmt-header-only simdjson::simdjson Threads::Threads)
  aeroframe_warnings(aeroframe_io)

  # The command-line tool: one file per command over the two libraries.
  add_executable(aeroframe_cli
    src/cli/main.cpp
    src/cli/app.cpp
    src/cli/number_option.cpp
    src/cli/representations.cpp
    src/cli/matrix.cpp
    src/cli/angles.cpp
    src/cli/rates.cpp
    src/cli/resolve.cpp
    src/cli/fin.cpp
    src/cli/draw.cpp
    src/cli/programs.cpp
    src/cli/plot.cpp
    src/cli/symbolic.cpp
    src/cli/completion.cpp)
  set_target_properties(aeroframe_cli PROPERTIES OUTPUT_NAME aeroframe)
  target_link_libraries(aeroframe_cli PRIVATE aeroframe_io CLI11::CLI11)
  aeroframe_warnings(aeroframe_cli)

  # Installation: the tool, its man page and completions, and the library as
  # a CMake package: find_package(aeroframe) + aeroframe::aeroframe.
  install(TARGETS aeroframe_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(FILES man/aeroframe.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
  install(FILES completions/aeroframe.bash DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
    RENAME aeroframe)
  # Column maps for --map-file NAME: installed under share/aeroframe/maps, and
  # copied into the build tree (build/share/aeroframe/maps) so that the
  # built binary finds them the same way, next to itself.
  file(GLOB aeroframe_maps CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/maps/*.map)
  file(COPY ${aeroframe_maps} DESTINATION ${CMAKE_CURRENT_BINARY_DIR}/share/aeroframe/maps)
  install(FILES ${aeroframe_maps} DESTINATION ${CMAKE_INSTALL_DATADIR}/aeroframe/maps)
  install(FILES completions/_aeroframe DESTINATION ${CMAKE_INSTALL_DATADIR}/zsh/vendor-completions)
  install(FILES completions/aeroframe.fish DESTINATION ${CMAKE_INSTALL_DATADIR}/fish/vendor_completions.d)
endif()

install(TARGETS aeroframe EXPORT aeroframeTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES
  src/aeroframe/aeroframe.hpp
  src/aeroframe/angles.hpp
  src/aeroframe/conversions.hpp
  src/aeroframe/degrees.hpp
  src/aeroframe/error.hpp
  src/aeroframe/forces.hpp
  src/aeroframe/frames.hpp
  src/aeroframe/rates.hpp
  src/aeroframe/quaternion_rates.hpp
  src/aeroframe/rotation.hpp
  src/aeroframe/representations.hpp
  src/aeroframe/given_rotation.hpp
  src/aeroframe/symbolic.hpp
  src/aeroframe/units.hpp
  ${CMAKE_CURRENT_BINARY_DIR}/include/aeroframe/version.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/aeroframe)
set(AEROFRAME_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/aeroframe)
install(EXPORT aeroframeTargets NAMESPACE aeroframe:: DESTINATION ${AEROFRAME_CMAKE_DIR})
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/aeroframeConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/aeroframeConfig.cmake
  INSTALL_DESTINATION ${AEROFRAME_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/aeroframeConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/aeroframeConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/aeroframeConfigVersion.cmake
  DESTINATION ${AEROFRAME_CMAKE_DIR})
# MIT: the licence goes with every install, the library alone included.
install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})

# A Debian package of all of it: cpack --config build/CPackConfig.cmake
# writes aeroframe_VERSION_ARCH.deb (its dependencies from dpkg-shlibdeps,
# Debian package dpkg-dev); then apt install ./aeroframe_*.deb.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME aeroframe)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "the aeroframe authors")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "flight-mechanics reference frames: transfer matrices, angle sets, rates")
set(CPACK_PACKAGE_DESCRIPTION "aeroframe converts between the reference frames of flight mechanics (earth, body,\n\
aerodynamic, stability): transfer matrices, attitude, path and incidence angles, rates, resolved\n\
vectors and fin loads, from the command line over CSV, TSV, NDJSON and JSON rows, or as a C++ library.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "the aeroframe authors <aeroframe@users.noreply.github.com>")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "gnuplot-nox")
include(CPack)

if(AEROFRAME_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
