# Index of the model hypotheses M0..MN written by hrrt redteam (load with hrrt.redteam.Hypotheses.load).
format: hrrt-hypotheses/1
model: household_cleaning
stop: saturation
iterations_run: 1
members:
  - name: M0
    iteration: 0
    file: M0.yaml
    pddl:
      - M0.domain.pddl
      - M0.problem.nominal.pddl
    edits: 0
    sha256: 79d5ea2c76eb5ec4284ad2f9a0f1a5d9ab2799c2e980634eff6e353587967587
