file_format: 1
# The facts behind docs/RESULTS.md's rows for this run, written by
# `paper_reproduce --tests` (make paper-tests) from the page's own runs;
# each bound is the page's figure with a margin.
name: "Case 3, SMC-LESO (sat), dM = 0.3, band disturbance: steady tracking error on each level"
diagram: ../paper/case3_smc_leso.yaml
params: [../paper/smc_leso_sat.params.yaml, ../tuned/smc_leso_sat.params.yaml]
set: ["dM=0.3", "white=0"]
expect:
  - metric: "plant.angles[0]"
    of: rms
    minus: "ref.y[0]"
    from: 3
    to: 4.99
    min: 2.908e-05
    max: 3.554e-05
  - metric: "plant.angles[0]"
    of: rms
    minus: "ref.y[0]"
    from: 7
    to: 8.99
    min: 2.559e-05
    max: 3.128e-05
  - metric: "plant.angles[0]"
    of: rms
    minus: "ref.y[0]"
    from: 11
    to: 12
    min: 2.382e-05
    max: 2.912e-05
  - metric: "plant.angles[1]"
    of: rms
    minus: "ref.y[1]"
    from: 3
    to: 4.99
    min: 2.929e-05
    max: 3.58e-05
  - metric: "plant.angles[1]"
    of: rms
    minus: "ref.y[1]"
    from: 7
    to: 8.99
    min: 4.172e-05
    max: 5.099e-05
  - metric: "plant.angles[1]"
    of: rms
    minus: "ref.y[1]"
    from: 11
    to: 12
    min: 3.253e-05
    max: 3.975e-05
  - metric: "plant.angles[2]"
    of: rms
    minus: "ref.y[2]"
    from: 3
    to: 4.99
    min: 3.268e-05
    max: 3.994e-05
  - metric: "plant.angles[2]"
    of: rms
    minus: "ref.y[2]"
    from: 7
    to: 8.99
    min: 3.072e-05
    max: 3.754e-05
  - metric: "plant.angles[2]"
    of: rms
    minus: "ref.y[2]"
    from: 11
    to: 12
    min: 3.285e-05
    max: 4.015e-05
