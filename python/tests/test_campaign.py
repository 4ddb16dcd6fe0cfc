"""sunsim.campaign against `sunsim campaign` (the CLI, conftest.py), on an 8-case campaign of 1-h runs.

The campaign is configs/campaign_acq4000.json's dispersions and criteria with 8 cases and the base case4000.json
shortened to 3600 s (duration_s cannot be dispersed, so the base is a file of its own beside the campaign file).
Every comparison is exact: the same library computes the same doubles, so there is no tolerance.
1. sunsim.campaign(file, output_dir=...) writes the CLI's three files byte for byte; its DataFrame equals the CLI's
   cases.csv read by pandas (each number exactly the double written), its statistics dict
   the CLI's campaign.json; every number is float() of the CLI's text, bit for bit (a check that does not use
   pandas' parser); a progress callable sees every case.
2. A dict campaign: its relative `base` resolves against the current directory (the same table and statistics
   as the file's; from another folder the base is not found).
3. jobs=1 and jobs=2 give the same table and files.
4. Per case: campaign_config(c, k) is `--case K --print-config`'s config; campaign_case results, pickled and in
   any order, give through campaign_tables the same table and statistics as sunsim.campaign.
5. Bad input raises ConfigError with the CLI's message, before anything runs: an unknown distribution, a key path
   not in the base, sigma < 0, jobs of a wrong type or out of [1, 4096]; nothing is written.
6. Ctrl-C (SIGINT in the process) during a campaign raises KeyboardInterrupt within 3 s, writes no file, and the
   next campaign works.
7. The GIL is released: while a campaign runs in a thread, the main thread keeps executing Python.
"""
import csv
import json
import os
import pickle
import signal
import threading
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import sunsim
from conftest import run_cli, same_bits

CASES = 8
DURATION_S = 3600


def write_campaign(root: Path, folder: Path, cases=CASES, duration_s=DURATION_S, **changes) -> Path:
    """A copy of campaign_acq4000.json in `folder` with `cases` cases, its base case4000.json (duration_s
    shortened) beside it as base.json; `changes` replace top-level keys."""
    base = json.loads((root / "configs" / "case4000.json").read_text())
    base["duration_s"] = duration_s
    (folder / "base.json").write_text(json.dumps(base, indent=2))
    camp = json.loads((root / "configs" / "campaign_acq4000.json").read_text())
    camp.update(base="base.json", cases=cases, **changes)
    path = folder / "campaign.json"
    path.write_text(json.dumps(camp, indent=2))
    return path


def read_cases(path) -> pd.DataFrame:
    """The CLI's cases.csv as pandas reads it, each number exactly (pandas < 3: the round-trip parser)."""
    exact = {} if int(pd.__version__.split(".")[0]) >= 3 else {"float_precision": "round_trip"}
    return pd.read_csv(path, **exact)


def assert_numbers_are_the_clis(cases: pd.DataFrame, path) -> None:
    """Independently of pandas' parser: every numeric cell is float() of the CLI's text (an empty text: NaN)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    assert list(cases.columns) == rows[0] and len(cases) == len(rows) - 1
    checked = 0
    for k, name in enumerate(rows[0]):
        if cases[name].dtype.kind not in "iuf":
            continue
        want = np.array([float(r[k]) if r[k] else np.nan for r in rows[1:]])
        assert same_bits(cases[name].to_numpy(dtype=np.float64), want), name
        checked += 1
    assert checked > 20  # index, seed, the dispersed values, the metrics


@pytest.fixture(scope="module")
def small(root, cli, tmp_path_factory):
    """The campaign file, and the CLI's outputs of it (jobs 2)."""
    folder = tmp_path_factory.mktemp("campaign")
    path = write_campaign(root, folder)
    run_cli(cli, "campaign", "--config", str(path), "--output-dir", str(folder / "cli"), "--jobs", "2", "-q")
    return path, folder / "cli"


NAME = "campaign_acq4000"
OUTPUTS = (".cases.csv", ".campaign.json", ".envelope.csv")


