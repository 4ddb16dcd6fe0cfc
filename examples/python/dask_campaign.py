"""Runs a sunsim campaign's cases on a dask.distributed cluster and gives the table of `sunsim campaign`.

Usage:  python examples/python/dask_campaign.py CAMPAIGN.json [--workers 2] [--output-dir DIR]
        (a LocalCluster of worker processes on this machine; --scheduler ADDRESS uses a running cluster)

The campaign is validated here (sunsim.load_campaign: the CLI's gate), sent once to every worker
(client.scatter), and each task runs one case, `sunsim.campaign_case(campaign, i)`: a case is a pure function of
(campaign file, i), so it may run on any worker, and only its result (status, summary metrics, envelope values)
comes back. `sunsim.campaign_tables` then builds the cases table and the statistics from the results, in any order
of completion: the same DataFrame and dict as `sunsim.campaign`, and with --output-dir the same three files as
`sunsim campaign --config CAMPAIGN.json` byte for byte, whatever the number of workers (the test compares with
the CLI's cases.csv).

On a real cluster the workers re-read the campaign's base config from its path: keep the campaign file and its
base on a filesystem every worker sees, at the same path (as for Slurm, README "Shards and Slurm"), and sunsim
installed in every worker's environment.
"""
from __future__ import annotations

import argparse
from typing import Any, Dict, Optional, Tuple

import pandas as pd

import sunsim


def run_campaign(campaign: Any, client: Any, output_dir: Optional[str] = None) -> Tuple[pd.DataFrame, Dict]:
    """Runs every case of `campaign` (a path, a dict or a sunsim.Campaign) on `client`'s cluster, one task per
    case, and returns `(cases, statistics)` as sunsim.campaign does (and, with `output_dir`, its three files)."""
    c = sunsim.load_campaign(campaign)  # a bad campaign is refused here, before any task is sent
    shared = client.scatter(c, broadcast=True)  # parsed once per worker, not once per task
    futures = client.map(sunsim.campaign_case, [shared] * c.cases, range(c.cases), pure=False)
    results = client.gather(futures)
    return sunsim.campaign_tables(c, results, output_dir=output_dir)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("campaign", help="a campaign file (as sunsim campaign --config)")
    ap.add_argument("--workers", type=int, default=2, help="worker processes of the LocalCluster (default 2)")
    ap.add_argument("--scheduler", default=None, help="address of a running dask scheduler instead")
    ap.add_argument("--output-dir", default=None, help="also write NAME.cases.csv, .campaign.json, .envelope.csv")
    args = ap.parse_args()
    from dask.distributed import Client, LocalCluster

    if args.scheduler:
        client = Client(args.scheduler)
    else:
        client = Client(LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True,
                                     dashboard_address=None))
    with client:
        cases, stats = run_campaign(args.campaign, client, args.output_dir)
    print(cases.drop(columns=["message"]).to_string(max_rows=20))
    for name, crit in stats["criteria"].items():
        lo, hi = crit["wilson95"]
        print(f"{name}: {crit['successes']}/{crit['trials']} = {100 * crit['rate']:.1f} % "
              f"(Wilson 95 %: {100 * lo:.1f}-{100 * hi:.1f} %)")


if __name__ == "__main__":
    main()
