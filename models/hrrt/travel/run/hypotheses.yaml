# Index of the model hypotheses M0..MN written by hrrt redteam (load with hrrt.redteam.Hypotheses.load).
format: hrrt-hypotheses/1
model: travel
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
    sha256: 72c860c1791e0e37cda0ef83b7960d066431f25132bd0857aad4a7aa231586cc
  - name: M1
    iteration: 1
    file: M1.yaml
    pddl:
      - M1.domain.pddl
      - M1.problem.nominal.pddl
    edits: 11
    sha256: 34f05ab5c71fe3106346ea798e49daba65a6f09036fe44b4f8cad050c9aab833
  - name: M2
    iteration: 2
    file: M2.yaml
    pddl:
      - M2.domain.pddl
      - M2.problem.nominal.pddl
    edits: 9
    sha256: 523abf585100e737fa694beaa054fc5ae4798ef84333dc622c0ad87070aff73d
  - name: M3
    iteration: 3
    file: M3.yaml
    pddl:
      - M3.domain.pddl
      - M3.problem.nominal.pddl
    edits: 8
    sha256: d4c49393d796171ddf2e8c85655e045c0e352e51bce97a1cb50158e9e0173d88
  - name: M4
    iteration: 4
    file: M4.yaml
    pddl:
      - M4.domain.pddl
      - M4.problem.nominal.pddl
    edits: 4
    sha256: 084728792bcc084beb38e3a22559c53b444c6fa93817ac9719d6899edf6e0956
  - name: M5
    iteration: 5
    file: M5.yaml
    pddl:
      - M5.domain.pddl
      - M5.problem.nominal.pddl
    edits: 7
    sha256: 31c8821f2ecec032468abe7667ab379dc2172576c559725c760444b5b736740b
