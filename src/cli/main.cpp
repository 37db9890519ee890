// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "app.hpp"

int main(int argc, char** argv) { return aeroframe::cli::run(argc, argv); }
