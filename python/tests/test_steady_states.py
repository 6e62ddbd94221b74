"""steady_states() against the CLI's `steady --json` and the harmonic balance; floquet() on a
linear chain against exp(lambda T) of its eigenvalues, and cancelled by KeyboardInterrupt."""
import _thread
import json
import threading
import time

import numpy as np
import pytest

import chainlab
from analysis_scenarios import (DUFFING, duffing, harmonic_balance_amplitudes, linear_chain,
                                uniform_matrices, linear_steady_state)
from conftest import run_cli


def test_steady_states_equal_the_clis_json(cli, tmp_path):
    out = tmp_path / "steady.json"
    run_cli(cli, "steady", "--set", "excitation.Omega=2.074", "--json", str(out), "--quiet")
    expected = json.loads(out.read_text())
    r = chainlab.steady_states(**{"excitation.Omega": 2.074})
    assert set(r) == set(expected) - {"wall_seconds", "provenance"}
    assert r["kind"] == "chainlab-steady-states" and r["scenario"] == expected["scenario"]
    assert r["starts"] == expected["starts"]
    assert len(r["states"]) == len(expected["states"]) >= 3
    assert {s["stability"] for s in r["states"]} >= {"stable", "saddle"}
    for state, cli_state in zip(r["states"], expected["states"]):
        assert set(state) == set(cli_state)
        np.testing.assert_array_equal(state["a"], cli_state["a"])
        np.testing.assert_array_equal(state["phi"], cli_state["phi"])
        assert state["eigenvalues"].dtype == np.complex128 and state["eigenvalues"].shape == (6,)
        np.testing.assert_array_equal(state["eigenvalues"],
                                      [complex(re, im) for re, im in cli_state["eigenvalues"]])
        assert state["stable"] == cli_state["stable"] == (state["eigenvalues"].real.max() < 0)
        for key in ("stability", "unstable_count", "residual", "start"):
            assert state[key] == cli_state[key]


def test_duffing_steady_states_are_the_harmonic_balance():
    # Inside the bistable band: three states, the middle one a saddle.
    Omega, a0 = 1.12, DUFFING["a0"]
    r = chainlab.steady_states(duffing(Omega))
    states = r["states"]
    assert len(states) == 3
    # u = X_1 - X_0 ~ |a e^{i phi} - a0| cos(...): the amplitudes of u, ascending.
    u = sorted(abs(s["a"][0] * np.exp(1j * s["phi"][0]) - a0) for s in states)
    np.testing.assert_allclose(u, harmonic_balance_amplitudes(Omega), rtol=1e-8)
    by_u = sorted(states, key=lambda s: abs(s["a"][0] * np.exp(1j * s["phi"][0]) - a0))
    assert [s["stability"] for s in by_u] == ["stable", "saddle", "stable"]


def test_steady_states_refuse_friction_and_bad_starts():
    with pytest.raises(chainlab.ScenarioError, match="friction.enabled"):
        chainlab.steady_states(**{"friction.enabled": True})
    with pytest.raises(chainlab.ScenarioError, match="random_starts"):
        chainlab.steady_states(random_starts=-1)


def test_linear_chain_floquet_multipliers_are_exp_lambda_T():
    n, alpha, gamma, a0, Omega = 3, 1.0, 0.2, 0.5, 1.3
    T = 2 * np.pi / Omega
    r = chainlab.floquet(linear_chain(n, alpha, gamma, a0, Omega), state=[0.0] * (2 * n))
    assert r["converged"] and r["stable"]
    K, C = uniform_matrices(n, alpha, gamma)
    J = np.block([[np.zeros((n, n)), np.eye(n)], [-K, -C]])
    expected = np.exp(np.linalg.eigvals(J) * T)
    mu = r["multipliers"]
    assert mu.dtype == np.complex128 and mu.shape == (2 * n,)
    # Each multiplier is one of exp(lambda T), matched one to one.
    for m in mu:
        k = np.argmin(np.abs(expected - m))
        assert abs(expected[k] - m) < 1e-8
        expected = np.delete(expected, k)
    np.testing.assert_allclose(r["moduli"], np.abs(mu))
    assert r["monodromy"].shape == (2 * n, 2 * n)
    np.testing.assert_allclose(np.sort_complex(np.linalg.eigvals(r["monodromy"])),
                               np.sort_complex(mu), atol=1e-12)
    # The orbit is the linear steady state: X_i(0) = Re Z_i, V_i(0) = -Omega Im Z_i.
    Z = linear_steady_state(n, alpha, gamma, a0, Omega)
    np.testing.assert_allclose(r["state"]["X"], Z.real, atol=1e-9)
    np.testing.assert_allclose(r["state"]["V"], -Omega * Z.imag, atol=1e-9)
    assert r["guess"]["origin"] == "given state" and r["period"] == pytest.approx(T)


def test_floquet_from_a_steady_state_of_the_slow_flow():
    # The upper Duffing branch at Omega = 1.12 shot from its slow-flow state: a stable orbit
    # whose amplitude is within a few per cent of the harmonic balance.
    s = duffing(1.12)
    upper = max(chainlab.steady_states(s)["states"], key=lambda st: st["a"][0])
    r = chainlab.floquet(s, slow_flow=upper)
    assert r["converged"] and r["stable"] and r["guess"]["origin"] == "slow-flow state"
    u = np.hypot(r["state"]["X"][0] - DUFFING["a0"], r["state"]["V"][0] / 1.12)
    assert u == pytest.approx(harmonic_balance_amplitudes(1.12)[-1], rel=0.03)
    with pytest.raises(chainlab.ScenarioError, match="state"):
        chainlab.floquet(s, state=[1.0, 2.0, 3.0])
    with pytest.raises(chainlab.ScenarioError, match="segments"):
        chainlab.floquet(s, segments=0)


@pytest.mark.parametrize("arguments", [
    # The run giving the guess takes minutes.
    {"preset": "fig6b", "run.tau_end": 1e7},
    # The shooting: every period map of a chain of 300 integrates 600 tangent columns.
    {"state": [0.0] * 600, "chain.n": 300, "max_iterations": 10000, "tolerance": 1e-15},
], ids=["guess_run", "shooting"])
def test_keyboard_interrupt_cancels_floquet(arguments):
    timer = threading.Timer(0.3, _thread.interrupt_main)
    start = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        chainlab.floquet(**arguments)
    assert time.monotonic() - start < 2.0
    timer.join()
    # The module is usable afterwards.
    assert chainlab.floquet(linear_chain(3, 1.0, 0.2, 0.5, 1.3), state=[0.0] * 6)["converged"]
