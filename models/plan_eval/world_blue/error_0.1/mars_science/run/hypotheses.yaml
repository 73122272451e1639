# Index of the model hypotheses M0..MN written by hrrt redteam (load with hrrt.redteam.Hypotheses.load).
format: hrrt-hypotheses/1
model: mars_science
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
    sha256: f5fba991a609fdd6d6442e54b2934dac02b8f7dcf059d13e17e409edffba8d55
  - name: M1
    iteration: 1
    file: M1.yaml
    pddl:
      - M1.domain.pddl
      - M1.problem.nominal.pddl
    edits: 8
    sha256: cace8892bcf3024b34b4489ad094ea08170d61a1f5ac3740f92705d1d028ba84
  - name: M2
    iteration: 2
    file: M2.yaml
    pddl:
      - M2.domain.pddl
      - M2.problem.nominal.pddl
    edits: 11
    sha256: 78a58a52454333003c9779db50aa402111bcfbae5ebef6f63f4660921573bf1c
  - name: M3
    iteration: 3
    file: M3.yaml
    pddl:
      - M3.domain.pddl
      - M3.problem.nominal.pddl
    edits: 13
    sha256: 62fb859babc498cb49135811d41beda2b2d1d5330e18f5ff55ec84a488a13c07
  - name: M4
    iteration: 4
    file: M4.yaml
    pddl:
      - M4.domain.pddl
      - M4.problem.nominal.pddl
    edits: 4
    sha256: a3902aaccbbe08cf00f3281b45f82edd6719ce5f64e1124d82e8f93cc84ffe7b
