// The compiled half of the Python package `advat` (_advat): scenarios loaded as the CLI
// loads them, one match stepped with actions from Python, the batched VectorEnv, pictures;
// the experiment layer (experiment, crossplay, nash) in lab.cc.
// The Python half (advat/__init__.py) builds the PettingZoo/Gymnasium-style classes on it.
#include <dlfcn.h>
#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "advat/config.h"
#include "advat/error.h"
#include "advat/lab/video.h"
#include "advat/match.h"
#include "advat/picture.h"
#include "advat/plugin.h"
#include "advat/rng.h"
#include "advat/vector_env.h"
#include "lab.h"

namespace py = pybind11;

namespace advat::python {
namespace {

// The policy built in the roles Python plays (never asked).
constexpr const char* kStandIn = "random";

Role parse_role(const std::string& name) {
  if (name == "tracker") return Role::kTracker;
  if (name == "target") return Role::kTarget;
  throw py::value_error("unknown agent '" + name + "'; agents are 'tracker' and 'target'");
}

py::array_t<uint8_t> to_array(const Image& image) {
  py::array_t<uint8_t> out({image.height, image.width, 3});
  std::memcpy(out.mutable_data(), image.pixels.data(), image.pixels.size());
  return out;
}

py::array_t<float> observation_array(const float* data, const Shape& s) {
  py::array_t<float> out({s.c, s.h, s.w});
  std::memcpy(out.mutable_data(), data, sizeof(float) * size_t(s.size()));
  return out;
}

py::dict spec_dict(const WorldSpec& spec) {
  py::dict d;
  d["world"] = spec.name;
  d["family"] = spec.family == WorldFamily::kGrid2d ? "grid2d" : "physics3d";
  d["distance_unit"] = spec.distance_unit;
  for (Role r : kRoles) {
    const Shape& s = spec.observation[r];
    py::dict role;
    role["observation_shape"] = py::make_tuple(s.c, s.h, s.w);
    role["observation_low"] = spec.observation_range[r].low;  // +-inf: unbounded
    role["observation_high"] = spec.observation_range[r].high;
    role["num_actions"] = spec.num_actions[r];
    role["action_names"] = spec.action_names[r];
    const PictureSize& v = spec.view[r];
    role["view_shape"] = v.width > 0 && v.height > 0
                             ? py::object(py::make_tuple(v.height, v.width, 3))
                             : py::object(py::none());
    d[role_name(r)] = role;
  }
  return d;
}

// One scenario's match, played by Python one step at a time. No method releases the GIL,
// so Python threads sharing one Env (parallel_env, single_agent_env) take turns.
struct Env {
  Scenario scenario;  // as loaded, for resolved_yaml
  std::vector<Role> from_python;
  std::unique_ptr<Match> match;

  Env(const std::string& path, const std::vector<std::string>& overrides,
      const std::vector<std::string>& python_roles)
      : scenario(load_scenario(path, overrides)) {
    for (const auto& name : python_roles) from_python.push_back(parse_role(name));
    match = make_match(with_stand_ins(scenario, from_python, kStandIn));
  }
  int act(Role r, int tracker_action) {
    require_running();
    if (std::find(from_python.begin(), from_python.end(), r) != from_python.end())
      throw py::value_error(std::string("the ") + role_name(r) + " is played from Python");
    return match->act(r, tracker_action);
  }

