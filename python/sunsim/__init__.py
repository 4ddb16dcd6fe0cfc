"""sunsim — the Sun-acquisition ADCS simulator's C++ library from Python.

The same config gate, models and numbers as the ``sunsim`` command line, with NumPy in and out:

* :func:`load_config` — a validated run configuration (errors: :class:`ConfigError`, the CLI's messages);
* :func:`run` — one run; a :class:`Result` with every CSV column as a float64 array, the summary, ``to_pandas()``;
* :class:`Controller` — flight software written in Python, flown by :func:`run` (the plant enforces the limits);
* calculators vectorised with NumPy broadcasting: :func:`igrf`, :func:`sun`, :func:`propagate`;
* :func:`campaign` — a Monte Carlo campaign or sweep on all cores (``sunsim campaign``): the cases table as a
  pandas DataFrame and the statistics; per case (for a cluster): :func:`campaign_case`, :func:`campaign_tables`.

Units follow the CSV and the JSON: every array and key carries its unit in its name (``point_err_deg``,
``Omega_rw_x_rpm``, ``b_b_x_nT``); what has no unit suffix is SI. The GIL is released while C++ runs, so runs in
several threads run in parallel; Ctrl-C interrupts a run with ``KeyboardInterrupt``.
"""
from __future__ import annotations

import json
import math
import os
import sys
import time
import warnings
from pathlib import Path
from typing import Any, Callable, Dict, Iterable, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _core
from ._core import CaseResult, ConfigError, DataError, NumericalError, OutputError, Readings

__all__ = [
    "__version__", "DATA_DIR", "CONFIGS_DIR", "CSV_COLUMNS", "ConfigError", "DataError", "NumericalError",
    "OutputError", "Config", "Result", "Readings", "Commands", "Controller", "IgrfModel", "load_config", "run",
    "igrf", "load_igrf", "sun", "propagate", "Campaign", "CaseResult", "load_campaign", "campaign",
    "campaign_config", "campaign_case", "campaign_tables",
]

#: The version of the C++ core, the same text as ``sunsim --version`` prints after "sunsim ".
__version__: str = _core.__version__
#: The coefficient tables shipped with the package (igrf13coeffs.txt, igrf14coeffs.txt).
DATA_DIR: Path = Path(__file__).resolve().parent / "data"
#: The shipped run configs (case4000.json, case6000.json, case4000_env.json).
CONFIGS_DIR: Path = Path(__file__).resolve().parent / "configs"
#: The CSV's column names, in order; :class:`Result` holds one array per name.
CSV_COLUMNS: Tuple[str, ...] = tuple(_core.csv_columns)

PathLike = Union[str, "os.PathLike[str]"]


class IgrfModel:
    """A loaded IGRF coefficient table (``igrf13``/``igrf14`` by name, or a path to a table in that layout)."""

    def __init__(self, model: Union[str, PathLike] = "igrf13") -> None:
        name = os.fspath(model)
        path = DATA_DIR / f"{name}coeffs.txt" if name in ("igrf13", "igrf14") else Path(name)
        self._m = _core.IgrfModel.load(str(path))

    @property
    def source(self) -> str:
        """The table's path."""
        return self._m.source

    @property
    def first_epoch(self) -> float:
        """The first epoch (decimal year)."""
        return self._m.first_epoch

    @property
    def max_date(self) -> float:
        """The latest accepted date (decimal year): 2030.0 for IGRF-13."""
        return self._m.max_date

    @property
    def sv_end(self) -> float:
        """The end of the secular-variation interval (decimal year); later dates are extrapolated."""
        return self._m.sv_end

    def __repr__(self) -> str:
        return f"IgrfModel({self.source!r})"


def load_igrf(model: Union[str, PathLike] = "igrf13") -> IgrfModel:
    """Loads a coefficient table once, to pass to :func:`igrf` as ``model=`` in a loop."""
    return IgrfModel(model)


