"""The Python package against independent sources: the command line's JSON
for the same request, closed forms computed here with mpmath, and the
behaviour promised for bad input, threads and cancellation."""

import json
import os
import signal
import subprocess
import threading
from concurrent.futures import ThreadPoolExecutor
from fractions import Fraction
from pathlib import Path

import mpmath
import pytest

import amdm

ROOT = Path(__file__).resolve().parents[2]
VEHICLES = ROOT / "data" / "vehicles"


def cli_json(*args):
    """`amdm ARGS --json` (or `--export json`) from the repository's release binary."""
    binary = Path(os.environ.get("AMDM_BIN", ROOT / "target" / "release" / "amdm"))
    assert binary.exists(), f"{binary} is missing: run `cargo build --release` first (or set AMDM_BIN)"
    out = subprocess.run([str(binary), *args], capture_output=True, text=True, check=True, cwd=ROOT)
    return json.loads(out.stdout)


def mp(x: Fraction):
    """A Fraction as an mpmath number, exactly at the working precision."""
    return mpmath.mpf(x.numerator) / x.denominator


# --- the command line's JSON -------------------------------------------------


def test_the_default_rocket_equals_the_cli():
    s = amdm.solve(amdm.Beam.preset("cone", beta="3/4"))
    assert s.to_dict() == cli_json("solve", "--beta", "3/4", "--json")
    assert amdm.solve(amdm.Beam.preset("cone")).to_dict() == cli_json("solve", "--json")
    assert s.certified and [m.index for m in s.modes] == [1, 2, 3]


def test_a_uniform_beam_under_thrust_at_the_nose_equals_the_cli():
    s = amdm.solve(
        amdm.Beam.preset("uniform"), modes=3, digits=12, thrust=1, thrust_at="nose", ends=("free", "pinned")
    )
    want = cli_json(
        "solve", "--taper", "uniform", "--left", "free", "--right", "pinned",
        "--thrust", "1", "--modes", "3", "--digits", "12", "--thrust-at", "nose", "--json",
    )
    assert s.to_dict() == want
    # the divergent mode: a negative eigenvalue, its exact bounds proved
    first = s.modes[0]
    assert first.kind == "negative" and first.lambda1_lower < first.lambda1_upper < 0


def test_alpha_and_fractions_are_the_clis_alpha():
    s = amdm.solve(amdm.Beam.preset("cone", alpha=Fraction(13, 20)), thrust="1", modes=2, digits=10)
    assert s.to_dict() == cli_json("solve", "--alpha", "0.65", "--thrust", "1", "--modes", "2", "--digits", "10", "--json")


def test_an_si_vehicle_file_equals_the_cli_with_its_frequencies_in_hz():
    path = "data/vehicles/two-stage.toml"
    v = amdm.Vehicle.from_file(ROOT / path)
    s = amdm.solve(v, modes=4, digits=10)
    want = cli_json("solve", "--beam", path, "--modes", "4", "--digits", "10", "--json")
    got = s.to_dict()
    # the same file, named by another path
    got["input"]["beam_file"]["path"] = want["input"]["beam_file"]["path"]
    assert got == want
    index, lo, hi = s.frequencies_hz()[0]
    # `amdm solve --beam` prints f1 = 2.629591074 Hz (10 digits, to nearest)
    assert index == 1 and lo < hi and lo < Fraction("2.6295910745") and Fraction("2.6295910735") < hi


def test_a_vehicle_from_text_and_from_a_dict_are_the_file():
    text = (VEHICLES / "stepped.toml").read_text()
    a = amdm.solve(amdm.Vehicle.from_toml(text), modes=2, digits=10).modes
    uniform = {"version": 1, "units": "nondimensional", "segment": [{"from": 0, "to": 1, "ei": 1, "rho_a": 1}]}
    b = amdm.solve(amdm.Vehicle.from_dict(uniform), modes=1, digits=10).modes
    want_a = cli_json("solve", "--beam", "data/vehicles/stepped.toml", "--modes", "2", "--digits", "10", "--json")
    assert [m.to_dict() for m in a] == want_a["modes"]
    want_b = cli_json("solve", "--taper", "uniform", "--modes", "1", "--digits", "10", "--json")
    assert b[0].omega == want_b["modes"][0]["omega"]


