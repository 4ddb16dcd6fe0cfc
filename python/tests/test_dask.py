"""examples/python/dask_campaign.py on a dask.distributed LocalCluster of 2 worker processes.

A 6-case campaign (campaign_acq4000.json's dispersions and criteria, base case4000.json shortened to 600 s) run one
case per task on the cluster gives the CLI's table exactly: its DataFrame equals `sunsim campaign`'s cases.csv read
by pandas (each number exact), its statistics the CLI's campaign.json, and the three files it writes are the
CLI's byte for byte (cases are pure functions of (campaign, i): the worker does not matter; no tolerance).
"""
import importlib.util
import json

import pandas as pd
import pytest

from conftest import run_cli
from test_campaign import NAME, OUTPUTS, read_cases, write_campaign


def load_example(root):
    spec = importlib.util.spec_from_file_location("dask_campaign", root / "examples" / "python" / "dask_campaign.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_dask_cluster_gives_the_cli_table(root, cli, tmp_path):
    distributed = pytest.importorskip("dask.distributed")

    path = write_campaign(root, tmp_path, cases=6, duration_s=600)
    run_cli(cli, "campaign", "--config", str(path), "--output-dir", str(tmp_path / "cli"), "-q")
    ex = load_example(root)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as c:
        with distributed.Client(c) as client:
            assert len(client.scheduler_info()["workers"]) == 2
            cases, stats = ex.run_campaign(path, client, output_dir=tmp_path / "dask")
    assert list(cases["index"]) == list(range(6))
    pd.testing.assert_frame_equal(cases, read_cases(tmp_path / "cli" / (NAME + ".cases.csv")), check_exact=True)
    assert stats == json.loads((tmp_path / "cli" / (NAME + ".campaign.json")).read_text())
    for suffix in OUTPUTS:
        assert (tmp_path / "dask" / (NAME + suffix)).read_bytes() == (tmp_path / "cli" / (NAME + suffix)).read_bytes()
