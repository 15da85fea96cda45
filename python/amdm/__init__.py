"""amdm from Python: certified natural frequencies and mode shapes of
nonuniform slender beams under thrust, by the Adomian modified decomposition
method in exact arithmetic (the Rust engine, called in-process; no
subprocess).

A frequency is *certified* only where the engine proved it: each printed
interval holds exactly one eigenvalue of the paper's Eq. (17), and the i-th
interval the i-th one. Bounds come as exact ``fractions.Fraction`` (the proved
binary bounds themselves), decimals as ``str`` (rounded outward, as the
command line's JSON prints them), and ``float`` for convenience only.

>>> import amdm
>>> rocket = amdm.Beam.preset("cone", beta="3/4")       # the paper's rocket, α = 1/4
>>> s = amdm.solve(rocket, modes=3, digits=20)
>>> s.certified, s.modes[0].omega
(True, '15.126609607971452965')
>>> lo, hi = s.modes[0].omega_bounds                    # exact Fractions
>>> lo < hi and float(lo) > 15.1266
True

Numbers are given exactly: ``"1/4"``, ``"0.25"``, ``Fraction(1, 4)`` and
``1`` mean what they say; a float is read by its shortest repr (``0.1`` is
1/10, as typed). The engine releases the GIL while it works, so threads and
Dask workers run in parallel, and Ctrl-C stops a long request (the engine is
cancelled at its next re-expansion step and ``KeyboardInterrupt`` is raised).
"""

from __future__ import annotations

import json
import math
from decimal import Decimal
from fractions import Fraction
from typing import Any, Dict, List, Optional, Tuple, Union

from . import _amdm

__all__ = [
    "AmdmError",
    "Beam",
    "CancelToken",
    "Cancelled",
    "Critical",
    "Flight",
    "InputError",
    "InternalError",
    "LimitExceeded",
    "Modal",
    "Mode",
    "ModeShape",
    "ProofNotReached",
    "Solution",
    "Sweep",
    "Vehicle",
    "critical",
    "flight",
    "modal",
    "mode_shape",
    "solve",
    "sweep",
]

__version__ = _amdm.__version__

Number = Union[int, str, Fraction, Decimal, float]

CancelToken = _amdm.CancelToken
CancelToken.__doc__ = """A flag that stops the requests it is given to (``cancel=token``)
from any thread: ``token.cancel()`` makes each raise :class:`Cancelled`."""


class AmdmError(Exception):
    """An error of the engine. ``parameter`` names the argument at fault (or
    ``None``), ``message`` says why."""

    def __init__(self, message: str, parameter: Optional[str] = None):
        super().__init__(f"{parameter}: {message}" if parameter else message)
        self.parameter = parameter
        self.message = message


class InputError(AmdmError, ValueError):
    """A bad argument or vehicle file; ``parameter`` names it (``"beta"``,
    ``"left"``, ``"beam (line 7, segment[0].ei)"``)."""


class LimitExceeded(InputError):
    """A request beyond one of the engine's documented limits (|λ2| ≤ 1000,
    ≤ 24 modes, ≤ 1000 digits, ...): refused before any work."""


class Cancelled(AmdmError):
    """The request was stopped by its ``cancel`` token or its ``time_limit``;
    nothing of it is reported."""


class ProofNotReached(AmdmError):
    """A proof the request needs could not be completed."""


class InternalError(AmdmError, RuntimeError):
    """A fault inside the engine (a Rust panic), caught at the boundary."""


_KINDS = {
    "input": InputError,
    "limit": LimitExceeded,
    "cancelled": Cancelled,
    "proof": ProofNotReached,
    "internal": InternalError,
}


def _raise_from(e: "_amdm.EngineError") -> AmdmError:
    kind, parameter, message = e.args
    return _KINDS.get(kind, AmdmError)(message, parameter)


def _engine(function, *args, **kwargs):
    try:
        return function(*args, **kwargs)
    except _amdm.EngineError as e:
        raise _raise_from(e) from None


def _exact(value: Optional[Number], name: str) -> Optional[str]:
    """``value`` as exact text for the engine."""
    if value is None:
        return None
    if isinstance(value, bool):
        raise InputError("expected a number, not a bool", name)
    if isinstance(value, int):
        return str(value)
    if isinstance(value, Fraction):
        return f"{value.numerator}/{value.denominator}"
    if isinstance(value, float):
        if not math.isfinite(value):
            raise InputError(f"{value!r} is not a finite number", name)
        return repr(value)
    if isinstance(value, Decimal):
        if not value.is_finite():
            raise InputError(f"{value} is not a finite number", name)
        return str(value)
    if isinstance(value, str):
        return value
    raise InputError(f"expected a number (int, str, Fraction, Decimal or float), not {type(value).__name__}", name)