def test_sweep_and_critical_equal_the_cli():
    w = amdm.sweep(amdm.Beam.preset("uniform"), 0, 10, 4, modes=3, digits=8)
    assert w.to_dict() == cli_json(
        "sweep", "--taper", "uniform", "--thrust-from", "0", "--thrust-to", "10",
        "--steps", "4", "--modes", "3", "--digits", "8", "--json",
    )
    table = w.to_pandas()
    assert len(table) == 5 * 3 and set(table["kind"]) == {"real"}
    c = amdm.critical(amdm.Beam.preset("uniform"), digits=8)
    assert c.to_dict() == cli_json("critical", "--taper", "uniform", "--digits", "8", "--json")
    assert c.kind == "flutter" and c.certified
    lo, hi = c.bracket
    # the README's 20-digit bracket of the same flutter lies inside the
    # 8-digit one; Beal (1965): P l²/(EI) = 3 λ2 ≈ 109.9 (Galerkin, 0.19 % high)
    assert lo <= Fraction("36.56306398624594377908") and Fraction("36.56306398624594377940") <= hi
    assert abs(3 * float(lo) - 109.9) / 109.9 < 0.003
    # the proof below the bracket (docs/method.md §6.8), as the CLI's JSON
    # has it: the windows hold, and first_proved says whether the disc did
    first = c["first_instability"]
    assert first["windows_proved"] is True
    assert c.first_proved == (first["closed_cells"] == first["cells"])


def test_the_mode_shape_equals_the_clis_export():
    shape = amdm.mode_shape(amdm.Beam.preset("uniform"), 1, samples=11, digits=12, left="clamped")
    want = cli_json(
        "mode", "--taper", "uniform", "--left", "clamped", "--mode", "1",
        "--samples", "11", "--digits", "12", "--export", "json",
    )
    assert shape.to_dict() == want
    assert shape.eta.shape == (11,) and shape.certified


def test_the_modal_data_set_equals_the_clis():
    vehicle = amdm.Vehicle.from_file(VEHICLES / "two-stage.toml")
    m = amdm.modal(vehicle, 2, 8, stations=["IMU", "nose"], extra_stations={"gyro": "20"})
    want = cli_json(
        "modal", "--beam", "data/vehicles/two-stage.toml", "--modes", "2", "--digits", "8",
        "--stations", "IMU,nose", "--station", "gyro=20", "--json",
    )
    got = m.to_dict()
    # the same file, named by another path
    got["input"]["beam_file"]["path"] = want["input"]["beam_file"]["path"]
    assert got == want
    (i, lo, hi), _ = m.generalised_masses()
    # the README's table prints M = 3028.5326 kg (8 digits)
    assert i == 1 and abs(lo - Fraction("3028.5326")) < Fraction(1, 10**4) and hi - lo < Fraction(1, 10**6)
    table = m.to_pandas()
    assert list(table["station"][:2]) == ["IMU", "nose"] and "shear_n_upper" in table.columns


def test_the_modal_data_of_the_uniform_beam_hold_its_closed_form():
    # free–free: w(1) = 1 gives the generalised mass 1/4 for every elastic
    # mode, and w(0) = (−1)^(i+1) (symmetric, antisymmetric)
    m = amdm.modal(amdm.Beam.preset("uniform"), 2, 12)
    for (i, lo, hi), mode in zip(m.generalised_masses(), m.modes):
        assert lo <= Fraction(1, 4) <= hi and hi - lo < Fraction(1, 10**11)
        base = mode["stations"][0]
        assert base["names"] == ["base"]
        w_lo, w_hi = Fraction(base["w"]["lower"]), Fraction(base["w"]["upper"])
        assert w_lo <= (-1) ** (i + 1) <= w_hi


