"""A figure with matplotlib: α(t) and the trajectory to the impact of the two presets.

    python examples/python/figure.py [OUT.png]

Writes tumble-python.png (or OUT.png); says so and exits cleanly if matplotlib is missing.
"""

import sys

import tumble

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("matplotlib is not installed: no figure")
    sys.exit(0)

out = sys.argv[1] if len(sys.argv) > 1 else "tumble-python.png"
fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4))
for name in tumble.presets():
    run = tumble.run(name)
    s = run.series
    label = f"{name} ({run.summary['mode']['kind']})"
    left.plot(s["t_s"], s["alpha_deg"], label=label)
    # The presets run on past ground contact; the trajectory stops at the impact.
    above = s["altitude_m"] >= 0
    (line,) = right.plot(s["x_m"][above] / 1000, s["altitude_m"][above] / 1000, label=label)
    impact = run.summary["impact"]
    if impact:
        right.plot(impact["x_m"] / 1000, 0, "x", color=line.get_color())
left.set(xlabel="t (s)", ylabel="α (deg, unwrapped)", title="angle of attack")
right.set(xlabel="X (km)", ylabel="altitude (km)", title="trajectory")
right.axhline(0, color="grey", lw=0.5)
left.legend()
fig.tight_layout()
fig.savefig(out, dpi=100)
print("wrote", out)