class Config:
    """A validated run configuration: the config after defaults and overrides, checked by the same gate as
    ``sunsim run`` (keys, ranges, and the run's dates against the IGRF table). Made by :func:`load_config`."""

    def __init__(self, rc: Any, igrf_model: Any, origin: str) -> None:
        self._rc = rc
        self._igrf = igrf_model
        self.origin = origin  #: where it came from (a path, or "<dict>"), as messages name it

    @property
    def name(self) -> str:
        """The run's name."""
        return self._rc.name

    @property
    def duration_s(self) -> float:
        """The simulated duration, s."""
        return self._rc.duration_s

    @property
    def resolved_json(self) -> str:
        """The resolved config as JSON text (what ``sunsim run`` writes as ``<name>.config.json``)."""
        return self._rc.resolved_json

    @property
    def resolved(self) -> Dict[str, Any]:
        """The resolved config as a dict (a fresh copy: edit it and pass it to :func:`load_config`)."""
        return json.loads(self._rc.resolved_json)

    def __reduce__(self):  # picklable (dask): rebuilt from its resolved JSON
        return (_config_from_json, (self._rc.resolved_json, self.origin))

    def __repr__(self) -> str:
        return f"<sunsim.Config {self.name!r} from {self.origin}, {self.duration_s:g} s>"


def _config_from_json(text: str, origin: str) -> Config:
    return _finish_config(_core.parse_run_config(text, origin, [], str(DATA_DIR)), origin)


def _finish_config(rc: Any, origin: str) -> Config:
    model = _core.IgrfModel.load(rc.igrf_coeffs)
    warning = _core.check_run_dates(rc, model, origin)
    if warning:
        warnings.warn(f"sunsim: {warning}", stacklevel=3)
    return Config(rc, model, origin)


def _override_list(overrides: Union[None, Mapping[str, Any], Iterable[str]]) -> list:
    if overrides is None:
        return []
    if isinstance(overrides, Mapping):
        out = []
        for key, value in overrides.items():
            if not isinstance(key, str):
                raise TypeError(f"load_config: override keys are key paths (str), got {key!r}")
            out.append(f"{key}={json.dumps(value)}")
        return out
    if isinstance(overrides, str):
        raise TypeError("load_config: overrides is a dict {'key.path': value} or a list of 'key.path=value' texts")
    out = list(overrides)
    for item in out:
        if not isinstance(item, str):
            raise TypeError(f"load_config: an override text must be 'key.path=value', got {item!r}")
    return out


def load_config(path_or_dict: Union[PathLike, Mapping[str, Any], Config],
                overrides: Union[None, Mapping[str, Any], Iterable[str]] = None) -> Config:
    """A validated run configuration.

    Args:
        path_or_dict: a JSON config file (as ``sunsim run --config``), a dict with the same keys, or a
            :class:`Config` (its resolved config, to which ``overrides`` apply).
        overrides: ``{"key.path": value}`` (each value as JSON, like ``--set key.path=value``) or a list of
            ``"key.path=value"`` texts.

    Raises:
        ConfigError: (a ``ValueError``) a bad or unknown key, a value out of range, a run outside the IGRF
            table's dates; the message is the CLI's (key path, value, allowed range).
        TypeError: ``path_or_dict`` or ``overrides`` of the wrong type.
    """
    sets = _override_list(overrides)
    if isinstance(path_or_dict, Config):
        return _finish_config(_core.parse_run_config(path_or_dict.resolved_json, path_or_dict.origin, sets,
                                                     str(DATA_DIR)), path_or_dict.origin)
    if isinstance(path_or_dict, Mapping):
        try:
            text = json.dumps(path_or_dict, allow_nan=False)
        except (TypeError, ValueError) as e:
            raise ConfigError(f"<dict>: not a JSON config: {e}") from None
        return _finish_config(_core.parse_run_config(text, "<dict>", sets, str(DATA_DIR)), "<dict>")
    if isinstance(path_or_dict, (str, os.PathLike)):
        path = os.fspath(path_or_dict)
        return _finish_config(_core.load_run_config(path, sets, str(DATA_DIR)), path)
    raise TypeError("load_config: expected a path, a dict or a sunsim.Config, got "
                    f"{type(path_or_dict).__name__}")


