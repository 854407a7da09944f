"""The paper's case 2 Monte Carlo (inertia I (1 + U[0, 0.25]) per axis),
run from Python and plotted as a histogram of each run's roll error
(docs/python.md): python3 examples/python/sweep_histogram.py [OUT.png] [RUNS]"""
import pathlib, sys
import matplotlib.pyplot as plt
import numpy as np
import blockflow

root = pathlib.Path(__file__).resolve().parents[2]
out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "out/case2_histogram.png")
runs = sys.argv[2] if len(sys.argv) > 2 else None  # "A:B", a part of the 200 runs
s = blockflow.sweep(root / "diagrams/paper/case2_smc_leso.sweep.yaml", runs=runs)
error = np.degrees(s["rms_error_roll"][s.ok])
plt.hist(error, bins=20)
plt.xlabel("RMS roll error (deg)")
plt.ylabel("runs")
plt.title("SMC-LESO, case 2: %d runs" % len(error))
out.parent.mkdir(parents=True, exist_ok=True)
plt.savefig(out)
print("runs %d failed %d mean %.17g max %.17g" % (len(s), int(np.sum(~s.ok)), np.mean(error), np.max(error)))
print("wrote", out)
