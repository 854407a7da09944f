file_format: 1
# The facts behind docs/RESULTS.md's rows for this run, written by
# `paper_reproduce --tests` (make paper-tests) from the page's own runs;
# each bound is the page's figure with a margin.
name: "Experiment analogue 1, SMC-LESO (sat): AME, STD and RMS of the roll error over [10, 20] s"
diagram: ../paper/exp1_smc_leso.yaml
params: [../paper/smc_leso_sat.params.yaml, ../tuned/smc_leso_sat.params.yaml]
expect:
  - metric: "plant.angles[0]"
    of: ame
    minus: "ref.y[0]"
    from: 10
    to: 20
    max: 6.302e-06
  - metric: "plant.angles[0]"
    of: std
    minus: "ref.y[0]"
    from: 10
    to: 20
    min: 5.447e-05
    max: 6.021e-05
  - metric: "plant.angles[0]"
    of: rms
    minus: "ref.y[0]"
    from: 10
    to: 20
    min: 5.457e-05
    max: 6.032e-05
