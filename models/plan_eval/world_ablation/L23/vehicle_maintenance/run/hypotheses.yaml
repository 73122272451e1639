# Index of the model hypotheses M0..MN written by hrrt redteam (load with hrrt.redteam.Hypotheses.load).
format: hrrt-hypotheses/1
model: vehicle_maintenance
stop: saturation
iterations_run: 2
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
    edits: 1
    sha256: 8ee127c1e3abea24689755643bad27d0a49ad8f0bd69690faaab969d4a939070
