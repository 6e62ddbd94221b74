"""The example scripts in examples/ run in their --coarse form and write what they say."""
import csv
import importlib.util
import os
import subprocess
import sys

import pytest

EXPECTED = {
    "fig2_slow_flow.py": ["fig2.csv"],
    "fig5_linear_response.py": ["fig5.csv"],
    "fig6_in_and_anti_phase.py": ["fig6a.csv", "fig6b.csv"],
    "fig7_chain_of_ten.py": ["fig7a_summary.csv", "fig7b_summary.csv"],
    "fig9_sweep.py": ["fig9a_a0.csv"],
    "fig13_map.py": ["fig13a_alpha_Omega.csv"],
    "fig16_friction.py": ["fig16_a0.csv"],
    "duffing_hysteresis_and_chaos.py": ["duffing_bifurcation.csv", "duffing_amplitudes.csv",
                                        "ueda_section.csv"],
    "steady_states_and_continuation.py": ["duffing_steady_states.csv",
                                          "duffing_frequency_response.csv"],
    "duffing_basins.py": ["duffing_basins.csv", "duffing_multistability.csv"],
    "long_chain_spacetime.py": ["spacetime.csv", "spacetime_peaks.csv"],
}


# Drawing takes seconds per figure: one example draws (when matplotlib is there), to test that
# path; the others write their CSV only.
DRAWS = "fig6_in_and_anti_phase.py"


def matplotlib_available():
    return importlib.util.find_spec("matplotlib") is not None


def run_example(examples_dir, name, out):
    env = dict(os.environ, MPLBACKEND="Agg")
    args = [sys.executable, str(examples_dir / name), "--coarse", "--out", str(out),
            "--threads", "2"]
    if name != DRAWS:
        args.append("--no-plot")
    result = subprocess.run(args, capture_output=True, text=True, timeout=120, env=env)
    assert result.returncode == 0, result.stderr
    return result.stdout


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def test_every_example_is_tested(examples_dir):
    scripts = [p.name for p in examples_dir.glob("*.py") if p.name != "example_support.py"]
    assert sorted(scripts) == sorted(EXPECTED)


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_example_runs_coarse(examples_dir, tmp_path, name):
    stdout = run_example(examples_dir, name, tmp_path)
    for file in EXPECTED[name]:
        assert rows(tmp_path / file), file
    if name == "fig6_in_and_anti_phase.py":
        assert "chain regime: in-phase" in stdout and "chain regime: anti-phase" in stdout
        for png in ("fig6a.png", "fig6b.png"):
            assert (tmp_path / png).exists() == matplotlib_available(), png
    if name == "fig7_chain_of_ten.py":
        regimes = [r["regime"] for r in rows(tmp_path / "fig7b_summary.csv")]
        assert regimes == ["anti-phase"] * 10
    if name == "fig9_sweep.py":
        cells = rows(tmp_path / "fig9a_a0.csv")
        assert len(cells) == 7 and all(c["status"] == "ok" for c in cells)
        # Fig. 9a: X_3 stays near anti-phase with X_0 (0.39-0.47) over the whole a0 range.
        assert all(0.38 < float(c["dtau_max_3"]) < 0.48 for c in cells)
    if name == "fig13_map.py":
        cells = rows(tmp_path / "fig13a_alpha_Omega.csv")
        assert len(cells) == 5 * 7 and all(c["status"] == "ok" for c in cells)
    if name == "fig16_friction.py":
        cells = {float(c["a0"]): c for c in rows(tmp_path / "fig16_a0.csv")}
        # SPEC: Delta X_10 = 0.021 at a0 = 2; at a0 = 2.5 the whole chain moves (4.15).
        assert float(cells[2.0]["range_10"]) == pytest.approx(0.021, abs=0.002)
        assert float(cells[2.5]["range_10"]) > 3.5
    if name == "fig5_linear_response.py":
        # The resonance peaks of |Z_1| lie within a grid step (0.01) of Eq. 38's frequencies.
        line = next(l for l in stdout.splitlines() if l.startswith("peaks of |Z_1|"))
        peaks = [float(v) for v in line.split("=")[1].split()]
        assert peaks == pytest.approx([0.5176, 1.4142, 1.9319], abs=0.011)
    if name == "duffing_hysteresis_and_chaos.py":
        amplitudes = {round(float(r["Omega"]), 3): r
                      for r in rows(tmp_path / "duffing_amplitudes.csv")}
        # Inside the hysteresis loop (folds 1.084, 1.170) up and down are on different branches.
        inside = amplitudes[1.12]
        assert float(inside["amplitude_up"]) > 2 * float(inside["amplitude_down"])
        outside = amplitudes[1.02]
        assert float(outside["amplitude_up"]) == pytest.approx(float(outside["amplitude_down"]),
                                                               rel=1e-3)
        assert "Ueda: section of 300 points: chaotic" in stdout
        exponent = float(stdout.split("Ueda: lambda_1 = ")[1].split()[0])
        assert 0.06 < exponent < 0.14  # Ueda's attractor: about 0.1
    if name == "steady_states_and_continuation.py":
        states = rows(tmp_path / "duffing_steady_states.csv")
        assert sorted(s["stability"] for s in states) == ["saddle", "stable", "stable"]
        # The harmonic balance's folds, 1.0823 and 1.1718.
        line = next(l for l in stdout.splitlines() if l.startswith("slow-flow folds"))
        folds = [float(v) for v in line.split("=")[1].split()]
        assert folds == pytest.approx([1.0823, 1.1718], abs=1e-4)
        assert "(stable)" in stdout
    if name == "duffing_basins.py":
        cells = rows(tmp_path / "duffing_basins.csv")
        assert len(cells) == 17 * 17 and {"A1", "A2"} <= {c["label"] for c in cells}
        counts = {round(float(r["Omega"]), 2): int(r["attractors"])
                  for r in rows(tmp_path / "duffing_multistability.csv")}
        assert counts[1.0] == 1 and counts[1.12] == 2 and counts[1.24] == 1
    if name == "long_chain_spacetime.py":
        grid = rows(tmp_path / "spacetime.csv")
        assert 0 < len(grid) <= 400 and len(grid[0]) == 2 + 100
        # The front travels at about the group velocity: 0.866 * 40 = 35 oscillators.
        front = int(stdout.split("front at oscillator ")[1].split()[0])
        assert 28 <= front <= 42
