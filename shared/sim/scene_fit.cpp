#include "sim/scene_fit.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/frames.hpp"
#include "core/so3.hpp"
#include "sim/least_squares.hpp"
#include "sim/object_parameters.hpp"

namespace ildvs::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kPenaltyPx = 1000.0;
constexpr int kShortIterations = 12;  // a start's trial run before the best ones are run to convergence

// Everything the fit varies, for every task (fitted or not in a given solve).
struct State {
  Pose ee_T_cam;
  std::vector<double> table_m;  // per task
  std::vector<SceneObject> objects;
  std::vector<double> weight;  // per task: its residuals' factor in the cost, 1/(its noise level)
};

Scene scene_of(const State& s, std::size_t task) {
  Scene scene;
  scene.object = s.objects[task];
  scene.table.height_m = s.table_m[task];
  return scene;
}

// One least-squares problem over some tasks (`active`) of a State: the hand-eye and the table heights (when
// fit_hand_eye) and the active tasks' objects. Parameters: hand-eye rotation as a correction of the start's
// (rotation vector), hand-eye offset, the table height(s), each active task's object numbers
// (object_parameters.hpp). Each parameter column knows which task it moves (or all), so the Jacobian costs
// one task's boxes per object parameter.
class Problem {
 public:
  Problem(const std::vector<FitTask>& tasks, std::vector<std::size_t> active, TableFit table,
          bool fit_hand_eye, const CameraIntrinsics& camera, State start)
      : tasks_(tasks), active_(std::move(active)), camera_(camera), start_(std::move(start)) {
    if (fit_hand_eye) {
      static const char* names[] = {"hand-eye rotation vector x rad",
                                    "hand-eye rotation vector y rad",
                                    "hand-eye rotation vector z rad",
                                    "hand-eye x m",
                                    "hand-eye y m",
                                    "hand-eye z m"};
      for (const char* n : names)
        add(n, -1, Kind::hand_eye);
      if (table == TableFit::shared) add("table height m", -1, Kind::table);
      if (table == TableFit::per_task) {
        for (std::size_t a = 0; a < active_.size(); ++a)
          add(tasks_[active_[a]].name + " table height m", static_cast<int>(a), Kind::table);
      }
    }
    for (std::size_t a = 0; a < active_.size(); ++a) {
      object_begin_.push_back(static_cast<Eigen::Index>(names_.size()));
      for (const auto& n : object_parameter_names(start_.objects[active_[a]]))
        add(tasks_[active_[a]].name + " " + n, static_cast<int>(a), Kind::object);
    }
    Eigen::Index rows = 0;
    for (const std::size_t t : active_) {
      row_begin_.push_back(rows);
      rows += 4 * static_cast<Eigen::Index>(tasks_[t].views.size());
    }
    rows_ = rows;
  }

  Eigen::Index size() const { return static_cast<Eigen::Index>(names_.size()); }
  const std::vector<std::string>& names() const { return names_; }

  Eigen::VectorXd x0() const {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(size());
    for (Eigen::Index j = 0; j < size(); ++j) {
      if (kind_[j] == Kind::hand_eye && j >= 3) x[j] = start_.ee_T_cam.position[j - 3];
      if (kind_[j] == Kind::table) x[j] = start_.table_m[owner_[j] < 0 ? active_[0] : active_[owner_[j]]];
    }
    for (std::size_t a = 0; a < active_.size(); ++a)
      encode_object(start_.objects[active_[a]], x.data() + object_begin_[a]);
    return x;
  }

  State decode(const Eigen::VectorXd& x) const {
    State s = start_;
    for (Eigen::Index j = 0; j < size(); ++j) {
      if (kind_[j] != Kind::table) continue;
      if (owner_[j] < 0) {
        for (double& t : s.table_m)
          t = x[j];
      } else {
        s.table_m[active_[owner_[j]]] = x[j];
      }
    }
    if (size() > 0 && kind_[0] == Kind::hand_eye) {
      s.ee_T_cam.orientation =
          (start_.ee_T_cam.orientation * from_rotation_vector(x.segment<3>(0))).normalized();
      s.ee_T_cam.position = x.segment<3>(3);
    }
    for (std::size_t a = 0; a < active_.size(); ++a)
      s.objects[active_[a]] = decode_object(start_.objects[active_[a]], x.data() + object_begin_[a]);
    return s;
  }

