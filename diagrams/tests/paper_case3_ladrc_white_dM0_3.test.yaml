file_format: 1
# The facts behind docs/RESULTS.md's rows for this run, written by
# `paper_reproduce --tests` (make paper-tests) from the page's own runs;
# each bound is the page's figure with a margin.
name: "Case 3, LADRC, dM = 0.3, white disturbance: steady tracking error on each level"
diagram: ../paper/case3_ladrc.yaml
params: [../tuned/ladrc.params.yaml]
set: ["dM=0.3", "white=1"]
expect:
  - metric: "plant.angles[0]"
    of: rms
    minus: "ref.y[0]"
    from: 3
    to: 4.99
    min: 8.462e-05
    max: 0.0001034
  - metric: "plant.angles[0]"
    of: rms
    minus: "ref.y[0]"
    from: 7
    to: 8.99
    min: 8.291e-05
    max: 0.0001013
  - metric: "plant.angles[0]"
    of: rms
    minus: "ref.y[0]"
    from: 11
    to: 12
    min: 8.974e-05
    max: 0.0001097
  - metric: "plant.angles[1]"
    of: rms
    minus: "ref.y[1]"
    from: 3
    to: 4.99
    min: 7.963e-05
    max: 9.732e-05
  - metric: "plant.angles[1]"
    of: rms
    minus: "ref.y[1]"
    from: 7
    to: 8.99
    min: 0.000105
    max: 0.0001283
  - metric: "plant.angles[1]"
    of: rms
    minus: "ref.y[1]"
    from: 11
    to: 12
    min: 0.0001025
    max: 0.0001253
  - metric: "plant.angles[2]"
    of: rms
    minus: "ref.y[2]"
    from: 3
    to: 4.99
    min: 8.482e-05
    max: 0.0001037
  - metric: "plant.angles[2]"
    of: rms
    minus: "ref.y[2]"
    from: 7
    to: 8.99
    min: 6.919e-05
    max: 8.457e-05
  - metric: "plant.angles[2]"
    of: rms
    minus: "ref.y[2]"
    from: 11
    to: 12
    min: 0.0001009
    max: 0.0001233
