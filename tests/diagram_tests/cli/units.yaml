# Values are printed in the unit they are written in: the lag ends at
# 1 - exp(-10) rad, 57.2932 deg.
file_format: 1
name: values in the units they are written in
diagram: ../lag.yaml
expect:
  - final: lag.y
    value: "57 deg"
    tol: "2 deg"
