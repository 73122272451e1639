# Index of the model hypotheses M0..MN written by hrrt redteam (load with hrrt.redteam.Hypotheses.load).
format: hrrt-hypotheses/1
model: household_cleaning
stop: saturation
iterations_run: 5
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
    edits: 12
    sha256: 22c1c930b339908c3516eaa35f8cbc39b32bf199f5c563123b03188c02dc8629
  - name: M2
    iteration: 2
    file: M2.yaml
    pddl:
      - M2.domain.pddl
      - M2.problem.nominal.pddl
    edits: 7
    sha256: 42881acda0f4adf2c3981be6c5de54b0fc509401e6a6dc587464c3c7e037618f
  - name: M3
    iteration: 3
    file: M3.yaml
    pddl:
      - M3.domain.pddl
      - M3.problem.nominal.pddl
    edits: 3
    sha256: 8189d71890d5526794254548033d21f82b6b3d1ffc0f3343c5b41e06795bde1d
  - name: M4
    iteration: 4
    file: M4.yaml
    pddl:
      - M4.domain.pddl
      - M4.problem.nominal.pddl
    edits: 1
    sha256: 12bc0894dc3cbfc35f2794c028e7c81d41342fd882a6dc6b85e17fa86620e1bd
