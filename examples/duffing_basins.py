#!/usr/bin/env python3
"""Basins of attraction of one Duffing oscillator inside its bistable band (Omega = 1.12,
u'' + 0.05 u' + u + u^3 = 0.03 Omega^2 cos(Omega tau)): the initial states (X_1(0), V_1(0))
that end on the small-amplitude and on the large-amplitude orbit (`chainlab-cli basins`), and
the number of attractors over Omega (`chainlab-cli multistability`): two inside the band of
folds 1.0823 - 1.1718, one outside (near the upper fold the large orbit's basin is small, and
a few random starts may miss it).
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
    return chainlab.scenario(d)


step = 0.25 if args.coarse else 0.025
basins = chainlab.basins(duffing(1.12), f"X0.1:-2:2:{step}", f"V0.1:-2:2:{step}",
                         threads=args.threads)
path = args.out / "duffing_basins.csv"
path.write_text(basins.csv())  # the same CSV as the CLI's --csv
print(f"wrote {path}")
for a in basins.attractors:
    if a["cells"]:
        amplitude = f", amplitude of X_1 {a['amplitude'][0]:.4f}" if a["amplitude"].size else ""
        print(f"{a['label']}: {a['kind']}, period {a['period']}, "
              f"{100 * a['fraction']:.1f} % of the initial states{amplitude}")

Omegas = np.round(np.arange(1.0, 1.26, 0.04 if args.coarse else 0.01), 10)
counts = chainlab.multistability(duffing(1.0), x=("Omega", Omegas), y=("a0", [0.03]),
                                 starts=12 if args.coarse else 24, seed=7, box_x=1.0, box_v=1.0,
                                 threads=args.threads)
write_csv(args.out / "duffing_multistability.csv", ["Omega", "attractors"],
          [Omegas, counts.attractors[0]])
print("attractors over Omega: " + " ".join(
    f"{W:.2f}:{n}" for W, n in zip(Omegas, counts.attractors[0])))

plt = pyplot(args)
if plt:
    figure, axes = plt.subplots(figsize=(5, 4.5))
    extent = [basins.x_values[0], basins.x_values[-1], basins.y_values[0], basins.y_values[-1]]
    axes.imshow(basins.ids, origin="lower", extent=extent, aspect="auto", cmap="coolwarm",
                interpolation="nearest")
    axes.set_xlabel("$X_1(0)$")
    axes.set_ylabel("$V_1(0)$")
    axes.set_title(r"Duffing basins at $\Omega$ = 1.12")
    save(plt, figure, args.out / "duffing_basins.png")