class Result:
    """One run's output: every CSV column as a float64 array (``result.point_err_deg``, ``result["t_s"]``),
    ``t`` (= ``t_s``), the summary dict (the summary JSON's keys), and :meth:`to_pandas`."""

    def __init__(self, columns: Dict[str, np.ndarray], summary: Dict[str, Any], config: Dict[str, Any],
                 controller_calls: int, wall_s: float) -> None:
        self.columns = columns  #: name -> array, in CSV order
        self.summary = summary  #: the summary JSON as a dict
        self.config = config    #: the resolved config as a dict
        self.controller_calls = controller_calls  #: flight-software steps flown
        self.wall_s = wall_s    #: wall time of the C++ run, s

    @property
    def t(self) -> np.ndarray:
        """Time of each row, s since the epoch (the column ``t_s``)."""
        return self.columns["t_s"]

    def __getattr__(self, name: str) -> np.ndarray:
        columns = self.__dict__.get("columns")
        if columns is not None and name in columns:
            return columns[name]
        raise AttributeError(f"sunsim.Result has no column or attribute {name!r}")

    def __getitem__(self, name: str) -> np.ndarray:
        return self.columns[name]

    def __len__(self) -> int:
        return len(self.columns["t_s"])

    def __dir__(self):
        return sorted(set(super().__dir__()) | set(self.columns))

    def to_pandas(self):
        """The columns as a ``pandas.DataFrame`` (pandas is an optional dependency)."""
        try:
            import pandas as pd
        except ImportError:
            raise ImportError("Result.to_pandas needs pandas: pip install pandas") from None
        return pd.DataFrame(self.columns, copy=False)

    def __repr__(self) -> str:
        return f"<sunsim.Result {self.summary.get('name')!r}: {len(self)} rows x {len(self.columns)} columns>"


class Commands:
    """What a :class:`Controller` returns (a dict with the same keys works too): the wheel torque command
    ``tau_rw_b`` (N m, body axes) and the coil dipole command ``m_mtq_b`` (A m^2), each 3 numbers (NumPy or
    plain floats); a missing one is zero. The plant clips them to the hardware's limits."""

    __slots__ = ("tau_rw_b", "m_mtq_b")

    def __init__(self, tau_rw_b: Sequence[float] = (0.0, 0.0, 0.0),
                 m_mtq_b: Sequence[float] = (0.0, 0.0, 0.0)) -> None:
        self.tau_rw_b = tau_rw_b
        self.m_mtq_b = m_mtq_b


class Controller:
    """Flight software written in Python: subclass it and implement :meth:`step`, then pass an instance to
    ``sunsim.run(config, controller=...)``. It replaces the built-in Sun-pointing controller: it is called once
    per control period (10 Hz in the shipped configs) with the sensor readings only (never the true state), and
    its commands are held until the next call. Whatever it commands, the plant clips each wheel torque to the
    torque limit, holds a wheel at its speed limit and clips each coil's dipole, as for C++ controllers.
    Keep state in ``self`` (the discrete memory of the flight software)."""

    def step(self, readings: Readings) -> Union[Commands, Mapping[str, Sequence[float]]]:
        """One control step.

        Args:
            readings: ``t`` (s), ``sun_valid`` (False in umbra: ``s_b`` is then zero), ``s_b`` (unit Sun vector,
                body), ``w_b_bi`` (gyro, rad/s), ``b_b`` (magnetometer, T), ``Omega_rw`` (wheel speeds, rad/s),
                each vector a (3,) float64 array.

        Returns:
            :class:`Commands`, or a dict ``{"tau_rw_b": ..., "m_mtq_b": ...}``.
        """
        raise NotImplementedError(f"{type(self).__name__}.step(readings) is not implemented")


def _progress_bar(name: str) -> Callable[[float, float], None]:
    start = time.monotonic()

    def show(fraction: float, t: float) -> None:
        width = 30
        fill = int(fraction * width + 0.5)
        sys.stderr.write(f"\r{name} [{'#' * fill}{' ' * (width - fill)}] {fraction * 100:3.0f}%  t = {t:7.0f} s  "
                         f"elapsed {time.monotonic() - start:5.1f} s")
        sys.stderr.flush()

    return show


