file_format: 1
# The facts behind docs/RESULTS.md's rows for this run, written by
# `paper_reproduce --tests` (make paper-tests) from the page's own runs;
# each bound is the page's figure with a margin.
name: "Experiment analogue 2, SMC-NESO: the error through each gust"
diagram: ../paper/exp2_smc_neso.yaml
params: [../tuned/smc_neso.params.yaml]
expect:
  # roll: from the gust at 46 s to the end of the stage
  - metric: "plant.angles[0]"
    of: rms
    minus: "ref.y[0]"
    from: 46
    to: 54.99
    min: 0.000229
    max: 0.0002799
  # yaw: from the gust at 82 s to the end of the stage
  - metric: "plant.angles[2]"
    of: rms
    minus: "ref.y[2]"
    from: 82
    to: 87.99
    min: 0.0002187
    max: 0.0002673
  # pitch: from the gust at 307 s to the end of the stage
  - metric: "plant.angles[1]"
    of: rms
    minus: "ref.y[1]"
    from: 307
    to: 340
    min: 0.0002524
    max: 0.0003085
