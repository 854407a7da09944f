file_format: 1
# Case 3's disturbance as docs/RESULTS.md reads the paper: Gaussian of mean 0
# and standard deviation dM / 3 (variance 0.01 at dM = 0.3), band-limited to
# 2 Hz and clipped to [-dM, dM]. Independent of the page's runs: over 400 s
# (about 2500 correlation times of the 2 Hz low-pass) the sample standard
# deviation is within 5 % of dM / 3 (its statistical error is about 1.4 %;
# clipping at three deviations lowers it by 0.25 %), the mean is near 0, and
# no sample leaves the bound. The white reading (white=1) is uniform in
# [-dM, dM], standard deviation dM / sqrt(3).
name: "Case 3: the band-limited disturbance has the paper's covariance and bound"
diagram: ../paper/case3_smc_leso.yaml
set: ["dM=3"]
t_end: 400
expect:
  - metric: "noise.y[0]"
    of: std
    min: 0.95
    max: 1.05
  - metric: "noise.y[1]"
    of: std
    min: 0.95
    max: 1.05
  - metric: "noise.y[2]"
    of: std
    min: 0.95
    max: 1.05
  - metric: "noise.y[0]"
    of: ame
    max: 0.1
  - bound: noise.y
    max_abs: 3
