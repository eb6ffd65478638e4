"""Behaviour cloning of the clairvoyant oracle with numpy only, evaluated against the heuristics.

Roll in with the oracle on the training instances, label every feasible node of every visited state
with the oracle's Q (info["oracle_q"]), fit Q ~ features by least squares, and evaluate the linear
policy argmax Q against the heuristics with explore.evaluate, on the same instances and seeds as
explore eval. The labels come from worlds of another seed than the evaluated ones. This is ExpLOre's
first iteration (beta = 1) with a ridge regression; a demonstration of the API, not a tuned policy.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/behaviour_cloning.py [CONFIG] [TRAIN_INSTANCES]
"""
import os
import sys

import numpy as np

import explore

config = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "..", "configs", "quickstart.yaml")
train_instances = int(sys.argv[2]) if len(sys.argv) > 2 else 6
cfg = explore.load_config(config)

env = explore.Env(cfg.with_overrides({"seed": cfg.resolved["seed"] + 1000}), oracle_q=True)  # other worlds
X, y = [], []
for i in range(min(train_instances, env.instance_count)):
    obs, info = env.reset(options={"instance": i})
    terminated = truncated = False
    while not (terminated or truncated):
        mask = info["action_mask"] == 1
        X.append(obs["features"][mask])
        y.append(info["oracle_q"][mask])
        obs, _, terminated, truncated, info = env.step(env.expert_action("oracle"))
X, y = np.concatenate(X), np.concatenate(y)
A = np.hstack([X, np.ones((len(X), 1), dtype=np.float32)])  # with an intercept
A = A.astype(np.float64)
# Ridge: some features are nearly collinear (distance travelled and budget left).
w = np.linalg.solve(A.T @ A + 1e-3 * len(A) * np.eye(A.shape[1]), A.T @ y)
print("fitted %d weights on %d labelled nodes; largest: %s" % (
    len(w), len(y), ", ".join("%s %+.3f" % (explore.feature_names[k], w[k]) for k in np.argsort(-np.abs(w[:-1]))[:3])))


def linear_bc(obs, info):
    q = obs["features"].astype(np.float64) @ w[:-1]
    return int(np.argmax(np.where(info["action_mask"] == 1, q, -np.inf)))


results = explore.evaluate(cfg, ["average_entropy", "unobserved_voxel", "proximity_count", "random", linear_bc])
for name, p in results["policies"].items():
    print("%-30s %.4f  [%.4f, %.4f]" % (name, p["final"]["mean"], *p["final"]["ci95"]))