def _word(value: Optional[str], name: str) -> Optional[str]:
    if value is None or isinstance(value, str):
        return value
    raise InputError(f"expected a string, not {type(value).__name__}", name)


def _count(value: Any, name: str) -> int:
    if isinstance(value, bool) or not isinstance(value, int):
        raise InputError(f"expected an int, not {type(value).__name__}", name)
    if value < 0:
        raise InputError(f"must not be negative, got {value}", name)
    return value


def _seconds(value: Optional[float]) -> Optional[float]:
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise InputError("expected seconds as a number", "time_limit")
    return float(value)


class Beam:
    """A preset beam: a cone, a wedge or the uniform beam (the paper's
    Eq. 11–12), with taper β = 1 − α.

    >>> Beam.preset("cone", alpha="1/4").beta
    Fraction(3, 4)
    >>> Beam.preset("uniform").taper
    'uniform'
    """

    def __init__(self, inner: "_amdm.PresetBeam"):
        self._inner = inner

    @classmethod
    def preset(cls, taper: str = "cone", *, alpha: Optional[Number] = None, beta: Optional[Number] = None) -> "Beam":
        """``taper`` is ``"cone"``, ``"wedge"`` or ``"uniform"``; give α =
        b1/b0 (``alpha``, the label of the paper's Tables 3–4) or the paper's β
        (``beta``), not both (default: β = 3/4, or 0 for the uniform beam).

        Raises :class:`InputError` naming ``taper``, ``alpha`` or ``beta``."""
        return cls(_engine(_amdm.PresetBeam, _word(taper, "taper"), _exact(alpha, "alpha"), _exact(beta, "beta")))

    @property
    def taper(self) -> str:
        """``cone``, ``wedge`` or ``uniform``."""
        return self._inner.taper

    @property
    def beta(self) -> Fraction:
        """β, exactly."""
        return Fraction(self._inner.beta)

    def __repr__(self) -> str:
        return f"amdm.Beam.preset({self.taper!r}, beta={str(self.beta)!r})"


class Vehicle:
    """A general beam from a vehicle file (docs/vehicle-file.md): segments,
    station tables, propellant, point masses, springs, its ends and thrust.

    >>> v = Vehicle.from_dict({"version": 1, "units": "nondimensional",
    ...     "segment": [{"from": 0, "to": 1, "ei": 1, "rho_a": 1}]})
    >>> v.units
    'nondimensional'
    """

    def __init__(self, inner: "_amdm.Vehicle"):
        self._inner = inner

    @classmethod
    def from_toml(cls, text: str) -> "Vehicle":
        """Parse the TOML text of a vehicle file. Raises :class:`InputError`
        naming the line and the field."""
        return cls(_engine(_amdm.Vehicle.parse, text, "toml", None))

    @classmethod
    def from_json(cls, text: str) -> "Vehicle":
        """Parse the JSON text of a vehicle file (the same fields as TOML)."""
        return cls(_engine(_amdm.Vehicle.parse, text, "json", None))

    @classmethod
    def from_file(cls, path: Any) -> "Vehicle":
        """Read a vehicle file (TOML or JSON, by extension or content)."""
        return cls(_engine(_amdm.Vehicle.read, str(path)))

    @classmethod
    def from_dict(cls, document: Dict[str, Any]) -> "Vehicle":
        """A vehicle file given as a dict (what ``json.load`` of a JSON file
        gives). Numbers are best given as strings (``"1/3"``); a float is
        written by its shortest repr and read exactly as that decimal."""
        return cls.from_json(json.dumps(document))

    @property
    def name(self) -> Optional[str]:
        """The file's ``name``."""
        return self._inner.name

    @property
    def units(self) -> str:
        """``si`` or ``nondimensional``."""
        return self._inner.units

    @property
    def frequency_scale(self) -> Fraction:
        """EI_ref/(ρA_ref l⁴) in s⁻², exactly: ω² = λ1 times this."""
        return Fraction(self._inner.frequency_scale)

    def __repr__(self) -> str:
        return f"<amdm.Vehicle {self.name!r} ({self.units})>"