def test_campaign_equals_the_cli(small, tmp_path):
    path, cli_dir = small
    seen = []
    cases, stats = sunsim.campaign(path, jobs=2, output_dir=tmp_path / "py",
                                   progress=lambda done, total, failed: seen.append((done, total, failed)))
    for suffix in OUTPUTS:
        assert (tmp_path / "py" / (NAME + suffix)).read_bytes() == (cli_dir / (NAME + suffix)).read_bytes(), suffix
    cli_cases = read_cases(cli_dir / (NAME + ".cases.csv"))
    assert len(cases) == CASES and list(cases["status"]) == ["ok"] * CASES
    assert "attitude.yaw_deg" in cases.columns and "t_acq_1deg_s" in cases.columns
    pd.testing.assert_frame_equal(cases, cli_cases, check_exact=True)
    assert_numbers_are_the_clis(cases, cli_dir / (NAME + ".cases.csv"))
    assert stats == json.loads((cli_dir / (NAME + ".campaign.json")).read_text())
    assert stats["metrics"]["t_acq_1deg_s"]["count"] + stats["metrics"]["t_acq_1deg_s"]["never"] == CASES
    assert seen[-1] == (CASES, CASES, 0)
    assert [d for d, _, _ in seen] == sorted(d for d, _, _ in seen)


def test_dict_campaign_resolves_its_base_against_the_current_directory(small, monkeypatch, tmp_path):
    path, cli_dir = small
    camp = json.loads(path.read_text())
    monkeypatch.chdir(path.parent)  # where base.json is
    cases, stats = sunsim.campaign(camp, jobs=2)
    pd.testing.assert_frame_equal(cases, read_cases(cli_dir / (NAME + ".cases.csv")), check_exact=True)
    assert stats == json.loads((cli_dir / (NAME + ".campaign.json")).read_text())
    monkeypatch.chdir(tmp_path)  # no base.json here
    with pytest.raises(sunsim.ConfigError, match=r'<dict>: base: .*cannot open "base.json"'):
        sunsim.campaign(camp)


def test_jobs_1_and_2_give_the_same_table(small, tmp_path):
    path, cli_dir = small
    one, stats_one = sunsim.campaign(path, jobs=1, output_dir=tmp_path / "one")
    two, stats_two = sunsim.campaign(path, jobs=2, output_dir=tmp_path / "two")
    pd.testing.assert_frame_equal(one, two, check_exact=True)
    assert stats_one == stats_two
    for suffix in OUTPUTS:
        assert (tmp_path / "one" / (NAME + suffix)).read_bytes() == (tmp_path / "two" / (NAME + suffix)).read_bytes()


def test_per_case_api_gives_the_campaign(small, cli):
    path, cli_dir = small
    c = sunsim.load_campaign(path)
    assert (c.name, c.cases, len(c)) == (NAME, CASES, CASES)
    k = 5
    printed = run_cli(cli, "campaign", "--config", str(path), "--case", str(k), "--print-config").stdout
    assert sunsim.campaign_config(c, k).resolved_json == printed
    results = [pickle.loads(pickle.dumps(sunsim.campaign_case(c, i))) for i in reversed(range(CASES))]
    assert [r.index for r in results] == list(reversed(range(CASES)))
    cases, stats = sunsim.campaign_tables(pickle.loads(pickle.dumps(c)), results)
    pd.testing.assert_frame_equal(cases, read_cases(cli_dir / (NAME + ".cases.csv")), check_exact=True)
    assert stats == json.loads((cli_dir / (NAME + ".campaign.json")).read_text())
    row = cases.set_index("index").loc[k]
    summary = sunsim.run(sunsim.campaign_config(c, k)).summary
    for m in c.metric_names:  # an array's elements are columns key[i]
        key, _, i = m.partition("[")
        assert row[m] == (summary[key][int(i[:-1])] if i else summary[key]), m
    with pytest.raises(sunsim.DataError, match="case 0 has no result"):
        sunsim.campaign_tables(c, results[:-1])
    with pytest.raises(sunsim.ConfigError, match=f"case {CASES} is not allowed"):
        sunsim.campaign_case(c, CASES)


