# Index of the model hypotheses M0..MN written by hrrt redteam (load with hrrt.redteam.Hypotheses.load).
format: hrrt-hypotheses/1
model: lunar_outpost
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
    sha256: 78446983800ef94c1bcf86bc7dae6ea5f72c5bde607cf5b179b9e95b2a50985c
  - name: M1
    iteration: 1
    file: M1.yaml
    pddl:
      - M1.domain.pddl
      - M1.problem.nominal.pddl
    edits: 10
    sha256: 8044a6dbe6716f3c4ba11dc064e26de386074735328f49f477ed9ba6d0bf981b
  - name: M2
    iteration: 2
    file: M2.yaml
    pddl:
      - M2.domain.pddl
      - M2.problem.nominal.pddl
    edits: 8
    sha256: 233d210dd2c8838509c1df48ae234b88cdec3726589de922fce4f54e939b989e
  - name: M3
    iteration: 3
    file: M3.yaml
    pddl:
      - M3.domain.pddl
      - M3.problem.nominal.pddl
    edits: 8
    sha256: 2b3e90fa4001d9a90ede33cbce5ae1afa02fcd742000200044ea73ce4797cd46
  - name: M4
    iteration: 4
    file: M4.yaml
    pddl:
      - M4.domain.pddl
      - M4.problem.nominal.pddl
    edits: 5
    sha256: 15b73edbba5f1a9a6f9c0af41851bc659a8cc6459dd3e82bb7d09dbe413a00a0
  - name: M5
    iteration: 5
    file: M5.yaml
    pddl:
      - M5.domain.pddl
      - M5.problem.nominal.pddl
    edits: 1
    sha256: 13fc5df562d2b5dec44b6f19bc45f4143d1cc364094d16a6e619aea4edc32ff4