def _inner(beam: Union[Beam, Vehicle]):
    if isinstance(beam, (Beam, Vehicle)):
        return beam._inner
    raise InputError("expected an amdm.Beam or an amdm.Vehicle", "beam")


def _frac(text: Optional[str]) -> Optional[Fraction]:
    return None if text is None else Fraction(text)


class Mode:
    """One eigenvalue of a :class:`Solution`, with the JSON's names:
    ``index``, ``kind`` (``real``, ``negative``, ``complex-pair``), the
    decimals ``omega``, ``lambda1`` (str), the bounds ``omega_lower``,
    ``omega_upper``, ``lambda1_lower``, ``lambda1_upper`` (exact
    ``Fraction``: the proved bounds themselves where the engine proved them,
    else the JSON's outward-rounded decimals), ``certified`` and ``reason``."""

    def __init__(self, entry: Dict[str, Any], exact: Optional[Tuple[str, str, str, str]]):
        self._entry = entry
        self.index: int = entry["index"]
        self.kind: str = entry["kind"]
        self.certified: bool = bool(entry.get("certified", False))
        self.reason: Optional[str] = entry.get("reason")
        self.omega: Optional[str] = entry.get("omega")
        self.lambda1: Optional[str] = entry.get("lambda1")
        decimal = lambda key: _frac(entry.get(key))  # noqa: E731
        if exact is not None and self.kind == "real":
            l_lo, l_hi, o_lo, o_hi = (Fraction(x) for x in exact)
            self.lambda1_lower, self.lambda1_upper = l_lo, l_hi
            self.omega_lower, self.omega_upper = o_lo, o_hi
        elif exact is not None and self.kind == "negative":
            self.lambda1_lower, self.lambda1_upper = Fraction(exact[0]), Fraction(exact[1])
            self.omega_lower = self.omega_upper = None
            self.growth_rate_lower, self.growth_rate_upper = Fraction(exact[2]), Fraction(exact[3])
        else:
            self.lambda1_lower, self.lambda1_upper = decimal("lambda1_lower"), decimal("lambda1_upper")
            self.omega_lower, self.omega_upper = decimal("omega_lower"), decimal("omega_upper")
        self.growth_rate: Optional[str] = entry.get("growth_rate")

    @property
    def omega_bounds(self) -> Tuple[Optional[Fraction], Optional[Fraction]]:
        """(Ω lower, Ω upper), exact."""
        return self.omega_lower, self.omega_upper

    @property
    def lambda1_bounds(self) -> Tuple[Optional[Fraction], Optional[Fraction]]:
        """(λ1 lower, λ1 upper), exact."""
        return self.lambda1_lower, self.lambda1_upper

    @property
    def omega_float(self) -> Optional[float]:
        """Ω = √λ1 as a float (convenience only; not a bound)."""
        return None if self.omega is None else float(self.omega)

    def to_dict(self) -> Dict[str, Any]:
        """The JSON entry of this mode, as the command line prints it."""
        return dict(self._entry)

    def __repr__(self) -> str:
        status = "certified" if self.certified else f"not certified: {self.reason}"
        return f"<amdm.Mode {self.index} {self.kind} Ω = {self.omega} ({status})>"


class _Result:
    """A result holding the command line's JSON object."""

    def __init__(self, document: Dict[str, Any]):
        self._json = document

    def to_dict(self) -> Dict[str, Any]:
        """The command line's JSON object for the same request (``amdm ...
        --json``), as a dict."""
        return json.loads(json.dumps(self._json))

    @property
    def input(self) -> Dict[str, Any]:
        """The exact parameters of the request (the JSON's ``input``)."""
        return self._json["input"]


