# Index of the model hypotheses M0..MN written by hrrt redteam (load with hrrt.redteam.Hypotheses.load).
format: hrrt-hypotheses/1
model: mars_science
stop: saturation
iterations_run: 1
members:
  - name: M0
    iteration: 0
    file: M0.yaml
    pddl:
      - M0.domain.pddl
      - M0.problem.nominal.pddl
    edits: 0
    sha256: f5fba991a609fdd6d6442e54b2934dac02b8f7dcf059d13e17e409edffba8d55
