"""Env.step overhead over the C++ episode step (docs/PERFORMANCE.md, "The Python Env").

On each instance, the same episode of one heuristic runs three times on one explore.Env:
  cpp       a C++ loop of Environment::policy_action and step: the episode step alone;
  cpp_obs   the same loop also building each step's observation and ground truth in C++ (the features
            of every feasible node, the action mask, the marginal coverage), as explore.Env does;
  python    through the Python API as a user runs it (env.expert_action, env.step returning obs with
            the zero-copy belief view, reward, terminated, truncated, info).
All three give the same rewards (checked). `overhead` is python / cpp_obs - 1: what Python adds to the
same work; `overhead_vs_step` is python / cpp - 1, observation included. Prints one JSON line per
repetition and the medians. Usage:
  env_overhead.py CONFIG [--policy NAME] [--instances N] [--repeats R] [--features 0|1] [--set KEY=VALUE ...]"""
import argparse
import json
import statistics
import time

import explore


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("config")
    ap.add_argument("--policy", default="average_entropy")
    ap.add_argument("--instances", type=int, default=4)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--features", type=int, default=1)
    ap.add_argument("--set", action="append", default=[])
    a = ap.parse_args()
    overrides = dict(s.split("=", 1) for s in a.set)
    env = explore.Env(explore.load_config(a.config, overrides=overrides), features=bool(a.features))
    n = min(a.instances, env.instance_count)
    overheads = []
    for r in range(a.repeats):
        cpp = cpp_obs = py = 0.0
        steps = 0
        for i in range(n):
            # The instance is built once (its views and travel costs are not part of a step); each
            # timed run starts with a reset of that instance (the start scan and the first decision's
            # gains), as an episode does.
            env.reset(options={"instance": i})

            def run_cpp():
                env._impl.reset(i)
                return env._impl.rollout(a.policy)

            def run_cpp_obs():
                env._impl.reset(i)
                return env._impl.rollout(a.policy, observe=True, features=bool(a.features))

            def run_python():
                obs, info = env.reset(options={"instance": i})
                terminated = truncated = False
                k = 0
                while not (terminated or truncated):
                    obs, reward, terminated, truncated, info = env.step(env.expert_action(a.policy))
                    k += 1
                assert not obs["belief"].flags.owndata  # the belief is a view, never a copy
                return k

            runs = [run_cpp, run_cpp_obs, run_python]
            shift = (r + i) % 3  # rotate the order: no method always runs first on a warm instance
            totals, rewards = {}, {}
            for run in runs[shift:] + runs[:shift]:
                t0 = time.perf_counter()
                k = run()
                totals[run] = time.perf_counter() - t0
                rewards[run] = env.total_reward
            assert rewards[run_cpp] == rewards[run_cpp_obs] == rewards[run_python], "the loops ran different episodes"
            steps += k
            cpp += totals[run_cpp]
            cpp_obs += totals[run_cpp_obs]
            py += totals[run_python]
        overheads.append((py / cpp_obs - 1.0, py / cpp - 1.0))
        print(json.dumps({"repeat": r, "steps": steps, "cpp_ms_per_step": 1e3 * cpp / steps,
                          "cpp_obs_ms_per_step": 1e3 * cpp_obs / steps, "python_ms_per_step": 1e3 * py / steps,
                          "overhead": py / cpp_obs - 1.0, "overhead_vs_step": py / cpp - 1.0}))
    print(json.dumps({"config": a.config, "policy": a.policy, "features": bool(a.features), "instances": n,
                      "repeats": a.repeats, "median_overhead": statistics.median(o[0] for o in overheads),
                      "median_overhead_vs_step": statistics.median(o[1] for o in overheads)}))


if __name__ == "__main__":
    main()
