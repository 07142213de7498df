"""A sweep into pandas: the fall mode and impact over the initial angle of attack, both roots.

    python examples/python/sweep_pandas.py
"""

import tumble

sweep = tumble.sweep("ariane5-frm", param="initial.alpha_deg", range="0:90:10", roots=["plus", "minus"])
try:
    frame = sweep.to_pandas()
except ImportError:
    print("pandas is not installed; the rows as dicts:")
    for row in sweep.rows:
        print(row["value"], row["root"], row["summary"]["mode"]["kind"])
else:
    print(frame[["value", "root", "mode", "period_s", "impact_x_m"]].to_string(index=False))
    print()
    print(frame.pivot(index="value", columns="root", values="mode"))
