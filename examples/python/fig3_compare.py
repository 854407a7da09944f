"""Figure 3's loop with each of the paper's three controllers, from Python
(docs/python.md): python3 examples/python/fig3_compare.py [OUT.png]"""
import pathlib, sys
import matplotlib.pyplot as plt
import numpy as np
import blockflow

root = pathlib.Path(__file__).resolve().parents[2]
out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "out/fig3_compare.png")
fig, axes = plt.subplots(3, 1, sharex=True, figsize=(8, 7))
for name in ["smc_leso", "smc_neso", "ladrc"]:
    r = blockflow.load(root / f"diagrams/fig3_{name}.yaml", log=["plant.angles", "ref.y"]).run(t_end=10)
    for i, ax in enumerate(axes):
        ax.plot(r.t, np.degrees(r["plant.angles"][:, i]), label=name)
    print(name, " ".join("%.17g" % v for v in r["plant.angles"][-1]))
for i, (ax, axis) in enumerate(zip(axes, ["roll", "pitch", "yaw"])):
    ax.plot(r.t, np.degrees(r["ref.y"][:, i]), "k--", label="reference")
    ax.set_ylabel(axis + " (deg)")
axes[0].legend()
out.parent.mkdir(parents=True, exist_ok=True)
fig.savefig(out)
print("wrote", out)
