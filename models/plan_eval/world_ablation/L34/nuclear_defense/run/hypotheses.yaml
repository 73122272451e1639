# Index of the model hypotheses M0..MN written by hrrt redteam (load with hrrt.redteam.Hypotheses.load).
format: hrrt-hypotheses/1
model: nuclear_defense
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
    sha256: 784f56a16c003c67645f65fcdd75ebeefda32212060257f99e3513c275d4af68
  - name: M1
    iteration: 1
    file: M1.yaml
    pddl:
      - M1.domain.pddl
      - M1.problem.nominal.pddl
    edits: 12
    sha256: 6389cb8fab2ae6208b3125e006d67e5d4a7e42514d1a220fe533804a797210a7
  - name: M2
    iteration: 2
    file: M2.yaml
    pddl:
      - M2.domain.pddl
      - M2.problem.nominal.pddl
    edits: 4
    sha256: 41a6947940d84f1c3d71dd123f14eb9e89fb57bb7c638f7393a590946b4df26c
