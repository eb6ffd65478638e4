"""explore: budgeted information gathering with mobile robots (ExpLOre, Choudhury et al., ICRA 2017).

The C++ library's configurations, evaluation, training, models and online planner, with numpy arrays in
and out, and explore.Env, a Gymnasium-style environment over explore eval's instances. See
docs/PYTHON.md.

    import explore
    cfg = explore.load_config("configs/quickstart.yaml", overrides={"eval.worlds": 2})
    results = explore.evaluate(cfg, ["average_entropy", "random"])
    print(results["policies"][0]["final"]["mean"])
"""
import json
import os

from . import _explore
from ._explore import Model, load_model  # noqa: F401  (re-exported)
from .env import Discrete, Env, to_gymnasium  # noqa: F401

__all__ = ["Config", "load_config", "evaluate", "train", "load_model", "Model", "Planner", "Env", "Discrete",
           "to_gymnasium", "feature_names", "metric_names"]

feature_names = list(_explore.Environment.feature_names)
"""The names of the learned policy's features, the columns of obs["features"] and of Model.predict."""
metric_names = list(_explore.metric_names())
"""The names of the information-gain metrics, the columns of Planner.next_view()["metrics"]."""


class Config:
    """A configuration file with overrides, checked as the CLI checks it (explore.load_config).

    `path` is the file ("" for every default), `overrides` the --set KEY=VALUE strings, and `resolved`
    the configuration with every default filled in (the "config" section of results.json)."""

    def __init__(self, path, overrides):
        self.path = path
        self.overrides = list(overrides)
        self.resolved = json.loads(_explore.resolve_config(path, self.overrides))

    def with_overrides(self, overrides):
        """A copy with more overrides (a dict {key: value}), applied after these."""
        return Config(self.path, self.overrides + _explore.overrides_list(overrides))

    def __repr__(self):
        return "explore.Config(%r, overrides=%r)" % (self.path, self.overrides)


def load_config(path, overrides=None):
    """Reads and checks a configuration file with the CLI's rules and --set semantics.

    `overrides` is a dict {key: value}; a list value is written as [a,b], a bool as true/false. Raises
    ValueError naming the file or field (a missing file, an unknown key, a value out of range)."""
    if path is None:
        path = ""
    if not isinstance(path, (str, os.PathLike)):
        raise TypeError("path: must be a file path (str), not %s" % type(path).__name__)
    return Config(os.fspath(path), _explore.overrides_list(overrides if overrides is not None else {}))


def _as_config(config):
    if isinstance(config, Config):
        return config
    if isinstance(config, (str, os.PathLike)):
        return load_config(config)
    raise TypeError("config: must be an explore.Config or a file path, not %s" % type(config).__name__)


def _threads(threads):
    if threads is None:
        return -1
    if not isinstance(threads, int) or threads < 0:
        raise ValueError("threads: must be an int >= 0 (0 = all cores)")
    return threads


def evaluate(config, policies=None, split="dev", out_dir=None, episodes=False, threads=None):
    """Runs explore eval: every policy on the same instances and seeds. Returns results.json as a dict.

    `policies` lists names (a heuristic, random, greedy, oracle, hallucinating_oracle, explore:MODEL) and
    Python callables fn(obs, info) -> node, which are evaluated as "callback:" + fn.__name__ (or give a
    (name, fn) pair). A callable sees the observation explore.Env gives (without the belief view: its own
    copy of the belief) and info["action_mask"] and info["marginal_coverage"]. None: the config's list.
    The GIL is released while the episodes run; callables are called from the worker threads, one
    decision at a time. `out_dir` also writes the report files; `episodes` writes episodes.jsonl there."""
    cfg = _as_config(config)
    overrides = list(cfg.overrides)
    registered = []
    try:
        if policies is not None:
            names = []
            for p in policies:
                if isinstance(p, str):
                    names.append(p)
                    continue
                if isinstance(p, tuple) and len(p) == 2 and isinstance(p[0], str) and callable(p[1]):
                    name, fn = p
                elif callable(p):
                    name, fn = getattr(p, "__name__", "policy"), p
                else:
                    raise TypeError("policies: each entry must be a name, a callable or a (name, callable) pair, not %r" % (p,))
                _explore.register_policy(name, fn)
                registered.append(name)
                names.append("callback:" + name)
            if not names:
                raise ValueError("policies: must name at least one policy")
            overrides.append("policies=[" + ",".join(names) + "]")
        if episodes and not out_dir:
            raise ValueError("episodes: needs out_dir")
        text = _explore.run_evaluation(cfg.path, overrides, split, os.fspath(out_dir) if out_dir else "", bool(episodes),
                                       _threads(threads))
        return json.loads(text)
    finally:
        for name in registered:
            _explore.unregister_policy(name)