  void require_running() const {
    if (match->done()) throw Error("the episode is over (or not started): call reset() first");
  }
  py::tuple step(int tracker_action, int target_action) {
    require_running();
    const Transition& tr = match->step(JointAction{tracker_action, target_action});
    return py::make_tuple(tr.t, tr.reward.tracker, tr.reward.target, tr.relation.rho,
                          tr.relation.theta, tr.relation.in_view, tr.lost_steps, tr.terminated,
                          tr.truncated);
  }
  py::tuple relation() const {
    const Transition& tr = match->last();
    return py::make_tuple(tr.relation.rho, tr.relation.theta, tr.relation.in_view, tr.lost_steps);
  }
  py::tuple pose(Role r) const {
    const Pose p = match->world().pose(r);
    return py::make_tuple(p.x, p.y, p.yaw_deg);
  }
};

// A numpy view of a VectorEnv buffer, kept alive by the Python VectorEnv object.
template <typename T>
py::array buffer_view(py::object owner, std::vector<T>& v, std::vector<py::ssize_t> shape) {
  return py::array(py::dtype::of<T>(), shape, {}, v.data(), owner);
}

py::array bool_view(py::object owner, std::vector<uint8_t>& v) {
  return py::array(py::dtype("bool"), {py::ssize_t(v.size())}, {}, v.data(), owner);
}

std::optional<Role> parse_learner(const std::string& name) {
  if (name == "both") return std::nullopt;
  return parse_role(name);
}

void bind_env(py::module_& m) {
  py::class_<Env>(m, "_Env")
      .def(py::init<const std::string&, const std::vector<std::string>&,
                    const std::vector<std::string>&>(),
           py::arg("scenario"), py::arg("overrides"), py::arg("python_roles"))
      .def_property_readonly("spec",
                             [](const Env& e) { return spec_dict(e.match->world().spec()); })
      .def_property_readonly("resolved_yaml",
                             [](const Env& e) { return to_yaml_string(e.scenario); })
      .def_property_readonly("max_steps", [](const Env& e) { return e.match->rules().max_steps; })
      .def_property_readonly("done", [](const Env& e) { return e.match->done(); })
      .def_property_readonly("has_view",
                             [](const Env& e) { return e.match->world().has_view(Role::kTracker); })
      .def("reset", [](Env& e, uint64_t episode_seed) { e.match->reset(episode_seed); })
      .def("observation",
           [](const Env& e, const std::string& role) {
             const Role r = parse_role(role);
             return observation_array(e.match->observation(r),
                                      e.match->world().spec().observation[r]);
           })
      .def(
          "act",
          [](Env& e, const std::string& role, int tracker_action) {
            return e.act(parse_role(role), tracker_action);
          },
          py::arg("role"), py::arg("tracker_action") = -1)
      .def("step", &Env::step, py::arg("tracker_action"), py::arg("target_action"))
      .def("relation", &Env::relation)
      .def("pose", [](const Env& e, const std::string& role) { return e.pose(parse_role(role)); })
      .def("top_down",
           [](const Env& e) { return to_array(top_down_with_agents(e.match->world())); })
      .def("view", [](const Env& e, const std::string& role) {
        return to_array(view_image(e.match->world(), parse_role(role)));
      });
}

void bind_vector_env(py::module_& m) {
  py::class_<VectorEnv>(m, "_VectorEnv")
      .def(py::init([](const std::string& scenario, int num_envs, int threads,
                       const std::vector<std::string>& overrides, const std::string& learner) {
             return std::make_unique<VectorEnv>(load_scenario(scenario, overrides), num_envs,
                                                threads, parse_learner(learner), kStandIn);
           }),
           py::arg("scenario"), py::arg("num_envs"), py::arg("threads"), py::arg("overrides"),
           py::arg("learner"))
      .def_property_readonly("num_envs", &VectorEnv::num_envs)
      .def_property_readonly("threads", &VectorEnv::threads)
      .def_property_readonly("spec", [](const VectorEnv& v) { return spec_dict(v.spec()); })
      .def_property_readonly("resolved_yaml",
                             [](const VectorEnv& v) { return to_yaml_string(v.scenario()); })
      .def("reset", &VectorEnv::reset, py::call_guard<py::gil_scoped_release>())
      .def("step",
           [](VectorEnv& v, py::array_t<int64_t, py::array::c_style | py::array::forcecast> a) {
             const py::ssize_t want = v.learner() ? v.num_envs() : 2 * py::ssize_t(v.num_envs());
             if (a.size() != want)
               throw py::value_error("vector_env.step: expected " + std::to_string(want) +
                                     " actions (" + (v.learner() ? "num_envs" : "num_envs x 2") +
                                     "), got " + std::to_string(a.size()));
             const int64_t* data = a.data();
             py::gil_scoped_release release;
             v.step(data);
           })
      .def("buffers", [](py::object self) {
        VectorEnv& v = self.cast<VectorEnv&>();
        const py::ssize_t n = v.num_envs();
        py::dict d;
        for (Role r : kRoles) {
          const Shape& s = v.spec().observation[r];
          d[role_name(r)] = buffer_view(self, v.obs[r], {n, s.c, s.h, s.w});
          d[py::str(std::string("final_") + role_name(r))] =
              buffer_view(self, v.final_obs[r], {n, s.c, s.h, s.w});
        }
        d["reward"] = buffer_view(self, v.reward, {n, 2});
        d["terminated"] = bool_view(self, v.terminated);
        d["truncated"] = bool_view(self, v.truncated);
        d["visible"] = bool_view(self, v.visible);
        d["distance"] = buffer_view(self, v.distance, {n});
        d["angle"] = buffer_view(self, v.angle, {n});
        d["lost_steps"] = buffer_view(self, v.lost_steps, {n});
        d["t"] = buffer_view(self, v.t, {n});
        d["episode_return"] = buffer_view(self, v.episode_return, {n});
        d["episode_length"] = buffer_view(self, v.episode_length, {n});
        d["tracker_action"] = buffer_view(self, v.tracker_action, {n});
        return d;
      });
}

using Frame = py::array_t<uint8_t, py::array::c_style | py::array::forcecast>;

// advat.write_video: pictures of one size (env.render()'s) into an MP4 or GIF (lab/video.h).
int write_video(const std::vector<Frame>& frames, const std::string& path, double fps) {
  if (frames.empty()) throw py::value_error("write_video: no frames given");
  const auto shape = [](const Frame& f, size_t i) {
    if (f.ndim() != 3 || f.shape(2) != 3)
      throw py::value_error(
          fmt::format("write_video: frame {} has {} dimensions; expected an "
                      "H x W x 3 uint8 array (RGB, as env.render() gives)",
                      i, f.ndim()));
    return std::make_pair(int(f.shape(0)), int(f.shape(1)));
  };
  const auto [h, w] = shape(frames[0], 0);
  lab::VideoWriter video;
  video.open(path, w, h, fps);
  Image img(w, h);
  for (size_t i = 0; i < frames.size(); ++i) {
    if (shape(frames[i], i) != std::make_pair(h, w))
      throw py::value_error(fmt::format("write_video: frame {} is {}x{}, frame 0 {}x{} (H x W)", i,
                                        frames[i].shape(0), frames[i].shape(1), h, w));
    std::memcpy(img.pixels.data(), frames[i].data(), img.pixels.size());
    video.add(img);
  }
  return video.close();
}

}  // namespace
}  // namespace advat::python

