"""lyapunov(): damped linear oscillator and linear chain exponents in closed form, Liouville's
sum, the CLI's numbers; bad arguments name the argument."""
import json

import numpy as np
import pytest

import chainlab
from analysis_scenarios import linear_exponents, single_oscillator
from conftest import run_cli

GAMMA = 0.1


def damped_linear_oscillator():
    return single_oscillator(alpha=1.0, beta=0.0, gamma=GAMMA, a0=0.5, Omega=0.7)


def test_damped_linear_oscillator_has_both_exponents_at_minus_half_the_damping():
    # J = [[0, 1], [-1, -gamma]]: eigenvalues -gamma/2 +- i sqrt(1 - gamma^2/4).
    r = chainlab.lyapunov(damped_linear_oscillator(), exponents=2, transient_periods=10,
                          periods=400)
    assert r.exponents.shape == (2,) and r.convergence.shape == (2, 400)
    np.testing.assert_allclose(r.exponents, [-GAMMA / 2] * 2, atol=1e-4)
    assert r.sum == pytest.approx(-GAMMA, abs=1e-8)
    assert r.trace == pytest.approx(-GAMMA, abs=1e-12)
    np.testing.assert_array_equal(r.convergence[:, -1], r.exponents)
    assert r.band.shape == (2,) and np.all(r.band < 1e-3)
    assert r.verdict == "regular" and r.finished and r.periods == 400


def test_linear_chain_spectrum_is_the_real_parts_of_the_eigenvalues():
    s = chainlab.scenario(**{"chain.n": 3, "chain.uniform.beta": 0.0,
                             "chain.uniform.gamma": 0.05, "run.rtol": 1e-10, "run.atol": 1e-12})
    r = chainlab.lyapunov(s, exponents=6, transient_periods=20, periods=1000)
    np.testing.assert_allclose(r.exponents, linear_exponents(3, 1.0, 0.05), atol=2e-4)
    # Liouville: the sum of all 2n is trace J = -(2 + 2 + 2) gamma.
    assert r.sum == pytest.approx(r.trace, abs=1e-8)
    assert r.trace == pytest.approx(-6 * 0.05, abs=1e-12)


def test_lyapunov_equals_the_clis(cli, tmp_path):
    s = damped_linear_oscillator()
    scenario = tmp_path / "s.json"
    scenario.write_text(s.to_json())
    out = tmp_path / "l.json"
    run_cli(cli, "lyapunov", "--scenario", str(scenario), "--exponents", "2",
            "--transient-periods", "5", "--periods", "60", "--json", str(out))
    j = json.loads(out.read_text())
    r = chainlab.lyapunov(s, exponents=2, transient_periods=5, periods=60)
    np.testing.assert_array_equal(r.exponents, j["lyapunov_exponents"])
    np.testing.assert_array_equal(r.convergence, j["convergence"])
    d = r.to_dict()
    assert set(j) - set(d) == {"wall_time_s", "provenance"}
    assert d["verdict"] == j["verdict"] and d["trace_jacobian"] == j["trace_jacobian"]


@pytest.mark.parametrize("arguments, field", [
    ({"exponents": 7}, "exponents"),  # n = 3: at most 2n = 6
    ({"exponents": 0}, "exponents"),
    ({"periods": 0}, "periods"),
    ({"transient_periods": -1}, "transient_periods"),
])
def test_bad_arguments_name_the_field(arguments, field):
    with pytest.raises(ValueError, match=rf"^{field}: "):
        chainlab.lyapunov(**arguments)


def test_bad_scenario_names_its_field():
    with pytest.raises(ValueError, match=r"^excitation\.Omega: "):
        chainlab.lyapunov(**{"excitation.Omega": -1.0})
