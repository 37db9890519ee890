cmake_minimum_required(VERSION 3.25)
project(aeroframe VERSION 0.1.0 DESCRIPTION "Flight-mechanics reference frames" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(AEROFRAME_WERROR "Treat warnings as errors (CI)" OFF)
option(AEROFRAME_TESTS "Build the tests" ON)
option(AEROFRAME_SANITIZE "Build with -fsanitize=address,undefined" OFF)

include(GNUInstallDirs)

# Dependencies: Debian packages, found through their CMake packages.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt 9 REQUIRED)
find_package(CLI11 2 REQUIRED)
find_package(simdjson REQUIRED)

add_library(aeroframe_warnings INTERFACE)
target_compile_options(aeroframe_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  # g++ 12 reports false -Wrestrict positives inside std::string (GCC bug 105329)
  -Wno-restrict
  $<$<BOOL:${AEROFRAME_WERROR}>:-Werror>)
if(AEROFRAME_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

configure_file(cmake/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/aeroframe/version.hpp @ONLY)

# The library: the mathematics, no text, no streams.
add_library(aeroframe
  src/aeroframe/rotation.cpp
  src/aeroframe/frames.cpp
  src/aeroframe/conversions.cpp
  src/aeroframe/rates.cpp
  src/aeroframe/forces.cpp)
add_library(aeroframe::aeroframe ALIAS aeroframe)
target_include_directories(aeroframe PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(aeroframe PUBLIC Eigen3::Eigen PRIVATE aeroframe_warnings)
target_compile_features(aeroframe PUBLIC cxx_std_20)
set_target_properties(aeroframe PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The row engine: parsing rows, formatting records (testable without the CLI).
add_library(aeroframe_io STATIC
  src/aeroframe/io/number.cpp
  src/aeroframe/io/sweep.cpp
  src/aeroframe/io/source.cpp
  src/aeroframe/io/sink.cpp
  src/aeroframe/io/engine.cpp)
target_link_libraries(aeroframe_io PUBLIC aeroframe fmt::fmt simdjson::simdjson PRIVATE aeroframe_warnings)

# The command-line tool: one file per command over the two libraries.
add_executable(aeroframe_cli
  src/cli/main.cpp
  src/cli/app.cpp
  src/cli/matrix.cpp
  src/cli/angles.cpp
  src/cli/rates.cpp
  src/cli/resolve.cpp
  src/cli/fin.cpp)
set_target_properties(aeroframe_cli PROPERTIES OUTPUT_NAME aeroframe)
target_link_libraries(aeroframe_cli PRIVATE aeroframe_io CLI11::CLI11 aeroframe_warnings)

if(AEROFRAME_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