def run(config: Union[Config, PathLike, Mapping[str, Any]], progress: Union[bool, Callable[[float, float], Any]] = False,
        controller: Optional[Controller] = None) -> Result:
    """Runs one simulation, as ``sunsim run`` does, and returns its output in memory (no file is written).

    Args:
        config: a :class:`Config`, or what :func:`load_config` takes (a path or a dict).
        progress: True for a progress bar on stderr, or a callable ``f(fraction, t_s)`` (called about 200 times).
        controller: flight software written in Python (a :class:`Controller`); None flies the config's
            built-in Sun-pointing controller.

    Returns:
        A :class:`Result`: its arrays equal the CSV of ``sunsim run`` for the same config, bit for bit.

    Raises:
        ConfigError: a bad config. NumericalError: an integrator failure, a NaN, an SGP4 error (with the time).
        KeyboardInterrupt: Ctrl-C (the run stops within one progress interval, about 0.5 % of the run).
        Whatever ``controller.step`` raised.
    """
    cfg = config if isinstance(config, Config) else load_config(config)
    if progress is True:
        callback = _progress_bar(cfg.name)
    elif progress is False or progress is None:
        callback = None
    elif callable(progress):
        callback = progress
    else:
        raise TypeError(f"run: progress must be a bool or a callable, got {type(progress).__name__}")
    step = None
    if controller is not None:
        step = getattr(controller, "step", None)
        if not callable(step):
            raise TypeError(f"run: controller must have a step(readings) method (a sunsim.Controller), got "
                            f"{type(controller).__name__}")
        if isinstance(controller, Controller) and type(controller).step is Controller.step:
            raise TypeError(f"run: {type(controller).__name__} does not implement step(readings)")
    out = _core.run(cfg._rc, cfg._igrf, callback, step)
    if callback is not None and progress is True:
        sys.stderr.write("\n")
    return Result(out["columns"], json.loads(out["summary_json"]), cfg.resolved, out["controller_calls"],
                  out["wall_s"])


def _float_array(name: str, value: Any) -> np.ndarray:
    try:
        a = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise TypeError(f"{name} must be a number or an array of numbers, got {type(value).__name__}") from None
    bad = ~np.isfinite(a)
    if bad.any():
        index = tuple(int(i) for i in np.argwhere(bad)[0]) if a.ndim else ()
        raise ValueError(f"{name} is not finite at index {index}: {a[index]!r}")
    return a


def igrf(date: Any, alt_km: Any, colat_deg: Any, elong_deg: Any, itype: int = 1,
         model: Union[str, PathLike, IgrfModel] = "igrf13", sv: bool = False) -> np.ndarray:
    """The IGRF field (``sunsim igrf``, the semantics of the official igrf13syn), vectorised with broadcasting.

    Args:
        date: decimal year (IGRF-13: 1900.0 to 2030.0; extrapolated after 2025.0).
        alt_km: itype 1: height above the WGS84 ellipsoid, km; itype 2: radius from the Earth's centre, km.
        colat_deg: colatitude, degrees, 0 (north pole) to 180 (geodetic for itype 1, geocentric for itype 2).
        elong_deg: east longitude, degrees (any value).
        itype: 1 geodetic (output in the local geodetic frame), 2 geocentric (x = -B_theta, y = B_phi, z = -B_r).
        model: "igrf13", "igrf14", a table's path, or an :class:`IgrfModel` (to load a table once).
        sv: the secular variation (nT/yr) instead of the main field (nT).

    Returns:
        An array of shape ``broadcast(date, alt_km, colat_deg, elong_deg).shape + (4,)``: x (north), y (east),
        z (down), f (total intensity), nT (nT/yr with ``sv``).

    Raises:
        ValueError: a NaN or infinite input (naming the argument and the index); ConfigError (a ValueError): a
            value out of range (naming the element, the value and the range); TypeError: a non-numeric input.
    """
    if isinstance(itype, bool) or not isinstance(itype, (int, np.integer)) or itype not in (1, 2):
        raise ValueError(f"igrf: itype must be 1 (geodetic) or 2 (geocentric), got {itype!r}")
    m = model if isinstance(model, IgrfModel) else IgrfModel(model)
    args = [_float_array(f"igrf: {n}", v) for n, v in
            (("date", date), ("alt_km", alt_km), ("colat_deg", colat_deg), ("elong_deg", elong_deg))]
    arrays = np.broadcast_arrays(*args)
    shape = arrays[0].shape
    flat = [np.ascontiguousarray(a.ravel(), dtype=np.float64) for a in arrays]
    out = _core.igrf(m._m, bool(sv), int(itype), *flat)
    return out.reshape(shape + (4,))


