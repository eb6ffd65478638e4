// The Python module explore._explore: numpy-facing bindings of the public API (include/explore/*.h).
// explore/__init__.py re-exports them and adds explore.Env (docs/PYTHON.md). Long calls (evaluate,
// train) release the GIL; Python callbacks take it back for each decision.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "explore/error.h"
#include "explore/environment.h"
#include "explore/evaluation.h"
#include "explore/model.h"
#include "explore/planner.h"
#include "explore/training.h"

namespace py = pybind11;
using explore::Pose;

namespace {

/// A pose from a sequence: (x, y, heading) in 2D, (x, y, z, heading, pitch[, roll]) in 3D; radians.
Pose pose_from(const py::handle& h, const std::string& field) {
  std::vector<double> v;
  try {
    v = h.cast<std::vector<double>>();
  } catch (const py::cast_error&) {
    throw py::value_error(field +
                          ": must be a sequence of numbers (x, y, heading) or (x, y, z, heading, pitch[, roll])");
  }
  Pose p;
  if (v.size() == 3) {
    p.x = v[0], p.y = v[1], p.heading = v[2];
  } else if (v.size() == 5 || v.size() == 6) {
    p.x = v[0], p.y = v[1], p.z = v[2], p.heading = v[3], p.pitch = v[4];
    if (v.size() == 6) p.roll = v[5];
  } else {
    throw py::value_error(field +
                          ": must have 3 numbers (x, y, heading) or 5-6 (x, y, z, heading, pitch[, roll]), not " +
                          std::to_string(v.size()));
  }
  for (double x : v)
    if (!std::isfinite(x)) throw py::value_error(field + ": must be finite");
  return p;
}

py::array_t<double> poses_array(const std::vector<Pose>& poses, int dims) {
  const py::ssize_t cols = dims == 2 ? 3 : 6;
  py::array_t<double> a({static_cast<py::ssize_t>(poses.size()), cols});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Pose& p = poses[i];
    const double v2[3] = {p.x, p.y, p.heading}, v3[6] = {p.x, p.y, p.z, p.heading, p.pitch, p.roll};
    for (py::ssize_t k = 0; k < cols; ++k) m(i, k) = dims == 2 ? v2[k] : v3[k];
  }
  return a;
}

std::vector<Pose> poses_from(const py::array_t<double, py::array::c_style | py::array::forcecast>& a,
                             const std::string& field) {
  if (a.ndim() != 2 || (a.shape(1) != 3 && a.shape(1) != 5 && a.shape(1) != 6))
    throw py::value_error(field + ": must be an array of shape (n, 3) in 2D or (n, 5|6) in 3D");
  std::vector<Pose> out;
  auto r = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) {
    py::list row;
    for (py::ssize_t k = 0; k < a.shape(1); ++k) row.append(r(i, k));
    out.push_back(pose_from(row, field + "[" + std::to_string(i) + "]"));
  }
  return out;
}