def test_the_modal_data_set_refuses_unknown_stations_naming_them():
    uniform = amdm.Beam.preset("uniform")
    with pytest.raises(amdm.InputError) as e:
        amdm.modal(uniform, stations=["gyro"])
    assert e.value.parameter == "stations" and "gyro" in str(e.value)
    with pytest.raises(amdm.InputError) as e:
        amdm.modal(uniform, normalise="station:gyro")
    assert e.value.parameter == "normalise"
    with pytest.raises(amdm.InputError) as e:
        amdm.modal(uniform, extra_stations={"gyro": 2})
    assert e.value.parameter == "extra_stations"


def test_the_flight_profile_equals_the_clis():
    path = "data/vehicles/two-stage-flight.toml"
    v = amdm.Vehicle.from_file(ROOT / path)
    f = amdm.flight(v, modes=2, digits=8)
    want = cli_json("flight", "--beam", path, "--modes", "2", "--digits", "8", "--json")
    got = f.to_dict()
    got["input"]["beam_file"] = want["input"]["beam_file"]
    assert got == want
    # at staging the first bending frequency jumps from 4.4 Hz to 18.5 Hz (README)
    hz = f.frequencies_hz(1)
    assert [t for t, _, _ in hz] == [0, 60, 120, 120, 380]
    assert hz[2][2] < 4.42 and hz[3][1] > 18.5
    assert len(f.to_pandas()) == 10
    g = amdm.flight(v, modes=1, digits=6, between=(0, 120, 2))
    assert [s["t"] for s in g.states] == ["0", "60", "120", "120"]


def test_flight_margins_hold_beals_flutter():
    # a uniform free–free SI beam (l = 2 m, EI = 8 N·m², ρA = 1 kg/m) flown at
    # 10 N: P = 3 λ2 EI/l² = 6 λ2 N, and Beal's flutter λ2* (the bracket of the
    # independent shooting in tests/common/references.rs) gives P_crit/P = 0.6 λ2*
    text = """version = 1
units = "si"
[load]
law = "inertia-relief"
at = "base"
[[segment]]
shape = "uniform"
from = 0
to = 2
ei = 8
rho_a = 1
[[flight]]
t = 0
thrust = 10
"""
    f = amdm.flight(amdm.Vehicle.from_toml(text), modes=2, digits=8, margins=True)
    ((t, lo, hi, status),) = f.margins()
    assert (t, status) == (0, "flutter-proved")
    assert lo <= Fraction("36.56306398624594377908") * Fraction(3, 5)
    assert Fraction("36.56306398624594377940") * Fraction(3, 5) <= hi
    assert hi - lo < Fraction(1, 10**6)
    g = amdm.flight(amdm.Vehicle.from_toml(text), modes=2, digits=8, margins=True, max_thrust=30)
    assert g.margins() == [(0, Fraction(18), None, "none-below-limit")]
    assert amdm.flight(amdm.Vehicle.from_toml(text), modes=2, digits=8).margins() == []


def test_the_docstring_examples_hold():
    import doctest

    import amdm.families

    failed, tried = doctest.testmod(amdm)
    assert tried > 10 and failed == 0
    failed, tried = doctest.testmod(amdm.families)
    assert tried >= 2 and failed == 0


# --- closed forms, computed here -----------------------------------------------


def roots_of(f, guesses):
    mpmath.mp.dps = 60
    return [mpmath.findroot(f, g) for g in guesses]


def test_exact_bounds_of_the_free_free_beam_contain_cos_x_cosh_x_equal_1():
    xs = roots_of(lambda x: mpmath.cos(x) * mpmath.cosh(x) - 1, [4.73, 7.85, 11.0])
    s = amdm.solve(amdm.Beam.preset("uniform"), modes=3, digits=30)
    for m, x in zip(s.modes, xs):
        assert m.certified and isinstance(m.omega_lower, Fraction)
        assert mp(m.omega_lower) <= x**2 <= mp(m.omega_upper)
        assert mp(m.lambda1_lower) <= x**4 <= mp(m.lambda1_upper)
        assert mp(m.omega_upper) - mp(m.omega_lower) < mpmath.mpf(10) ** -29 * x**2