class Solution(_Result):
    """What :func:`solve` returns: ``modes`` (list of :class:`Mode`),
    ``certified``, ``modes_certified``, ``spectrum_certified``, ``reason``,
    ``spectrum``, ``truncation_bound`` and, for an SI vehicle file,
    ``dimensional`` (ω in rad/s and f in Hz with outward-rounded bounds)."""

    def __init__(self, document: Dict[str, Any], exact: List[Tuple[int, str, str, str, str]]):
        super().__init__(document)
        by_index = {b[0]: b[1:] for b in exact}
        self.modes: List[Mode] = [Mode(m, by_index.get(m["index"])) for m in document["modes"]]
        self.certified: bool = document["certified"]
        self.modes_certified: bool = document.get("modes_certified", False)
        self.spectrum_certified: bool = document.get("spectrum_certified", False)
        self.reason: Optional[str] = document.get("reason")
        self.spectrum: Optional[Dict[str, Any]] = document.get("spectrum")
        self.truncation_bound: Optional[Dict[str, Any]] = document.get("truncation_bound")
        self.dimensional: Optional[Dict[str, Any]] = document.get("dimensional")

    def frequencies_hz(self) -> List[Tuple[int, Fraction, Fraction]]:
        """(index, f lower, f upper) in Hz for an SI vehicle file, from the
        JSON's outward-rounded decimals (so still bounds); empty otherwise."""
        if not self.dimensional:
            return []
        return [
            (m["index"], Fraction(m["frequency_hz_lower"]), Fraction(m["frequency_hz_upper"]))
            for m in self.dimensional["modes"]
        ]

    def to_pandas(self):
        """The modes as a ``pandas.DataFrame`` (one row a mode, the JSON's
        columns; pandas is needed for this call only)."""
        import pandas

        return pandas.DataFrame([m.to_dict() for m in self.modes])

    def __repr__(self) -> str:
        return f"<amdm.Solution {len(self.modes)} modes, certified: {self.certified}>"


class Critical(_Result):
    """What :func:`critical` returns: ``kind`` (``flutter``, ``divergence``
    or ``None`` when none was found), ``lambda2`` (str), ``certified``, the
    proved bracket of λ2 as exact Fractions in ``bracket`` (or ``None``),
    ``first_proved`` (whether the instability is proved the first below the
    bracket, docs/method.md §6.8; what was proved is in
    ``result["first_instability"]``), and every field of the JSON by
    ``result["field"]`` or ``to_dict()``."""

    def __init__(self, document: Dict[str, Any], bracket: Optional[Tuple[str, str]]):
        super().__init__(document)
        self.bracket: Optional[Tuple[Fraction, Fraction]] = (
            None if bracket is None else (Fraction(bracket[0]), Fraction(bracket[1]))
        )
        self.certified: bool = bool(document.get("certified", False))
        self.kind: Optional[str] = document.get("kind")
        self.lambda2: Optional[str] = document.get("lambda2")
        self.first_proved: bool = bool(document.get("first_proved", False))

    def __getitem__(self, key: str) -> Any:
        return self._json[key]

    def __repr__(self) -> str:
        return f"<amdm.Critical certified: {self.certified}, bracket: {self.bracket}>"


class Sweep(_Result):
    """What :func:`sweep` returns: ``points`` (the JSON's list, one per grid
    thrust) and ``to_pandas()``, one row per (thrust, mode)."""

    def __init__(self, document: Dict[str, Any]):
        super().__init__(document)
        self.points: List[Dict[str, Any]] = document.get("points", [])

    def to_pandas(self):
        """One row per thrust and mode: ``lambda2`` and the mode's JSON
        fields (pandas is needed for this call only)."""
        import pandas

        rows = []
        for p in self.points:
            for m in p.get("modes", []):
                row = {"lambda2": p.get("lambda2")}
                row.update(m)
                rows.append(row)
        return pandas.DataFrame(rows)

    def __repr__(self) -> str:
        return f"<amdm.Sweep {len(self.points)} points>"


class ModeShape(_Result):
    """What :func:`mode_shape` returns: ``eta``, ``phi``, ``dphi``, ``ddphi``
    (numpy arrays of φ̄, φ̄′, φ̄″ on the grid, normalised ∫φ̄² dη = 1),
    ``omega`` (str) and ``certified``; the whole export in ``to_dict()``."""

    def __init__(self, document: Dict[str, Any]):
        super().__init__(document)
        import numpy

        table = document.get("samples") or {"columns": [], "rows": []}
        columns = table["columns"]

        def column(name: str):
            if name not in columns:
                return numpy.array([], dtype=float)
            at = columns.index(name)
            return numpy.array([float(row[at]) for row in table["rows"]], dtype=float)

        self.eta = column("eta")
        self.phi = column("phi")
        self.dphi = column("dphi_deta")
        self.ddphi = column("d2phi_deta2")
        mode = document.get("mode") or {}
        self.omega: Optional[str] = mode.get("omega")
        self.certified: bool = mode.get("status") == "certified"

    def __repr__(self) -> str:
        return f"<amdm.ModeShape Ω = {self.omega}, {len(self.eta)} samples>"


