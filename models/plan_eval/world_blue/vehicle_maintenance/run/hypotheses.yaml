# Index of the model hypotheses M0..MN written by hrrt redteam (load with hrrt.redteam.Hypotheses.load).
format: hrrt-hypotheses/1
model: vehicle_maintenance
stop: saturation
iterations_run: 4
members:
  - name: M0
    iteration: 0
    file: M0.yaml
    pddl:
      - M0.domain.pddl
      - M0.problem.nominal.pddl
    edits: 0
    sha256: f350257d6ac59c0ec23921d4d4752862bac4194d4febb0ce1f02d6f96c98aff8
  - name: M1
    iteration: 1
    file: M1.yaml
    pddl:
      - M1.domain.pddl
      - M1.problem.nominal.pddl
    edits: 12
    sha256: f17c54052516892b5236294005b64d4d3f2111dc3cf2043bec33dc1652d53a83
  - name: M2
    iteration: 2
    file: M2.yaml
    pddl:
      - M2.domain.pddl
      - M2.problem.nominal.pddl
    edits: 16
    sha256: d486d1c1f7f1d931b97ff904457f57970fb650fb2191bf7b04a98367dff76303
  - name: M3
    iteration: 3
    file: M3.yaml
    pddl:
      - M3.domain.pddl
      - M3.problem.nominal.pddl
    edits: 5
    sha256: e76b56b1015c87acaaec7be1b0bed7ef8cdf1e36b0e793e885f11eab80fc299d
