# Index of the model hypotheses M0..MN written by hrrt redteam (load with hrrt.redteam.Hypotheses.load).
format: hrrt-hypotheses/1
model: ai_captain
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
    sha256: 60538309fb513b4088e6328a699225ee36887a6b59fb91e105da5a0f82dfd082
  - name: M1
    iteration: 1
    file: M1.yaml
    pddl:
      - M1.domain.pddl
      - M1.problem.nominal.pddl
    edits: 27
    sha256: 61ca16ba1c2555fac8c3131872025e16321a38b7c4f56cfaf602cf0fd238e974
  - name: M2
    iteration: 2
    file: M2.yaml
    pddl:
      - M2.domain.pddl
      - M2.problem.nominal.pddl
    edits: 19
    sha256: e0d9f246f66f487b722ca42c4d6c904bacdda7fbbe25958857955d86c308d82c
  - name: M3
    iteration: 3
    file: M3.yaml
    pddl:
      - M3.domain.pddl
      - M3.problem.nominal.pddl
    edits: 1
    sha256: 6d6c8878ca21f000975bdba068b11b64fae139d4c27d35b58fd5cdf0eff967af
