file_format: 1
name: SMC-LESO written as one channel used three times tracks the three steps
diagram: ../fig3_smc_leso_channels.yaml
expect:
  - final: plant.angles[0]
    value: "57 deg"
    tol: "2 deg"
  - final: plant.angles[1]
    value: "-86 deg"
    tol: "2 deg"
  - final: plant.angles[2]
    value: "115 deg"
    tol: "2 deg"
  - band: plant.angles[0]
    around: ref.y[0]
    within: "1.5 deg"
    after: 4
