// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/io/drawing.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <vector>

#include "aeroframe/conversions.hpp"
#include "aeroframe/degrees.hpp"
#include "aeroframe/error.hpp"
#include "aeroframe/frames.hpp"

namespace aeroframe::io {

Mat3 camera_matrix(const View& view) {
  return T_b0({view.azimuth + 180, -view.elevation, 0});
}

Pixel project(const Mat3& T_s0, const Vec3& v, double scale, double cx, double cy) {
  const Vec3 s = T_s0 * v;
  return {cx + scale * s.y(), cy + scale * s.z()};
}

namespace {

// One colour per axis (the pixel tests find each axis by it), one per
// angle set for the arcs, grey for frame 0.
constexpr const char* grey = "#8c8c8c";
constexpr const char* axis_colour[4][3] = {
    {grey, grey, grey},                 // 0
    {"#0047ab", "#00a0d0", "#6a3fc0"},  // b
    {"#208a3c", "#46b85c", "#0f6b52"},  // i
    {"#d62020", "#e87d00", "#b0306e"},  // a
};
constexpr const char* attitude_colour = "#1c2f66";
constexpr const char* incidence_colour = "#7a2a8a";
constexpr const char* path_colour = "#8a1c1c";
constexpr const char* text_colour = "#222222";

// Text in SVG: & < > escaped (the values are numbers, the rest ours).
std::string xml(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else out += c;
  }
  return out;
}

std::string colour_id(const char* colour) { return std::string(colour + 1); }

class Canvas {
 public:
  explicit Canvas(const View& v) : T_s0_(camera_matrix(v)) {}
  Pixel at(const Vec3& v) const { return project(T_s0_, v, picture_scale, picture_cx, picture_cy); }

  void marker(const char* colour) {
    for (const std::string& m : markers_)
      if (m == colour) return;
    markers_.emplace_back(colour);
  }
  std::string defs() const {
    std::string s = "<defs>\n";
    for (const std::string& c : markers_)
      s += fmt::format(
          "  <marker id=\"arrow-{}\" viewBox=\"0 0 10 10\" refX=\"10\" refY=\"5\" markerUnits=\"userSpaceOnUse\" "
          "markerWidth=\"11\" markerHeight=\"11\" orient=\"auto\"><path d=\"M0,1 L10,5 L0,9 z\" fill=\"{}\"/></marker>\n",
          colour_id(c.c_str()), c);
    return s + "</defs>\n";
  }

  /// A line from the origin to v, with an arrowhead whose point is at v.
  void axis(const Vec3& v, const char* colour, const std::string& label, double width) {
    marker(colour);
    line(v, colour, width, fmt::format(" marker-end=\"url(#arrow-{})\"", colour_id(colour)));
    label_at(v, 1.14, label, text_colour);
  }
  void dashed(const Vec3& v, const char* colour) { line(v, colour, 1, " stroke-dasharray=\"4 3\""); }
  /// The arc r (cos t a + sin t b), t from 0 to `angle` degrees, an
  /// arrowhead at its end (the sense of the angle), and its label.
  void arc(const Vec3& a, const Vec3& b, double angle, double r, const char* colour, const std::string& label,
           const char* id) {
    if (std::fabs(angle) < 0.5) {  // too small to draw: the label at the reference
      label_at(a * r, 1.12, label, colour);
      return;
    }
    marker(colour);
    const int n = std::max(8, static_cast<int>(std::fabs(angle) / 3));
    std::string d;
    for (int k = 0; k <= n; ++k) {
      double s, c;
      sincosd(angle * k / n, s, c);
      const Pixel p = at(r * (c * a + s * b));
      d += fmt::format("{}{:.2f},{:.2f}", k ? " L" : "M", p.x, p.y);
    }
    body_ += fmt::format(
        "<path id=\"arc-{}\" d=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.6\" marker-end=\"url(#arrow-{})\"/>\n",
        id, d, colour, colour_id(colour));
    double s, c;
    sincosd(angle / 2, s, c);
    label_at(r * (c * a + s * b), 1.16, label, colour);
  }
  void polygon(const std::vector<Vec3>& pts, const char* fill, const char* stroke) {
    std::string d;
    for (const Vec3& v : pts) {
      const Pixel p = at(v);
      d += fmt::format("{}{:.2f},{:.2f}", d.empty() ? "" : " ", p.x, p.y);
    }
    body_ += fmt::format(
        "<polygon points=\"{}\" fill=\"{}\" fill-opacity=\"0.35\" stroke=\"{}\" stroke-width=\"0.8\"/>\n", d, fill,
        stroke);
  }
  /// Text; "x_b" is written x with a subscript b.
  void text(double x, double y, const std::string& t, const char* colour, const char* extra = "") {
    std::string s = xml(t);
    for (std::size_t at = s.find('_'); at != std::string::npos && at + 1 < s.size(); at = s.find('_', at)) {
      std::size_t end = at + 1;
      while (end < s.size() && s[end] != ' ') ++end;
      const std::string sub = s.substr(at + 1, end - at - 1);
      s.replace(at, end - at, "<tspan font-size=\"10\" dy=\"3\">" + sub + "</tspan><tspan dy=\"-3\"></tspan>");
    }
    body_ += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" fill=\"{}\"{}>{}</text>\n", x, y, colour, extra, s);
  }
  const std::string& body() const { return body_; }

