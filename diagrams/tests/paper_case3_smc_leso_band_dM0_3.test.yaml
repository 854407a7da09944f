file_format: 1
# The facts behind docs/RESULTS.md's rows for this run, written by
# `paper_reproduce --tests` (make paper-tests) from the page's own runs;
# each bound is the page's figure with a margin.
name: "Case 3, SMC-LESO, dM = 0.3, band disturbance: steady tracking error on each level"
diagram: ../paper/case3_smc_leso.yaml
params: [../tuned/smc_leso.params.yaml]
set: ["dM=0.3", "white=0"]
expect:
  - metric: "plant.angles[0]"
    of: rms
    minus: "ref.y[0]"
    from: 3
    to: 4.99
    min: 0.002585
    max: 0.00316
  - metric: "plant.angles[0]"
    of: rms
    minus: "ref.y[0]"
    from: 7
    to: 8.99
    min: 0.005398
    max: 0.006597
  - metric: "plant.angles[0]"
    of: rms
    minus: "ref.y[0]"
    from: 11
    to: 12
    min: 0.00409
    max: 0.004999
  - metric: "plant.angles[1]"
    of: rms
    minus: "ref.y[1]"
    from: 3
    to: 4.99
    min: 0.002243
    max: 0.002742
  - metric: "plant.angles[1]"
    of: rms
    minus: "ref.y[1]"
    from: 7
    to: 8.99
    min: 0.004486
    max: 0.005483
  - metric: "plant.angles[1]"
    of: rms
    minus: "ref.y[1]"
    from: 11
    to: 12
    min: 0.003993
    max: 0.00488
  - metric: "plant.angles[2]"
    of: rms
    minus: "ref.y[2]"
    from: 3
    to: 4.99
    min: 0.008768
    max: 0.01072
  - metric: "plant.angles[2]"
    of: rms
    minus: "ref.y[2]"
    from: 7
    to: 8.99
    min: 0.01581
    max: 0.01933
  - metric: "plant.angles[2]"
    of: rms
    minus: "ref.y[2]"
    from: 11
    to: 12
    min: 0.00786
    max: 0.009607