  Eigen::VectorXd residuals(const Eigen::VectorXd& x) const {
    const State s = decode(x);
    Eigen::VectorXd r(rows_);
    for (std::size_t a = 0; a < active_.size(); ++a)
      r.segment(row_begin_[a], task_rows(a)) = task_residuals(s, a);
    return r;
  }

  Eigen::MatrixXd jacobian(const Eigen::VectorXd& x, const Eigen::VectorXd& r) const {
    Eigen::MatrixXd j = Eigen::MatrixXd::Zero(r.size(), size());
    for (Eigen::Index c = 0; c < size(); ++c) {
      const double h = 1e-6 * kScale;
      Eigen::VectorXd plus = x, minus = x;
      plus[c] += h;
      minus[c] -= h;
      const State sp = decode(plus), sm = decode(minus);
      for (std::size_t a = 0; a < active_.size(); ++a) {
        if (owner_[c] >= 0 && owner_[c] != static_cast<int>(a)) continue;
        j.block(row_begin_[a], c, task_rows(a), 1) =
            (task_residuals(sp, a) - task_residuals(sm, a)) / (2.0 * h);
      }
    }
    return j;
  }

  LeastSquaresResult solve(const Eigen::VectorXd& x0, int iterations) const {
    LeastSquaresOptions o;
    o.max_iterations = iterations;
    // Boxes are piecewise smooth, so near the minimum steps creep along kinks: stop when an iteration gains
    // less than 10⁻⁶ of the cost (5·10⁻⁷ of the rms; 10⁻⁷ was tried and gives the same worlds, 60 % slower).
    o.relative_tolerance = 1e-6;
    const ResidualFunction r = [this](const Eigen::VectorXd& x) { return residuals(x); };
    const JacobianFunction j = [this](const Eigen::VectorXd& x, const Eigen::VectorXd& res) {
      return jacobian(x, res);
    };
    return levenberg_marquardt(r, j, x0, Eigen::VectorXd::Constant(size(), kScale), o);
  }

 private:
  enum class Kind : std::uint8_t { hand_eye, table, object };
  static constexpr double kScale = 0.01;  // every parameter's typical magnitude: rad and m

  void add(std::string name, int owner, Kind kind) {
    names_.push_back(std::move(name));
    owner_.push_back(owner);
    kind_.push_back(kind);
  }
  Eigen::Index task_rows(std::size_t a) const {
    return 4 * static_cast<Eigen::Index>(tasks_[active_[a]].views.size());
  }

  Eigen::VectorXd task_residuals(const State& s, std::size_t a) const {
    const std::size_t t = active_[a];
    const ObjectSilhouette object(scene_of(s, t));
    const auto& views = tasks_[t].views;
    Eigen::VectorXd r(4 * static_cast<Eigen::Index>(views.size()));
    for (std::size_t i = 0; i < views.size(); ++i)
      r.segment<4>(4 * static_cast<Eigen::Index>(i)) = box_residual(object, camera_, s.ee_T_cam, views[i]);
    return r * s.weight[t];
  }

  const std::vector<FitTask>& tasks_;
  std::vector<std::size_t> active_;
  CameraIntrinsics camera_;
  State start_;
  std::vector<std::string> names_;
  std::vector<int> owner_;  // -1: every active task; else the index into active_
  std::vector<Kind> kind_;
  std::vector<Eigen::Index> object_begin_;
  std::vector<Eigen::Index> row_begin_;
  Eigen::Index rows_ = 0;
};

struct Solved {
  State state;
  double cost = std::numeric_limits<double>::infinity();
  int iterations = 0;
};

Solved run(const Problem& p, int iterations) {
  const LeastSquaresResult fit = p.solve(p.x0(), iterations);
  return {p.decode(fit.x), fit.cost, fit.iterations};
}

