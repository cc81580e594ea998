#include "eval/protocol.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/frames.hpp"
#include "core/so3.hpp"
#include "text/finite_number.hpp"

namespace ildvs::eval {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t");
  return s.substr(a, b - a + 1);
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(s);
  while (std::getline(in, item, sep))
    out.push_back(trim(item));
  if (!s.empty() && s.back() == sep) out.emplace_back();
  return out;
}

double number(const std::string& text, const std::string& item) {
  const std::optional<double> v = text::finite_number(text);
  if (!v) throw std::invalid_argument("position '" + item + "': '" + text + "' is not a number");
  return *v;
}

// "+15", "-3", "0": a signed whole number for labels.
std::string signed_whole(double v) {
  std::ostringstream s;
  s << (v > 0 ? "+" : "") << std::lround(v);
  return s.str();
}

}  // namespace

std::vector<ObjectOffset> paper_positions() {
  return {{0.15, 0.0, 0.0, "+x 15 cm"},
          {-0.15, 0.0, 0.0, "-x 15 cm"},
          {0.0, 0.15, 0.0, "+y 15 cm"},
          {0.0, -0.15, 0.0, "-y 15 cm"}};
}

std::vector<ObjectOffset> parse_positions(const std::string& spec) {
  std::vector<ObjectOffset> out;
  for (const std::string& item : split(spec, ';')) {
    if (item.empty()) throw std::invalid_argument("--positions: an empty item in '" + spec + "'");
    if (item == "trained") {
      out.push_back({0.0, 0.0, 0.0, "trained"});
      continue;
    }
    if (item == "paper") {
      for (const auto& p : paper_positions())
        out.push_back(p);
      continue;
    }
    const auto fields = split(item, ',');
    if (fields.size() < 2 || fields.size() > 3) {
      throw std::invalid_argument("position '" + item +
                                  "': expected 'trained', 'paper' or dx,dy[,dyaw_deg] (metres, degrees)");
    }
    ObjectOffset o;
    o.dx_m = number(fields[0], item);
    o.dy_m = number(fields[1], item);
    if (fields.size() == 3) o.dyaw_deg = number(fields[2], item);
    if (std::abs(o.dx_m) > 1.0 || std::abs(o.dy_m) > 1.0)
      throw std::invalid_argument("position '" + item + "': offsets beyond 1 m leave the table");
    if (std::abs(o.dyaw_deg) > 180.0)
      throw std::invalid_argument("position '" + item + "': dyaw must be within [-180, 180] degrees");
    o.label = o.trained() ? "trained"
                          : "x" + signed_whole(100.0 * o.dx_m) + " y" + signed_whole(100.0 * o.dy_m) + " cm" +
                                (o.dyaw_deg != 0.0 ? " yaw " + signed_whole(o.dyaw_deg) + " deg" : "");
    out.push_back(o);
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (out[i].dx_m == out[j].dx_m && out[i].dy_m == out[j].dy_m && out[i].dyaw_deg == out[j].dyaw_deg)
        throw std::invalid_argument("--positions: '" + out[i].label + "' is given twice");
    }
  }
  if (out.empty()) throw std::invalid_argument("--positions: no position given");
  return out;
}

Pose offset_object(const Pose& p, const ObjectOffset& o) {
  Pose moved = p;
  moved.position += Eigen::Vector3d(o.dx_m, o.dy_m, 0.0);
  moved.orientation =
      Eigen::Quaterniond(Eigen::AngleAxisd(o.dyaw_deg * kPi / 180.0, Eigen::Vector3d::UnitZ())) *
      p.orientation;
  return moved;
}

Pose aimed_start(const Pose& start, const Pose& ee_T_cam, const Eigen::Vector3d& centre,
                 const Eigen::Vector3d& moved) {
  const Pose cam = compose(start, ee_T_cam);
  const Eigen::Vector3d seen = (centre - cam.position).normalized();
  const Eigen::Vector3d wanted = (moved - cam.position).normalized();
  // R turns the direction the demonstration saw the object in onto the moved object's: turning the camera by
  // R shows the moved object where the old one was.
  const Eigen::Quaterniond turn = Eigen::Quaterniond::FromTwoVectors(seen, wanted);
  Pose aimed_cam = cam;
  aimed_cam.orientation = (turn * cam.orientation).normalized();
  return compose(aimed_cam, inverse(ee_T_cam));
}

Pose perturb_start(const Pose& start, const StartPerturbation& p, Rng& rng) {
  // Uniform in the ball: a direction uniform on the sphere, a radius with density ∝ r².
  const auto direction = [&rng] {
    const double z = rng.uniform(-1.0, 1.0), a = rng.uniform(0.0, 2.0 * kPi);
    const double r = std::sqrt(1.0 - z * z);
    return Eigen::Vector3d(r * std::cos(a), r * std::sin(a), z);
  };
  const Eigen::Vector3d dp = p.position_m * std::cbrt(rng.uniform()) * direction();
  const double angle = p.angle_deg * kPi / 180.0 * rng.uniform();
  const Eigen::Vector3d axis = direction();
  Pose out = start;
  out.position += dp;
  out.orientation = (from_rotation_vector(angle * axis) * start.orientation).normalized();
  return out;
}

std::uint64_t trial_seed(std::uint64_t base, const std::string& task, std::size_t position, int trial) {
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a of the task name
  for (const char c : task)
    h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
  return derive_seed(derive_seed(derive_seed(base, h), position), static_cast<std::uint64_t>(trial));
}

}  // namespace ildvs::eval
