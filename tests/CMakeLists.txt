# SPDX-License-Identifier: MIT
# Copyright (c) 2026 the aeroframe authors
find_package(Catch2 2 REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
include(Catch)

# One test file per library header, as {fmt} does.
add_executable(unit_tests
  main.cpp
  test_degrees.cpp
  test_rotation.cpp
  test_drawing.cpp
  test_extended.cpp
  test_multi.cpp
  test_representations.cpp
  test_given_rotation.cpp
  test_symbolic.cpp
  test_frames.cpp
  test_number.cpp
  test_sweep.cpp
  test_input.cpp
  test_engine.cpp
  test_names.cpp
  test_map.cpp
  test_sink.cpp
  test_plan.cpp
  test_pipeline.cpp
  test_compute.cpp
  test_conversions.cpp
  test_rates.cpp
  test_quaternion_rates.cpp
  test_forces.cpp
  test_units.cpp
  test_umbrella.cpp)
target_link_libraries(unit_tests PRIVATE aeroframe_io Catch2::Catch2)
aeroframe_warnings(unit_tests)
catch_discover_tests(unit_tests)
# The pipeline's tests alone, for the ThreadSanitizer build (.ci/run): the
# threaded code without compiling the other test files under TSan.
if(AEROFRAME_TSAN)
  add_executable(pipeline_tests main.cpp test_pipeline.cpp)
  target_link_libraries(pipeline_tests PRIVATE aeroframe_io Catch2::Catch2)
endif()
# catch_discover_tests makes the test list a CMake list: a ';' in a test
# case's name splits it, and a '[' or ']' starts or ends a bracketed
# element that swallows the names after it; either way ctest gets tests
# that match no case, run nothing and pass.  Refuse such names here rather
# than lose the tests.  The test sources are configure dependencies, so
# that an incremental build runs the check again after an edit (it once
# passed locally and failed on a fresh clone).
file(GLOB unit_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${unit_test_sources})
foreach(source ${unit_test_sources})
  file(STRINGS ${source} cases REGEX "TEST_CASE\\(\"[^\"]*[][;]")
  if(cases)
    message(FATAL_ERROR "${source}: a TEST_CASE name holds ';', '[' or ']', which ctest would split (and run nothing): ${cases}")
  endif()
endforeach()

# Golden tests of the real binary: exact stdout, stderr and exit status.
file(GLOB golden_cases CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.t)
foreach(case ${golden_cases})
  get_filename_component(name ${case} NAME_WE)
  add_test(NAME cli.${name}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/golden.py $<TARGET_FILE:aeroframe_cli> ${case})
endforeach()

# The README's console examples, run as they are written.
add_test(NAME readme.examples
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/golden.py $<TARGET_FILE:aeroframe_cli> ${PROJECT_SOURCE_DIR}/README.md)
# doc/coming-from.md's worked lines (MATLAB, scipy, JSBSim, AeroSandbox,
# PyFME, Eigen), run as they are written: the page cannot go stale.
add_test(NAME doc.coming_from
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/golden.py $<TARGET_FILE:aeroframe_cli> ${PROJECT_SOURCE_DIR}/doc/coming-from.md)

# Shell integration: completions regenerated and loaded by each shell, the
# man page linted, its options complete, its EXAMPLES run.
foreach(check completions-fresh bash zsh fish man-lint man-options man-examples)
  add_test(NAME shell.${check}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/shell_integration.py ${check}
      $<TARGET_FILE:aeroframe_cli> ${PROJECT_SOURCE_DIR})
endforeach()

# The installed package, used by a small project of its own ({fmt}'s find-package test).
add_test(NAME install.consumer
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run ${PROJECT_BINARY_DIR})
# The library alone (-DAEROFRAME_LIBRARY_ONLY=ON): found without CLI11, fmt, simdjson; shared, versioned.
add_test(NAME install.library_only
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer/library_only ${PROJECT_SOURCE_DIR})

# Real data through the installed tool: --map-file nesc and nesc-si found next
# to it, values against an independent computation, --keep all byte for byte.
add_test(NAME realdata.installed
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/realdata.py ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})

# --threads 1, 2, 3, 8 give the same bytes, status and messages: every input
# format and --on-error mode over 200k rows with bad ones, and a sweep.
add_test(NAME threads.identity
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/threads_identity.py $<TARGET_FILE:aeroframe_cli>)

# --chunk K/N: the parts concatenated are one run, for every input format
# and every concatenable output, in 1, 2, 3, 7, 64 parts and more parts than rows.
# The sanitizer pass (CI's second run of the suite) takes 2 and 7 parts only:
# each part is a process, and a sanitized process takes some 0.2 s to start
# and to check for leaks at its exit; the parts of 64 took 5 minutes there.
if(AEROFRAME_SANITIZE)
  set(chunk_parts --parts 2,7)
endif()
add_test(NAME chunk.identity
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/chunk_identity.py $<TARGET_FILE:aeroframe_cli> ${chunk_parts})

# Scale-out: GNU parallel --pipe over chunks gives the bytes of one run.
add_test(NAME scaleout.parallel COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scaleout.sh $<TARGET_FILE:aeroframe_cli>)

# --plot through gnuplot (skipped where gnuplot is not installed, except the
# check that its absence is a clear error).
foreach(check svg png text missing readme)
  add_test(NAME plot.${check}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/plot_test.py $<TARGET_FILE:aeroframe_cli> ${check})
  set_tests_properties(plot.${check} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()

# aeroframe draw: the axes where the library's matrices put them, read from
# the pixels of the PNG (needs rsvg-convert and python3-pil for Debian's
# python3: skipped without), and the README's pictures up to date.
if(EXISTS /usr/bin/python3)
  set(AEROFRAME_DEBIAN_PYTHON /usr/bin/python3)
else()
  set(AEROFRAME_DEBIAN_PYTHON ${Python3_EXECUTABLE})
endif()
add_test(NAME draw.pixels COMMAND ${AEROFRAME_DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/draw_test.py $<TARGET_FILE:aeroframe_cli>)
add_test(NAME draw.readme
  COMMAND ${AEROFRAME_DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/draw_test.py $<TARGET_FILE:aeroframe_cli> readme)
set_tests_properties(draw.pixels PROPERTIES SKIP_RETURN_CODE 77)

# Every printed digit: each command's outputs against mpmath at 50 digits,
# 3000 rows a command (tests/accuracy/accuracy.py; skipped without
# python3-mpmath).  Fails on any output that is not correctly rounded but
# for the documented classes it counts apart.  (Not fewer rows in the
# sanitizer pass: at 1000 the sample of one command held more than the 1 %
# of rows outside its domain that the script allows.)
add_test(NAME accuracy.mpmath
  COMMAND ${AEROFRAME_DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/accuracy/accuracy.py $<TARGET_FILE:aeroframe_cli> --rows 3000)
set_tests_properties(accuracy.mpmath PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)

# The LaTeX of matrix --symbolic compiles (skipped without pdflatex).
add_test(NAME symbolic.latex COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/symbolic_latex.sh $<TARGET_FILE:aeroframe_cli>)
set_tests_properties(symbolic.latex PROPERTIES SKIP_RETURN_CODE 77)