// A cup before its handle is placed: the body only, its bottom as wide as its rim.
SceneObject without_handle(SceneObject o) {
  o.cup.handle.reset();
  return o;
}

// The first guess of a task's object seen through a hand-eye guess: at the point nearest to the box rays, as
// large as the boxes are at that distance.
SceneObject first_guess(const FitTask& task, const SceneFitOptions& o, const Pose& ee_T_cam, double yaw) {
  const Eigen::Vector3d p = nearest_point_to_box_rays(task.views, o.camera, ee_T_cam);
  double side_m = 0.0;
  for (const auto& s : task.views) {
    const double depth = (compose(s.base_T_ee, ee_T_cam).position - p).norm();
    side_m += std::max(s.box_px.width() / o.camera.fx, s.box_px.height() / o.camera.fy) * depth;
  }
  side_m = std::clamp(side_m / static_cast<double>(task.views.size()), 0.01, 1.0);
  SceneObject g = task.prior;
  g.position_m = p.head<2>();
  switch (g.shape) {
    case ObjectShape::box:
      g.yaw_rad = yaw;
      g.size_m.head<2>() = Eigen::Vector2d(side_m, side_m / 2);
      break;
    case ObjectShape::cylinder:
      g.size_m.head<2>() = Eigen::Vector2d(side_m, side_m);
      break;
    case ObjectShape::cup:
      g = without_handle(g);
      g.size_m.head<2>() = Eigen::Vector2d(side_m, side_m);
      g.cup.bottom_diameter_m = side_m;
      break;
  }
  return g;
}

// Stage 1: one task alone, with its own hand-eye, from yaw_starts rotations about the flange axis (and two
// object yaws for a box); each start runs a few iterations, the best two run to convergence. Bounding boxes
// are piecewise smooth in the parameters, so starts far from the truth stall in poor local minima and are
// cheap to drop early.
Solved fit_alone(const std::vector<FitTask>& tasks, std::size_t t, const SceneFitOptions& o,
                 const State& base) {
  std::vector<Solved> starts;
  for (int k = 0; k < o.yaw_starts; ++k) {
    const Pose guess{Eigen::Vector3d::Zero(), Eigen::Quaterniond(Eigen::AngleAxisd(
                                                  2.0 * kPi * k / o.yaw_starts, Eigen::Vector3d::UnitZ()))};
    for (const double yaw : {0.0, kPi / 2}) {
      if (tasks[t].prior.shape != ObjectShape::box && yaw != 0.0) continue;  // only a box has a yaw to guess
      State s = base;
      s.ee_T_cam = guess;
      s.objects[t] = first_guess(tasks[t], o, guess, yaw);
      starts.push_back(run(Problem(tasks, {t}, TableFit::fixed, true, o.camera, s), kShortIterations));
    }
  }
  std::stable_sort(starts.begin(), starts.end(),
                   [](const Solved& a, const Solved& b) { return a.cost < b.cost; });
  Solved best;
  for (std::size_t i = 0; i < std::min<std::size_t>(2, starts.size()); ++i) {
    const Solved s =
        run(Problem(tasks, {t}, TableFit::fixed, true, o.camera, starts[i].state), o.max_iterations);
    if (s.cost < best.cost) best = s;
  }
  return best;
}

// A cup's handle placed: from yaw_starts directions about the cup's axis, a few iterations each with the
// hand-eye held; the best.
SceneObject place_handle(const std::vector<FitTask>& tasks, std::size_t t, const SceneFitOptions& o,
                         const State& s) {
  Solved best;
  for (int k = 0; k < o.yaw_starts; ++k) {
    State trial = s;
    SceneObject& cup = trial.objects[t];
    cup.cup.handle = tasks[t].prior.cup.handle;
    cup.yaw_rad = -kPi + 2.0 * kPi * (k + 0.5) / o.yaw_starts;
    const Solved r = run(Problem(tasks, {t}, TableFit::fixed, false, o.camera, trial), kShortIterations);
    if (r.cost < best.cost) best = r;
  }
  return best.state.objects[t];
}

