"""A dispersion into pyarrow: 2000 samples drawn around a preset, their summary, and the
records as a pyarrow.Table, grouped by fall mode; the impact-X histogram by mode if
matplotlib is installed.

    python examples/python/dispersion.py [OUT.png]

Writes tumble-dispersion.png (or OUT.png) when matplotlib is there; needs pyarrow for the
records and says so without it.
"""

import sys

import tumble

d = tumble.mc("ariane5-frm", samples=2000, seed=1,
              disperse={"initial.alpha_deg": {"dist": "uniform", "min": 40, "max": 140}})
s = d.summary
print(f"{s['samples']} samples of {s['preset']}, {s['failed']} failed, "
      f"{s['not_landed']} not landed")
for mode, share in s["modes"].items():
    if share["count"]:
        lo, hi = share["ci95"]
        print(f"  {mode:>12}: {share['probability']:.3f} (95 % CI {lo:.3f} to {hi:.3f})")
x = s["impact"]["x_m"]
print(f"impact X: median {x['quantiles']['0.5'] / 1000:.1f} km, "
      f"99 % of impacts below {x['quantiles']['0.99'] / 1000:.1f} km")

try:
    import pyarrow.compute as pc
except ImportError:
    print("pyarrow is not installed: no records")
    sys.exit(0)

records = d.records  # a pyarrow.Table, the columns of `tumble mc --out FILE.parquet`
print(records.schema.metadata[b"tumble.keys"].decode())
by_mode = records.group_by("mode").aggregate([("impact_x_m", "mean"), ("sample", "count")])
for row in by_mode.sort_by("mode").to_pylist():
    print(f"  {row['mode']:>12}: {row['sample_count']} samples, "
          f"mean impact X {row['impact_x_m_mean'] / 1000:.2f} km")
frm = records.filter(pc.equal(records["mode"], "FRM"))
print(f"FRM: {frm.num_rows} samples, initial alpha from "
      f"{pc.min(frm['initial.alpha_deg']).as_py():.1f} to "
      f"{pc.max(frm['initial.alpha_deg']).as_py():.1f} deg")

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("matplotlib is not installed: no figure")
    sys.exit(0)

out = sys.argv[1] if len(sys.argv) > 1 else "tumble-dispersion.png"
fig, ax = plt.subplots(figsize=(7, 4))
for mode in records["mode"].unique().to_pylist():
    if mode is None:
        continue
    rows = records.filter(pc.equal(records["mode"], mode))
    xs = [v / 1000 for v in rows["impact_x_m"].to_pylist() if v is not None]
    ax.hist(xs, bins=40, alpha=0.6, label=f"{mode} ({len(xs)})")
ax.set(xlabel="impact X (km)", ylabel="samples", title="impact X by fall mode")
ax.legend()
fig.tight_layout()
fig.savefig(out, dpi=100)
print("wrote", out)