def _bounds(entry: Dict[str, str]) -> Tuple[Fraction, Fraction]:
    """An enclosure of the modal JSON (outward-rounded decimals) as Fractions."""
    return Fraction(entry["lower"]), Fraction(entry["upper"])


class Modal(_Result):
    """What :func:`modal` returns: ``modes``, the JSON's list (per mode its
    ``index``, ``certified``, ``omega``, ``generalised_mass``, effective
    masses, ``stations`` with w, w′, w″, the moment and the shear, ``si``
    values for an SI file, and ``left`` under thrust), ``normalisation`` and
    ``left_eigenvectors`` (what is known of them); every value an enclosure
    ``{"lower", "upper", "value"}`` of the true eigenfunction's."""

    def __init__(self, document: Dict[str, Any]):
        super().__init__(document)
        modal = document["modal"]
        self.modes: List[Dict[str, Any]] = modal["modes"]
        self.normalisation: str = modal["normalisation"]
        self.left_eigenvectors: str = modal["left_eigenvectors"]

    def generalised_masses(self) -> List[Tuple[int, Fraction, Fraction]]:
        """(index, M lower, M upper) of each mode with proved data: in kg for
        an SI vehicle file, nondimensional otherwise."""
        out = []
        for m in self.modes:
            if not m.get("certified"):
                continue
            entry = m["si"]["generalised_mass_kg"] if "si" in m else m["generalised_mass"]
            out.append((m["index"], *_bounds(entry)))
        return out

    def to_pandas(self):
        """One row per mode and station: ``mode``, ``station`` (its names),
        ``side``, ``eta`` and each quantity's value, lower and upper bound
        (SI columns for an SI file; pandas is needed for this call only)."""
        import pandas

        rows = []
        for m in self.modes:
            for st in m.get("stations", []):
                row = {"mode": m["index"], "station": " ".join(st["names"]), "side": st["side"], "eta": st["eta"]}
                values = st.get("si", {k: st[k] for k in ("w", "dw", "d2w", "moment", "shear")})
                for name, e in values.items():
                    row[name] = e["value"]
                    row[name + "_lower"] = e["lower"]
                    row[name + "_upper"] = e["upper"]
                rows.append(row)
        return pandas.DataFrame(rows)

    def __repr__(self) -> str:
        return f"<amdm.Modal {len(self.modes)} modes, {self.normalisation}>"


class Flight(_Result):
    """What :func:`flight` returns: ``states`` (the JSON's list: per state
    ``t``, ``name``, ``thrust_n``, ``mass_kg``, ``acceleration_m_s2``,
    ``fills``, ``drops`` and ``modes`` with f in Hz and its outward-rounded
    bounds), ``close_approaches``, ``to_dict()`` and ``to_pandas()``."""

    def __init__(self, document: Dict[str, Any]):
        super().__init__(document)
        self.states: List[Dict[str, Any]] = document["states"]
        self.close_approaches: List[Dict[str, Any]] = document.get("close_approaches", [])

    def frequencies_hz(self, mode: int = 1) -> List[Tuple[Fraction, Fraction, Fraction]]:
        """(t in s, f lower, f upper) of mode ``mode`` at every state where it
        is a real mode (the JSON's outward-rounded decimals, still bounds)."""
        out = []
        for st in self.states:
            for m in st["modes"]:
                if m["index"] == mode and m["kind"] == "real":
                    out.append((Fraction(st["t"]), Fraction(m["frequency_hz_lower"]), Fraction(m["frequency_hz_upper"])))
        return out

    def margins(self) -> List[Tuple[Fraction, Optional[Fraction], Optional[Fraction], str]]:
        """(t in s, P_crit/P lower, P_crit/P upper, status) at every state of
        a flight asked with ``margins=True`` (the JSON's outward-rounded
        decimals; ``None`` where there is no such bound: no critical thrust
        below the limit has only a lower bound, an unstable state none)."""
        out = []
        for st in self.states:
            m = st.get("margin")
            if m is None:
                continue
            lo = None if m["margin_lower"] is None else Fraction(m["margin_lower"])
            hi = None if m["margin_upper"] is None else Fraction(m["margin_upper"])
            out.append((Fraction(st["t"]), lo, hi, m["status"]))
        return out

    def to_pandas(self):
        """One row per state and mode: ``t``, ``name``, ``thrust_n``,
        ``mass_kg`` and the mode's fields (pandas is needed for this call
        only)."""
        import pandas

        rows = []
        for st in self.states:
            for m in st["modes"]:
                row = {k: st[k] for k in ("t", "name", "thrust_n", "mass_kg", "acceleration_m_s2")}
                row.update(m)
                rows.append(row)
        return pandas.DataFrame(rows)

    def __repr__(self) -> str:
        return f"<amdm.Flight {len(self.states)} states>"