 private:
  // a line from the origin to v
  void line(const Vec3& v, const char* colour, double width, const std::string& extra) {
    const Pixel o = at(Vec3::Zero()), p = at(v);
    body_ += fmt::format("<line x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\" stroke=\"{}\" stroke-width=\"{}\"{}/>\n",
                         o.x, o.y, p.x, p.y, colour, width, extra);
  }
  // a label beyond the point v (pushed out from the origin by `out`)
  void label_at(const Vec3& v, double out, const std::string& t, const char* colour) {
    const Pixel o = at(Vec3::Zero()), p = at(v);
    double dx = p.x - o.x, dy = p.y - o.y;
    const double len = std::hypot(dx, dy);
    if (len > 1e-9) dx /= len, dy /= len;
    const double push = len * (out - 1) + 10;
    // inside the drawing's part of the picture (left of the legend)
    const double x = std::clamp(p.x + dx * push, 30.0, 380.0), y0 = std::clamp(p.y + dy * push + 4.5, 16.0, 442.0);
    // a label on another (axes that coincide: x_b on x_0 at psi = theta =
    // 0) goes just below or above it, the nearest free place
    double y = y0;
    auto free = [&](double yy) {
      if (yy < 16 || yy > 442) return false;
      for (const Pixel& q : labels_)
        if (std::fabs(q.x - x) < 34 && std::fabs(q.y - yy) < 13) return false;
      return true;
    };
    for (int k = 1; !free(y) && k < 40; ++k) y = y0 + (k % 2 ? 1 : -1) * 14 * ((k + 1) / 2);
    labels_.push_back({x, y});
    text(x, y, t, colour, " text-anchor=\"middle\"");
  }

  Mat3 T_s0_;
  std::vector<Pixel> labels_;  // where the labels of axes and arcs are
  std::vector<std::string> markers_;
  std::string body_;
};

Vec3 row(const Mat3& T, int i) { return T.row(i).transpose(); }

// A silhouette in body axes (x forward, y right, z down): fuselage, wings,
// tailplane and fin, for the eye to find the nose and the right wing.
void aircraft(Canvas& c, const Mat3& T_b0) {
  const Mat3 T_0b = T_b0.transpose();
  auto poly = [&](std::vector<Vec3> p, double side) {
    for (Vec3& v : p) v = T_0b * Vec3(0.8 * v.x(), 0.8 * side * v.y(), 0.8 * v.z());
    c.polygon(p, "#7fa7d9", "#31548a");
  };
  poly({{0.8, 0, 0}, {0.55, 0.07, 0}, {-0.6, 0.05, 0}, {-0.66, 0, 0}, {-0.6, -0.05, 0}, {0.55, -0.07, 0}}, 1);
  for (double side : {1.0, -1.0}) {
    poly({{0.18, 0.04, 0}, {-0.12, 0.75, 0}, {-0.27, 0.75, 0}, {-0.2, 0.04, 0}}, side);
    poly({{-0.44, 0.03, 0}, {-0.58, 0.27, 0}, {-0.67, 0.27, 0}, {-0.64, 0.03, 0}}, side);
  }
  poly({{-0.4, 0, 0}, {-0.62, 0, -0.3}, {-0.71, 0, -0.3}, {-0.66, 0, 0}}, 1);
}

