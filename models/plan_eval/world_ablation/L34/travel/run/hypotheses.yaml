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
    sha256: e493026d39c976e9bf8ff1e2453443287f83942723f4b4d3b57ad2161705719c
  - name: M3
    iteration: 3
    file: M3.yaml
    pddl:
      - M3.domain.pddl
      - M3.problem.nominal.pddl
    edits: 1
    sha256: 0758f91fee383228cdbbd02d42e49f5d61c986630104b97582bc6faeba459c54
