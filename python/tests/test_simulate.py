"""simulate() against the CLI's JSON summary of the same run, the grid and the arrays' layout,
slowflow() against the CLI's CSV, and cancellation by KeyboardInterrupt."""
import _thread
import json
import math
import threading
import time

import numpy as np
import pytest

import chainlab
from conftest import run_cli


@pytest.fixture(scope="module")
def fig6b():
    return chainlab.simulate(preset="fig6b")


def test_fig6b_summary_equals_the_clis_json(cli, tmp_path, fig6b):
    # The module keeps the trace, as the CLI does with --csv: the same path, the same counts.
    out = tmp_path / "fig6b.json"
    run_cli(cli, "simulate", "--preset", "fig6b", "--quiet", "--json", str(out),
            "--csv", str(tmp_path / "fig6b.csv"))
    expected = json.loads(out.read_text())
    got = fig6b.summary
    # The file also says what produced it; the module's result is the run itself.
    assert set(got) == set(expected) - {"provenance"}
    for key in ("regime", "analysis_valid", "window_samples", "status", "solver", "final"):
        assert got[key] == expected[key], key
    assert got["oscillators"] == expected["oscillators"]
    # Fig. 6b: the anti-phase state; harmonic amplitudes of X_1..X_3 as the CLI prints them.
    assert got["regime"] == "anti-phase"
    np.testing.assert_array_equal(
        fig6b.harmonic_amplitudes, [o["harmonic_amplitude"] for o in expected["oscillators"]])
    np.testing.assert_allclose(fig6b.harmonic_amplitudes, [0.35855, 0.27384, 0.24721], atol=1e-5)
    # Fig. 8: X_3 lags X_0 by about 0.43 T, X_2 by 0.92-0.94 T.
    assert got["oscillators"][2]["dtau_max"] == pytest.approx(0.43, abs=0.01)
    assert 0.92 <= got["oscillators"][1]["dtau_max"] <= 0.94


def test_fig6b_trace_is_the_grid_of_the_run(fig6b):
    s = fig6b.scenario
    h = s.period / s.samples_per_period
    count = math.floor(s.tau_end / h + 1e-9) + 1
    assert fig6b.tau.shape == (count,)
    assert fig6b.X.shape == fig6b.V.shape == (count, 3)
    np.testing.assert_allclose(fig6b.tau, h * np.arange(count), rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(fig6b.x0, s.a0 * np.cos(s.Omega * fig6b.tau), atol=1e-12)
    np.testing.assert_array_equal(fig6b.X[0], s.initial_displacements)
    np.testing.assert_array_equal(fig6b.V[0], [0, 0, 0])
    # Column i-1 of V is dX_i/dtau: central differences of X on the grid agree to O(h^2).
    dX = (fig6b.X[2:] - fig6b.X[:-2]) / (2 * h)
    assert np.max(np.abs(dX - fig6b.V[1:-1])) < 2e-4 * np.max(np.abs(fig6b.V))
    # The arrays hold the core's buffers: C order, not copies of a Python list.
    assert fig6b.X.flags["C_CONTIGUOUS"] and fig6b.X.base is not None


def test_trace_options_keep_what_is_asked():
    short = {"run.tau_end": 100}
    none = chainlab.simulate(preset="fig6b", keep_trace=False, **short)
    assert none.X.shape == (0, 3) and none.summary["status"] == "finished"
    tail = chainlab.simulate(preset="fig6b", trace_from=90, **short)
    full = chainlab.simulate(preset="fig6b", **short)
    assert tail.tau[0] >= 90 and full.tau[full.tau.size - tail.tau.size] == tail.tau[0]
    np.testing.assert_array_equal(tail.X, full.X[-tail.tau.size:])


def test_slowflow_equals_the_clis_csv(cli, tmp_path):
    out, err = tmp_path / "slow.csv", tmp_path / "error.csv"
    run_cli(cli, "slowflow", "--preset", "fig2", "--quiet", "--csv", str(out),
            "--error-csv", str(err))
    rows = np.loadtxt(out, delimiter=",", skiprows=1)
    r = chainlab.slowflow(preset="fig2", error=True)
    n = r.scenario.n
    assert r.a.shape == (rows.shape[0], n)
    np.testing.assert_array_equal(r.tau, rows[:, 0])
    np.testing.assert_array_equal(r.a, rows[:, 1:1 + n])
    np.testing.assert_array_equal(r.phi, rows[:, 1 + n:])
    errors = np.loadtxt(err, delimiter=",", skiprows=1)
    np.testing.assert_array_equal(r.error[:errors.shape[0]], errors[:, 1:])
    # Eq. 21 by hand from the full run on the same grid.
    full = chainlab.simulate(preset="fig2")
    k = min(full.tau.size, r.tau.size)
    by_hand = full.X[:k] - r.a[:k] * np.cos(r.scenario.Omega * r.tau[:k, None] + r.phi[:k])
    np.testing.assert_allclose(r.error[:k], by_hand, atol=1e-12)


def test_a_blow_up_raises_solver_error_with_the_data_so_far():
    # (X_1 - X_0)^3 overflows at once, as in the core's test of the same failure.
    with pytest.raises(chainlab.SolverError, match="non-finite") as caught:
        chainlab.simulate(**{"initial.X0": 1e120, "run.tau_end": 100})
    result = caught.value.result
    assert result.status == "failed" and result.summary["status"] == "failed"
    assert result.X.shape == (1, 3) and result.X[0, 0] == 1e120
    with pytest.raises(RuntimeError, match="slow flow failed"):
        chainlab.slowflow(**{"initial.X0": 1e120, "run.tau_end": 100})


def test_keyboard_interrupt_stops_a_long_run_quickly():
    # tau_end = 1e6 takes minutes; the interrupt comes after 0.3 s.
    timer = threading.Timer(0.3, _thread.interrupt_main)
    start = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        chainlab.simulate(preset="fig6b", keep_trace=False, **{"run.tau_end": 1e6})
    assert time.monotonic() - start < 2.0
    timer.join()
    # The module is usable afterwards.
    assert chainlab.simulate(preset="fig6b", **{"run.tau_end": 50}).status == "finished"


def test_the_gil_is_released_while_integrating():
    ticks = []
    stop = threading.Event()

    def count():
        while not stop.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.005)

    thread = threading.Thread(target=count)
    thread.start()
    start = time.monotonic()
    chainlab.simulate(preset="fig6b", keep_trace=False, **{"run.tau_end": 300000})
    elapsed = time.monotonic() - start
    stop.set()
    thread.join()
    during = [t for t in ticks if start <= t <= start + elapsed]
    # With the GIL held the counter could not run at all during the call; a margin for load.
    assert elapsed > 0.05 and len(during) > max(5, 0.1 * elapsed / 0.005)
