# Index of the model hypotheses M0..MN written by hrrt redteam (load with hrrt.redteam.Hypotheses.load).
format: hrrt-hypotheses/1
model: lunar_outpost
stop: saturation
iterations_run: 3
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
    edits: 12
    sha256: bd8ddf2f747ac149154fd89a63641ac3f959759f458b0540861f25ba82a52dd3
  - name: M2
    iteration: 2
    file: M2.yaml
    pddl:
      - M2.domain.pddl
      - M2.problem.nominal.pddl
    edits: 1
    sha256: fd0f90d0c3d955fed1f719814bd763cb6fe89667b465917c5074c4db254e9a3d
