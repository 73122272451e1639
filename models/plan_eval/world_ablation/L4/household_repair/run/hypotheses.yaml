# Index of the model hypotheses M0..MN written by hrrt redteam (load with hrrt.redteam.Hypotheses.load).
format: hrrt-hypotheses/1
model: household_repair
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
    sha256: 4545ccc7a506a329526554a35bc139f8d8607b02768264339ba5e8be07ac6a68
  - name: M1
    iteration: 1
    file: M1.yaml
    pddl:
      - M1.domain.pddl
      - M1.problem.nominal.pddl
    edits: 8
    sha256: 0400f6f86c3be02a000c119a71c97683697c6f1bacb60e31e865cff202503456
  - name: M2
    iteration: 2
    file: M2.yaml
    pddl:
      - M2.domain.pddl
      - M2.problem.nominal.pddl
    edits: 4
    sha256: 9b1a36f4502e13b8f6e8506b42ae3398ff4c221f2b9c1aecb145d5a80ac7d8d1