def train(config, out_dir=None, resume=None, threads=None, verbose=False):
    """Runs explore train: writes model.bin, dataset.bin, training.json into out_dir (a new run), or
    continues the run in `resume`. Returns {"model": path, "best_iteration": k, "iterations": [...]}.
    The GIL is released while it trains, so other Python threads keep running."""
    if (out_dir is None) == (resume is None):
        raise ValueError("train: give out_dir (a new run) or resume (a run folder to continue)")
    if resume is not None:
        if config is not None:
            raise ValueError("train: a resumed run uses its own config.json; pass config=None")
        return _explore.run_training("", [], "", os.fspath(resume), _threads(threads), bool(verbose))
    cfg = _as_config(config)
    return _explore.run_training(cfg.path, cfg.overrides, os.fspath(out_dir), "", _threads(threads), bool(verbose))


class Planner:
    """The online next-best-view planner (explore::Planner, docs/API.md) with numpy in and out.

    Poses are (x, y, heading) in 2D and (x, y, z, heading, pitch[, roll]) in 3D, in metres and radians."""

    def __init__(self, config):
        cfg = _as_config(config)
        self._impl = _explore.Planner.from_config(cfg.path, cfg.overrides)

    def integrate_scan(self, angles, ranges, pose):
        """A 2D laser scan: ray i at heading + angles[i] returned ranges[i] metres (inf/nan: no return)."""
        self._impl.integrate_scan(angles, ranges, pose)

    def integrate_depth(self, depth, pose):
        """A float32 (height, width) depth image of the configured camera (z-depth in metres, 0 = none)."""
        self._impl.integrate_depth(depth, pose)

    def integrate_points(self, points, pose):
        """An (n, 3) point cloud in the sensor's body frame (x forward, y left, z up)."""
        self._impl.integrate_points(points, pose)

    def set_belief(self, data, resolution, origin=(0.0, 0.0)):
        """A map built elsewhere: an int8 (height, width) array in nav_msgs/OccupancyGrid semantics (row 0
        at the smallest y, -1 unknown, 0-100 occupancy), its resolution and lower-left origin."""
        self._impl.set_belief(data, float(resolution), float(origin[0]), float(origin[1]))

    def set_candidates(self, poses):
        self._impl.set_candidates(poses)

    def sample_candidates(self, count, seed):
        """Draws `count` candidates in the known free space from `seed`; returns them (n, 3|6)."""
        return self._impl.sample_candidates(count, seed)

    def candidates(self):
        return self._impl.candidates()

    def mark_visited(self, index):
        self._impl.mark_visited(index)

    def next_view(self, current_pose, budget_left, steps_left):
        """{"index", "pose", "route", "policy", "feasible", "scores", "metrics"}: the chosen candidate (-1:
        none is feasible), the route the budget was priced with (poses from the robot to the view: two with
        straight-line travel, the cells of a route on the planner's belief with travel.known: belief), and
        per candidate its feasibility, the policy's score and the registered metrics (columns named by
        explore.metric_names)."""
        return self._impl.next_view(current_pose, float(budget_left), int(steps_left))

    def belief(self):
        """The belief's occupancy probabilities, a read-only float32 view without a copy: (height, width)
        in 2D, (depth, height, width) in 3D, row y = 0 first. It follows later updates."""
        return self._impl.belief()

    @property
    def policy(self):
        return self._impl.policy