def cli_error(cli, *args) -> str:
    p = run_cli(cli, "campaign", *args, check=False)
    assert p.returncode != 0
    return p.stderr.strip()


@pytest.mark.parametrize("key,value", [
    ("orbit.mean_anomaly_deg", "gauss(0, 360)"),   # an unknown distribution
    ("attitude.w_rad_s", "uniform(0, 0.03)"),      # a key path not in the base
    ("orbit.mean_anomaly_deg", "normal(0, -1)"),   # sigma < 0
])
def test_bad_campaign_raises_the_cli_message(root, cli, tmp_path, key, value):
    camp = json.loads((root / "configs" / "campaign_acq4000.json").read_text())
    camp["dispersions"][key] = value
    path = write_campaign(root, tmp_path, dispersions=camp["dispersions"])
    message = cli_error(cli, "--config", str(path), "--output-dir", str(tmp_path / "cli"))
    assert message.startswith("sunsim: error: " + str(path) + ": dispersions." + key + ": ")
    with pytest.raises(sunsim.ConfigError) as e:
        sunsim.campaign(path, output_dir=tmp_path / "py")
    assert "sunsim: error: " + str(e.value) == message
    assert isinstance(e.value, ValueError)
    assert not (tmp_path / "py").exists()


@pytest.mark.parametrize("jobs,cli_arg", [(0, "0"), (-1, "-1"), (4097, "4097")])
def test_jobs_out_of_range_raises_the_cli_message(small, cli, tmp_path, jobs, cli_arg):
    path, _ = small
    message = cli_error(cli, "--config", str(path), "--jobs", cli_arg, "--output-dir", str(tmp_path / "cli"))
    with pytest.raises(sunsim.ConfigError) as e:
        sunsim.campaign(path, jobs=jobs, output_dir=tmp_path / "py")
    assert str(e.value) == message.splitlines()[0] == f"--jobs: Value {cli_arg} not in range 1 to 4096"
    assert not (tmp_path / "py").exists()


@pytest.mark.parametrize("jobs,cli_arg", [("two", "two"), (2.5, "2.5"), (True, "true"), ([2], "[2]")])
def test_jobs_of_a_wrong_type_raises_the_cli_message(small, cli, tmp_path, jobs, cli_arg):
    path, _ = small
    message = cli_error(cli, "--config", str(path), "--jobs", cli_arg, "--output-dir", str(tmp_path / "cli"))
    with pytest.raises(sunsim.ConfigError) as e:
        sunsim.campaign(path, jobs=jobs, output_dir=tmp_path / "py")
    # the CLI's line, with the Python value's repr and its type
    assert str(e.value) == (f"--jobs: Value {jobs!r} not in range 1 to 4096 (an integer is needed, got "
                            f"{type(jobs).__name__})")
    assert message.splitlines()[0] == f"--jobs: Value {cli_arg} not in range 1 to 4096"
    assert not (tmp_path / "py").exists()


def test_sigint_stops_a_campaign(root, tmp_path, sigint_default):
    path = write_campaign(root, tmp_path, cases=4, duration_s=86400 * 3)  # ~3 s a case
    timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    t0 = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        sunsim.campaign(path, jobs=2, output_dir=tmp_path / "out")
    timer.join()
    assert time.monotonic() - t0 < 3
    assert os.listdir(tmp_path / "out") == []
    cases, _ = sunsim.campaign(write_campaign(root, tmp_path, cases=2, duration_s=10), jobs=2)
    assert list(cases["status"]) == ["ok", "ok"]


def test_python_runs_while_a_campaign_runs(root, tmp_path):
    path = write_campaign(root, tmp_path, cases=2, duration_s=86400)  # ~1 s a case
    out = []
    worker = threading.Thread(target=lambda: out.append(sunsim.campaign(path, jobs=1)))
    worker.start()
    count = 0
    while worker.is_alive() and count < 10_000_000:
        count += 1
    worker.join()
    assert count > 1000  # the GIL held by the campaign would leave the loop blocked until it ends
    assert list(out[0][0]["status"]) == ["ok", "ok"]
