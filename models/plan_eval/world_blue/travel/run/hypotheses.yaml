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
    edits: 20
    sha256: e740cc3fad65bca02facabbffb93d5c40ccad52ceb04997a9bcf4e5bc7cda26f
  - name: M2
    iteration: 2
    file: M2.yaml
    pddl:
      - M2.domain.pddl
      - M2.problem.nominal.pddl
    edits: 9
    sha256: e384ad8c1049658a34a442c5a09f628767164583cd67a9cdac5d4fbefd51ad5b
  - name: M3
    iteration: 3
    file: M3.yaml
    pddl:
      - M3.domain.pddl
      - M3.problem.nominal.pddl
    edits: 1
    sha256: 8e7825d52f06eb309d268d4063af0b3ce7ef266444626f4133285d8d025f4faa
