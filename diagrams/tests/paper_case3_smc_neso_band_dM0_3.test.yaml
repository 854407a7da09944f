file_format: 1
# The facts behind docs/RESULTS.md's rows for this run, written by
# `paper_reproduce --tests` (make paper-tests) from the page's own runs;
# each bound is the page's figure with a margin.
name: "Case 3, SMC-NESO, dM = 0.3, band disturbance: steady tracking error on each level"
diagram: ../paper/case3_smc_neso.yaml
params: [../tuned/smc_neso.params.yaml]
set: ["dM=0.3", "white=0"]
expect:
  - metric: "plant.angles[0]"
    of: rms
    minus: "ref.y[0]"
    from: 3
    to: 4.99
    min: 0.0001239
    max: 0.0001514
  - metric: "plant.angles[0]"
    of: rms
    minus: "ref.y[0]"
    from: 7
    to: 8.99
    min: 6.35e-05
    max: 7.761e-05
  - metric: "plant.angles[0]"
    of: rms
    minus: "ref.y[0]"
    from: 11
    to: 12
    min: 8.224e-05
    max: 0.0001005
  - metric: "plant.angles[1]"
    of: rms
    minus: "ref.y[1]"
    from: 3
    to: 4.99
    min: 8.382e-05
    max: 0.0001024
  - metric: "plant.angles[1]"
    of: rms
    minus: "ref.y[1]"
    from: 7
    to: 8.99
    min: 0.000117
    max: 0.0001429
  - metric: "plant.angles[1]"
    of: rms
    minus: "ref.y[1]"
    from: 11
    to: 12
    min: 8.642e-05
    max: 0.0001056
  - metric: "plant.angles[2]"
    of: rms
    minus: "ref.y[2]"
    from: 3
    to: 4.99
    min: 9.481e-05
    max: 0.0001159
  - metric: "plant.angles[2]"
    of: rms
    minus: "ref.y[2]"
    from: 7
    to: 8.99
    min: 9.303e-05
    max: 0.0001137
  - metric: "plant.angles[2]"
    of: rms
    minus: "ref.y[2]"
    from: 11
    to: 12
    min: 0.0001087
    max: 0.0001329