def _utc_texts(utc: Any) -> Tuple[list, Tuple[int, ...]]:
    import datetime as _dt

    a = np.asarray(utc)
    if a.dtype.kind == "M":
        return [str(s) for s in np.datetime_as_string(a.ravel(), unit="ms")], a.shape
    if a.dtype.kind in ("U", "S"):
        return [str(s) for s in a.ravel()], a.shape
    if a.dtype.kind == "O":
        texts = []
        for x in a.ravel():
            if isinstance(x, _dt.datetime):
                if x.tzinfo is not None:
                    x = x.astimezone(_dt.timezone.utc).replace(tzinfo=None)
                texts.append(x.isoformat(timespec="milliseconds"))
            elif isinstance(x, str):
                texts.append(x)
            else:
                raise TypeError(f"sun: utc must be ISO texts, datetimes or datetime64, got {type(x).__name__}")
        return texts, a.shape
    raise TypeError(f"sun: utc must be ISO texts (YYYY-MM-DDThh:mm:ss[.fff]), datetimes or datetime64, got {a.dtype}")


def sun(utc: Any, model: str = "almanac") -> Tuple[np.ndarray, np.ndarray]:
    """The Sun (``sunsim sun``): unit vector Earth -> Sun in the inertial frame (TEME) and the distance.

    Args:
        utc: a UTC instant or an array of them: ISO texts ``YYYY-MM-DDThh:mm:ss[.fff][Z]``, ``datetime``
            (naive = UTC) or ``numpy.datetime64`` (UT1 = UTC).
        model: "almanac" (Astronomical Almanac low-precision formula) or "erfa" (IAU SOFA routines).

    Returns:
        ``(s_i, dist_au)``: shapes ``utc.shape + (3,)`` and ``utc.shape``.
    """
    texts, shape = _utc_texts(utc)
    s, d = _core.sun(texts, model)
    return s.reshape(shape + (3,)), d.reshape(shape)


_ORBIT_KEYS = ("semi_major_axis_km", "eccentricity", "inclination_deg", "raan_deg", "arg_perigee_deg")


def propagate(orbit: Union[Mapping[str, float], str, Sequence[str]], t_s: Any) -> Tuple[np.ndarray, np.ndarray]:
    """Positions and velocities in TEME at times ``t_s`` (any shape).

    Args:
        orbit: two-body elements as the config's ``orbit`` section (``semi_major_axis_km``, ``eccentricity``,
            ``inclination_deg``, ``raan_deg``, ``arg_perigee_deg`` and ``mean_anomaly_deg`` or
            ``true_anomaly_deg``; ``t_s`` counts from their epoch), or a TLE (its text, or its 2 or 3 lines;
            SGP4/SDP4, ``t_s`` counts from the TLE epoch).
        t_s: seconds since the epoch.

    Returns:
        ``(r_i, v_i)`` in m and m/s, each of shape ``t_s.shape + (3,)``.
    """
    t = _float_array("propagate: t_s", t_s)
    flat = np.ascontiguousarray(t.ravel())
    if isinstance(orbit, Mapping):
        keys = set(orbit)
        anomalies = keys & {"mean_anomaly_deg", "true_anomaly_deg"}
        missing = [k for k in _ORBIT_KEYS if k not in keys]
        unknown = sorted(keys - set(_ORBIT_KEYS) - {"mean_anomaly_deg", "true_anomaly_deg"})
        if unknown:
            raise ConfigError(f"propagate: orbit.{unknown[0]}: unknown key; allowed: "
                              + ", ".join(_ORBIT_KEYS + ("mean_anomaly_deg", "true_anomaly_deg")))
        if missing or len(anomalies) != 1:
            raise ConfigError("propagate: orbit needs " + ", ".join(_ORBIT_KEYS)
                              + " and one of mean_anomaly_deg, true_anomaly_deg")
        values = [_float_array(f"propagate: orbit.{k}", orbit[k]).item() for k in _ORBIT_KEYS]
        anomaly = anomalies.pop()
        r, v = _core.propagate_kepler(*values, _float_array(f"propagate: orbit.{anomaly}", orbit[anomaly]).item(),
                                      anomaly == "true_anomaly_deg", flat)
    else:
        lines = orbit.splitlines() if isinstance(orbit, str) else list(orbit)
        lines = [ln for ln in lines if ln.strip()]
        if len(lines) == 3:
            lines = lines[1:]
        if len(lines) != 2 or not all(isinstance(ln, str) for ln in lines):
            raise ConfigError("propagate: a TLE is two element lines (an optional name line first)")
        r, v = _core.propagate_tle(lines[0], lines[1], flat)
    return r.reshape(t.shape + (3,)), v.reshape(t.shape + (3,))


