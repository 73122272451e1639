# Index of the model hypotheses M0..MN written by hrrt redteam (load with hrrt.redteam.Hypotheses.load).
format: hrrt-hypotheses/1
model: household_repair
stop: saturation
iterations_run: 6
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
    sha256: 3bfa04508db725911a1de6c0cdd004a77187a09aee36cb604caec546faee7649
  - name: M2
    iteration: 2
    file: M2.yaml
    pddl:
      - M2.domain.pddl
      - M2.problem.nominal.pddl
    edits: 4
    sha256: 8b55a0404c0d2cab234aa0bf8c5568436a3a6311aa1806f79877a491b87c6519
  - name: M3
    iteration: 3
    file: M3.yaml
    pddl:
      - M3.domain.pddl
      - M3.problem.nominal.pddl
    edits: 6
    sha256: 8a788e438916f2c34a39af708ccee35ca46a58d1ab83608b042c4edf0fbcf66d
  - name: M4
    iteration: 4
    file: M4.yaml
    pddl:
      - M4.domain.pddl
      - M4.problem.nominal.pddl
    edits: 3
    sha256: b67dee78d9e3b4161914ff3ec050e5b1ba34103e2815a62287b279860e896bab
  - name: M5
    iteration: 5
    file: M5.yaml
    pddl:
      - M5.domain.pddl
      - M5.problem.nominal.pddl
    edits: 4
    sha256: a6bf19127f3595d9e3d7af22e021d8ea18d8e51acdc210c2f0b95311c78722c4
