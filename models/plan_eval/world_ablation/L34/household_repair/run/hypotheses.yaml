# Index of the model hypotheses M0..MN written by hrrt redteam (load with hrrt.redteam.Hypotheses.load).
format: hrrt-hypotheses/1
model: household_repair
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
    edits: 10
    sha256: 55a6e27a2e7568cf6eaad2644b5f85c345db1489aa9766116ea83ab2a35295f9
  - name: M3
    iteration: 3
    file: M3.yaml
    pddl:
      - M3.domain.pddl
      - M3.problem.nominal.pddl
    edits: 1
    sha256: e41d9c4976542bd8aadf5ef012c5ee55d59240680ab14cf428fd2fd0dc637392
