# Every kind of expectation on a first-order lag with tau = 0.5, bounds from
# the closed form y = 1 - exp(-t / tau): rise time tau ln 9 = 1.0986,
# 2 % settling time tau ln 50 = 1.9560, no overshoot, ITAE of 1 - y over
# [0, 5] = tau^2 (1 - 11 exp(-10)) = 0.24988.
file_format: 1
name: the first-order lag meets its closed form
diagram: lag.yaml
expect:
  - final: lag.y
    value: "= 1 - exp(-10)"
    tol: 1e-6
  - rise_time: lag.y
    target: 1
    max: 1.0990
  - settling_time: lag.y
    target: 1
    max: 1.9565
  - overshoot: lag.y
    target: 1
    max_percent: 0
  - band: lag.y
    around: u.y
    within: "= 1.001 * exp(-4)"
    after: 2
  - bound: lag.y
    max_abs: 1
  - metric: lag.y
    of: itae
    minus: u.y
    min: 0.2498
    max: 0.2500
  - metric: lag.y
    of: ame
    minus: 1
    from: 4
    max: "= exp(-8)"