def test_exact_bounds_of_the_cantilever_contain_cos_x_cosh_x_equal_minus_1():
    xs = roots_of(lambda x: mpmath.cos(x) * mpmath.cosh(x) + 1, [1.88, 4.69])
    s = amdm.solve(amdm.Beam.preset("uniform"), modes=2, digits=25, ends=("clamped", "free"))
    for m, x in zip(s.modes, xs):
        assert mp(m.omega_lower) <= x**2 <= mp(m.omega_upper)


def test_the_pinned_beam_has_omega_k_pi_squared_and_the_sine_shape():
    mpmath.mp.dps = 60
    s = amdm.solve(amdm.Beam.preset("uniform"), modes=3, digits=30, ends=("pinned", "pinned"))
    for k, m in enumerate(s.modes, start=1):
        assert mp(m.omega_lower) <= (k * mpmath.pi) ** 2 <= mp(m.omega_upper)
    shape = amdm.mode_shape(amdm.Beam.preset("uniform"), 1, samples=9, digits=14, left="pinned", right="pinned")
    # φ̄1 = √2 sin(πη), normalised ∫φ̄² = 1, φ̄'(0) > 0
    for eta, phi in zip(shape.eta, shape.phi):
        assert abs(phi - float(mpmath.sqrt(2) * mpmath.sin(mpmath.pi * eta))) < 1e-10


def test_exact_bounds_of_the_complete_cone_contain_its_bessel_roots():
    # sharp tip (β = 1), free base: J4(2k) I3(2k) − I4(2k) J3(2k) = 0 and
    # Ω = k², the bounded Bessel solutions ξ^-1 Z_2(2k√ξ) of (ξ⁴φ″)″ = k⁴ ξ² φ
    mpmath.mp.dps = 60

    def f(k):
        z = 2 * k
        return mpmath.besselj(4, z) * mpmath.besseli(3, z) - mpmath.besseli(4, z) * mpmath.besselj(3, z)

    grid = [mpmath.mpf(i) / 20 for i in range(10, 240)]
    brackets = [(a, b) for a, b in zip(grid, grid[1:]) if f(a) * f(b) < 0][:3]
    ks = [mpmath.findroot(f, bracket, solver="anderson") for bracket in brackets]
    s = amdm.solve(amdm.Beam.preset("cone", beta=1), modes=3, digits=30)
    assert s.certified and len(ks) == 3
    for m, k in zip(s.modes, ks):
        assert mp(m.omega_lower) <= k**2 <= mp(m.omega_upper)


# --- errors ----------------------------------------------------------------------


@pytest.mark.parametrize(
    "make, error, parameter",
    [
        (lambda: amdm.Beam.preset("cone", beta="0.2.5"), amdm.InputError, "beta"),
        (lambda: amdm.Beam.preset("cylinder"), amdm.InputError, "taper"),
        (lambda: amdm.Beam.preset("cone", alpha=17), amdm.InputError, "alpha"),
        (lambda: amdm.Beam.preset("cone", alpha="1/4", beta="3/4"), amdm.InputError, "alpha"),
        (lambda: amdm.Beam.preset("cone", beta=True), amdm.InputError, "beta"),
        (lambda: amdm.solve(amdm.Beam.preset("uniform"), thrust=10_000), amdm.LimitExceeded, "thrust"),
        (lambda: amdm.solve(amdm.Beam.preset("uniform"), modes=50), amdm.LimitExceeded, "modes"),
        (lambda: amdm.solve(amdm.Beam.preset("uniform"), modes=0), amdm.InputError, "modes"),
        (lambda: amdm.solve(amdm.Beam.preset("uniform"), left="hinged"), amdm.InputError, "left"),
        (lambda: amdm.solve(amdm.Beam.preset("uniform"), thrust=float("nan")), amdm.InputError, "thrust"),
        (lambda: amdm.solve(amdm.Beam.preset("uniform"), thrust_newtons=5), amdm.InputError, "thrust_newtons"),
        (lambda: amdm.solve("cone"), amdm.InputError, "beam"),
        (lambda: amdm.solve(amdm.Vehicle.from_file(VEHICLES / "beck.toml"), left="free"), amdm.InputError, "left"),
        (lambda: amdm.solve(amdm.Vehicle.from_file(VEHICLES / "two-stage.toml"), thrust=0), amdm.InputError, "thrust"),
        (lambda: amdm.sweep(amdm.Beam.preset("uniform"), 0, 1, 10_000), amdm.LimitExceeded, "steps"),
        (lambda: amdm.mode_shape(amdm.Beam.preset("uniform"), 0), amdm.InputError, "mode"),
        (lambda: amdm.flight(amdm.Vehicle.from_file(VEHICLES / "two-stage.toml")), amdm.InputError, "vehicle"),
        (lambda: amdm.flight(amdm.Beam.preset("uniform")), amdm.InputError, "vehicle"),
        (lambda: amdm.flight(amdm.Vehicle.from_file(VEHICLES / "two-stage-flight.toml"), between=(0, 1, 0)), amdm.InputError, "between"),
    ],
)
def test_bad_input_raises_naming_the_parameter(make, error, parameter):
    with pytest.raises(error) as e:
        make()
    assert e.value.parameter == parameter, str(e.value)
    assert str(e.value).startswith(parameter)


