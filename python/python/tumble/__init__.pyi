"""Type stubs for tumble: runs, sweeps, fall-mode maps and dispersions of falling rockets, stages
and debris."""

import os
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple, Union, final

import numpy as np
import numpy.typing as npt

DEFAULT_PRESET: str
"""The preset a call uses when given none: ``"ariane5-frm"``."""

MAX_RUNS: int
"""Most runs one sweep or map may ask for."""

_Value = Union[float, int, bool, str, None]
_Set = Union[Mapping[str, _Value], Sequence[str], None]
_Preset = Union["Inputs", str, "os.PathLike[str]", None]
_Numbers = Union[str, Sequence[float]]

class InputError(ValueError):
    """Bad input: an unknown key or preset, a value that breaks its key's rule, a file that
    does not parse. The message is the command line's, naming the key or file."""

class RunError(RuntimeError):
    """A run that failed: it diverged or ran out of its step budget. The message says when and
    why, as the command line does."""

def presets() -> Dict[str, str]:
    """The embedded presets: name → description, in the order ``tumble presets`` lists them."""

def keys() -> Dict[str, Dict[str, str]]:
    """Every preset key ``with_values`` and ``set=`` accept: key → {"label", "unit", "rule"}."""

@final
class Inputs:
    """The inputs of one run: a preset with any overrides, always valid."""

    @staticmethod
    def load(name_or_path: Union[str, "os.PathLike[str]"]) -> "Inputs":
        """An embedded preset by name or a preset file by path; InputError if there is none
        or it breaks a rule."""
    def with_values(self, values: Union[Mapping[str, _Value], Sequence[str]]) -> "Inputs":
        """A copy with some keys changed, e.g. ``{"rocket.mass_kg": 5000}``, checked like
        ``--set`` (all or nothing); ``None`` unsets an optional key."""
    def to_dict(self) -> Dict[str, Any]:
        """The inputs as a nested dict in the shape of a preset file."""
    def to_toml(self) -> str:
        """The inputs as preset TOML, which ``Inputs.load`` reads back."""
    @property
    def name(self) -> str:
        """The preset's name."""
    @property
    def description(self) -> str:
        """The preset's description."""
    def __getitem__(self, key: str, /) -> Union[float, bool, str, None]:
        """The value of a key (KeyError for an unknown one)."""
    def __eq__(self, other: object, /) -> bool: ...

@final
class Run:
    """The result of one run: its summary, time series and events."""

    @property
    def summary(self) -> Dict[str, Any]:
        """The summary, equal to ``tumble run --format json``."""
    @property
    def series(self) -> Dict[str, npt.NDArray[np.float64]]:
        """The time series as float64 arrays named like the CSV's columns: ``t_s``,
        ``alpha_deg``, ``alpha_rate_deg_s``, ``alpha_acc_rad_s2``, ``speed_m_s``,
        ``gamma_deg``, ``x_m``, ``altitude_m``."""
    @property
    def events(self) -> List[Dict[str, Any]]:
        """The events in time order: ``kind`` (``"moment_zero"``, ``"turning_point"``,
        ``"impact"``) and the state there under the series' column names."""
    @property
    def inputs(self) -> Inputs:
        """The inputs this run ran with."""
    def to_pandas(self) -> Any:
        """The time series as a pandas DataFrame (needs pandas)."""

def run(inputs_or_preset: _Preset = None, set: _Set = None) -> Run:
    """Runs a preset (default ``ariane5-frm``) or ``Inputs`` with ``set=`` overrides, off the
    GIL; Ctrl-C cancels it. InputError for bad input, RunError when the run diverges."""

@final
class Sweep:
    """The rows of a sweep, one per run in the order of the values (then model, then root)."""

    @property
    def rows(self) -> List[Dict[str, Any]]:
        """The rows, equal to ``tumble sweep --format json``."""
    @property
    def param(self) -> str:
        """The swept key."""
    @property
    def failed(self) -> int:
        """How many runs failed (their rows carry ``error``)."""
    def to_pandas(self) -> Any:
        """The rows as a DataFrame with the columns of ``tumble sweep --format csv``."""
    def __len__(self) -> int: ...

def sweep(
    inputs_or_preset: _Preset = None,
    *,
    param: str,
    values: Optional[_Numbers] = None,
    range: Union[str, Tuple[float, float, float], None] = None,
    roots: Union[str, Sequence[str], None] = None,
    models: Union[str, Sequence[str], None] = None,
    set: _Set = None,
) -> Sweep:
    """Sweeps one numeric key over ``values`` or ``range`` (STOP included) for each root and
    model, on all cores off the GIL; Ctrl-C cancels. InputError for bad options."""

@final
class Map:
    """The fall mode over a grid of two inputs."""

    @property
    def cells(self) -> List[Dict[str, Any]]:
        """The cells, x fastest, equal to the ``cells`` of ``tumble map --format json``."""
    @property
    def x(self) -> Dict[str, Any]:
        """The horizontal axis: ``{"param": key, "values": [...]}``."""
    @property
    def y(self) -> Dict[str, Any]:
        """The vertical axis: ``{"param": key, "values": [...]}``."""
    def to_pandas(self) -> Any:
        """The cells as a DataFrame with the columns of ``tumble map --format csv``."""
    def __len__(self) -> int: ...

def map(
    inputs_or_preset: _Preset = None,
    *,
    x: str,
    xs: _Numbers,
    y: str,
    ys: _Numbers,
    set: _Set = None,
) -> Map:
    """Maps the fall mode over ``x`` × ``y`` beside the pendulum picture's prediction, on all
    cores off the GIL; Ctrl-C cancels. InputError for bad options."""

_Dist = Union[str, Mapping[str, Union[float, int, str]]]

@final
class Dispersion:
    """The result of a dispersion run: its summary and one record per sample."""

    @property
    def summary(self) -> Dict[str, Any]:
        """The summary, equal to ``tumble mc --format json``."""
    @property
    def records(self) -> Any:
        """The records as a ``pyarrow.Table``, equal to ``pyarrow.parquet.read_table`` of the
        file ``tumble mc --out FILE.parquet`` writes (ImportError without pyarrow)."""
    def to_pandas(self) -> Any:
        """The records as a pandas DataFrame (needs pyarrow and pandas)."""
    def __arrow_c_stream__(self, requested_schema: Optional[object] = None) -> object:
        """The records as an Arrow C stream capsule (the Arrow PyCapsule interface)."""
    def __len__(self) -> int: ...

def mc(
    preset: Union[str, "os.PathLike[str]", None] = None,
    *,
    set: _Set = None,
    disperse: Union[Mapping[str, _Dist], Sequence[str], None] = None,
    samples: Optional[int] = None,
    seed: Optional[int] = None,
    shard: Optional[str] = None,
) -> Dispersion:
    """A dispersion (Monte Carlo) run of a preset with the options of ``tumble mc``, on all
    cores off the GIL; Ctrl-C cancels. InputError for bad options."""
