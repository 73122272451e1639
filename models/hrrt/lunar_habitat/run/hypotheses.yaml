# Index of the model hypotheses M0..MN written by hrrt redteam (load with hrrt.redteam.Hypotheses.load).
format: hrrt-hypotheses/1
model: lunar_habitat_stowage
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
    sha256: 1a7c13d4825728f9ede6b90f69b234fafb0439cfe03202008958c01482e84bf0
  - name: M1
    iteration: 1
    file: M1.yaml
    pddl:
      - M1.domain.pddl
      - M1.problem.nominal.pddl
    edits: 9
    sha256: 46e4258ba0eabaf20d1525ed231a0b81348298568765d1ae923e220f2add5d4f
  - name: M2
    iteration: 2
    file: M2.yaml
    pddl:
      - M2.domain.pddl
      - M2.problem.nominal.pddl
    edits: 3
    sha256: a52fbf473fcac057ecd94ddeb4f1e28d5899b6aa405cee6bbef25f8bc504a2a0