def test_a_bad_vehicle_file_names_the_line_and_the_field():
    text = (VEHICLES / "stepped.toml").read_text().replace("rho_a", "rhoa", 1)
    with pytest.raises(amdm.InputError) as e:
        amdm.Vehicle.from_toml(text)
    assert e.value.parameter.startswith("beam (line "), e.value.parameter
    with pytest.raises(amdm.InputError):
        amdm.Vehicle.from_file(ROOT / "no-such-file.toml")


# --- threads and stopping -----------------------------------------------------------


def test_two_threads_solve_at_once_and_agree_with_one():
    beams = [amdm.Beam.preset("cone", beta="3/4"), amdm.Beam.preset("uniform")]
    alone = [amdm.solve(b, modes=6, digits=30).to_dict() for b in beams]
    with ThreadPoolExecutor(max_workers=2) as pool:
        together = list(pool.map(lambda b: amdm.solve(b, modes=6, digits=30).to_dict(), beams))
    assert together == alone


def test_the_gil_is_released_while_the_engine_works():
    ticks = [0]
    done = threading.Event()

    def count():
        while not done.is_set():
            ticks[0] += 1

    counter = threading.Thread(target=count)
    counter.start()
    try:
        before = ticks[0]
        amdm.solve(amdm.Beam.preset("cone", beta="3/4"), modes=12, digits=100)
        during = ticks[0] - before
    finally:
        done.set()
        counter.join()
    # a call holding the GIL would let the counter run only between its
    # bytecodes, a few times; released, it counts on its own core
    assert during > 10_000, during


def test_a_cancel_token_stops_a_long_request():
    token = amdm.CancelToken()
    threading.Timer(0.3, token.cancel).start()
    with pytest.raises(amdm.Cancelled):
        amdm.solve(amdm.Beam.preset("cone", beta="3/4"), modes=20, digits=300, cancel=token)
    assert token.cancelled


def test_a_time_limit_stops_a_long_request():
    with pytest.raises(amdm.Cancelled) as e:
        amdm.solve(amdm.Beam.preset("cone", beta="3/4"), modes=20, digits=300, time_limit=0.3)
    assert "did not finish within 0.3 s" in str(e.value)
    with pytest.raises(amdm.Cancelled):
        amdm.sweep(amdm.Beam.preset("cone", beta="3/4"), 0, 10, 40, modes=4, digits=100, time_limit=0.2)


def test_ctrl_c_stops_a_request_with_keyboard_interrupt():
    # Python's own Ctrl-C handler, whatever the test runner inherited (a
    # process started in the background of a non-interactive shell starts
    # with SIGINT ignored, and Python then installs no handler)
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
        with pytest.raises(KeyboardInterrupt):
            amdm.solve(amdm.Beam.preset("cone", beta="3/4"), modes=20, digits=300)
    finally:
        signal.signal(signal.SIGINT, previous)
    # the engine is usable again at once
    assert amdm.solve(amdm.Beam.preset("uniform"), modes=1, digits=10).certified
