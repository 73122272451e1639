# Index of the model hypotheses M0..MN written by hrrt redteam (load with hrrt.redteam.Hypotheses.load).
format: hrrt-hypotheses/1
model: vehicle_maintenance
stop: saturation
iterations_run: 3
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
    edits: 11
    sha256: 277edd5e7770907fdad62c8a42739b943749a1e61f530210582f5310ecac8772
  - name: M2
    iteration: 2
    file: M2.yaml
    pddl:
      - M2.domain.pddl
      - M2.problem.nominal.pddl
    edits: 11
    sha256: c176c20a6820d45137a854df6d598982436172ed01859592625da8685be7cd2f
