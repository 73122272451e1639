# Index of the model hypotheses M0..MN written by hrrt redteam (load with hrrt.redteam.Hypotheses.load).
format: hrrt-hypotheses/1
model: nuclear_defense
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
    sha256: 784f56a16c003c67645f65fcdd75ebeefda32212060257f99e3513c275d4af68