class Campaign:
    """A validated campaign file (``sunsim campaign --config FILE``): its cases, dispersions, sweep and criteria,
    checked by the same gate as the CLI. Made by :func:`load_campaign`; picklable (a worker re-reads the base
    config from its path: on a cluster, give paths every worker sees, as for Slurm)."""

    def __init__(self, c: Any, origin: str) -> None:
        self._c = c
        self._igrf = _core.IgrfCache()  # the cases' field tables, each loaded once per Campaign object
        self.origin = origin  #: the campaign file's path, or "<dict>"

    @property
    def name(self) -> str:
        """The campaign's name (the outputs' prefix; case i's run is named ``NAME_00000i``)."""
        return self._c.name

    @property
    def cases(self) -> int:
        """The number of cases (Monte Carlo ``cases``, or the sweep's grid points times ``repeat``)."""
        return self._c.cases

    @property
    def seed(self) -> int:
        """The campaign's seed."""
        return self._c.seed

    @property
    def output_dir(self) -> str:
        """The campaign file's ``output_dir`` (what the CLI writes to without ``--output-dir``)."""
        return self._c.output_dir

    @property
    def case_columns(self) -> List[str]:
        """The cases table's columns of the swept and dispersed values (``key[i]``, ``attitude.yaw_deg``, ...)."""
        return list(self._c.case_columns)

    @property
    def metric_names(self) -> List[str]:
        """The cases table's metric columns: every number of the run's summary but ``wall_s``."""
        return list(self._c.metric_names)

    @property
    def text(self) -> str:
        """The campaign file's text (for a dict: its JSON)."""
        return self._c.text

    @property
    def base(self) -> Dict[str, Any]:
        """The base run config, resolved (a dict)."""
        return json.loads(self._c.base_resolved_json)

    def __len__(self) -> int:
        return self.cases

    def __reduce__(self):  # picklable (dask): parsed again from its text, the base read again from its path
        return (_campaign_from_text, (self._c.text, self.origin))

    def __repr__(self) -> str:
        return f"<sunsim.Campaign {self.name!r} from {self.origin}, {self.cases} cases>"


def _campaign_from_text(text: str, origin: str) -> Campaign:
    return Campaign(_core.parse_campaign(text, origin, str(DATA_DIR)), origin)


def load_campaign(campaign_file_or_dict: Union[PathLike, Mapping[str, Any], Campaign]) -> Campaign:
    """A validated campaign (the gate of ``sunsim campaign``: nothing runs).

    Args:
        campaign_file_or_dict: a campaign file (JSON, as ``sunsim campaign --config``; its ``base``, if a path, is
            relative to the file's folder, as for the CLI), a dict with the same keys (a relative ``base`` path,
            and relative paths in an inline base, resolve against the **current directory**), or a
            :class:`Campaign` (returned as it is).

    Raises:
        ConfigError: (a ``ValueError``) an unknown key or distribution, sigma < 0, lo >= hi, a key path that is
            not in the base, a bad base config; the CLI's message (key path, value, what is allowed).
        TypeError: another type.
    """
    if isinstance(campaign_file_or_dict, Campaign):
        return campaign_file_or_dict
    if isinstance(campaign_file_or_dict, Mapping):
        try:
            text = json.dumps(campaign_file_or_dict, allow_nan=False)
        except (TypeError, ValueError) as e:
            raise ConfigError(f"<dict>: not a JSON campaign: {e}") from None
        return Campaign(_core.parse_campaign(text, "<dict>", str(DATA_DIR)), "<dict>")
    if isinstance(campaign_file_or_dict, (str, os.PathLike)):
        path = os.fspath(campaign_file_or_dict)
        return Campaign(_core.load_campaign(path, str(DATA_DIR)), path)
    raise TypeError("load_campaign: expected a campaign file's path, a dict or a sunsim.Campaign, got "
                    f"{type(campaign_file_or_dict).__name__}")


