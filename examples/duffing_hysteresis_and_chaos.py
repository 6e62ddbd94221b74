#!/usr/bin/env python3
"""The nonlinear analyses on one Duffing oscillator u = X_1 - X_0,
u'' + gamma u' + alpha u + beta u^3 = a0 Omega^2 cos(Omega tau):

1. the hysteresis of its resonance (alpha = beta = 1, gamma = 0.05, a0 = 0.03): a bifurcation
   diagram over Omega swept up and down (`chainlab-cli bifurcation`), which jumps at the two
   folds of the harmonic balance, and the Lyapunov exponents on both branches inside the loop;
2. Ueda's strange attractor (alpha = 0, beta = 1, gamma = 0.05, a0 Omega^2 = 7.5, Omega = 1):
   the largest Lyapunov exponent, the stroboscopic section it classifies as chaotic, and the
   amplitude spectrum's lines.
"""
import numpy as np

from example_support import arguments, import_chainlab, pyplot, save, write_csv

chainlab = import_chainlab()
args = arguments(__doc__)
coarse = args.coarse


def single_oscillator(alpha, beta, gamma, a0, Omega, X0=0.0):
    d = chainlab.scenario(**{"chain.n": 1}).to_dict()
    d["chain"] = {"n": 1, "links": {
        "alpha_left": [alpha], "alpha_right": [0.0], "beta_left": [beta], "beta_right": [0.0],
        "gamma_left": [gamma], "gamma_right": [0.0]}}
    d["excitation"] = {"a0": a0, "Omega": Omega}
    d["initial"] = {"X0": X0}
    d["run"].update(rtol=1e-9, atol=1e-11)
    return chainlab.scenario(d)


# 1. Hysteresis.
a0 = 0.03
duffing = single_oscillator(1.0, 1.0, 0.05, a0, 1.0)
step = 0.02 if coarse else 0.002
values = np.round(np.arange(1.0, 1.26 + step / 2, step), 10)
diagram = chainlab.bifurcation(duffing, "Omega", values, oscillators=[1],
                               transient_periods=60 if coarse else 200, periods=4 if coarse else 16,
                               threads=args.threads)
path = args.out / "duffing_bifurcation.csv"
path.write_text(diagram.csv())  # the same CSV as the CLI's --csv
print(f"wrote {path}")


def amplitude(cell):
    # At the section (phase 0) X_0 = a0 and X_0' = 0: the amplitude of u.
    return float(np.max(np.hypot(cell["X"][0] - a0, cell["V"][0] / cell["value"])))


branches = {}
for cell in diagram.cells:
    branches.setdefault(cell["direction"], []).append((cell["value"], amplitude(cell)))
for direction, points in branches.items():
    points.sort()
    jumps = np.abs(np.diff([a for _, a in points]))
    at = points[int(np.argmax(jumps))][0]
    print(f"sweeping {direction:>4}: the amplitude jumps between Omega = {at:.3f} and "
          f"{at + step:.3f}")
write_csv(args.out / "duffing_amplitudes.csv", ["Omega", "amplitude_up", "amplitude_down"],
          [[W for W, _ in branches["up"]], [a for _, a in branches["up"]],
           [a for _, a in branches["down"]]])

inside = 1.13
periods = 200 if coarse else 1000
for direction in ("up", "down"):
    # From the cell's last section point (a whole number of periods: the exciter in step), on
    # that branch; both are stable orbits, with both exponents near -gamma/2.
    cell = next(c for c in diagram.cells if c["direction"] == direction and
                abs(c["value"] - inside) < step / 2)
    on_branch = duffing.updated(**{"excitation.Omega": inside,
                                   "initial.X0": float(cell["X"][0][-1]),
                                   "initial.V0": float(cell["V"][0][-1])})
    r = chainlab.lyapunov(on_branch, exponents=2, transient_periods=100, periods=periods)
    print(f"Omega = {inside} on the {direction}-sweep branch (amplitude {amplitude(cell):.3f}): "
          f"lambda = {r.exponents[0]:.4f}, {r.exponents[1]:.4f} (sum {r.sum:.4f} = trace J "
          f"{r.trace:.4f}), {r.verdict}")

# 2. Ueda's attractor.
ueda = single_oscillator(0.0, 1.0, 0.05, 7.5, 1.0, X0=10.0)
lyapunov = chainlab.lyapunov(ueda, exponents=2, transient_periods=100,
                             periods=300 if coarse else 3000)
print(f"Ueda: lambda_1 = {lyapunov.exponents[0]:.4f} +- {lyapunov.band[0]:.4f}, "
      f"lambda_2 = {lyapunov.exponents[1]:.4f}: {lyapunov.verdict}")
section = chainlab.section(ueda, transient_periods=100, periods=300 if coarse else 5000,
                           largest_lyapunov=lyapunov.exponents[0])
print(f"Ueda: section of {section.tau.size} points: {section.label}")
write_csv(args.out / "ueda_section.csv", ["tau", "X1", "V1"],
          [section.tau, section.X[:, 0], section.V[:, 0]])
spectrum = chainlab.spectrum(ueda, transient_periods=100, periods=50 if coarse else 400)
print("Ueda: largest spectral lines of X_1: " + ", ".join(
    f"{p['harmonic']:.2f} Omega ({p['amplitude']:.3f})" for p in spectrum.peaks(1)[:5]))

plt = pyplot(args)
if plt:
    figure, (left, right) = plt.subplots(1, 2, figsize=(11, 4))
    for direction, marker in (("up", "o-"), ("down", "s--")):
        points = branches[direction]
        left.plot([W for W, _ in points], [a for _, a in points], marker, ms=3,
                  label=f"swept {direction}")
    left.set_xlabel(r"$\Omega$")
    left.set_ylabel("amplitude of $u = X_1 - X_0$")
    left.set_title("Duffing resonance: hysteresis")
    left.legend()
    right.plot(section.X[:, 0], section.V[:, 0], ".", ms=1.5)
    right.set_xlabel("$X_1$")
    right.set_ylabel("$X_1'$")
    right.set_title(f"Ueda's attractor, $\\lambda_1$ = {lyapunov.exponents[0]:.3f}")
    save(plt, figure, args.out / "duffing_hysteresis_and_chaos.png")