std::string printed(const Drawing& d, const std::string& name) {
  for (const auto& [n, v] : d.printed)
    if (n == name) return v;
  return "?";
}

}  // namespace

std::string svg(const Drawing& d) {
  if ((d.body || d.stability) && !d.attitude) throw Error("the body and stability frames need the attitude psi theta phi");
  if ((d.aero || d.stability) && !d.incidence)
    throw Error("the aerodynamic and stability frames need the incidence alpha beta (or what gives it)");
  Canvas c(d.view);
  const Vec3 up(0, 0, -1);
  const std::string deg = d.unit == "rad" ? " rad" : "°";
  auto value = [&](const char* name) { return printed(d, name) + deg; };
  std::optional<Mat3> B0, A0, I0;
  if (d.attitude) B0 = T_b0(*d.attitude);
  if (d.attitude && d.incidence) {
    FrameAngles k;
    k.attitude = d.attitude;
    k.alpha = d.incidence->alpha;
    k.beta = d.incidence->beta;
    A0 = transfer(Frame::aero, Frame::earth, k, 1);
    I0 = transfer(Frame::stability, Frame::earth, k, 1);
  } else if (d.path) {
    A0 = T_a0(*d.path);
  }

  // frame 0 first, then the silhouette, the references and arcs, the axes
  if (d.earth) {
    const char* names[3] = {"x_0 north", "y_0 east", "z_0 down"};
    for (int i = 0; i < 3; ++i) c.axis(Vec3::Unit(i), grey, names[i], 1.2);
  }
  if (d.aircraft && B0) aircraft(c, *B0);
  if (d.earth && d.body && d.attitude) {  // psi, theta, phi
    const Attitude& a = *d.attitude;
    double sp, cp, st, ct;
    sincosd(a.psi, sp, cp);
    sincosd(a.theta, st, ct);
    const Vec3 h(cp, sp, 0), y2(-sp, cp, 0), z2(st * cp, st * sp, ct);
    c.dashed(h, grey);
    c.dashed(y2 * 0.8, grey);
    c.arc(Vec3::UnitX(), Vec3::UnitY(), a.psi, 0.3, attitude_colour, "ψ", "psi");
    c.arc(h, up, a.theta, 0.52, attitude_colour, "θ", "theta");
    c.arc(y2, z2, a.phi, 0.42, attitude_colour, "φ", "phi");
  }
  if (d.earth && d.aero && A0) {  // chi, gamma, mu, from the path angles of T_a0
    const Path p = d.path ? *d.path : path_from(*d.attitude, *d.incidence, 1e-9);
    double sc, cc, sg, cg;
    sincosd(p.chi, sc, cc);
    sincosd(p.gamma, sg, cg);
    const Vec3 h(cc, sc, 0), y2(-sc, cc, 0), z2(sg * cc, sg * sc, cg);
    c.dashed(h, "#c8a0a0");
    c.dashed(y2 * 0.8, "#c8a0a0");
    c.arc(Vec3::UnitX(), Vec3::UnitY(), p.chi, 0.4, path_colour, "χ", "chi");
    c.arc(h, up, p.gamma, 0.64, path_colour, "γ", "gamma");
    c.arc(y2, z2, p.mu, 0.5, path_colour, "μ", "mu");
  }
  // alpha from x_b to x_i (b drawn, and a or i), beta from x_i to x_a (a
  // drawn, and b or i); x_i dashed when i is not drawn
  const bool alpha_arc = d.body && (d.aero || d.stability), beta_arc = d.aero && (d.body || d.stability);
  if (B0 && I0 && (alpha_arc || beta_arc)) {
    const Vec3 xb = row(*B0, 0), yb = row(*B0, 1), zb = row(*B0, 2), xi = row(*I0, 0);
    if (!d.stability) c.dashed(xi * 0.95, incidence_colour);
    if (alpha_arc) c.arc(xb, zb, d.incidence->alpha, 0.78, incidence_colour, "α", "alpha");
    if (beta_arc) c.arc(xi, yb, d.incidence->beta, 0.9, incidence_colour, "β", "beta");
  }
  // y_i is y_b (T_bi turns about it) and z_i is z_a (T_ia turns about it):
  // drawn once, named twice
  const bool with_i = d.stability && I0;
  const std::string names[4][3] = {{},
                                   {"x_b", with_i ? "y_b = y_i" : "y_b", "z_b"},
                                   {"x_i", "y_i", "z_i"},
                                   {"x_a", "y_a", with_i ? "z_a = z_i" : "z_a"}};
  auto frame = [&](int f, const Mat3& T) {
    for (int i = 0; i < 3; ++i) {
      if (f == 2 && ((i == 1 && d.body && B0) || (i == 2 && d.aero && A0))) continue;
      c.axis(row(T, i), axis_colour[f][i], names[f][i], 2.2);
    }
  };
  if (d.stability && I0) frame(2, *I0);
  if (d.aero && A0) frame(3, *A0);
  if (d.body && B0) frame(1, *B0);

  // the legend, and the state in words
  double y = 34;
  std::string words;
  auto group = [&](const char* title, const char* colour, std::initializer_list<std::pair<const char*, const char*>> v) {
    c.text(415, y, title, text_colour, " font-weight=\"bold\"");
    y += 19;
    std::string w;
    for (const auto& [sym, name] : v) {
      const std::string line = fmt::format("{} = {}", sym, value(name));
      // 12 px fits 24 characters (UTF-8: ψ and ° are two bytes) in the 177 px
      // to the edge; a longer value is smaller
      const auto chars = std::count_if(line.begin(), line.end(), [](char ch) { return (ch & 0xC0) != 0x80; });
      c.text(423, y, line, colour, chars <= 24 ? " font-size=\"12\"" : " font-size=\"10\"");
      w += fmt::format("{}{} {}", w.empty() ? "" : ", ", name, value(name));
      y += 18;
    }
    words += fmt::format("{}{}: {}", words.empty() ? "" : "; ", title, w);
    y += 8;
  };
  if (d.attitude) group("attitude (0 → b)", attitude_colour, {{"ψ", "psi"}, {"θ", "theta"}, {"φ", "phi"}});
  if (d.incidence) group("incidence (b → a)", incidence_colour, {{"α", "alpha"}, {"β", "beta"}});
  if (d.path || (d.attitude && d.incidence)) group("path (0 → a)", path_colour, {{"χ", "chi"}, {"γ", "gamma"}, {"μ", "mu"}});
  c.text(415, picture_height - 34, fmt::format("view: azimuth {:.6g}°,", d.view.azimuth), text_colour, " font-size=\"11\"");
  c.text(415, picture_height - 20, fmt::format("elevation {:.6g}°", d.view.elevation), text_colour, " font-size=\"11\"");

  std::vector<std::string> shown;
  if (d.earth) shown.emplace_back("earth frame 0 (x north, y east, z down) in grey");
  if (d.body && d.attitude) shown.emplace_back("body frame b in blue");
  if (d.stability && I0) shown.emplace_back("stability frame i in green");
  if (d.aero && A0) shown.emplace_back("aerodynamic frame a (x_a along the air velocity) in red");
  std::string frames = fmt::format("{}", fmt::join(shown, "; "));
  if (!frames.empty()) frames[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(frames[0])));
  const std::string desc = fmt::format(
      "{}. {}. Each angle is an arc from its reference to the turned axis, the arrowhead in its sense. Seen from "
      "azimuth {} degrees and elevation {} degrees.",
      frames, words, d.view.azimuth, d.view.elevation);
  return fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\" "
      "font-family=\"DejaVu Sans, Liberation Sans, sans-serif\" font-size=\"13\">\n"
      "<title>{title}</title>\n<desc>{desc}</desc>\n{defs}"
      "<rect width=\"{w}\" height=\"{h}\" fill=\"white\"/>\n{body}</svg>\n",
      fmt::arg("w", picture_width), fmt::arg("h", picture_height), fmt::arg("title", xml("aeroframe draw: " + words)),
      fmt::arg("desc", xml(desc)), fmt::arg("defs", c.defs()), fmt::arg("body", c.body()));
}

}  // namespace aeroframe::io
