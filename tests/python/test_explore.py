"""The Python module (docs/PYTHON.md): Env reproduces explore eval bit for bit, callables are evaluated
as built-in policies are, the belief view is zero-copy, train releases the GIL, and bad input raises
an exception naming the field. Run by ctest (Python.pytest) with build/python on PYTHONPATH."""
import os
import threading
import time

import numpy as np
import pytest

import explore

SOURCE = os.environ.get("EXPLORE_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
QUICKSTART = os.path.join(SOURCE, "configs", "quickstart.yaml")
# Small and quick: 2 worlds x 2 node sets of the quickstart preset (2D, 200 x 200, |A| = 150, T = 20).
SMALL = {"eval.worlds": 2, "eval.node_sets": 2, "threads": 2}
HEURISTICS = ["average_entropy", "occlusion_aware", "unobserved_voxel", "rear_side_voxel", "rear_side_entropy",
              "proximity_count"]

TRAIN_YAML = """seed: 5
budget: 150
horizon: 8
nodes: 40
world: {generator: block_world, width: 60, height: 60}
sensor: {range: 20, rays: 32}
train:
  iterations: 3
  points_per_iteration: 40
  worlds: 2
  node_sets: 3
  validation_worlds: 1
  validation_node_sets: 2
  forest: {trees: 8}
"""


def rollout(env, instance, choose):
    obs, info = env.reset(options={"instance": instance})
    while True:
        obs, reward, terminated, truncated, info = env.step(choose(obs, info))
        if terminated or truncated:
            return env.total_reward


def test_env_rollouts_reproduce_explore_eval_bit_for_bit():
    cfg = explore.load_config(QUICKSTART, overrides=SMALL)
    policies = HEURISTICS + ["random", "oracle"]
    results = explore.evaluate(cfg, policies)
    env = explore.Env(cfg, features=False)
    assert env.instance_count == 4
    for name in policies:
        expected = results["policies"][name]["final_per_instance"]
        got = [rollout(env, i, lambda obs, info: env.expert_action(name)) for i in range(env.instance_count)]
        assert got == expected, name  # exact: the same states, seeds and additions


def test_a_python_callable_gives_the_same_numbers_through_evaluate_and_env():
    cfg = explore.load_config(QUICKSTART, overrides=SMALL)
    seen = []

    def greedy_on_features(obs, info):
        # The largest unobserved_voxel feature (column 2) per metre of travel, among the feasible nodes.
        f = obs["features"]
        score = np.where(info["action_mask"] == 1, f[:, 2] - 0.5 * f[:, 6], -np.inf)
        seen.append(obs["belief"].shape)
        return int(np.argmax(score))

    results = explore.evaluate(cfg, ["average_entropy", greedy_on_features])
    assert "callback:greedy_on_features" in results["policies"]
    expected = results["policies"]["callback:greedy_on_features"]["final_per_instance"]
    env = explore.Env(cfg)
    got = [rollout(env, i, greedy_on_features) for i in range(env.instance_count)]
    assert got == expected
    assert seen and all(s == (200, 200) for s in seen)
    # The paired comparison against the built-in heuristic is part of the results, as for any policy.
    assert results["policies"]["callback:greedy_on_features"]["final"]["mean"] > 0


def test_a_failing_or_wrong_callable_raises_naming_the_policy():
    cfg = explore.load_config(QUICKSTART, overrides=SMALL)

    def broken(obs, info):
        raise KeyError("no such thing")

    with pytest.raises(RuntimeError, match="callback:broken"):
        explore.evaluate(cfg, [broken])

    def visited(obs, info):
        return 0  # the start node is always visited

    with pytest.raises(ValueError, match="callback:visited: chose node 0, which is not feasible"):
        explore.evaluate(cfg, [visited])


def test_an_evaluation_with_a_callable_keeps_no_instances_to_resume_from(tmp_path):
    # A callable's code cannot be fingerprinted, so an interrupted evaluation with one must not leave
    # instances that a run with a changed callable would reuse.
    cfg = explore.load_config(QUICKSTART, overrides=SMALL)
    calls = []

    def tires(obs, info):
        calls.append(1)
        if len(calls) > 30:  # after a few instances have finished
            raise KeyError("interrupted")
        return int(np.argmax(info["action_mask"]))

    with pytest.raises(RuntimeError, match="callback:tires"):
        explore.evaluate(cfg, ["random", tires], out_dir=str(tmp_path / "run"), threads=1)
    assert not (tmp_path / "run" / "eval_checkpoint").exists()


def test_the_belief_view_is_zero_copy_and_follows_the_episode():
    env = explore.Env(explore.load_config(QUICKSTART, overrides=SMALL))
    obs, info = env.reset(options={"instance": 1})
    belief = obs["belief"]
    assert belief.dtype == np.float32 and not belief.flags.writeable and not belief.flags.owndata
    with pytest.raises(ValueError):
        belief[0, 0] = 0.5
    before = belief.copy()
    env.step(int(np.flatnonzero(info["action_mask"])[-1]))
    assert not np.array_equal(before, belief), "the same array sees the step's update"
    # A view of an earlier episode stays readable after a reset (it holds that episode).
    kept = belief.copy()
    env.reset(options={"instance": 0})
    assert np.array_equal(kept, belief)
    # Features: one row per node, zero for infeasible ones, in [0, 1] for the normalised gains.
    obs, info = env.reset(options={"instance": 0})
    f = obs["features"]
    assert f.shape == (len(obs["candidates"]), len(explore.feature_names))
    assert np.all(f[info["action_mask"] == 0] == 0)
    assert np.all((f[:, :6] >= 0) & (f[:, :6] <= 1))


def test_oracle_labels_and_marginal_coverage_are_consistent():
    env = explore.Env(explore.load_config(QUICKSTART, overrides=SMALL), oracle_q=True)
    obs, info = env.reset(options={"instance": 2})
    q, gain, mask = info["oracle_q"], info["marginal_coverage"], info["action_mask"]
    assert np.all(np.isnan(q[mask == 0])) and not np.any(np.isnan(q[mask == 1]))
    # Q counts the action's own coverage and then the oracle's roll-out: never less than the action alone.
    assert np.all(q[mask == 1] >= gain[mask == 1] - 1e-12)
    a = int(np.argmax(np.where(mask == 1, gain, -1)))
    _, reward, _, _, _ = env.step(a)
    assert reward == gain[a]


def test_a_model_predicts_what_the_learned_policy_chooses_and_train_releases_the_gil(tmp_path):
    config = tmp_path / "train.yaml"
    config.write_text(TRAIN_YAML)
    ticks = [0]
    done = threading.Event()

    def count():
        while not done.is_set():
            ticks[0] += 1
            time.sleep(0.001)

    counter = threading.Thread(target=count)
    counter.start()
    t0 = time.time()
    try:
        out = explore.train(str(config), out_dir=str(tmp_path / "run"))
    finally:
        done.set()
        counter.join()
    wall = time.time() - t0
    assert os.path.exists(out["model"]) and len(out["iterations"]) == 3
    # A thread that needs the GIL every millisecond kept running while train ran (with the GIL held it
    # could not tick at all; the bound is loose for a loaded machine, where each sleep takes longer).
    assert ticks[0] > max(10, 0.02 * wall * 1000), (ticks[0], wall)
    model = explore.load_model(out["model"])
    assert model.kind == explore.load_config(str(config)).resolved["train"]["regressor"]
    env = explore.Env(str(config))
    obs, info = env.reset(options={"instance": 0})
    for _ in range(3):
        q = model.predict(obs["features"])
        mine = int(np.argmax(np.where(info["action_mask"] == 1, q, -np.inf)))  # ties: the lowest index, as in C++
        assert mine == env.expert_action("explore:" + out["model"])
        obs, _, terminated, truncated, info = env.step(mine)
        if terminated or truncated:
            break
    # Resuming the finished run trains nothing.
    assert explore.train(None, resume=str(tmp_path / "run"))["already_finished"]


def test_the_planner_takes_numpy_maps_and_scans():
    # A 2D planner on the quickstart grid (200 x 200 cells of 1 m).
    planner = explore.Planner(explore.load_config(QUICKSTART))
    belief = planner.belief()
    assert belief.shape == (200, 200) and not belief.flags.owndata
    before = belief.copy()
    angles = np.linspace(-np.pi / 2, np.pi / 2, 91)
    planner.integrate_scan(angles, np.full(91, 15.0), (100.0, 100.0, 0.0))
    assert not np.array_equal(before, belief), "the view follows the planner's belief"
    cands = planner.sample_candidates(30, seed=3)
    assert cands.shape == (30, 3)
    v = planner.next_view((100.0, 100.0, 0.0), budget_left=500.0, steps_left=10)
    assert 0 <= v["index"] < 30 and v["feasible"][v["index"]] == 1
    assert v["metrics"].shape == (30, len(explore.metric_names)) and v["scores"].shape == (30,)
    assert explore.metric_names[:2] == ["average_entropy", "occlusion_aware"]
    assert v["route"].shape == (2, 3)  # straight-line travel: the robot, then the view
    assert tuple(v["route"][0]) == (100.0, 100.0, 0.0) and np.array_equal(v["route"][1], v["pose"])
    # Travel planned on the planner's own belief: the route runs from the robot to the view through
    # cells it does not hold occupied.
    on_belief = explore.Planner(explore.load_config(QUICKSTART, {"travel.cost": "geodesic", "travel.known": "belief"}))
    on_belief.integrate_scan(angles, np.full(91, 15.0), (100.0, 100.0, 0.0))
    on_belief.sample_candidates(30, seed=3)
    w = on_belief.next_view((100.0, 100.0, 0.0), budget_left=500.0, steps_left=10)
    assert w["route"].shape[1] == 3 and len(w["route"]) >= 2
    assert tuple(w["route"][0][:2]) == (100.0, 100.0) and np.array_equal(w["route"][-1], w["pose"])
    # An occupancy grid in ROS semantics, of another size: the planner re-bases, the old view stays valid.
    grid = np.full((50, 80), -1, dtype=np.int8)
    grid[20:30, 10:70] = 0
    planner.set_belief(grid, resolution=0.5)
    assert planner.belief().shape == (50, 80)
    assert np.array_equal(before.shape, belief.shape)
    with pytest.raises(ValueError, match="map.data: must be an int8 array"):
        planner.set_belief(grid.astype(np.float64), resolution=0.5)


def test_bad_input_raises_exceptions_naming_the_field(tmp_path):
    with pytest.raises(ValueError, match="/no/such/config.yaml"):
        explore.load_config("/no/such/config.yaml")
    with pytest.raises(ValueError, match="nodes"):
        explore.load_config(QUICKSTART, overrides={"nodes": 1})
    with pytest.raises(ValueError, match="unknown policy 'nope'"):
        explore.evaluate(explore.load_config(QUICKSTART, overrides=SMALL), ["nope"])
    with pytest.raises(TypeError, match="policies"):
        explore.evaluate(explore.load_config(QUICKSTART, overrides=SMALL), [42])
    env = explore.Env(explore.load_config(QUICKSTART, overrides=SMALL))
    with pytest.raises(RuntimeError, match="reset"):
        env.step(1)
    obs, info = env.reset(options={"instance": 0})
    with pytest.raises(ValueError, match="action: node 0 is not feasible"):
        env.step(0)
    with pytest.raises(ValueError, match="action: node 100000 is not feasible"):
        env.step(100000)
    with pytest.raises(TypeError, match="action"):
        env.step("three")
    with pytest.raises(ValueError, match="instance"):
        env.reset(options={"instance": 99})
    with pytest.raises(ValueError, match="unknown keys"):
        env.reset(options={"instanse": 1})
    with pytest.raises(ValueError, match="unknown policy"):
        env.expert_action("nope")
    planner = explore.Planner(explore.load_config(QUICKSTART))
    with pytest.raises(ValueError, match="scan: angles and ranges"):
        planner.integrate_scan(np.zeros(3), np.zeros(4), (1.0, 1.0, 0.0))
    with pytest.raises(ValueError, match="pose: must have 3 numbers"):
        planner.integrate_scan(np.zeros(3), np.zeros(3), (1.0, 1.0))
    with pytest.raises(ValueError, match="candidates: must be an array of shape"):
        planner.set_candidates(np.zeros((4, 2)))
    with pytest.raises(ValueError, match="depth: a depth image needs a 3D planner|depth: must be"):
        planner.integrate_depth(np.zeros((4, 4), dtype=np.float32), (1.0, 1.0, 0.0))
    config = tmp_path / "train.yaml"
    config.write_text(TRAIN_YAML)
    out = explore.train(str(config), out_dir=str(tmp_path / "run"), threads=2)
    model = explore.load_model(out["model"])
    with pytest.raises(ValueError, match=r"features: must be a float32 array of shape \(n, 24\)"):
        model.predict(np.zeros((3, 24)))
    with pytest.raises(ValueError, match="features"):
        model.predict(np.zeros((3, 7), dtype=np.float32))
    with pytest.raises(ValueError, match="holds a training run already"):
        explore.train(str(config), out_dir=str(tmp_path / "run"))
    with pytest.raises(ValueError, match="model.bin"):
        explore.load_model(str(tmp_path / "model.bin"))


def test_the_examples_run(tmp_path):
    import subprocess
    import sys

    env = dict(os.environ)
    examples = os.path.join(SOURCE, "examples", "python")
    run = lambda *args: subprocess.run([sys.executable, *args], env=env, cwd=tmp_path, capture_output=True, text=True,
                                       timeout=300)
    r = run(os.path.join(examples, "random_policy.py"), QUICKSTART, "2")
    assert r.returncode == 0 and "mean reward" in r.stdout, r.stderr
    r = run(os.path.join(examples, "behaviour_cloning.py"), QUICKSTART, "2")
    assert r.returncode == 0 and "callback:linear_bc" in r.stdout, r.stderr
    r = run(os.path.join(examples, "plot_curves.py"), QUICKSTART, str(tmp_path / "curves.png"))
    try:
        import matplotlib  # noqa: F401
        assert r.returncode == 0 and (tmp_path / "curves.png").stat().st_size > 1000, r.stderr
    except ImportError:
        assert "matplotlib is not installed" in r.stderr


def test_to_gymnasium_wraps_the_env_with_gymnasium_spaces(monkeypatch):
    # gymnasium is not installable here: a stand-in with the parts of its API that to_gymnasium uses
    # (gymnasium.Env with reset(seed=...), spaces.Discrete, Box, Dict) checks the wrapper itself.
    import sys
    import types

    gym = types.ModuleType("gymnasium")
    spaces = types.ModuleType("gymnasium.spaces")

    class Env:
        def reset(self, *, seed=None, options=None):
            self.np_random = np.random.default_rng(seed)

    class Discrete:
        def __init__(self, n):
            self.n = n

    class Box:
        def __init__(self, low, high, shape, dtype):
            self.shape, self.dtype = tuple(shape), dtype

    class Dict(dict):
        pass

    gym.Env, gym.spaces = Env, spaces
    spaces.Discrete, spaces.Box, spaces.Dict = Discrete, Box, Dict
    monkeypatch.setitem(sys.modules, "gymnasium", gym)
    monkeypatch.setitem(sys.modules, "gymnasium.spaces", spaces)
    g = explore.to_gymnasium(explore.Env(explore.load_config(QUICKSTART, overrides=SMALL)))
    assert isinstance(g, Env) and g.action_space.n == 150
    assert g.observation_space["belief"].shape == (200, 200)
    assert g.observation_space["features"].shape == (150, len(explore.feature_names))
    obs, info = g.reset(seed=3, options={"instance": 1})
    obs, reward, terminated, truncated, info = g.step(int(np.flatnonzero(info["action_mask"])[0]))
    assert reward >= 0 and not truncated


@pytest.mark.parametrize("config, overrides", [
    ("paper3d_office_desk.yaml", {"eval.worlds": 1, "eval.node_sets": 2, "nodes": 20, "sensor.camera.stride": 16}),
    ("real2d_maps.yaml", {"eval.node_sets": 1, "nodes": 60, "horizon": 6}),
])
def test_3d_worlds_and_imported_maps_reproduce_explore_eval(config, overrides, monkeypatch):
    monkeypatch.chdir(SOURCE)  # the shipped configs name ../shared/data from the repository root
    path = os.path.join(SOURCE, "configs", config)
    if config.startswith("real2d") and not os.path.exists(os.path.join(SOURCE, "..", "shared", "data", "maps2d", "intel.pgm")):
        pytest.skip("../shared/data/maps2d is absent (the real SLAM maps): " + config + " not checked")
    cfg = explore.load_config(path, overrides=overrides)
    policies = ["unobserved_voxel", "random"]
    results = explore.evaluate(cfg, policies)
    env = explore.Env(cfg)
    for name in policies:
        got = [rollout(env, i, lambda obs, info: env.expert_action(name)) for i in range(env.instance_count)]
        assert got == results["policies"][name]["final_per_instance"], name
    obs, _ = env.reset(options={"instance": 0})
    assert obs["belief"].ndim == (3 if env.dims == 3 else 2)
    assert obs["candidates"].shape[1] == (6 if env.dims == 3 else 3)
