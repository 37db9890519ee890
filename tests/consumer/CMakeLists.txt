# SPDX-License-Identifier: MIT
# Copyright (c) 2026 the aeroframe authors
# A project of its own that uses the installed aeroframe package.
cmake_minimum_required(VERSION 3.25)
project(aeroframe_consumer LANGUAGES CXX)
find_package(aeroframe 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE aeroframe::aeroframe)
