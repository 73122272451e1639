# Index of the model hypotheses M0..MN written by hrrt redteam (load with hrrt.redteam.Hypotheses.load).
format: hrrt-hypotheses/1
model: vehicle_maintenance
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
    sha256: f350257d6ac59c0ec23921d4d4752862bac4194d4febb0ce1f02d6f96c98aff8
  - name: M1
    iteration: 1
    file: M1.yaml
    pddl:
      - M1.domain.pddl
      - M1.problem.nominal.pddl
    edits: 8
    sha256: 6a4428f9e0bc726b4d76b5c5fd6f0414c856fa7067d3792f045108c8e38f0aae
  - name: M2
    iteration: 2
    file: M2.yaml
    pddl:
      - M2.domain.pddl
      - M2.problem.nominal.pddl
    edits: 8
    sha256: ef20cab824d470601fd8ccf4a104e4727014e2152c153db201afd061aceae02a
  - name: M3
    iteration: 3
    file: M3.yaml
    pddl:
      - M3.domain.pddl
      - M3.problem.nominal.pddl
    edits: 4
    sha256: 402936485b8af2fe32a567a80eb946ce7308c86ee171c29378ee02d0178284f2
  - name: M4
    iteration: 4
    file: M4.yaml
    pddl:
      - M4.domain.pddl
      - M4.problem.nominal.pddl
    edits: 4
    sha256: 7dce5d88b8918aafea5452560a53e2416d83322f528e96fb183bda6caa93fb67
  - name: M5
    iteration: 5
    file: M5.yaml
    pddl:
      - M5.domain.pddl
      - M5.problem.nominal.pddl
    edits: 3
    sha256: 649d55a0b4dd83bace90a489fa534e602d34c46be00756e750467cdf5954f32e
