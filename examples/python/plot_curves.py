"""Cumulative-reward curves of an evaluation, drawn with matplotlib (python3-matplotlib) when present.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/plot_curves.py [CONFIG] [OUT.png]
"""
import os
import sys

import explore

config = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "..", "configs", "quickstart.yaml")
out = sys.argv[2] if len(sys.argv) > 2 else "curves.png"
results = explore.evaluate(explore.load_config(config), ["average_entropy", "occlusion_aware", "unobserved_voxel",
                                                         "proximity_count", "random", "oracle"])
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.exit("plot_curves: matplotlib is not installed (apt install python3-matplotlib); results: %s" % {
        name: round(p["final"]["mean"], 4) for name, p in results["policies"].items()})
fig, ax = plt.subplots(figsize=(6, 4))
for name, p in results["policies"].items():
    steps = range(1, len(p["per_step"]) + 1)
    ax.plot(steps, p["per_step"], label=name)
    low, high = zip(*p["per_step_ci95"])
    ax.fill_between(steps, low, high, alpha=0.15)
ax.set_xlabel("step")
ax.set_ylabel("cumulative reward (share of F(V))")
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(out, dpi=120)
print("plot_curves: wrote", out)
