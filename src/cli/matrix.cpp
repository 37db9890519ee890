// aeroframe matrix: elementary matrices, Euler sequences, the matrix between
// two named frames, or a checked DCM; shown as a matrix, a quaternion or
// Euler angles.
#include <fmt/format.h>

#include <array>

#include "aeroframe/degrees.hpp"
#include "aeroframe/frames.hpp"
#include "aeroframe/representations.hpp"
#include "app.hpp"

namespace aeroframe::cli {

namespace {

const std::array<std::string, 9> element_names = {"m11", "m12", "m13", "m21", "m22", "m23", "m31", "m32", "m33"};

// One representation asked for with --as.
struct Representation {
  enum Kind { matrix, quat, euler } kind = matrix;
  Sequence seq{};
};

std::vector<Representation> parse_as(const std::string& text) {
  std::vector<Representation> reps;
  for (const auto& item : split_list(text)) {
    Representation r;
    if (item == "matrix") r.kind = Representation::matrix;
    else if (item == "quat") r.kind = Representation::quat;
    else if (item.rfind("euler:", 0) == 0) {
      r.kind = Representation::euler;
      r.seq = Sequence::parse(item.substr(6));
    } else {
      throw io::UsageError("--as: unknown representation \"" + item + "\" (matrix, quat, euler:SEQ)");
    }
    reps.push_back(r);
  }
  if (reps.empty()) reps.push_back(Representation{});
  return reps;
}

// How the matrix of one row is made.
enum class Form { axis, sequence, frames, dcm };

struct Matrix {
  std::string what;
  std::vector<std::string> positional;
  std::string dcm;
  std::string as = "matrix";

