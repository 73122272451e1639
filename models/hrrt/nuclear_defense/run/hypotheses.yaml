# Index of the model hypotheses M0..MN written by hrrt redteam (load with hrrt.redteam.Hypotheses.load).
format: hrrt-hypotheses/1
model: nuclear_defense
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
    sha256: 784f56a16c003c67645f65fcdd75ebeefda32212060257f99e3513c275d4af68
  - name: M1
    iteration: 1
    file: M1.yaml
    pddl:
      - M1.domain.pddl
      - M1.problem.nominal.pddl
    edits: 11
    sha256: 7bd34733171b4e9aed69399f45bc73e08e833d16ec2a66821951ac52bbdbe509
  - name: M2
    iteration: 2
    file: M2.yaml
    pddl:
      - M2.domain.pddl
      - M2.problem.nominal.pddl
    edits: 2
    sha256: defc7f17389f409353e640252b6287c024830feb1883576addc623ba11d90696
  - name: M3
    iteration: 3
    file: M3.yaml
    pddl:
      - M3.domain.pddl
      - M3.problem.nominal.pddl
    edits: 4
    sha256: 5a30e9ad2484f8c9eb91408a8e91cb41e539e2be7356d0f4cc38a935f8d48925
  - name: M4
    iteration: 4
    file: M4.yaml
    pddl:
      - M4.domain.pddl
      - M4.problem.nominal.pddl
    edits: 6
    sha256: 951e4e0e37b1d7912249f5d994bb4a0648f96d0ab1c0d48fa8a5f477967c7510
  - name: M5
    iteration: 5
    file: M5.yaml
    pddl:
      - M5.domain.pddl
      - M5.problem.nominal.pddl
    edits: 5
    sha256: f9e13764c24d39f2a7f238229dda6bc6ad2bae6cd53ab6626ed01090aaacf554
