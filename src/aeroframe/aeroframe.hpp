// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// The whole library in one include: #include <aeroframe/aeroframe.hpp>.
//
//   angles.hpp           Attitude, Path, Incidence (degrees)
//   degrees.hpp          exact degree trigonometry, wrapping
//   error.hpp            aeroframe::Error and its Parameter tag
//   rotation.hpp         elementary rotations, Euler sequences, DCM checks
//   representations.hpp  quaternions, axis-angle, rotation vectors
//   given_rotation.hpp   a rotation as given, each representation from it
//   frames.hpp           the frames 0 b i a, transfer(), resolve()
//   conversions.hpp      between the angle sets, and from velocities
//   rates.hpp            body, Euler and aerodynamic rates
//   quaternion_rates.hpp the derivative of the attitude quaternion, and back
//   forces.hpp           coefficient sets, the fin problem
//   symbolic.hpp         transfer matrices as formulas
//   units.hpp            degrees or radians, in and out
//   version.hpp          the version string
#pragma once

#include "aeroframe/angles.hpp"
#include "aeroframe/conversions.hpp"
#include "aeroframe/degrees.hpp"
#include "aeroframe/error.hpp"
#include "aeroframe/forces.hpp"
#include "aeroframe/frames.hpp"
#include "aeroframe/given_rotation.hpp"
#include "aeroframe/quaternion_rates.hpp"
#include "aeroframe/rates.hpp"
#include "aeroframe/representations.hpp"
#include "aeroframe/rotation.hpp"
#include "aeroframe/symbolic.hpp"
#include "aeroframe/units.hpp"
#include "aeroframe/version.hpp"
