"""python3 -m mtmr.crossval on a dask LocalCluster: mtmr crossval's agreement.csv."""
import os
import subprocess
import sys

import pytest

from mtmr import crossval
from conftest import run_cli


def run_module(*args):
    return subprocess.run([sys.executable, "-m", "mtmr.crossval", *map(str, args)],
                          capture_output=True, text=True, env=dict(os.environ))


TWO_PREMISE = os.path.join(os.path.dirname(__file__), "..", "..", "data", "domains", "uav-p2.yaml")


@pytest.mark.parametrize("extra", [[], ["--graph-max-nodes", "40", "--numeric-every", "3"],
                                   ["--no-numeric", "--inference", "rules",
                                    "--domain", TWO_PREMISE],
                                   ["--no-numeric", "--deep-rules", "all"]],
                         ids=["defaults", "limits", "two-premise-rules", "deep-rules-over-every-node"])
def test_two_dask_workers_write_the_cli_agreement_csv(tmp_path, extra):
    args = ["--cases", 300, "--seed", 11, "--robots", "1:5", *extra]
    cli_status, _, cli_err = run_cli("crossval", *args, "--out", tmp_path / "cli")
    done = run_module(*args, "--workers", 2, "--chunk", 17, "--out", tmp_path / "dask")
    assert done.returncode == cli_status, done.stderr + cli_err
    cli_csv = (tmp_path / "cli" / "agreement.csv").read_bytes()
    assert (tmp_path / "dask" / "agreement.csv").read_bytes() == cli_csv
    assert sorted(os.listdir(tmp_path / "dask" / "disagreements")) == sorted(
        os.listdir(tmp_path / "cli" / "disagreements"))
    assert "| exact | graph | numeric | count | agree |" in done.stdout
    assert (tmp_path / "dask" / "agreement.md").read_text().startswith(
        "Command: `python3 -m mtmr.crossval --cases 300 --seed 11")
    if "--graph-max-nodes" in extra:
        assert b"limit reached" in cli_csv   # the limits case does exercise undecided rows


def test_the_csv_does_not_depend_on_the_chunks():
    options = crossval.crossval_options(120, seed=4, numeric_every=2)
    csvs = {crossval.run(options, client=None, chunk=chunk)[1] for chunk in (1, 7, 120)}
    assert len(csvs) == 1
    rows = crossval.run(options, chunk=50)[0]
    assert [r[0] for r in rows] == list(range(120))
    assert sum(1 for r in rows if r[3]) == 60   # the numeric judge on every 2nd case


def test_bad_arguments_exit_with_status_2():
    assert run_module("--robots", "3:1").returncode == 2
    assert run_module("--cases", 0).returncode == 2
    both = run_module("--workers", 2, "--scheduler", "tcp://127.0.0.1:1")
    assert both.returncode == 2   # argparse: not allowed together
    missing = run_module("--domain", "/nonexistent/domain.yaml")
    assert missing.returncode == 2 and "/nonexistent/domain.yaml:0:0:" in missing.stderr
