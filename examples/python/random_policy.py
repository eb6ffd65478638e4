"""A random policy through explore.Env: the Gymnasium loop, with the feasibility mask.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/random_policy.py [CONFIG] [EPISODES]
"""
import os
import sys

import explore

config = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "..", "configs", "quickstart.yaml")
episodes = int(sys.argv[2]) if len(sys.argv) > 2 else 5

env = explore.Env(config, features=False)
totals = []
for episode in range(episodes):
    obs, info = env.reset(seed=episode)  # an instance drawn from the seed; options={"instance": i} picks one
    terminated = truncated = False
    while not (terminated or truncated):
        action = env.action_space.sample(mask=info["action_mask"])
        obs, reward, terminated, truncated, info = env.step(action)
    totals.append(env.total_reward)
    print("episode %d: instance %d, %d steps, reward %.4f" % (episode, info["instance"], obs["step"], env.total_reward))
print("mean reward %.4f over %d episodes" % (sum(totals) / len(totals), len(totals)))
