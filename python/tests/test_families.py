"""A 20-vehicle family on a LocalCluster of 2 worker processes: the table
holds every member, in order, each equal to the same member solved here in
this process, and the base member equal to the command line's result."""

import json
import subprocess
import tomllib
from pathlib import Path

import pytest

import amdm
import amdm.families as families

distributed = pytest.importorskip("distributed")

ROOT = Path(__file__).resolve().parents[2]
STEPPED = ROOT / "data" / "vehicles" / "stepped.toml"
FIELDS = {"segment[0].ei": 0.05, "segment[1].ei": 0.05, "segment[1].rho_a": 0.02}


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
    with distributed.Client(cluster) as c:
        yield c
    cluster.close()


def test_a_dispersion_is_reproducible_and_exact():
    base = tomllib.loads(STEPPED.read_text())
    a = families.dispersion(base, FIELDS, count=20, seed=3)
    assert a == families.dispersion(base, FIELDS, count=20, seed=3)
    assert a != families.dispersion(base, FIELDS, count=20, seed=4)
    # member 0 is the base; the others differ in every perturbed field
    assert a[0]["segment"][1]["ei"] == "1/16"
    assert all(m["segment"][1]["ei"] != "1/16" for m in a[1:])
    with pytest.raises(amdm.InputError):
        families.dispersion(base, {"segment[5].ei": 0.1}, count=2, seed=1)


def test_twenty_vehicles_on_two_workers(client):
    base = tomllib.loads(STEPPED.read_text())
    members = families.dispersion(base, FIELDS, count=20, seed=11)
    table = families.run(members, client, modes=4, digits=10)
    assert list(table["member"]) == list(range(20))
    assert table["certified"].all()
    # every row is what this process computes for the same member
    for i in (0, 7, 19):
        direct = families.solve_member(i, members[i], {"modes": 4, "digits": 10})
        assert table.iloc[i].to_dict() == direct
    # the base member is the command line's stepped.toml
    cli = subprocess.run(
        [str(ROOT / "target" / "release" / "amdm"), "solve", "--beam", str(STEPPED), "--modes", "4", "--digits", "10", "--json"],
        capture_output=True, text=True, check=True,
    )
    want = json.loads(cli.stdout)["modes"]
    assert [table.iloc[0][f"omega_{k}"] for k in range(1, 5)] == [m["omega"] for m in want]
    # the members differ: the dispersion reached the frequencies
    assert table["omega_1"].nunique() == 20
    # the same rows whatever the tasks' share of the family
    for batch in (1, 7):
        assert families.run(members, client, batch=batch, modes=4, digits=10).equals(table)
    with pytest.raises(amdm.InputError, match="batch"):
        families.run(members, client, batch=0, modes=4, digits=10)


def test_a_member_the_engine_refuses_is_a_row_not_a_failure(client):
    base = tomllib.loads(STEPPED.read_text())
    bad = json.loads(json.dumps(base))
    bad["segment"][0]["ei"] = "-1"
    table = families.run([base, bad], client, modes=2, digits=8)
    assert list(table["certified"]) == [True, False]
    assert "segment" in table.iloc[1]["reason"]
