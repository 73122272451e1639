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
    edits: 17
    sha256: 1dad7b6c6268266ae221a88688ed47de637dd67ee4f7b2fe960f5e6d7100e8d3
  - name: M2
    iteration: 2
    file: M2.yaml
    pddl:
      - M2.domain.pddl
      - M2.problem.nominal.pddl
    edits: 5
    sha256: 6f659e2f86bac68b99628b84b316f0478c3d7b4fc7c2105d0eabffe567997d8c
  - name: M3
    iteration: 3
    file: M3.yaml
    pddl:
      - M3.domain.pddl
      - M3.problem.nominal.pddl
    edits: 3
    sha256: c4423dc7250e3d39efaf72027f754c7259791928549523d45a39c4427e3da1d1
