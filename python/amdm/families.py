"""Families of vehicles on a ``dask.distributed`` cluster: a list of vehicle
documents, or a dispersion (a base vehicle and seeded random perturbations of
named fields), each solved by :func:`amdm.solve` on Dask's own workers, the
results gathered into one table with every member's certified flag.

The same code runs on a laptop and on a cluster; only the ``Client`` differs::

    from dask.distributed import Client, LocalCluster
    import amdm.families as families

    base = tomllib.load(open("data/vehicles/two-stage.toml", "rb"))
    members = families.dispersion(base, {"segment[1].ei": 0.05, "segment[1].added_mass": 0.02}, count=200, seed=1)
    with Client(LocalCluster(n_workers=2, threads_per_worker=1)) as client:
        table = families.run(members, client, modes=4, digits=10)
    table[["member", "certified", "omega_1", "f_1_hz"]]

On a batch system, make the cluster with dask-jobqueue instead
(``SLURMCluster(cores=..., memory=..., walltime=...)`` or ``PBSCluster``),
``cluster.scale(jobs=N)``, and pass ``Client(cluster)``: each job starts Dask
workers that import this package, so it must be installed in the jobs'
Python environment (the same ``pip install ./python`` on the shared file
system). Workers are best started with one thread each: the engine runs one
request per thread, and a worker process per core uses every core.
"""

from __future__ import annotations

import copy
import random
import re
from fractions import Fraction
from typing import Any, Dict, List, Optional, Sequence, Tuple

import amdm

__all__ = ["dispersion", "run", "solve_member", "solve_members"]

_STEP = re.compile(r"^([A-Za-z_][A-Za-z0-9_]*)(?:\[(\d+)\])?$")

#: Decimal places of a perturbation factor: the factors are exact rationals
#: of this many digits, so every member is an exact vehicle.
FACTOR_DIGITS = 6


def _locate(document: Dict[str, Any], field: str) -> Tuple[Any, Any]:
    """The container and key of ``field`` (``"segment[1].ei"``,
    ``"attachment[0].mass"``, ``"load.newtons"``) in ``document``."""
    parts = field.split(".")
    node: Any = document
    for depth, part in enumerate(parts):
        match = _STEP.match(part)
        if match is None:
            raise amdm.InputError(f"cannot read {part!r} of {field!r}", "fields")
        name, index = match.group(1), match.group(2)
        last = depth == len(parts) - 1
        if not isinstance(node, dict) or name not in node:
            raise amdm.InputError(f"the vehicle has no {field!r}", "fields")
        if index is None:
            if last:
                return node, name
            node = node[name]
            continue
        items = node[name]
        at = int(index)
        if not isinstance(items, list) or at >= len(items):
            raise amdm.InputError(f"the vehicle has no {field!r}", "fields")
        if last:
            return items, at
        node = items[at]
    raise amdm.InputError(f"cannot read {field!r}", "fields")


def _exact(value: Any, field: str) -> Fraction:
    if isinstance(value, bool):
        raise amdm.InputError(f"{field!r} is not a number", "fields")
    if isinstance(value, (int, Fraction)):
        return Fraction(value)
    if isinstance(value, float):
        return Fraction(repr(value))
    if isinstance(value, str):
        return Fraction(value)
    raise amdm.InputError(f"{field!r} is not a number", "fields")


def _scaled(value: Any, factor: Fraction, field: str) -> Any:
    """``value`` (a number or a polynomial's coefficients) times ``factor``,
    as exact text."""
    if isinstance(value, list):
        return [_scaled(v, factor, field) for v in value]
    x = _exact(value, field) * factor
    return f"{x.numerator}/{x.denominator}"


