"""spacetime() against the CLI's CSV and a linear chain's steady state; the transmission in
simulate()'s summary against the uniform chain's closed form."""
import numpy as np
import pytest

import chainlab
from analysis_scenarios import linear_chain, linear_steady_state
from conftest import run_cli


def test_spacetime_equals_the_clis_csv(cli, tmp_path):
    out = tmp_path / "st.csv"
    run_cli(cli, "spacetime", "--set", "chain.n=12", "--set", "run.tau_end=40", "--from", "10",
            "--columns", "30", "--rows", "5", "--quiet", "--csv", str(out))
    r = chainlab.spacetime(tau_from=10, columns=30, rows=5,
                           **{"chain.n": 12, "run.tau_end": 40})
    assert r["csv"] == out.read_text()
    assert r["status"] == "finished" and r["from"] == 10 and r["to"] == 40
    assert r["X"].shape == (len(r["tau_from"]), 5) and len(r["tau_from"]) <= 30
    assert r["oscillators"] == [(1, 2), (3, 4), (5, 7), (8, 9), (10, 12)]
    # The window's first and last grid samples, h = T / 200 apart.
    h = 2 * np.pi / chainlab.scenario(**{"chain.n": 12}).Omega / 200
    assert 10 <= r["tau_from"][0] < 10 + h and 40 - h < r["tau_to"][-1] <= 40


def test_spacetime_of_a_linear_chain_keeps_its_steady_amplitudes():
    # Started on the steady state, one column over the analysis window: each oscillator's
    # signed extreme sample, whose size is the steady-state amplitude |Z_i| to the grid's peak
    # sampling (200 samples a period).
    n, alpha, gamma, a0, Omega = 3, 1.0, 0.2, 0.5, 1.3
    Zc = linear_steady_state(n, alpha, gamma, a0, Omega)
    s = linear_chain(n, alpha, gamma, a0, Omega).to_dict()
    s["run"]["tau_end"] = 200.0
    s["initial"] = {"X0": Zc.real.tolist(), "V0": (-Omega * Zc.imag).tolist()}
    r = chainlab.spacetime(s, columns=1, rows=n)
    T = 2 * np.pi / Omega
    assert r["from"] == pytest.approx(200 - 20 * T)
    extreme = np.abs(r["X"][0])
    Z = np.abs(Zc)
    assert np.all(extreme <= Z * (1 + 1e-5))
    np.testing.assert_allclose(extreme, Z, rtol=2e-4)


def test_bad_window_is_named():
    with pytest.raises(chainlab.ScenarioError, match="tau_from"):
        chainlab.spacetime(tau_from=50, tau_to=20)
    with pytest.raises(chainlab.ScenarioError, match="columns"):
        chainlab.spacetime(columns=0)


def test_transmission_in_the_summary_is_the_uniform_chains_evanescent_wave():
    # Above the pass band (Omega > 2 sqrt(alpha)) the wave decays along the chain: the exact
    # amplitudes Z_i = a0 (l^i + l^(2n-i)) / (1 + l^(2n)), l + 1/l = 2 - Omega^2/(alpha + i
    # Omega gamma), |l| < 1, and the fit's decay per oscillator is their log slope.
    n, alpha, gamma, a0, Omega = 10, 1.0, 0.2, 0.5, 2.5
    c = 2 - Omega**2 / (alpha + 1j * Omega * gamma)
    lam = min(np.roots([1, -c, 1]), key=abs)
    i = np.arange(1, n + 1)
    Zc = a0 * (lam**i + lam ** (2 * n - i)) / (1 + lam ** (2 * n))
    Z = np.abs(Zc)
    # Started on the steady state (X_i = Re Z_i, V_i = -Omega Im Z_i): no transient to wait for.
    s = linear_chain(n, alpha, gamma, a0, Omega).to_dict()
    s["run"]["tau_end"] = 60.0
    s["initial"] = {"X0": Zc.real.tolist(), "V0": (-Omega * Zc.imag).tolist()}
    summary = chainlab.simulate(s, keep_trace=False).summary
    t = summary["transmission"]
    A = np.array([o["harmonic_amplitude"] for o in summary["oscillators"]])
    first, last = t["fit_oscillators"]
    assert first == 1 and last >= 3
    np.testing.assert_allclose(A[first - 1:last], Z[first - 1:last], rtol=1e-3)
    slope = np.polyfit(i[first - 1:last], np.log(Z[first - 1:last]), 1)[0]
    assert t["decay_per_oscillator"] == pytest.approx(-slope, rel=1e-3)
    assert t["penetration_depth"] == pytest.approx(-1 / slope, rel=1e-3)
