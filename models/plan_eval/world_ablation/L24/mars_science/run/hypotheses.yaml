# Index of the model hypotheses M0..MN written by hrrt redteam (load with hrrt.redteam.Hypotheses.load).
format: hrrt-hypotheses/1
model: mars_science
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
    sha256: f5fba991a609fdd6d6442e54b2934dac02b8f7dcf059d13e17e409edffba8d55
  - name: M1
    iteration: 1
    file: M1.yaml
    pddl:
      - M1.domain.pddl
      - M1.problem.nominal.pddl
    edits: 3
    sha256: 3fa7ea88814eac7aeb0ae6d6c76aefb534c4ad316a9bfde67f79f6882a4cdf8d
  - name: M2
    iteration: 2
    file: M2.yaml
    pddl:
      - M2.domain.pddl
      - M2.problem.nominal.pddl
    edits: 3
    sha256: 0577832a308fd582809baa6c33d826cbd65b92f99163e41495c83da540ce9ec4
