"""A first run: the Ariane 5 tumbling case, its fall mode, impact and time series.

    python examples/python/first_run.py
"""

import tumble

print("presets:", ", ".join(tumble.presets()))

run = tumble.run("ariane5-frm")
s = run.summary
print(f"fall mode {s['mode']['kind']}, max |α̈| {s['alpha_acc_max_rad_s2']:.4f} rad/s²")
if s["impact"]:
    i = s["impact"]
    print(f"impact at t = {i['time_s']:.2f} s, X = {i['x_m']:.0f} m, {i['speed_m_s']:.1f} m/s")

# The same body starting at 5°: inputs change like --set, checked the same way.
inputs = tumble.Inputs.load("ariane5-frm").with_values({"initial.alpha_deg": 5})
print("α₀ = 5°:", tumble.run(inputs).summary["mode"]["kind"])

t, alpha = run.series["t_s"], run.series["alpha_deg"]
print(f"{len(t)} points; α goes from {alpha[0]:.0f}° to {alpha[-1]:.0f}° (unwrapped)")
print("first events:", [(e["kind"], round(e["t_s"], 2)) for e in run.events[:3]])

try:
    tumble.run(set={"rocket.mass_kg": -1})
except tumble.InputError as e:
    print("refused:", e)
