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
    edits: 15
    sha256: 97e76a2ff8e68c4e0d1c1fdd0bbdb8be343929246d9816a5b6a41f50ace43338
  - name: M3
    iteration: 3
    file: M3.yaml
    pddl:
      - M3.domain.pddl
      - M3.problem.nominal.pddl
    edits: 5
    sha256: 7a33328ba213947ed7d3f41b560794474582093bd4f1ce1d9da4c21568a96eb9
