# Index of the model hypotheses M0..MN written by hrrt redteam (load with hrrt.redteam.Hypotheses.load).
format: hrrt-hypotheses/1
model: household_cleaning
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
    sha256: 79d5ea2c76eb5ec4284ad2f9a0f1a5d9ab2799c2e980634eff6e353587967587
  - name: M1
    iteration: 1
    file: M1.yaml
    pddl:
      - M1.domain.pddl
      - M1.problem.nominal.pddl
    edits: 8
    sha256: 968d0c20f759bfd3fad7628aeb87c730ff18153d03d4e5a38e3373f3231e3b29
  - name: M2
    iteration: 2
    file: M2.yaml
    pddl:
      - M2.domain.pddl
      - M2.problem.nominal.pddl
    edits: 5
    sha256: e18f15fdba10e4723528c6e84d473fc9f467535ef887955f4f28ac2b79b8c692
  - name: M3
    iteration: 3
    file: M3.yaml
    pddl:
      - M3.domain.pddl
      - M3.problem.nominal.pddl
    edits: 8
    sha256: 7050f9740a7cb2020db29b2cd0f3b998d2894dfe573347b65d78f4a68455bac8
  - name: M4
    iteration: 4
    file: M4.yaml
    pddl:
      - M4.domain.pddl
      - M4.problem.nominal.pddl
    edits: 4
    sha256: da2f0b3841bb90560c00a2a027752b206ea10a709993f7ec9eaaf35e0d60417b
  - name: M5
    iteration: 5
    file: M5.yaml
    pddl:
      - M5.domain.pddl
      - M5.problem.nominal.pddl
    edits: 4
    sha256: fbb1944fb52ceedbcd6661508d8d44be98f9cf7a9a41e1f8b9c5379a9d4f7f92
