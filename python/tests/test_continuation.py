"""continuation(): the single Duffing oscillator's frequency response and its folds against the
harmonic balance (slow flow and periodic orbits), the arguments each method takes, and
cancellation by KeyboardInterrupt."""
import _thread
import threading
import time

import numpy as np
import pytest

import chainlab
from analysis_scenarios import DUFFING, duffing, harmonic_balance_cubic, harmonic_balance_folds


def test_slow_flow_folds_are_the_harmonic_balance():
    folds = harmonic_balance_folds()
    assert folds == pytest.approx([1.0823, 1.1718], abs=1e-4)
    r = chainlab.continuation(duffing(0.5), "Omega", 0.5, 1.5)
    assert r["method"] == "slowflow" and r["parameter"] == "Omega"
    assert [e["type"] for e in r["events"]] == ["fold", "fold"]
    # Along the branch the upper fold comes first; the same equations, so to rounding.
    assert [e["parameter"] for e in r["events"]] == pytest.approx(folds[::-1], abs=1e-7)
    assert len(r["branches"]) == 1
    branch = r["branches"][0]
    W, a, phi, stable = branch["parameter"], branch["amplitudes"], branch["phi"], branch["stable"]
    assert a.shape == (len(W), 1) and phi.shape == a.shape and stable.dtype == bool
    assert len(W) == len(branch["points"])
    # Every point is on the harmonic balance: u = X_1 - X_0, A = |a e^{i phi} - a0|.
    A2 = np.abs(a[:, 0] * np.exp(1j * phi[:, 0]) - DUFFING["a0"]) ** 2
    residual = harmonic_balance_cubic(W, A2) / (DUFFING["a0"] * W**2) ** 2
    assert np.max(np.abs(residual)) < 1e-6
    # Stable, then the saddle between the folds, then stable again.
    changes = np.flatnonzero(np.diff(stable.astype(int)))
    assert len(changes) == 2 and stable[0] and stable[-1]
    assert W[changes[0] + 1] == pytest.approx(folds[1], abs=1e-3)


def test_orbit_continuation_folds_near_the_harmonic_balance():
    folds = harmonic_balance_folds()
    s = duffing(1.0, tau_end=600.0)
    r = chainlab.continuation(s, "Omega", 1.0, 1.25, method="orbit")
    assert r["method"] == "orbit"
    assert [e["type"] for e in r["events"]] == ["fold", "fold"]
    assert [e["parameter"] for e in r["events"]] == pytest.approx(folds[::-1], rel=0.02)
    branch = r["branches"][0]
    assert branch["amplitudes"].shape == (len(branch["parameter"]), 1)
    assert branch["stable"].dtype == bool and not branch["stable"].all()


def test_each_method_takes_its_own_arguments():
    with pytest.raises(chainlab.ScenarioError, match="start"):
        chainlab.continuation(duffing(1.0), "Omega", end=1.5)
    with pytest.raises(chainlab.ScenarioError, match='belongs to method="orbit"'):
        chainlab.continuation(duffing(1.0), "Omega", 1.0, 1.5, periods=2)
    with pytest.raises(chainlab.ScenarioError, match="max_branches"):
        chainlab.continuation(duffing(1.0), "Omega", 1.0, 1.5, method="orbit", max_branches=2)
    with pytest.raises(chainlab.ScenarioError, match="method"):
        chainlab.continuation(duffing(1.0), "Omega", 1.0, 1.5, method="shooting")
    with pytest.raises(chainlab.ScenarioError, match="param"):
        chainlab.continuation(duffing(1.0), "Omegaa", 1.0, 1.5)
    with pytest.raises(chainlab.ScenarioError, match="no friction term"):
        chainlab.continuation(duffing(1.0), "mu", 0.0, 0.1)
    with pytest.raises(chainlab.ScenarioError, match="max_step"):
        chainlab.continuation(duffing(1.0), "Omega", 1.0, 1.5, max_step=0)


def test_keyboard_interrupt_cancels_a_long_continuation():
    # A chain of 40 in tiny steps takes minutes; the interrupt comes after 0.3 s.
    timer = threading.Timer(0.3, _thread.interrupt_main)
    start = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        chainlab.continuation(None, "Omega", 0.1, 3.0, max_step=1e-5, max_points=10000000,
                              **{"chain.n": 40})
    assert time.monotonic() - start < 2.0
    timer.join()
