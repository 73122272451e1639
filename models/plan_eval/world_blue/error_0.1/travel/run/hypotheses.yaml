# Index of the model hypotheses M0..MN written by hrrt redteam (load with hrrt.redteam.Hypotheses.load).
format: hrrt-hypotheses/1
model: travel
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
    sha256: 72c860c1791e0e37cda0ef83b7960d066431f25132bd0857aad4a7aa231586cc
  - name: M1
    iteration: 1
    file: M1.yaml
    pddl:
      - M1.domain.pddl
      - M1.problem.nominal.pddl
    edits: 25
    sha256: 577ef16e6c4ed63d09c199ca907b1d908027e56703fed375a7f3d2b891d8cfea
  - name: M2
    iteration: 2
    file: M2.yaml
    pddl:
      - M2.domain.pddl
      - M2.problem.nominal.pddl
    edits: 15
    sha256: 3b1dc5f07fe321b85ff2a5e7e65adbd556ce5bfaeada2530f6831b5b1a2937c2
  - name: M3
    iteration: 3
    file: M3.yaml
    pddl:
      - M3.domain.pddl
      - M3.problem.nominal.pddl
    edits: 6
    sha256: d19f09129bfd33ceb1df5f0b1b225829e7bb83398498173f3ffa28a24f01ba95
