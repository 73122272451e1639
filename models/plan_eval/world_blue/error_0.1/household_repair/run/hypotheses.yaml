# Index of the model hypotheses M0..MN written by hrrt redteam (load with hrrt.redteam.Hypotheses.load).
format: hrrt-hypotheses/1
model: household_repair
stop: saturation
iterations_run: 5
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
    edits: 5
    sha256: 036dc36aedcdd942a3120b554c1470ebffcc96c6a9b7893434a7c3f6903324f2
  - name: M2
    iteration: 2
    file: M2.yaml
    pddl:
      - M2.domain.pddl
      - M2.problem.nominal.pddl
    edits: 13
    sha256: 843a618dc73ebad5586e66d06d49698112a3540d2633a1451cda909aa6c08a0a
  - name: M3
    iteration: 3
    file: M3.yaml
    pddl:
      - M3.domain.pddl
      - M3.problem.nominal.pddl
    edits: 12
    sha256: a575e5c4bc3985a098b577d8ff5b40b4830602b6ed37320155ddd6ec97f932a9
  - name: M4
    iteration: 4
    file: M4.yaml
    pddl:
      - M4.domain.pddl
      - M4.problem.nominal.pddl
    edits: 1
    sha256: ea5c4fbe1d1b9598d0836324a5ba04de4a0288be996939b5404b41e31a96578f
