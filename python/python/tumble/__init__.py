"""How a rocket, a spent stage or debris falls once its engines stop.

``tumble`` runs the model of the ``tumble`` command line from Python: ``run`` one preset,
``sweep`` one input over many values, ``map`` the fall mode over two inputs, ``mc`` a
dispersion (Monte Carlo) run whose records come as a ``pyarrow.Table``. Inputs are checked
as ``--set`` checks them and errors carry the command line's messages: ``InputError`` (a
``ValueError``) for bad input, ``RunError`` (a ``RuntimeError``) for a run that diverged.
Solves release the GIL, sweeps and maps use every core, and Ctrl-C cancels a call within one
solver step.

>>> import tumble
>>> run = tumble.run("ariane5-om", set={"initial.alpha_deg": 20})
>>> run.summary["mode"]["kind"]
'OM'
"""

from ._tumble import (
    DEFAULT_PRESET,
    MAX_RUNS,
    Dispersion,
    InputError,
    Inputs,
    Map,
    Run,
    RunError,
    Sweep,
    keys,
    map,
    mc,
    presets,
    run,
    sweep,
)

__all__ = [
    "DEFAULT_PRESET",
    "MAX_RUNS",
    "Dispersion",
    "InputError",
    "Inputs",
    "Map",
    "Run",
    "RunError",
    "Sweep",
    "keys",
    "map",
    "mc",
    "presets",
    "run",
    "sweep",
]
