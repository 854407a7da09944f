# A test fileith a typo in a field:, cited.ag.y/miterationp.kxpe,ct:
  ,ted.ag.y/mp.kxpepect:
  - final: lag.y
    valeu: :
  - fol: 0.01
