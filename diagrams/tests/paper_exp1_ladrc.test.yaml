file_format: 1
# The facts behind docs/RESULTS.md's rows for this run, written by
# `paper_reproduce --tests` (make paper-tests) from the page's own runs;
# each bound is the page's figure with a margin.
name: "Experiment analogue 1, LADRC: AME, STD and RMS of the roll error over [10, 20] s"
diagram: ../paper/exp1_ladrc.yaml
params: [../tuned/ladrc.params.yaml]
expect:
  - metric: "plant.angles[0]"
    of: ame
    minus: "ref.y[0]"
    from: 10
    to: 20
    max: 2.385e-05
  - metric: "plant.angles[0]"
    of: std
    minus: "ref.y[0]"
    from: 10
    to: 20
    min: 0.0001734
    max: 0.0001916
  - metric: "plant.angles[0]"
    of: rms
    minus: "ref.y[0]"
    from: 10
    to: 20
    min: 0.000174
    max: 0.0001923
