file_format: 1
# Case 3's other reading (white=1): uniform white noise in [-dM, dM] redrawn
# every 20 ms, so its standard deviation is dM / sqrt(3) = 0.1732 at
# dM = 0.3 (variance 0.03, 3 times the paper's 0.01; docs/RESULTS.md, case 3).
# Over 400 s, 20000 independent draws: within 3 % of it (the statistical
# error is 0.4 %).
name: "Case 3, white reading: uniform in [-dM, dM], standard deviation dM / sqrt(3)"
diagram: ../paper/case3_smc_leso.yaml
set: ["dM=0.3", "white=1"]
t_end: 400
expect:
  - metric: "noise.y[0]"
    of: std
    min: 0.168
    max: 0.1784
  - bound: noise.y
    max_abs: 0.3
