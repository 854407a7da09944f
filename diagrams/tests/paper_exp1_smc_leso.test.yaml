file_format: 1
# The facts behind docs/RESULTS.md's rows for this run, written by
# `paper_reproduce --tests` (make paper-tests) from the page's own runs;
# each bound is the page's figure with a margin.
name: "Experiment analogue 1, SMC-LESO: AME, STD and RMS of the roll error over [10, 20] s"
diagram: ../paper/exp1_smc_leso.yaml
params: [../tuned/smc_leso.params.yaml]
expect:
  - metric: "plant.angles[0]"
    of: ame
    minus: "ref.y[0]"
    from: 10
    to: 20
    max: 0.0004091
  - metric: "plant.angles[0]"
    of: std
    minus: "ref.y[0]"
    from: 10
    to: 20
    min: 0.002751
    max: 0.003041
  - metric: "plant.angles[0]"
    of: rms
    minus: "ref.y[0]"
    from: 10
    to: 20
    min: 0.002764
    max: 0.003054