def _model_kwargs(model, left, right, thrust_at, load) -> Dict[str, Any]:
    return dict(
        model=_word(model, "model"),
        left=_word(left, "left"),
        right=_word(right, "right"),
        thrust_at=None if thrust_at is None else _exact(thrust_at, "thrust_at"),
        load=_word(load, "load"),
    )


def solve(
    beam: Union[Beam, Vehicle],
    modes: int = 3,
    digits: int = 20,
    *,
    thrust: Optional[Number] = None,
    thrust_pl2: Optional[Number] = None,
    thrust_newtons: Optional[Number] = None,
    thrust_at: Optional[Union[str, Number]] = None,
    load: Optional[str] = None,
    left: Optional[str] = None,
    right: Optional[str] = None,
    ends: Optional[Tuple[str, str]] = None,
    model: Optional[str] = None,
    max_terms: Optional[int] = None,
    time_limit: Optional[float] = None,
    cancel: Optional[CancelToken] = None,
) -> Solution:
    """The certified first ``modes`` eigenvalues Ω_i = √λ1 (``amdm solve``).

    ``thrust`` is λ2 (Eq. 16), ``thrust_pl2`` P l²/(E I_ref), ``thrust_newtons``
    P in N (SI vehicle files); ``thrust_at`` is ``"base"`` (default),
    ``"nose"`` or a station η; ``load`` ``"inertia-relief"`` (default),
    ``"follower"`` or ``"dead"``; ``left``/``right`` (or ``ends=(left,
    right)``) ``"free"``, ``"clamped"``, ``"pinned"``, ``"sliding"`` or
    ``"spring:kt=A,kr=B"``; ``model`` ``"eq17"`` or ``"paper-eq18"``.
    ``time_limit`` (seconds) and ``cancel`` stop it with :class:`Cancelled`.

    >>> s = solve(Beam.preset("uniform"), modes=1, digits=12, ends=("clamped", "free"))
    >>> s.modes[0].omega                                    # 1.8751040687…²
    '3.51601526850'

    Raises :class:`InputError` (naming the argument), :class:`LimitExceeded`,
    :class:`Cancelled`."""
    if ends is not None:
        if left is not None or right is not None:
            raise InputError("give ends or left/right, not both", "ends")
        left, right = ends
    text, exact = _engine(
        _amdm.solve,
        _inner(beam),
        _count(modes, "modes"),
        _count(digits, "digits"),
        max_terms=None if max_terms is None else _count(max_terms, "max_terms"),
        thrust=_exact(thrust, "thrust"),
        thrust_pl2=_exact(thrust_pl2, "thrust_pl2"),
        thrust_newtons=_exact(thrust_newtons, "thrust_newtons"),
        time_limit=_seconds(time_limit),
        cancel=cancel,
        **_model_kwargs(model, left, right, thrust_at, load),
    )
    return Solution(json.loads(text), exact)


def critical(
    beam: Union[Beam, Vehicle],
    digits: int = 20,
    *,
    max_thrust: Number = 100,
    modes: int = 3,
    thrust_at: Optional[Union[str, Number]] = None,
    load: Optional[str] = None,
    left: Optional[str] = None,
    right: Optional[str] = None,
    model: Optional[str] = None,
    max_terms: Optional[int] = None,
    time_limit: Optional[float] = None,
    cancel: Optional[CancelToken] = None,
) -> Critical:
    """The first critical thrust (flutter or divergence) in 0 < λ2 ≤
    ``max_thrust``, found along the certified spectrum and bracketed by proof
    (``amdm critical``).

    >>> c = critical(Beam.preset("uniform"), digits=8)     # Beal's flutter, P l²/(EI) = 3 λ2 ≈ 109.7
    >>> c.kind, c.lambda2, c.certified
    ('flutter', '36.563064', True)
    >>> c.bracket[0] < Fraction("36.56306398624594377908") < c.bracket[1]   # the 20-digit value
    True
    """
    text, bracket = _engine(
        _amdm.critical,
        _inner(beam),
        _count(digits, "digits"),
        _exact(max_thrust, "max_thrust"),
        _count(modes, "modes"),
        max_terms=None if max_terms is None else _count(max_terms, "max_terms"),
        time_limit=_seconds(time_limit),
        cancel=cancel,
        **_model_kwargs(model, left, right, thrust_at, load),
    )
    return Critical(json.loads(text), bracket)