def dispersion(
    base: Dict[str, Any],
    fields: Dict[str, float],
    count: int,
    seed: int,
) -> List[Dict[str, Any]]:
    """``count`` vehicles from ``base`` (a vehicle document as a dict), each
    field of ``fields`` (``"segment[1].ei"``, ``"attachment[0].mass"``,
    ``"load.newtons"``, ...) multiplied by its own factor 1 + σ·N(0, 1) with
    σ the field's relative standard deviation, rounded to
    :data:`FACTOR_DIGITS` decimals (exact). Member 0 is the base itself. The
    same seed gives the same members.

    >>> base = {"version": 1, "units": "nondimensional",
    ...         "segment": [{"from": 0, "to": 1, "ei": 1, "rho_a": 1}]}
    >>> members = dispersion(base, {"segment[0].ei": 0.1}, count=3, seed=7)
    >>> members[0]["segment"][0]["ei"], members == dispersion(base, {"segment[0].ei": 0.1}, 3, 7)
    ('1/1', True)
    """
    if count < 1:
        raise amdm.InputError("a family has at least one member", "count")
    rng = random.Random(seed)
    members = []
    for member in range(count):
        doc = copy.deepcopy(base)
        for field, sigma in fields.items():
            where, key = _locate(doc, field)
            draw = 0.0 if member == 0 else rng.gauss(0.0, 1.0)
            factor = Fraction(round(1.0 + float(sigma) * draw, FACTOR_DIGITS)).limit_denominator(10**FACTOR_DIGITS)
            if factor <= 0:
                raise amdm.InputError(f"σ = {sigma} of {field!r} drew a factor ≤ 0", "fields")
            where[key] = _scaled(where[key], factor, field)
        members.append(doc)
    return members


def solve_member(member: int, document: Dict[str, Any], options: Dict[str, Any]) -> Dict[str, Any]:
    """One row of the table: the member's number, ``certified``, the reason
    when not, and per mode k ``omega_k`` (str), its exact bounds
    ``omega_k_lower``/``omega_k_upper`` (Fraction) and, for SI vehicles,
    ``f_k_hz`` (str). A member the engine refuses is a row with
    ``certified = False`` and the error as its reason."""
    row: Dict[str, Any] = {"member": member}
    try:
        s = amdm.solve(amdm.Vehicle.from_dict(document), **options)
    except amdm.AmdmError as e:
        row.update(certified=False, reason=str(e))
        return row
    row.update(certified=s.certified, reason=s.reason)
    for m in s.modes:
        k = m.index
        row[f"kind_{k}"] = m.kind
        row[f"omega_{k}"] = m.omega
        row[f"omega_{k}_lower"] = m.omega_lower
        row[f"omega_{k}_upper"] = m.omega_upper
    for m in (s.dimensional or {}).get("modes", []):
        row[f"f_{m['index']}_hz"] = m["frequency_hz"]
    return row


def solve_members(first: int, documents: Sequence[Dict[str, Any]], options: Dict[str, Any]) -> List[Dict[str, Any]]:
    """:func:`solve_member` for each of ``documents``, numbered from
    ``first``: one Dask task's share of a family."""
    return [solve_member(first + i, d, options) for i, d in enumerate(documents)]


#: Tasks per worker thread that :func:`run` makes by default: enough to
#: even out members of unequal cost, few enough that the scheduler's cost
#: per task (a few milliseconds on a small machine, against about 0.1 s a
#: member) stays small.
TASKS_PER_THREAD = 4


def run(
    documents: Sequence[Dict[str, Any]],
    client: Optional[Any] = None,
    *,
    table: bool = True,
    batch: Optional[int] = None,
    **options: Any,
):
    """Solve every vehicle of ``documents`` on the Dask cluster of ``client``
    (default: the current client, ``distributed.get_client()``), with the
    options of :func:`amdm.solve` (``modes``, ``digits``, ``thrust``, ...).
    Returns a ``pandas.DataFrame`` with one row per member in order (or the
    list of rows with ``table=False``).

    Each Dask task solves ``batch`` consecutive members (default: the family
    split into :data:`TASKS_PER_THREAD` tasks per worker thread; ``batch=1``
    makes one task per member); the engine releases the GIL, so a worker's
    threads run tasks in parallel too. The rows do not depend on ``batch``."""
    if client is None:
        from distributed import get_client

        client = get_client()
    documents = list(documents)
    if batch is None:
        threads = max(1, sum(client.nthreads().values()))
        batch = max(1, -(-len(documents) // (TASKS_PER_THREAD * threads)))
    if batch < 1:
        raise amdm.InputError(f"at least 1 member per task, not {batch}", "batch")
    starts = list(range(0, len(documents), batch))
    futures = client.map(
        solve_members, starts, [documents[s : s + batch] for s in starts], options=options, pure=False
    )
    rows = [row for part in client.gather(futures) for row in part]
    rows.sort(key=lambda r: r["member"])
    if not table:
        return rows
    import pandas

    return pandas.DataFrame(rows)