// One canonical description: a box's yaw in (−π/2, π/2] with its length along x the longer side (a box
// turned by π is the same box), a cup's in (−π, π].
void canonicalise(SceneObject& o) {
  if (o.shape == ObjectShape::box) {
    if (o.size_m.y() > o.size_m.x()) {
      std::swap(o.size_m.x(), o.size_m.y());
      o.yaw_rad += kPi / 2;
    }
    o.yaw_rad = std::remainder(o.yaw_rad, kPi);
  } else if (o.shape == ObjectShape::cup) {
    o.yaw_rad = o.cup.handle ? std::remainder(o.yaw_rad, 2 * kPi) : 0.0;
  }
}

}  // namespace

Eigen::Vector4d box_residual(const ObjectSilhouette& object, const CameraIntrinsics& camera,
                             const Pose& ee_T_cam, const ViewSample& sample) {
  const auto seen = object.visible_box(camera, compose(sample.base_T_ee, ee_T_cam), 1e-3);
  if (!seen) return Eigen::Vector4d::Constant(kPenaltyPx);
  return {seen->u_min - sample.box_px.u_min, seen->v_min - sample.box_px.v_min,
          seen->u_max - sample.box_px.u_max, seen->v_max - sample.box_px.v_max};
}

Eigen::Vector4d box_residual(const Scene& scene, const CameraIntrinsics& camera, const Pose& ee_T_cam,
                             const ViewSample& sample) {
  return box_residual(ObjectSilhouette(scene), camera, ee_T_cam, sample);
}

Eigen::Vector3d nearest_point_to_box_rays(const std::vector<ViewSample>& samples,
                                          const CameraIntrinsics& camera, const Pose& ee_T_cam) {
  // Σ (I − d dᵀ)(p − c) = 0 over rays c + t·d.
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const auto& s : samples) {
    const Pose base_T_cam = compose(s.base_T_ee, ee_T_cam);
    const Eigen::Vector2d centre((s.box_px.u_min + s.box_px.u_max) / 2,
                                 (s.box_px.v_min + s.box_px.v_max) / 2);
    const Eigen::Vector2d n = pixel_to_normalised(camera, centre);
    const Eigen::Vector3d d = (base_T_cam.orientation * Eigen::Vector3d(n.x(), n.y(), 1.0)).normalized();
    const Eigen::Matrix3d m = Eigen::Matrix3d::Identity() - d * d.transpose();
    a += m;
    b += m * base_T_cam.position;
  }
  return a.ldlt().solve(b);
}

