// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Our own main, so that Catch2's full header (with BENCHMARK) is available
// to the tests; Debian's libCatch2WithMain.a is built without it.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
