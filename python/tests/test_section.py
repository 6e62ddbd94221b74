"""section(): a linear chain's section is the harmonic-balance point; the CLI's numbers; bad
arguments name the argument."""
import json

import numpy as np
import pytest

import chainlab
from analysis_scenarios import linear_chain, linear_steady_state, single_oscillator
from conftest import run_cli


def test_linear_chain_section_is_one_point_at_the_closed_form():
    s = linear_chain(n=3, alpha=1.0, gamma=0.2, a0=0.5, Omega=1.3)
    r = chainlab.section(s, transient_periods=300, periods=8, phase=0.3)
    assert r.tau.shape == (8,) and r.X.shape == (8, 3) and r.V.shape == (8, 3)
    np.testing.assert_allclose(r.tau, (300 + np.arange(8) + 0.3) * 2 * np.pi / 1.3, rtol=1e-13)
    # Omega tau_k = 2 pi (P + k + phase): the point is Z rotated by 2 pi phase.
    z = linear_steady_state(3, 1.0, 0.2, 0.5, 1.3) * np.exp(2j * np.pi * 0.3)
    for k in range(8):
        np.testing.assert_allclose(r.X[k], z.real, atol=1e-9)
        np.testing.assert_allclose(r.V[k], (1j * 1.3 * z).real, atol=1e-9)
    assert (r.label, r.period, r.kind) == ("period-1", 1, "periodic")
    assert r.classification["label"] == "period-1"
    assert r.classification["mismatch"] < 1e-9
    # The amplitude scale A = max |Z_i| (a0 = 0.5 is smaller here).
    assert r.classification["amplitude_scale"] == pytest.approx(np.abs(z).max(), rel=1e-8)
    # The core's own closed form (response()) gives the same |Z_i|.
    curve = chainlab.response(s, Omega_from=1.3, Omega_to=1.4, points=2)
    np.testing.assert_allclose(curve["amplitude"][:, 0], np.abs(z), rtol=1e-12)


def test_section_equals_the_clis(cli, tmp_path):
    s = chainlab.scenario(preset="fig6b")
    r = chainlab.section(s, transient_periods=20, periods=5, phase=0.25)
    path = tmp_path / "s.json"
    run_cli(cli, "section", "--preset", "fig6b", "--transient-periods", "20", "--periods", "5",
            "--phase", "0.25", "--json", str(path), "--quiet")
    j = json.loads(path.read_text())
    np.testing.assert_array_equal(r.X, [p["X"] for p in j["points"]])
    np.testing.assert_array_equal(r.V, [p["V"] for p in j["points"]])
    assert r.label == j["classification"]["class"]
    assert r.to_dict()["points"] == j["points"]


@pytest.mark.parametrize("arguments, field", [
    ({"periods": 0}, "periods"),
    ({"transient_periods": -1}, "transient_periods"),
    ({"phase": 1.0}, "phase"),
    ({"tolerance": 0.0}, "tolerance"),
    ({"periods": 10**12}, "periods"),
])
def test_bad_arguments_name_the_field(arguments, field):
    with pytest.raises(ValueError, match=rf"^{field}: ") as caught:
        chainlab.section(**arguments)
    assert isinstance(caught.value, chainlab.ScenarioError)
    assert [f for f, _ in caught.value.problems] == [field]


def test_uedas_attractor_is_chaotic_with_its_largest_exponent():
    # u'' + 0.05 u' + u^3 = 7.5 cos(tau): Ueda's strange attractor, lambda_1 ~ 0.1.
    ueda = single_oscillator(0.0, 1.0, 0.05, 7.5, 1.0, X0=10.0, rtol=1e-9, atol=1e-11)
    exponent = chainlab.lyapunov(ueda, transient_periods=100, periods=300).exponents[0]
    assert 0.06 < exponent < 0.14
    alone = chainlab.section(ueda, transient_periods=100, periods=300)
    assert alone.label == "quasi-periodic"  # the points alone cannot tell chaos from a torus
    r = chainlab.section(ueda, transient_periods=100, periods=300, largest_lyapunov=exponent)
    assert (r.label, r.kind, r.period) == ("chaotic", "chaotic", 0)
    assert r.classification["largest_lyapunov"] == exponent
    np.testing.assert_array_equal(r.X, alone.X)
    with pytest.raises(ValueError, match=r"^largest_lyapunov: "):
        chainlab.section(ueda, periods=2, largest_lyapunov=float("nan"))