  io::Planner planner(const Globals& g) {
    const auto reps = parse_as(as);
    const double tol = g.tol;
    const GimbalPolicy policy = g.gimbal == "zero-first" ? GimbalPolicy::zero_first : GimbalPolicy::zero_last;
    const std::string what_ = what;
    const bool has_dcm = !dcm.empty();
    return [=](const std::vector<std::string>& known) {
      io::Spec spec;
      Form form;
      Axis axis = Axis::x;
      Sequence seq{};
      Frame to = Frame::body, from = Frame::earth;
      if (what_.empty()) {
        bool dcm_columns = true;
        for (const auto& m : element_names) dcm_columns = dcm_columns && io::has(known, m);
        if (!has_dcm && !dcm_columns)
          throw io::MissingInputs(
              "matrix needs an axis (x|y|z), a sequence (zyx ...), a frame pair (b/0 ...) or --dcm");
        form = Form::dcm;
      } else if (has_dcm) {
        throw io::UsageError("--dcm is the matrix itself: give it without " + what_);
      } else if (what_.size() == 1 && what_.find_first_of("xyzXYZ") == 0) {
        form = Form::axis;
        axis = static_cast<Axis>(std::tolower(what_[0]) - 'x');
      } else if (const auto slash = what_.find('/'); slash != std::string::npos) {
        form = Form::frames;
        to = parse_frame(what_.substr(0, slash));
        from = parse_frame(what_.substr(slash + 1));
      } else {
        form = Form::sequence;
        seq = Sequence::parse(what_);
      }
      // inputs
      FramePath frames;
      if (form == Form::axis) {
        spec.inputs.push_back(io::angle("angle"));
      } else if (form == Form::sequence) {
        for (const char* n : {"a1", "a2", "a3"}) spec.inputs.push_back(io::angle(n));
      } else if (form == Form::dcm) {
        for (const auto& m : element_names) spec.inputs.push_back(io::plain(m));
      } else {
        frames = plan_frames(to, from, known, "matrix " + what_);
        for (const auto& n : frames.angles) spec.inputs.push_back(angle_in(n));
      }

      // outputs
      for (const auto& r : reps) {
        if (r.kind == Representation::matrix) {
          if (form != Form::dcm)
            for (const auto& m : element_names) spec.outputs.push_back(io::plain(m));
        } else if (r.kind == Representation::quat) {
          for (const char* n : {"q0", "q1", "q2", "q3"}) spec.outputs.push_back(io::plain(n));
        } else {
          for (const char* n : {"angle1", "angle2", "angle3"}) spec.outputs.push_back(io::angle(n));
          spec.outputs.push_back(io::flag(
              "gimbal_lock", fmt::format("gimbal lock in {}: only the sum or difference of angle1 and angle3 is "
                                         "defined; {} set to 0 (--gimbal {})",
                                         r.seq.name(), policy == GimbalPolicy::zero_last ? "angle3" : "angle1",
                                         policy == GimbalPolicy::zero_last ? "zero-last" : "zero-first")));
        }
      }

      spec.kernel = [=](const double* in, double* out) {
        Mat3 T;
        switch (form) {
          case Form::axis: T = T_axis(axis, in[0]); break;
          case Form::sequence: T = euler_matrix(seq, in[0], in[1], in[2]); break;
          case Form::dcm:
            for (int k = 0; k < 9; ++k) T(k / 3, k % 3) = in[k];
            check_rotation(T, tol);
            break;
          default: T = transfer(to, from, frames.read(in), tol);
        }
        double* o = out;
        for (const auto& r : reps) {
          if (r.kind == Representation::matrix) {
            if (form == Form::dcm) continue;
            for (int k = 0; k < 9; ++k) *o++ = T(k / 3, k % 3);
          } else if (r.kind == Representation::quat) {
            const Quaternion q = quaternion(T);
            *o++ = q.q0;
            *o++ = q.q1;
            *o++ = q.q2;
            *o++ = q.q3;
          } else {
            const EulerAngles e = euler_angles(T, r.seq, policy, tol);
            *o++ = e.angle1;
            *o++ = e.angle2;
            *o++ = e.angle3;
            *o++ = e.gimbal_lock ? 1 : 0;
          }
        }
      };
      return spec;
    };
  }
};

}  // namespace

Command& add_matrix(CLI::App& root, Globals&, std::vector<Command*>& all) {
  static Matrix m;  // lives as long as the program
  Command& c = new_command(root, all, "matrix", "transfer matrices: elementary, Euler sequences, named frames, DCM");
  CLI::App* app = c.app;
  app->footer(
      "Examples:\n"
      "  aeroframe matrix x 30                              Tx(30 deg)\n"
      "  aeroframe matrix zyx 30 10 20                      Tx(20) Ty(10) Tz(30)\n"
      "  aeroframe matrix b/0 --psi 30 --theta 10 --phi 20  T_b0\n"
      "  aeroframe matrix --dcm \"1 0 0 0 0 1 0 -1 0\" --as euler:zyx");
  CLI::Option* what =
      app->add_option("what", m.what, "x|y|z, a sequence (zyx, zxz, ...), or frames TO/FROM of 0 b a i")->group("Inputs");
  std::vector<std::string> forms = {"x", "y", "z"};
  forms.insert(forms.end(), sequence_names.begin(), sequence_names.end());
  for (const char* pair : {"b/0", "0/b", "a/0", "0/a", "b/a", "a/b", "i/a", "a/i", "b/i", "i/b", "i/0", "0/i"})
    forms.emplace_back(pair);
  add_completion_choices(what, forms);
  app->add_option("angles", m.positional, "the angle (axis) or the three angles (sequence), first rotation first")
      ->group("Inputs");
  for (const char* n : {"psi", "theta", "phi"}) add_value(c, n, std::string("attitude angle ") + n + " [angle]");
  for (const char* n : {"chi", "gamma", "mu"}) add_value(c, n, std::string("path angle ") + n + " [angle]");
  add_value(c, "alpha", "angle of attack [angle]");
  add_value(c, "beta", "sideslip, > 0 with wind from the right [angle]");
  app->add_option("--dcm", m.dcm, "a matrix to check and convert: \"m11 m12 m13 m21 ... m33\" (row by row)")
      ->group("Inputs");
  CLI::Option* as =
      app->add_option("--as", m.as, "matrix|quat|euler:SEQ, or several: quat,euler:zyx (default matrix)")->group("Output");
  std::vector<std::string> reps = {"matrix", "quat"};
  for (auto n : sequence_names) reps.push_back("euler:" + std::string(n));
  add_completion_choices(as, reps);
  c.extra_values = [] {
    std::vector<std::pair<std::string, std::string>> v;
    if (!m.dcm.empty()) {
      const auto parts = split_list(m.dcm);
      if (parts.size() != 9)
        throw io::UsageError(fmt::format("--dcm takes 9 numbers (row by row), got {}", parts.size()));
      for (std::size_t k = 0; k < 9; ++k) v.emplace_back(element_names[k], parts[k]);
    }
    const bool axis = m.what.size() == 1;
    const bool sequence = !axis && !m.what.empty() && m.what.find('/') == std::string::npos;
    const std::size_t most = axis ? 1 : sequence ? 3 : 0;
    if (m.positional.size() > most)
      throw io::UsageError(most == 0 ? "matrix " + m.what + " takes its angles as options (--psi 30 ...), not positionally"
                                     : fmt::format("matrix {} takes {} angle{}, got {}", m.what, most,
                                                   most > 1 ? "s" : "", m.positional.size()));
    for (std::size_t k = 0; k < m.positional.size(); ++k)
      v.emplace_back(axis ? std::string("angle") : fmt::format("a{}", k + 1), m.positional[k]);
    return v;
  };
  c.planner = [](const Globals& g) { return m.planner(g); };
  return c;
}

}  // namespace aeroframe::cli
