# Index of the model hypotheses M0..MN written by hrrt redteam (load with hrrt.redteam.Hypotheses.load).
format: hrrt-hypotheses/1
model: ai_captain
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
    sha256: 60538309fb513b4088e6328a699225ee36887a6b59fb91e105da5a0f82dfd082
  - name: M1
    iteration: 1
    file: M1.yaml
    pddl:
      - M1.domain.pddl
      - M1.problem.nominal.pddl
    edits: 9
    sha256: c012956f0f8eb5e14ba2fb2e0373a379dca22235ac96be0bf197445233b1da0a
  - name: M2
    iteration: 2
    file: M2.yaml
    pddl:
      - M2.domain.pddl
      - M2.problem.nominal.pddl
    edits: 8
    sha256: 0673cf0abd7924f41eb220fb08358b58c76b0727718ee4002677d2e484b39118
  - name: M3
    iteration: 3
    file: M3.yaml
    pddl:
      - M3.domain.pddl
      - M3.problem.nominal.pddl
    edits: 6
    sha256: 7244e5f7bd30846abd1e5b501318819076db9267882071503b7d56be09b057b3
  - name: M4
    iteration: 4
    file: M4.yaml
    pddl:
      - M4.domain.pddl
      - M4.problem.nominal.pddl
    edits: 7
    sha256: 945774c23463333741d0158307dcc23070428ebcbd8490c40fd897a0f828b7e8
  - name: M5
    iteration: 5
    file: M5.yaml
    pddl:
      - M5.domain.pddl
      - M5.problem.nominal.pddl
    edits: 6
    sha256: 4792a056138f8627540421d77f15caa5291124ab95b85f8b2533ff984807c724
