file_format: 1
# The facts behind docs/RESULTS.md's rows for this run, written by
# `paper_reproduce --tests` (make paper-tests) from the page's own runs;
# each bound is the page's figure with a margin.
name: "Experiment analogue 2, SMC-LESO (sat): the error through each gust"
diagram: ../paper/exp2_smc_leso.yaml
params: [../paper/smc_leso_sat.params.yaml, ../tuned/smc_leso_sat.params.yaml]
expect:
  # roll: from the gust at 46 s to the end of the stage
  - metric: "plant.angles[0]"
    of: rms
    minus: "ref.y[0]"
    from: 46
    to: 54.99
    min: 6.254e-05
    max: 7.643e-05
  # yaw: from the gust at 82 s to the end of the stage
  - metric: "plant.angles[2]"
    of: rms
    minus: "ref.y[2]"
    from: 82
    to: 87.99
    min: 5.305e-05
    max: 6.484e-05
  # pitch: from the gust at 307 s to the end of the stage
  - metric: "plant.angles[1]"
    of: rms
    minus: "ref.y[1]"
    from: 307
    to: 340
    min: 6.218e-05
    max: 7.6e-05
