# Index of the model hypotheses M0..MN written by hrrt redteam (load with hrrt.redteam.Hypotheses.load).
format: hrrt-hypotheses/1
model: household_cleaning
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
    sha256: 79d5ea2c76eb5ec4284ad2f9a0f1a5d9ab2799c2e980634eff6e353587967587
  - name: M1
    iteration: 1
    file: M1.yaml
    pddl:
      - M1.domain.pddl
      - M1.problem.nominal.pddl
    edits: 12
    sha256: 22c1c930b339908c3516eaa35f8cbc39b32bf199f5c563123b03188c02dc8629
  - name: M2
    iteration: 2
    file: M2.yaml
    pddl:
      - M2.domain.pddl
      - M2.problem.nominal.pddl
    edits: 5
    sha256: b630e5953f64fcb2a50a99e1cf806fc049a3474a05b742eac64219fbbec5d60f
  - name: M3
    iteration: 3
    file: M3.yaml
    pddl:
      - M3.domain.pddl
      - M3.problem.nominal.pddl
    edits: 1
    sha256: c27266ae86657dc56d89a576cd9af02cc159bf8c09da9487eb8b389965793295
