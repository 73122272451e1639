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
    edits: 8
    sha256: d56b37e97f7c008d59de771588823b31c0228edbfe3c9fbf90326b410d6a4cfe