/// A read-only numpy view of the belief's occupancy probabilities (no copy): shape (height, width) in
/// 2D, (depth, height, width) in 3D, row y = 0 first; `owner` keeps the memory alive.
py::array belief_view(const explore::EvidenceGrid& belief, py::object owner) {  // owner null: a copy
  const auto& g = belief.geometry();
  const auto& cells = belief.cells();
  const py::ssize_t item = sizeof(cells[0]);
  std::vector<py::ssize_t> shape, strides;
  if (g.volumetric()) {
    shape = {g.depth, g.height, g.width};
    strides = {item * g.width * g.height, item * g.width, item};
  } else {
    shape = {g.height, g.width};
    strides = {item * g.width, item};
  }
  py::array a(py::dtype::of<float>(), shape, strides, &cells[0].p, owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

std::vector<std::string> overrides_from(const py::object& overrides) {
  std::vector<std::string> out;
  if (overrides.is_none()) return out;
  if (!py::isinstance<py::dict>(overrides)) throw py::type_error("overrides: must be a dict {key: value}");
  for (auto [k, v] : overrides.cast<py::dict>()) {
    const std::string key = py::str(k);
    std::string value;
    if (py::isinstance<py::bool_>(v))
      value = v.cast<bool>() ? "true" : "false";
    else if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
      value = "[";
      bool first = true;
      for (auto e : v) {
        value += (first ? "" : ",") + std::string(py::isinstance<py::bool_>(e) ? (e.cast<bool>() ? "true" : "false")
                                                                               : std::string(py::str(e)));
        first = false;
      }
      value += "]";
    } else
      value = py::str(v);
    out.push_back(key + "=" + value);
  }
  return out;
}

/// A 1-D (or rows × cols) numpy array that takes over `v`'s memory: no copy.
template <class T>
py::array_t<T> take(std::vector<T>&& v, py::ssize_t cols = 0) {
  auto* owned = new std::vector<T>(std::move(v));
  py::capsule free(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  const auto n = static_cast<py::ssize_t>(owned->size());
  if (cols > 0) return py::array_t<T>({n / cols, cols}, owned->data(), free);
  return py::array_t<T>(n, owned->data(), free);
}

py::dict observation_dict(explore::Observation&& o, std::size_t features) {
  py::dict d;
  d["step"] = o.step;
  d["horizon"] = o.horizon;
  d["current"] = o.current;
  d["budget"] = o.budget;
  d["budget_left"] = o.budget_left;
  d["travelled"] = o.travelled;
  d["action_mask"] = take(std::move(o.action_mask));
  if (!o.features.empty()) d["features"] = take(std::move(o.features), static_cast<py::ssize_t>(features));
  return d;
}

py::array_t<double> doubles(const std::vector<double>& v) {
  return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
}

py::dict truth_dict(explore::StepTruth&& t) {
  py::dict d;
  d["marginal_coverage"] = take(std::move(t.marginal_coverage));
  if (!t.oracle_q.empty()) d["oracle_q"] = take(std::move(t.oracle_q));
  return d;
}

/// What explore.Env needs after a reset or a step, in one call: the observation's raw parts, the
/// ground truth and the episode's flags.
py::tuple env_state(const explore::Environment& e, bool features, bool oracle_q) {
  explore::Observation o = e.observe(features);
  explore::StepTruth t = e.truth(oracle_q);
  const bool terminated = std::find(o.action_mask.begin(), o.action_mask.end(), 1) == o.action_mask.end();
  const bool truncated = o.step >= o.horizon;
  return py::make_tuple(observation_dict(std::move(o), explore::Environment::feature_names().size()),
                        truth_dict(std::move(t)), terminated, truncated);
}

/// Wraps a Python callable as a callback policy: it is called with the GIL held, and a Python error is
/// turned into a C++ one (with its message) before the GIL is let go again.
explore::CallbackPolicy python_policy(py::object fn, const std::string& name) {
  auto holder = std::make_shared<py::object>(std::move(fn));
  const std::size_t features = explore::Environment::feature_names().size();
  auto release = [](py::object* o) {  // the last reference may drop in a worker thread
    py::gil_scoped_acquire gil;
    delete o;
  };
  std::shared_ptr<py::object> owned(new py::object(*holder), release);
  holder.reset();
  return [owned, features, name](const explore::Observation& o, const explore::StepTruth& t) -> int {
    py::gil_scoped_acquire gil;
    try {
      // The observation and info explore.Env gives (env.py), the belief as the callback's own copy:
      // the episode's grid lives only during the call.
      const int dims = o.belief->geometry().volumetric() ? 3 : 2;
      py::array_t<double> nodes = poses_array(*o.nodes, dims);
      py::dict obs;
      obs["belief"] = belief_view(*o.belief, py::object());  // no owner: numpy copies
      obs["pose"] = nodes[py::int_(o.current)];
      obs["budget_left"] = o.budget_left;
      obs["step"] = o.step;
      obs["candidates"] = nodes;
      obs["features"] = py::array_t<float>(
          {static_cast<py::ssize_t>(o.action_mask.size()), static_cast<py::ssize_t>(features)}, o.features.data());
      py::dict info = truth_dict(explore::StepTruth(t));
      info["action_mask"] =
          py::array_t<std::uint8_t>(static_cast<py::ssize_t>(o.action_mask.size()), o.action_mask.data());
      return (*owned)(obs, info).cast<int>();
    } catch (py::error_already_set& e) {
      throw std::runtime_error("policy callback:" + name + ": " + std::string(e.what()));
    } catch (const py::cast_error&) {
      throw std::runtime_error("policy callback:" + name + ": must return a node index (an int)");
    }
  };
}

}  // namespace

PYBIND11_MODULE(_explore, m) {
  m.doc() = "explore: budgeted information gathering (ExpLOre), the C++ library's Python bindings";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const explore::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });

  m.def(
      "resolve_config",
      [](const std::string& path, const std::vector<std::string>& overrides) {
        return explore::resolve_configuration(path, overrides);
      },
      py::arg("path"), py::arg("overrides"),
      "The configuration resolved with every default, as a JSON string; ValueError naming a bad file or field.");

  m.def("metric_names", &explore::metric_names, "The names of the columns of Planner.next_view's metrics.");
  m.def("overrides_list", &overrides_from, py::arg("overrides"), "A dict of overrides as --set KEY=VALUE strings.");

  m.def(
      "register_policy",
      [](const std::string& name, py::object fn) {
        if (!PyCallable_Check(fn.ptr()))
          throw py::type_error("policy " + name + ": must be callable as fn(obs, info) -> action");
        explore::register_callback_policy(name, python_policy(std::move(fn), name));
      },
      py::arg("name"), py::arg("fn"));
  m.def("unregister_policy", &explore::unregister_callback_policy, py::arg("name"));

  m.def(
      "run_evaluation",
      [](const std::string& path, const std::vector<std::string>& overrides, const std::string& split,
         const std::string& out_dir, bool episodes, int threads) {
        explore::EvaluationOptions o;
        o.config_path = path, o.overrides = overrides, o.split = split, o.out_dir = out_dir, o.episodes = episodes;
        o.threads = threads;
        std::string json;
        {
          py::gil_scoped_release nogil;
          json = explore::run_evaluation(o).results_json;
        }
        return json;
      },
      py::arg("path"), py::arg("overrides"), py::arg("split"), py::arg("out_dir"), py::arg("episodes"),
      py::arg("threads"));

  m.def(
      "run_training",
      [](const std::string& path, const std::vector<std::string>& overrides, const std::string& out_dir,
         const std::string& resume_dir, int threads, bool verbose) {
        explore::TrainingOptions o;
        o.config_path = path, o.overrides = overrides, o.out_dir = out_dir, o.resume_dir = resume_dir,
        o.threads = threads;
        if (verbose)
          o.on_message = [](const std::string& line) {
            py::gil_scoped_acquire gil;
            py::print(line);
          };
        explore::TrainingOutcome r;
        {
          py::gil_scoped_release nogil;
          r = explore::train_model(o);
        }
        py::dict d;
        d["run_dir"] = r.run_dir;
        d["model"] = r.model_path;
        d["best_iteration"] = r.best_iteration;
        d["already_finished"] = r.already_finished;
        py::list its;
        for (const auto& i : r.iterations) {
          py::dict it;
          it["iteration"] = i.iteration, it["beta"] = i.beta, it["data_points"] = i.data_points;
          it["validation"] = i.validation, it["validation_ci95"] = py::make_tuple(i.validation_low, i.validation_high);
          it["wall_seconds"] = i.wall_seconds;
          its.append(it);
        }
        d["iterations"] = its;
        return d;
      },
      py::arg("path"), py::arg("overrides"), py::arg("out_dir"), py::arg("resume_dir"), py::arg("threads"),
      py::arg("verbose"));

  py::class_<explore::Model>(m, "Model", "A trained ExpLOre model (explore.load_model).")
      .def_property_readonly("kind", &explore::Model::kind)
      .def_property_readonly("features_seen", &explore::Model::features_seen)
      .def(
          "predict",
          [](const explore::Model& model, const py::array& features) {
            if (!py::isinstance<py::array_t<float>>(features) || features.ndim() != 2 ||
                features.shape(1) != static_cast<py::ssize_t>(model.feature_count()))
              throw py::value_error(
                  "features: must be a float32 array of shape (n, " + std::to_string(model.feature_count()) +
                  "), not " + std::string(py::str(features.dtype())) + " of shape " +
                  std::string(py::str(py::tuple(
                      py::cast(std::vector<py::ssize_t>(features.shape(), features.shape() + features.ndim()))))));
            auto rows = py::array_t<float, py::array::c_style>::ensure(features);
            std::vector<double> q;
            {
              py::gil_scoped_release nogil;
              q = model.predict(rows.data(), static_cast<std::size_t>(rows.shape(0)));
            }
            return doubles(q);
          },
          py::arg("features"), "Predicted Q of each row of a float32 (n, features) array.");
  m.def("load_model", &explore::Model::load, py::arg("path"));

  py::class_<explore::Environment>(m, "Environment", "explore::Environment: explore eval's instances, step by step.")
      .def(py::init([](const std::string& path, const std::vector<std::string>& overrides, const std::string& split,
                       int threads, bool neighbourhood, bool routes) {
             explore::EnvironmentOptions o;
             o.config_path = path, o.overrides = overrides, o.split = split, o.threads = threads;
             o.neighbourhood_features = neighbourhood;
             o.route_features = routes;
             return explore::Environment(o);
           }),
           py::arg("path"), py::arg("overrides"), py::arg("split"), py::arg("threads"),
           py::arg("neighbourhood_features"), py::arg("route_features") = false)
      .def_property_readonly("instance_count", &explore::Environment::instance_count)
      .def_property_readonly("horizon", &explore::Environment::horizon)
      .def_property_readonly("budget", &explore::Environment::budget)
      .def_property_readonly("dims", &explore::Environment::dims)
      .def_property_readonly_static("feature_names", [](py::object) { return explore::Environment::feature_names(); })
      .def("reset", &explore::Environment::reset, py::arg("instance"), py::call_guard<py::gil_scoped_release>())
      .def("step", &explore::Environment::step, py::arg("action"))
      .def_property_readonly("terminated", &explore::Environment::terminated)
      .def_property_readonly("truncated", &explore::Environment::truncated)
      .def_property_readonly("total_reward", &explore::Environment::total_reward)
      .def_property_readonly("instance", &explore::Environment::instance)
      .def_property_readonly("path", &explore::Environment::path)
      .def("nodes", [](const explore::Environment& e) { return poses_array(e.nodes(), e.dims()); })
      .def("belief",
           [](const explore::Environment& e) {
             // The capsule owns a reference to the episode, so the view outlives a reset.
             auto* handle = new std::shared_ptr<const void>(e.episode_handle());
             py::capsule owner(handle, [](void* p) { delete static_cast<std::shared_ptr<const void>*>(p); });
             return belief_view(e.belief(), owner);
           })
      .def(
          "observe",
          [](const explore::Environment& e, bool features) {
            return observation_dict(e.observe(features), explore::Environment::feature_names().size());
          },
          py::arg("features") = true)
      .def("state", &env_state, py::arg("features"), py::arg("oracle_q"),
           "(observation parts, truth, terminated, truncated) of the current state")
      .def(
          "step_state",
          [](explore::Environment& e, int action, bool features, bool oracle_q) {
            const double reward = e.step(action);
            return py::make_tuple(reward, env_state(e, features, oracle_q));
          },
          py::arg("action"), py::arg("features"), py::arg("oracle_q"))
      .def(
          "truth",
          [](const explore::Environment& e, bool oracle_q) {
            explore::StepTruth t;
            {
              py::gil_scoped_release nogil;
              t = e.truth(oracle_q);
            }
            return truth_dict(std::move(t));
          },
          py::arg("oracle_q") = false)
      .def("policy_action", &explore::Environment::policy_action, py::arg("policy"))
      .def(
          "rollout",
          [](explore::Environment& e, const std::string& policy, bool observe, bool features) {
            // The same episode as a Python loop of policy_action and step, in C++: the reference of the
            // Env.step overhead benchmark (bench/python/env_overhead.py), with or without the observation
            // and ground truth each step that explore.Env builds.
            int steps = 0;
            while (!e.truncated() && !e.terminated()) {
              e.step(e.policy_action(policy)), ++steps;
              if (observe) e.observe(features), e.truth(false);
            }
            return steps;
          },
          py::arg("policy"), py::arg("observe") = false, py::arg("features") = true,
          py::call_guard<py::gil_scoped_release>());

  py::class_<explore::Planner>(m, "Planner", "explore::Planner, the online next-best-view API (docs/API.md).")
      .def_static(
          "from_config",
          [](const std::string& path, const std::vector<std::string>& overrides) {
            return explore::Planner::from_config_file(path, overrides);
          },
          py::arg("path"), py::arg("overrides"))
      .def(
          "integrate_scan",
          [](explore::Planner& p, const py::array_t<double, py::array::forcecast>& angles,
             const py::array_t<double, py::array::forcecast>& ranges, const py::object& pose) {
            if (angles.ndim() != 1 || ranges.ndim() != 1 || angles.shape(0) != ranges.shape(0))
              throw py::value_error("scan: angles and ranges must be 1-D arrays of the same length");
            explore::LaserScan scan;
            scan.angles.assign(angles.data(), angles.data() + angles.shape(0));
            scan.ranges.assign(ranges.data(), ranges.data() + ranges.shape(0));
            p.integrate(scan, pose_from(pose, "pose"));
          },
          py::arg("angles"), py::arg("ranges"), py::arg("pose"))
      .def(
          "integrate_depth",
          [](explore::Planner& p, const py::array& depth, const py::object& pose) {
            if (!py::isinstance<py::array_t<float>>(depth) || depth.ndim() != 2)
              throw py::value_error("depth: must be a float32 array of shape (height, width), metres of z-depth");
            auto d = py::array_t<float, py::array::c_style>::ensure(depth);
            explore::DepthImage image;
            image.height = static_cast<int>(d.shape(0)), image.width = static_cast<int>(d.shape(1));
            image.depth.assign(d.data(), d.data() + d.size());
            p.integrate(image, pose_from(pose, "pose"));
          },
          py::arg("depth"), py::arg("pose"))
      .def(
          "integrate_points",
          [](explore::Planner& p, const py::array_t<double, py::array::c_style | py::array::forcecast>& pts,
             const py::object& pose) {
            if (pts.ndim() != 2 || pts.shape(1) != 3)
              throw py::value_error("points: must be an array of shape (n, 3) in the sensor's body frame");
            explore::PointCloud cloud;
            auto r = pts.unchecked<2>();
            for (py::ssize_t i = 0; i < pts.shape(0); ++i) cloud.points.push_back({r(i, 0), r(i, 1), r(i, 2)});
            p.integrate(cloud, pose_from(pose, "pose"));
          },
          py::arg("points"), py::arg("pose"))
      .def(
          "set_belief",
          [](explore::Planner& p, const py::array& data, double resolution, double origin_x, double origin_y) {
            if (!py::isinstance<py::array_t<std::int8_t>>(data) || data.ndim() != 2)
              throw py::value_error(
                  "map.data: must be an int8 array of shape (height, width): -1 unknown, 0-100 occupancy");
            auto d = py::array_t<std::int8_t, py::array::c_style>::ensure(data);
            explore::OccupancyGridMap map;
            map.height = static_cast<int>(d.shape(0)), map.width = static_cast<int>(d.shape(1));
            map.resolution = resolution, map.origin_x = origin_x, map.origin_y = origin_y;
            map.data.assign(d.data(), d.data() + d.size());
            p.set_belief(map);
          },
          py::arg("data"), py::arg("resolution"), py::arg("origin_x") = 0.0, py::arg("origin_y") = 0.0)
      .def(
          "set_candidates",
          [](explore::Planner& p, const py::array_t<double, py::array::c_style | py::array::forcecast>& poses) {
            p.set_candidates(poses_from(poses, "candidates"));
          },
          py::arg("poses"))
      .def(
          "sample_candidates",
          [](explore::Planner& p, int count, std::uint64_t seed) {
            return poses_array(p.sample_candidates(count, seed), p.config().grid.volumetric() ? 3 : 2);
          },
          py::arg("count"), py::arg("seed"))
      .def("candidates",
           [](const explore::Planner& p) { return poses_array(p.candidates(), p.config().grid.volumetric() ? 3 : 2); })
      .def("mark_visited", &explore::Planner::mark_visited, py::arg("index"), py::arg("visited") = true)
      .def(
          "next_view",
          [](explore::Planner& p, const py::object& pose, double budget_left, int steps_left) {
            const explore::ViewChoice v = p.next_view(pose_from(pose, "current_pose"), budget_left, steps_left);
            py::dict d;
            const int dims = p.config().grid.volumetric() ? 3 : 2;
            d["index"] = v.index;
            d["pose"] = poses_array({v.pose}, dims)[py::int_(0)];
            d["route"] = poses_array(v.route, dims);  // (k, 3) or (k, 6): the route the budget was priced with
            d["policy"] = v.policy;
            d["feasible"] = py::array_t<std::uint8_t>(static_cast<py::ssize_t>(v.feasible.size()), v.feasible.data());
            d["scores"] = doubles(v.scores);
            py::array_t<double> metrics({static_cast<py::ssize_t>(v.metrics.size()),
                                         static_cast<py::ssize_t>(v.metrics.empty() ? 0 : v.metrics[0].size())});
            auto m = metrics.mutable_unchecked<2>();
            for (std::size_t i = 0; i < v.metrics.size(); ++i)
              for (std::size_t k = 0; k < v.metrics[i].size(); ++k) m(i, k) = v.metrics[i][k];
            d["metrics"] = metrics;
            return d;
          },
          py::arg("current_pose"), py::arg("budget_left"), py::arg("steps_left"))
      .def("belief",
           [](const explore::Planner& p) {
             // The capsule holds the grid's memory: the view stays valid past a re-basing set_belief.
             auto* handle = new std::shared_ptr<const void>(p.belief_handle());
             py::capsule owner(handle, [](void* h) { delete static_cast<std::shared_ptr<const void>*>(h); });
             return belief_view(p.belief(), owner);
           })
      .def_property_readonly("policy", [](const explore::Planner& p) { return p.config().policy; });
}
