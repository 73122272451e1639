# Index of the model hypotheses M0..MN written by hrrt redteam (load with hrrt.redteam.Hypotheses.load).
format: hrrt-hypotheses/1
model: lunar_outpost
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
    sha256: 78446983800ef94c1bcf86bc7dae6ea5f72c5bde607cf5b179b9e95b2a50985c
  - name: M1
    iteration: 1
    file: M1.yaml
    pddl:
      - M1.domain.pddl
      - M1.problem.nominal.pddl
    edits: 26
    sha256: e1d547313beccf6633970f4c7ef069bf4d84fc4d99e9a381670d4c0fdede35a2
  - name: M2
    iteration: 2
    file: M2.yaml
    pddl:
      - M2.domain.pddl
      - M2.problem.nominal.pddl
    edits: 7
    sha256: 9d19417d5cba9ea54866c859c34f88001c0c0fb7d14da96d03abe80e64618b72
  - name: M3
    iteration: 3
    file: M3.yaml
    pddl:
      - M3.domain.pddl
      - M3.problem.nominal.pddl
    edits: 7
    sha256: 28566b83cf12f8044ad550eeb35b721d7927ce55a65dbd9de0dec791414a3332