PYBIND11_MODULE(_advat, m) {
  using namespace advat;
  // Plugins link nothing of advat and take the core's symbols from the process, as in the
  // CLI. Python opens extensions RTLD_LOCAL, which would hide libadvat.so from them, so it is
  // reopened into the global scope.
  Dl_info core;
  if (dladdr(reinterpret_cast<void*>(&advat::load_plugin), &core) && core.dli_fname)
    dlopen(core.dli_fname, RTLD_NOW | RTLD_NOLOAD | RTLD_GLOBAL);
  m.doc() = "advat's compiled core; use the `advat` package, not this module";
  py::register_exception<Error>(m, "Error", PyExc_RuntimeError);
  m.def("load_plugin", &load_plugin, py::arg("path"),
        "Loads a shared-library plugin into the registry (as a scenario's plugins: list does).");
  m.def(
      "derive_seed", [](uint64_t seed, uint64_t a) { return derive_seed(seed, a); },
      "The episode seed of episode `a` of `advat eval --seed seed`.");
  m.def("write_video", &advat::python::write_video, py::arg("frames"), py::arg("path"),
        py::arg("fps") = 10.0,
        "Writes frames (a list of H x W x 3 uint8 arrays, as env.render() gives) as a video: "
        "H.264 MP4 or GIF by the path's extension. Returns the frames written.");
  advat::python::bind_env(m);
  advat::python::bind_vector_env(m);
  advat::python::bind_lab(m);
}