def _case_index(campaign: Campaign, index: Any) -> int:
    if isinstance(index, bool) or not isinstance(index, (int, np.integer)):
        raise TypeError(f"case index must be an integer, got {type(index).__name__}")
    return int(index)


def campaign_config(campaign: Union[PathLike, Mapping[str, Any], Campaign], index: int) -> Config:
    """Case ``index``'s run config (``sunsim campaign --config FILE --case K --print-config``): the base with the
    case's values, through the run config's gate. ``sunsim.run`` of it gives exactly the case's row."""
    c = load_campaign(campaign)
    rc = _core.case_config(c._c, _case_index(c, index))
    return _finish_config(rc, c.origin)


def campaign_case(campaign: Union[PathLike, Mapping[str, Any], Campaign], index: int) -> CaseResult:
    """Runs case ``index`` alone (one thread, as inside ``sunsim campaign``) and returns its result: status,
    message, summary metrics and envelope values, picklable. What a worker of a distributed campaign runs;
    :func:`campaign_tables` turns every case's result into the campaign's tables.

    Raises:
        ConfigError: ``index`` outside [0, cases). KeyboardInterrupt: Ctrl-C. (A case that fails records its
        status and message in the result, it does not raise.)
    """
    c = load_campaign(campaign)
    return _core.run_case(c._c, _case_index(c, index), c._igrf)


def _ensure_dir(path: str) -> None:
    """mkdir of the last folder only, as ``sunsim campaign`` (same messages)."""
    if os.path.isdir(path):
        return
    if os.path.exists(path):
        raise OutputError(f'output folder "{path}" exists and is not a folder')
    parent = os.path.dirname(path) or "."
    if not os.path.isdir(parent):
        raise OutputError(f'output folder "{path}": its parent "{parent}" does not exist (sunsim creates only the '
                          "last folder of the path)")
    try:
        os.mkdir(path)
    except FileExistsError:
        pass
    except OSError as e:
        raise OutputError(f'output folder "{path}" cannot be created: {e.strerror}') from None


def _tables(c: Campaign, files: Tuple[str, str, str], output_dir: Optional[PathLike]):
    cases_csv, campaign_json, envelope_csv = files
    if output_dir is not None:
        d = os.fspath(output_dir)
        base = os.path.join(d, c.name)
        _core.write_files_atomic([(base + ".cases.csv", cases_csv), (base + ".campaign.json", campaign_json),
                                  (base + ".envelope.csv", envelope_csv)])
    try:
        import pandas as pd
    except ImportError:
        raise ImportError("sunsim.campaign returns a pandas DataFrame: pip install pandas") from None
    import io

    # Each number must be the double the C++ wrote (number_text: the shortest text that reads back exactly).
    # pandas < 3: float_precision="round_trip" (Python's correctly rounded parser; the default "high" one is not
    # guaranteed exact); pandas >= 3 deprecates the option, its default parser being the exact one.
    exact = {} if int(pd.__version__.split(".")[0]) >= 3 else {"float_precision": "round_trip"}
    cases = pd.read_csv(io.StringIO(cases_csv), **exact)
    return cases, json.loads(campaign_json)


def campaign_tables(campaign: Union[PathLike, Mapping[str, Any], Campaign], results: Iterable[Any],
                    output_dir: Optional[PathLike] = None):
    """The campaign's tables from every case's :func:`campaign_case` result (gathered from anywhere, any order):
    the same ``(cases, statistics)`` as :func:`campaign`, and with ``output_dir`` the same three files.

    Raises:
        DataError: a case missing or given twice, or a result of another campaign.
    """
    c = load_campaign(campaign)
    results = list(results)
    for r in results:
        if not isinstance(r, _core.CaseResult):
            raise TypeError(f"campaign_tables: results are sunsim.campaign_case's results, got {type(r).__name__}")
    if output_dir is not None:
        _ensure_dir(os.fspath(output_dir))
    return _tables(c, _core.campaign_files(c._c, results), output_dir)


