"""Type stubs of sunsim._core, the C++ extension (python/src/core.cpp). Use the package ``sunsim``: its
functions validate and broadcast their arguments before calling these."""
from typing import Any, Callable, Dict, List, Optional, Tuple

import numpy as np
import numpy.typing as npt

__version__: str
csv_columns: Tuple[str, ...]

class ConfigError(ValueError):
    """A bad config or argument: the library's (the CLI's) message, naming the key, the value and the range."""

class DataError(ValueError):
    """A bad or missing data file (coefficient table): names the file and the line."""

class NumericalError(RuntimeError):
    """An integrator failure, a NaN, an SGP4 error: names the simulated time and the reason."""

class OutputError(OSError):
    """An output that cannot be written."""

class Interrupted(KeyboardInterrupt):
    """The run's stop flag was set (Ctrl-C arrives as the KeyboardInterrupt Python raised)."""

class RunConfig:
    @property
    def name(self) -> str: ...
    @property
    def duration_s(self) -> float: ...
    @property
    def output_interval_s(self) -> float: ...
    @property
    def igrf_coeffs(self) -> str: ...
    @property
    def resolved_json(self) -> str: ...

class IgrfModel:
    @staticmethod
    def load(path: str) -> IgrfModel: ...
    @property
    def source(self) -> str: ...
    @property
    def first_epoch(self) -> float: ...
    @property
    def last_epoch(self) -> float: ...
    @property
    def sv_end(self) -> float: ...
    @property
    def max_date(self) -> float: ...
    @property
    def max_degree(self) -> int: ...

class Readings:
    """The sensor readings of one control sample (what a sunsim.Controller's step() receives)."""
    @property
    def t(self) -> float:
        """s since the epoch"""
    @property
    def sun_valid(self) -> bool:
        """False in umbra (s_b is then zero)"""
    @property
    def s_b(self) -> npt.NDArray[np.float64]:
        """Sun unit vector, body frame, (3,)"""
    @property
    def w_b_bi(self) -> npt.NDArray[np.float64]:
        """gyro: body rate w.r.t. inertial, body frame, rad/s, (3,)"""
    @property
    def b_b(self) -> npt.NDArray[np.float64]:
        """magnetometer, body frame, T, (3,)"""
    @property
    def Omega_rw(self) -> npt.NDArray[np.float64]:
        """wheel speeds relative to the body, rad/s, (3,)"""

def parse_run_config(text: str, origin: str, overrides: List[str], data_dir: str) -> RunConfig: ...
def load_run_config(path: str, overrides: List[str], data_dir: str) -> RunConfig: ...
def check_run_dates(config: RunConfig, igrf: IgrfModel, origin: str) -> str: ...
def run(config: RunConfig, igrf: IgrfModel, progress: Optional[Callable[[float, float], Any]],
        controller: Optional[Callable[[Readings], Any]]) -> Dict[str, Any]: ...
def igrf(model: IgrfModel, sv: bool, itype: int, date: npt.NDArray[np.float64], alt_km: npt.NDArray[np.float64],
         colat_deg: npt.NDArray[np.float64], elong_deg: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]: ...
def sun(utc: List[str], model: str) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
def propagate_kepler(a_km: float, e: float, i_deg: float, raan_deg: float, argp_deg: float, anomaly_deg: float,
                     true_anomaly: bool, t: npt.NDArray[np.float64]
                     ) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
def propagate_tle(line1: str, line2: str, t: npt.NDArray[np.float64]
                  ) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...

class Campaign:
    """A parsed campaign file (adcs::Campaign): use sunsim.Campaign."""
    @property
    def name(self) -> str: ...
    @property
    def origin(self) -> str: ...
    @property
    def text(self) -> str: ...
    @property
    def base_origin(self) -> str: ...
    @property
    def output_dir(self) -> str: ...
    @property
    def cases(self) -> int: ...
    @property
    def metric_names(self) -> List[str]: ...
    @property
    def seed(self) -> int: ...
    @property
    def case_csv(self) -> bool: ...
    @property
    def base_resolved_json(self) -> str: ...
    @property
    def case_columns(self) -> List[str]: ...

class IgrfCache:
    """The field tables of a campaign's cases, each loaded once (thread-safe)."""
    def __init__(self) -> None: ...

class CaseResult:
    """One case's result (sunsim.campaign_case): picklable; sunsim.campaign_tables gathers them."""
    @property
    def index(self) -> int: ...
    @property
    def status(self) -> str:
        """ok, config_error, data_error, numerical_error or error"""
    @property
    def message(self) -> str:
        """the failure's message ("" when ok)"""
    @property
    def metrics(self) -> Dict[str, float]:
        """the summary metrics (empty unless ok; -1 for a metric that never happened)"""
    def __getstate__(self) -> Tuple[Any, ...]: ...
    def __setstate__(self, state: Tuple[Any, ...]) -> None: ...

def parse_campaign(text: str, origin: str, data_dir: str) -> Campaign: ...
def load_campaign(path: str, data_dir: str) -> Campaign: ...
def case_config(campaign: Campaign, index: int) -> RunConfig: ...
def run_campaign(campaign: Campaign, jobs: int, igrf: IgrfCache, progress: Optional[Callable[[int, int], Any]],
                 case_csv_dir: str) -> Tuple[str, str, str]:
    """Every case on `jobs` threads, GIL released: (cases_csv, campaign_json, envelope_csv), the CLI's text."""
def run_case(campaign: Campaign, index: int, igrf: IgrfCache) -> CaseResult: ...
def campaign_files(campaign: Campaign, results: List[CaseResult]) -> Tuple[str, str, str]: ...
def write_files_atomic(files: List[Tuple[str, str]]) -> None: ...
