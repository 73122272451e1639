# Index of the model hypotheses M0..MN written by hrrt redteam (load with hrrt.redteam.Hypotheses.load).
format: hrrt-hypotheses/1
model: nuclear_defense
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
    sha256: 784f56a16c003c67645f65fcdd75ebeefda32212060257f99e3513c275d4af68
  - name: M1
    iteration: 1
    file: M1.yaml
    pddl:
      - M1.domain.pddl
      - M1.problem.nominal.pddl
    edits: 15
    sha256: ef963cd28c3266583ccd5e3e536f2e6f8edaf68f9f13081d28df1a6ecf0111b1
  - name: M2
    iteration: 2
    file: M2.yaml
    pddl:
      - M2.domain.pddl
      - M2.problem.nominal.pddl
    edits: 5
    sha256: 1f29eeb4fe02e0eff68c107a027eedf49dbf6717d908344a8fce5067cadfe6dd
  - name: M3
    iteration: 3
    file: M3.yaml
    pddl:
      - M3.domain.pddl
      - M3.problem.nominal.pddl
    edits: 2
    sha256: 79ef85bc0410ab177511e354b6cb0e644b257417e54deb404289d3d4de1d996e