def _campaign_bar(name: str, total: int) -> Callable[[int, int, int], None]:
    start = time.monotonic()

    def show(done: int, total_: int, failed: int) -> None:
        el = time.monotonic() - start
        frac = done / total_ if total_ else 1.0
        rem = el * (1 - frac) / frac if done else 0.0
        width = 30
        fill = int(frac * width + 0.5)
        sys.stderr.write(f"\r{name} [{'#' * fill}{' ' * (width - fill)}] {done}/{total_} cases, {failed} failed  "
                         f"elapsed {el:6.1f} s  remaining {rem:6.1f} s")
        sys.stderr.flush()

    return show


def _jobs(jobs: Any) -> int:
    """--jobs: an integer in [1, 4096] (the CLI's range and message); None: every core."""
    if jobs is None:
        return max(1, min(os.cpu_count() or 1, 4096))
    if isinstance(jobs, bool) or not isinstance(jobs, (int, np.integer)):
        raise ConfigError(f"--jobs: Value {jobs!r} not in range 1 to 4096 (an integer is needed, got "
                          f"{type(jobs).__name__})")
    if not 1 <= int(jobs) <= 4096:
        raise ConfigError(f"--jobs: Value {int(jobs)} not in range 1 to 4096")
    return int(jobs)


def campaign(campaign_file_or_dict: Union[PathLike, Mapping[str, Any], Campaign], jobs: Optional[int] = None,
             progress: Union[bool, Callable[[int, int, int], Any]] = False,
             output_dir: Optional[PathLike] = None):
    """Runs a Monte Carlo campaign or a parameter sweep, as ``sunsim campaign --config FILE``.

    Args:
        campaign_file_or_dict: a campaign file (JSON; its ``base`` path is relative to the file's folder, as for
            the CLI), a dict with the same keys (a relative ``base`` path, and relative paths inside an inline
            base, resolve against the **current directory**), or a :class:`Campaign`.
        jobs: cases run at once, each on one thread (``--jobs``); None: every core.
        progress: True for a progress bar on stderr (cases done, failures, elapsed and remaining time), or a
            callable ``f(done, total, failed)`` called as cases end.
        output_dir: if given, also writes ``NAME.cases.csv``, ``NAME.campaign.json`` and ``NAME.envelope.csv``
            there, byte for byte the CLI's (the folder is created if its parent exists; with the campaign's
            ``outputs.case_csv``, each case's CSV goes to ``NAME.cases/``). None writes no file. No journal is
            kept: an interrupted call is not resumed.

    Returns:
        ``(cases, statistics)``: ``cases`` a ``pandas.DataFrame``, the table of ``NAME.cases.csv`` (one row per
        case: index, seed, status, the dispersed and swept values, every summary metric, message), equal to
        ``pandas.read_csv(NAME.cases.csv, float_precision="round_trip")`` of the CLI's file value for value;
        ``statistics`` the dict of ``NAME.campaign.json`` (per metric count, never, mean, std, min, P1 ... P99,
        max; each criterion's success rate and Wilson interval; status counts; the campaign and base config).

    Raises:
        ConfigError: a bad campaign (unknown distribution or key, a key path not in the base, sigma < 0,
            lo >= hi, ...) or a bad ``jobs`` (not an integer, or outside [1, 4096]): the CLI's message, before
            anything runs. (A case that fails is a row with its status and message, it does not raise.)
        KeyboardInterrupt: Ctrl-C: the cases stop at their next step, no file is written.
        OutputError: ``output_dir`` cannot be made or written.
    """
    n_jobs = _jobs(jobs)
    c = load_campaign(campaign_file_or_dict)
    if progress is True:
        bar = _campaign_bar(c.name, c.cases)
    elif progress is False or progress is None:
        bar = None
    elif callable(progress):
        bar = progress
    else:
        raise TypeError(f"campaign: progress must be a bool or a callable, got {type(progress).__name__}")
    case_csv_dir = ""
    if output_dir is not None:
        _ensure_dir(os.fspath(output_dir))
        if c._c.case_csv:
            case_csv_dir = os.path.join(os.fspath(output_dir), c.name + ".cases")
            _ensure_dir(case_csv_dir)
    callback = None if bar is None else (lambda done, failed: bar(done, c.cases, failed))
    files = _core.run_campaign(c._c, n_jobs, c._igrf, callback, case_csv_dir)
    if progress is True:
        sys.stderr.write("\n")
    return _tables(c, files, output_dir)
