// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// A picture of one flight state as SVG: the earth, body, stability and
// aerodynamic frames as the library's transfer matrices place them, and
// each angle as an arc in the plane where the reference measures it.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "aeroframe/angles.hpp"
#include "aeroframe/rotation.hpp"

namespace aeroframe::io {

/// The eye: the picture is the parallel projection of frame 0 on the
/// screen of a camera whose frame s is a body frame turned by heading
/// azimuth + 180 and pitch -elevation, so that it looks at the origin from
/// that azimuth and elevation: T_s0 = T_b0(azimuth + 180, -elevation, 0),
/// screen right = y_s, screen down = z_s.
struct View {
  double azimuth = 135;   ///< degrees clockwise from north to the eye, seen from above; any finite value
  double elevation = 30;  ///< degrees above the horizontal, in [-90, 90]
};

/// The screen position (pixels, y down) of v given in frame 0, for a
/// picture of `scale` pixels per unit centred at (cx, cy).
/// @param T_s0 the camera's matrix (camera_matrix).
struct Pixel {
  double x, y;
};
Mat3 camera_matrix(const View& view);
Pixel project(const Mat3& T_s0, const Vec3& v, double scale, double cx, double cy);

/// What is drawn; which angle sets are known decides which frames can be.
struct Drawing {
  std::optional<Attitude> attitude;
  std::optional<Incidence> incidence;
  std::optional<Path> path;
  /// The values as the user reads them (the text a record prints, with
  /// --precision and the output unit), by name: psi, alpha, chi...
  std::vector<std::pair<std::string, std::string>> printed;
  std::string unit = "deg";  ///< "deg" or "rad": the unit of `printed`
  View view;
  bool earth = true, body = true, aero = true, stability = false;
  bool aircraft = false;  ///< a simple silhouette along the body axes
};

/// Picture size and scale: 600 x 450 px, the frames' unit axes 165 px long.
inline constexpr int picture_width = 600, picture_height = 450;
inline constexpr double picture_scale = 165, picture_cx = 210, picture_cy = 222;

/// The SVG document (UTF-8, self-contained: no external fonts, images or
/// scripts), with a <title> and a <desc> that give the state in words.
/// @throws Error when a frame is asked for whose angles are not known.
std::string svg(const Drawing& d);

}  // namespace aeroframe::io