def sweep(
    beam: Union[Beam, Vehicle],
    thrust_from: Number,
    thrust_to: Number,
    steps: int,
    *,
    modes: int = 4,
    digits: int = 10,
    thrust_at: Optional[Union[str, Number]] = None,
    load: Optional[str] = None,
    left: Optional[str] = None,
    right: Optional[str] = None,
    model: Optional[str] = None,
    max_terms: Optional[int] = None,
    time_limit: Optional[float] = None,
    cancel: Optional[CancelToken] = None,
) -> Sweep:
    """Ω_i(λ2) on the exact grid thrust_from + k (thrust_to − thrust_from)/steps,
    k = 0..steps (``amdm sweep``); complex pairs past a coalescence.

    >>> w = sweep(Beam.preset("uniform"), 0, 10, 2, modes=2, digits=6)
    >>> len(w.points)
    3
    """
    text = _engine(
        _amdm.sweep,
        _inner(beam),
        _exact(thrust_from, "thrust_from"),
        _exact(thrust_to, "thrust_to"),
        _count(steps, "steps"),
        _count(modes, "modes"),
        _count(digits, "digits"),
        max_terms=None if max_terms is None else _count(max_terms, "max_terms"),
        time_limit=_seconds(time_limit),
        cancel=cancel,
        **_model_kwargs(model, left, right, thrust_at, load),
    )
    return Sweep(json.loads(text))


def mode_shape(
    beam: Union[Beam, Vehicle],
    mode: int = 1,
    *,
    samples: int = 101,
    digits: int = 16,
    thrust: Optional[Number] = None,
    thrust_pl2: Optional[Number] = None,
    thrust_newtons: Optional[Number] = None,
    thrust_at: Optional[Union[str, Number]] = None,
    load: Optional[str] = None,
    left: Optional[str] = None,
    right: Optional[str] = None,
    model: Optional[str] = None,
    terms: Optional[int] = None,
    max_terms: Optional[int] = None,
    time_limit: Optional[float] = None,
    cancel: Optional[CancelToken] = None,
) -> ModeShape:
    """The normalised shape of mode ``mode`` at its certified eigenvalue
    (Eq. 38–40; ``amdm mode --export json``), on η_k = k/(samples − 1).

    >>> s = mode_shape(Beam.preset("uniform"), 1, samples=5, digits=10, left="clamped")
    >>> s.eta.tolist()
    [0.0, 0.25, 0.5, 0.75, 1.0]
    """
    text = _engine(
        _amdm.mode_shape,
        _inner(beam),
        _count(mode, "mode"),
        _count(samples, "samples"),
        _count(digits, "digits"),
        terms=None if terms is None else _count(terms, "terms"),
        max_terms=None if max_terms is None else _count(max_terms, "max_terms"),
        thrust=_exact(thrust, "thrust"),
        thrust_pl2=_exact(thrust_pl2, "thrust_pl2"),
        thrust_newtons=_exact(thrust_newtons, "thrust_newtons"),
        time_limit=_seconds(time_limit),
        cancel=cancel,
        **_model_kwargs(model, left, right, thrust_at, load),
    )
    return ModeShape(json.loads(text))


