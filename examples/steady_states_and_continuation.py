#!/usr/bin/env python3
"""The frequency response of one Duffing oscillator u = X_1 - X_0,
u'' + 0.05 u' + u + u^3 = 0.03 Omega^2 cos(Omega tau), from its steady states:

1. the slow flow's steady states at Omega = 1.12, inside the bistable band: two stable states
   and the saddle between them (`chainlab-cli steady`), and the periodic orbit of the full
   equations shot from the upper one with its Floquet multipliers (`chainlab-cli floquet`);
2. the branch of steady states continued in Omega (`chainlab-cli continue`): the resonance
   bent over to the right, its two folds (where sweeps up and down jump) and the unstable middle
   part between them; in the full form also the periodic orbits' branch, whose folds lie within
   a per cent of the slow flow's.
"""
import numpy as np

from example_support import arguments, import_chainlab, pyplot, save, write_csv

chainlab = import_chainlab()
args = arguments(__doc__)


def duffing(Omega):
    d = chainlab.scenario(**{"chain.n": 1}).to_dict()
    d["chain"] = {"n": 1, "links": {
        "alpha_left": [1.0], "alpha_right": [0.0], "beta_left": [1.0], "beta_right": [0.0],
        "gamma_left": [0.05], "gamma_right": [0.0]}}
    d["excitation"] = {"a0": 0.03, "Omega": Omega}
    d["initial"] = {"X0": 0.0}
    d["run"].update(rtol=1e-10, atol=1e-12, tau_end=600.0)
    return chainlab.scenario(d)


# 1. Steady states inside the band.
steady = chainlab.steady_states(duffing(1.12))
for k, state in enumerate(steady["states"], 1):
    print(f"steady state {k}: a_1 = {state['a'][0]:.5f}, phi_1 = {state['phi'][0]:+.4f}, "
          f"{state['stability']} (max Re lambda = {state['eigenvalues'].real.max():+.2e})")
write_csv(args.out / "duffing_steady_states.csv", ["a1", "phi1", "stability"],
          [[s["a"][0] for s in steady["states"]], [s["phi"][0] for s in steady["states"]],
           [s["stability"] for s in steady["states"]]])
upper = max(steady["states"], key=lambda s: s["a"][0])
orbit = chainlab.floquet(duffing(1.12), slow_flow=upper)
print("orbit shot from the upper state: multipliers "
      + ", ".join(f"{abs(m):.4f}" for m in orbit["multipliers"])
      + (" (stable)" if orbit["stable"] else " (unstable)"))

# 2. The frequency response.
response = chainlab.continuation(duffing(0.5), "Omega", 0.5, 1.5)
folds = [e["parameter"] for e in response["events"] if e["type"] == "fold"]
print("slow-flow folds at Omega = " + " ".join(f"{W:.5f}" for W in sorted(folds)))
branch = response["branches"][0]
write_csv(args.out / "duffing_frequency_response.csv", ["Omega", "a1", "stable"],
          [branch["parameter"], branch["amplitudes"][:, 0], branch["stable"].astype(int)])
orbits = None
if not args.coarse:
    orbits = chainlab.continuation(duffing(1.0), "Omega", 1.0, 1.25, method="orbit",
                                   threads=args.threads)
    print("orbit folds at Omega = " + " ".join(
        f"{e['parameter']:.5f}" for e in orbits["events"] if e["type"] == "fold"))

plt = pyplot(args)
if plt:
    figure, axes = plt.subplots(figsize=(6, 4))
    W, a, stable = branch["parameter"], branch["amplitudes"][:, 0], branch["stable"]
    # Stable solid, unstable dashed: one segment per run of equal stability.
    edges = np.flatnonzero(np.diff(stable.astype(int))) + 1
    for piece in np.split(np.arange(len(W)), edges):
        piece = np.append(piece, min(piece[-1] + 1, len(W) - 1))
        axes.plot(W[piece], a[piece], "-" if stable[piece[0]] else "--", color="C0")
    if orbits:
        b = orbits["branches"][0]
        axes.plot(b["parameter"], b["amplitudes"][:, 0], ":", color="C1",
                  label="periodic orbits (half range of $X_1$)")
        axes.legend()
    for W_fold in folds:
        axes.axvline(W_fold, color="grey", lw=0.5)
    axes.set_xlabel(r"$\Omega$")
    axes.set_ylabel("$a_1$")
    axes.set_title("Duffing frequency response (stable solid, unstable dashed)")
    save(plt, figure, args.out / "duffing_frequency_response.png")
