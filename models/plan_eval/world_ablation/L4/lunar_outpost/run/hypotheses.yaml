# Index of the model hypotheses M0..MN written by hrrt redteam (load with hrrt.redteam.Hypotheses.load).
format: hrrt-hypotheses/1
model: lunar_outpost
stop: saturation
iterations_run: 2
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
    edits: 6
    sha256: 279e80560b4acf59d25eadeeca30749604b02c02a3299d8caa605477a6e9eefd