def modal(
    beam: Union[Beam, Vehicle],
    modes: int = 3,
    digits: int = 10,
    *,
    normalise: str = "nose",
    stations: Optional[List[str]] = None,
    extra_stations: Optional[Dict[str, Number]] = None,
    thrust: Optional[Number] = None,
    thrust_pl2: Optional[Number] = None,
    thrust_newtons: Optional[Number] = None,
    thrust_at: Optional[Union[str, Number]] = None,
    load: Optional[str] = None,
    left: Optional[str] = None,
    right: Optional[str] = None,
    ends: Optional[Tuple[str, str]] = None,
    model: Optional[str] = None,
    time_limit: Optional[float] = None,
    cancel: Optional[CancelToken] = None,
) -> Modal:
    """The modal data set of the first ``modes`` modes (``amdm modal
    --json``): proved enclosures of the true eigenfunction at the stations
    (the base, a vehicle file's ``[[station]]`` tables and named attachments,
    ``extra_stations`` as name → x in m for an SI file or η otherwise, the
    nose; ``stations`` lists only those named), the generalised and effective
    masses and, under thrust, the left eigenvectors. ``normalise`` is
    ``"nose"`` (w = 1 at η = 1), ``"base"``, ``"mass"`` (generalised mass 1)
    or ``"station:NAME"``.

    >>> m = modal(Beam.preset("uniform"), 1, 10, extra_stations={"middle": "1/2"})
    >>> lo, hi = m.generalised_masses()[0][1:]          # the closed form: 1/4
    >>> lo <= Fraction(1, 4) <= hi
    True

    The thrust, load, end and model arguments are those of :func:`solve`.
    Raises :class:`InputError` (naming the argument: an unknown station in
    ``stations`` or ``normalise``, one outside the beam in
    ``extra_stations``), :class:`LimitExceeded`, :class:`Cancelled`."""
    if ends is not None:
        if left is not None or right is not None:
            raise InputError("give ends or left/right, not both", "ends")
        left, right = ends
    text = _engine(
        _amdm.modal,
        _inner(beam),
        _count(modes, "modes"),
        _count(digits, "digits"),
        normalise=_word(normalise, "normalise"),
        extra=[(str(k), _exact(v, "extra_stations")) for k, v in (extra_stations or {}).items()],
        listed=None if stations is None else [str(n) for n in stations],
        thrust=_exact(thrust, "thrust"),
        thrust_pl2=_exact(thrust_pl2, "thrust_pl2"),
        thrust_newtons=_exact(thrust_newtons, "thrust_newtons"),
        time_limit=_seconds(time_limit),
        cancel=cancel,
        **_model_kwargs(model, left, right, thrust_at, load),
    )
    return Modal(json.loads(text))


def flight(
    vehicle: Vehicle,
    modes: int = 4,
    digits: int = 10,
    *,
    between: Optional[Tuple[Number, Number, int]] = None,
    max_terms: Optional[int] = None,
    margins: bool = False,
    max_thrust: Number = "100",
    time_limit: Optional[float] = None,
    cancel: Optional[CancelToken] = None,
) -> Flight:
    """Every state of a vehicle file's ``[[flight]]`` profile certified as
    :func:`solve` certifies a beam (``amdm flight --json``): the file's
    states, or with ``between=(t0, t1, steps)`` the grid t0 + k (t1 − t0)/steps
    with the fills and the thrust linear in t between the file's states.
    With ``margins=True`` each state also carries ``margin`` (``amdm flight
    --margins``): the first critical thrust of its beam searched in
    0 < λ2 ≤ ``max_thrust``, in N, and P_crit/P with bounds (see
    :meth:`Flight.margins`).

    >>> bar = Vehicle.from_toml('''version = 1
    ... units = "si"
    ... [[segment]]
    ... shape = "uniform"
    ... from = 0
    ... to = 10
    ... ei = 1e6
    ... rho_a = 10
    ... [[flight]]
    ... t = 0
    ... thrust = 0
    ... ''')
    >>> t, lo, hi = flight(bar, modes=1, digits=6).frequencies_hz()[0]
    >>> t, float(lo) < 11.26029829 < float(hi)  # 4.7300407² √(EI/(ρA l⁴)) / 2π
    (Fraction(0, 1), True)

    Raises :class:`InputError` (a file without states, a bad ``between``),
    :class:`LimitExceeded`, :class:`Cancelled`."""
    if not isinstance(vehicle, Vehicle):
        raise InputError("expected an amdm.Vehicle with [[flight]] states", "vehicle")
    grid = None
    if between is not None:
        if len(between) != 3:
            raise InputError("between is (t0, t1, steps)", "between")
        grid = (_exact(between[0], "between"), _exact(between[1], "between"), _count(between[2], "between"))
    text = _engine(
        _amdm.flight,
        _inner(vehicle),
        _count(modes, "modes"),
        _count(digits, "digits"),
        between=grid,
        max_terms=None if max_terms is None else _count(max_terms, "max_terms"),
        margins=bool(margins),
        max_thrust=_exact(max_thrust, "max_thrust"),
        time_limit=_seconds(time_limit),
        cancel=cancel,
    )
    return Flight(json.loads(text))