SceneFitResult fit_scene(const std::vector<FitTask>& tasks, const SceneFitOptions& o) {
  if (tasks.empty()) throw std::invalid_argument("fit_scene: no tasks");
  if (!is_valid(o.camera)) throw std::invalid_argument("fit_scene: invalid camera intrinsics");
  if (o.yaw_starts < 1) throw std::invalid_argument("fit_scene: yaw_starts must be at least 1");
  for (const auto& t : tasks) {
    if (t.views.empty()) throw std::invalid_argument("fit_scene: task '" + t.name + "' has no views");
    if (t.prior.shape == ObjectShape::cup) {
      if (const auto problem = cup_shape_problem(t.prior))
        throw std::invalid_argument("fit_scene: task '" + t.name + "': cup prior " + problem->key + " " +
                                    problem->problem);
    }
  }
  std::vector<std::size_t> all(tasks.size());
  for (std::size_t t = 0; t < tasks.size(); ++t)
    all[t] = t;
  State base;
  base.table_m.assign(tasks.size(), o.table_height_m);
  base.weight.assign(tasks.size(), 1.0);
  for (const auto& t : tasks)
    base.objects.push_back(t.prior);

  // Stage 1: every task alone, each with its own hand-eye; a cup first without its handle, then with it.
  std::vector<State> alone;
  for (std::size_t t = 0; t < tasks.size(); ++t) {
    State s = fit_alone(tasks, t, o, base).state;
    if (tasks[t].prior.shape == ObjectShape::cup && tasks[t].prior.cup.handle) {
      s.objects[t] = place_handle(tasks, t, o, s);
      s = run(Problem(tasks, {t}, TableFit::fixed, true, o.camera, s), o.max_iterations).state;
    }
    alone.push_back(s);
  }

  // Stage 2: all tasks with one hand-eye, from each task's own (the other objects first placed under it).
  Solved final_fit;
  for (std::size_t k = 0; k < tasks.size(); ++k) {
    State s = base;
    s.ee_T_cam = alone[k].ee_T_cam;
    for (std::size_t t = 0; t < tasks.size(); ++t) {
      s.objects[t] = alone[t].objects[t];
      if (t != k) s = run(Problem(tasks, {t}, TableFit::fixed, false, o.camera, s), kShortIterations).state;
    }
    const Solved r = tasks.size() > 1 || o.table != TableFit::fixed
                         ? run(Problem(tasks, all, o.table, true, o.camera, s), o.max_iterations)
                         : run(Problem(tasks, all, o.table, true, o.camera, s), 0);
    if (r.cost < final_fit.cost) final_fit = r;
  }
  // Stage 3, maximum likelihood for tasks of different noise: each task's residuals weighted by 1/(its rms),
  // re-estimated after each solve, so a clean task is not outvoted by a noisy one on the shared hand-eye.
  for (int round = 0; tasks.size() > 1 && o.weigh_tasks && round < 2; ++round) {
    State s = final_fit.state;
    for (std::size_t t = 0; t < tasks.size(); ++t) {
      s.weight[t] = 1.0;
      const Problem alone_t(tasks, {t}, TableFit::fixed, false, o.camera, s);
      const Eigen::VectorXd r = alone_t.residuals(alone_t.x0());
      s.weight[t] = 1.0 / std::max(0.1, std::sqrt(r.squaredNorm() / static_cast<double>(r.size())));
    }
    final_fit = run(Problem(tasks, all, o.table, true, o.camera, s), o.max_iterations);
  }

  // The result, each parameter's standard error from the Jacobian at the solution.
  SceneFitResult out;
  State& f = final_fit.state;
  for (auto& object : f.objects)
    canonicalise(object);
  out.ee_T_cam = f.ee_T_cam;
  out.ee_T_cam.orientation.normalize();
  out.iterations = final_fit.iterations;
  const Problem at(tasks, all, o.table, true, o.camera, f);
  const Eigen::VectorXd x = at.x0();
  const Eigen::VectorXd r = at.residuals(x);
  const Eigen::MatrixXd j = at.jacobian(x, r);
  const double dof = std::max<double>(1.0, static_cast<double>(r.size() - x.size()));
  const Eigen::MatrixXd covariance =
      (j.transpose() * j).completeOrthogonalDecomposition().pseudoInverse() * (r.squaredNorm() / dof);
  const Eigen::Vector3d rotation = rotation_vector(out.ee_T_cam.orientation);
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double value = i < 3 ? rotation[i] : x[i];
    out.parameters.push_back({at.names()[i], value, std::sqrt(std::max(0.0, covariance(i, i)))});
  }
  double all_squares = 0.0;
  std::size_t all_views = 0;
  for (std::size_t t = 0; t < tasks.size(); ++t) {
    TaskFit task;
    task.table_height_m = f.table_m[t];
    task.object = f.objects[t];
    const ObjectSilhouette silhouette(scene_of(f, t));
    double sq = 0.0;
    for (const auto& v : tasks[t].views) {
      const Eigen::Vector4d e = box_residual(silhouette, o.camera, f.ee_T_cam, v);
      sq += e.squaredNorm();
      task.max_px = std::max(task.max_px, e.cwiseAbs().maxCoeff());
    }
    task.rms_px = std::sqrt(sq / (4.0 * static_cast<double>(tasks[t].views.size())));
    task.weight = f.weight[t];
    all_squares += sq;
    all_views += tasks[t].views.size();
    out.max_px = std::max(out.max_px, task.max_px);
    out.tasks.push_back(task);
  }
  out.rms_px = std::sqrt(all_squares / (4.0 * static_cast<double>(all_views)));
  return out;
}

}  // namespace ildvs::sim
