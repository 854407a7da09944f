file_format: 1
# The facts behind docs/RESULTS.md's rows for this run, written by
# `paper_reproduce --tests` (make paper-tests) from the page's own runs;
# each bound is the page's figure with a margin.
name: "Case 3, SMC-NESO, dM = 3, white disturbance: steady tracking error on each level"
diagram: ../paper/case3_smc_neso.yaml
params: [../tuned/smc_neso.params.yaml]
set: ["dM=3", "white=1"]
expect:
  - metric: "plant.angles[0]"
    of: rms
    minus: "ref.y[0]"
    from: 3
    to: 4.99
    min: 0.02149
    max: 0.02627
  - metric: "plant.angles[0]"
    of: rms
    minus: "ref.y[0]"
    from: 7
    to: 8.99
    min: 0.01017
    max: 0.01243
  - metric: "plant.angles[0]"
    of: rms
    minus: "ref.y[0]"
    from: 11
    to: 12
    min: 0.01168
    max: 0.01427
  - metric: "plant.angles[1]"
    of: rms
    minus: "ref.y[1]"
    from: 3
    to: 4.99
    min: 0.03366
    max: 0.04114
  - metric: "plant.angles[1]"
    of: rms
    minus: "ref.y[1]"
    from: 7
    to: 8.99
    min: 0.007325
    max: 0.008952
  - metric: "plant.angles[1]"
    of: rms
    minus: "ref.y[1]"
    from: 11
    to: 12
    min: 0.01826
    max: 0.02232
  - metric: "plant.angles[2]"
    of: rms
    minus: "ref.y[2]"
    from: 3
    to: 4.99
    min: 0.004944
    max: 0.006043
  - metric: "plant.angles[2]"
    of: rms
    minus: "ref.y[2]"
    from: 7
    to: 8.99
    min: 0.001635
    max: 0.001998
  - metric: "plant.angles[2]"
    of: rms
    minus: "ref.y[2]"
    from: 11
    to: 12
    min: 0.00448
    max: 0.005476
